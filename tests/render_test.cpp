// Pictures (render stage): real pixels against geometry known in closed form — a sphere's disc,
// occlusion, colour areas, a through-hole block seen down its hole — plus determinism, the
// automatic view, PNG round trips and the CLI on the bundled 1GRM.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "common/error.hpp"
#include "curation/curation.hpp"
#include "output/output.hpp"
#include "pipeline/pipeline.hpp"
#include "render/render.hpp"
#include "synth/synth.hpp"
#include "cli_support.hpp"

namespace isocurate {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;
constexpr Rgb kBlack{0, 0, 0}, kWhite{255, 255, 255};

/// Icosphere (vertices on the sphere): subdivided icosahedron, outward triangles.
Mesh icosphere(double radius, int levels) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  Mesh m;
  for (Vec3 v : {Vec3{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                 {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}})
    m.vertices.push_back(radius * normalized(v));
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto [it, fresh] = mid.emplace(std::minmax(a, b), int(m.vertices.size()));
      if (fresh) m.vertices.push_back(radius * normalized(m.vertices[a] + m.vertices[b]));
      return it->second;
    };
    std::vector<std::array<int, 3>> next;
    for (auto [a, b, c] : m.triangles) {
      const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.insert(next.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    m.triangles = next;
  }
  return m;
}

/// Unlit: every covered sample gets exactly its face colour, so coverage can be measured.
RenderOptions flat(int w, int h) {
  RenderOptions o;
  o.width = w, o.height = h, o.supersample = 4, o.outlines = false;
  o.ambient = 1, o.diffuse = 0, o.specular = 0;
  o.background = kBlack;
  return o;
}

MeshAttributes uniform(const Mesh& m, Rgb c) {
  MeshAttributes a;
  a.faceColors.assign(m.triangles.size(), c);
  return a;
}

/// Covered pixels, counting a partly covered pixel by its fraction (green channel / 200).
double coveredPixels(const Image& img) {
  double s = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) s += img.at(x, y)[1] / 200.0;
  return s;
}

TEST(Render, ImageHasTheRequestedSizeAndIsNotBlank) {
  const Mesh s = icosphere(10, 3);
  Camera cam;
  cam.eye = {0, -60, 0}, cam.target = {}, cam.up = {0, 0, 1};
  RenderOptions o;
  o.width = 123, o.height = 77;
  const Image img = renderMesh(s, {}, cam, o);
  EXPECT_EQ(img.width, 123);
  EXPECT_EQ(img.height, 77);
  ASSERT_EQ(img.rgb.size(), 3u * 123 * 77);
  int background = 0, grey = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgb c = img.at(x, y);
      background += c == o.background;
      grey += c[0] == c[1] && c[1] == c[2] && c[0] < 250;  // the rest colour is a neutral grey
    }
  EXPECT_GT(background, img.width * img.height / 4);
  EXPECT_GT(grey, img.width * img.height / 10);
  // Shaded, not flat: the lit centre is brighter than near the silhouette.
  EXPECT_GT(img.at(61 - 5, 38 - 5)[0], img.at(61 + 18, 38 + 8)[0] + 20);
}

TEST(Render, SphereCoversTheAnalyticDisc) {
  const double r = 10, d = 50;
  const Mesh s = icosphere(r, 5);
  const MeshAttributes a = uniform(s, {200, 200, 200});
  Camera cam;
  cam.eye = {0, 0, d}, cam.target = {}, cam.up = {0, 1, 0}, cam.fovYDeg = 40;
  const int h = 300;
  // Perspective: the silhouette is the cone tangent to the sphere, half-angle asin(r/d).
  const double rpx = 0.5 * h * std::tan(std::asin(r / d)) / std::tan(20 * std::numbers::pi / 180);
  const double persp = coveredPixels(renderMesh(s, a, cam, flat(h, h)));
  EXPECT_NEAR(persp, std::numbers::pi * rpx * rpx, 0.01 * std::numbers::pi * rpx * rpx);
  // Orthographic: a disc of radius r in a picture orthoHeight high.
  cam.fovYDeg = 0, cam.orthoHeight = 30;
  const double opx = r * h / cam.orthoHeight;
  const double ortho = coveredPixels(renderMesh(s, a, cam, flat(h, h)));
  EXPECT_NEAR(ortho, std::numbers::pi * opx * opx, 0.01 * std::numbers::pi * opx * opx);
}

/// A square in the plane z = height, side 2 half, centred at (cx, cy).
void addSquare(Mesh& m, MeshAttributes& a, Vec3 c, double half, Rgb color) {
  const int b = int(m.vertices.size());
  for (Vec3 d : {Vec3{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}}) m.vertices.push_back(c + d);
  m.triangles.push_back({b, b + 1, b + 2});
  m.triangles.push_back({b, b + 2, b + 3});
  a.faceColors.insert(a.faceColors.end(), 2, color);
}

TEST(Render, ZBufferKeepsTheNearestSurfaceWhateverTheOrder) {
  const Rgb red{255, 0, 0}, blue{0, 0, 255};
  Camera cam;
  cam.eye = {0, 0, 50}, cam.target = {}, cam.up = {0, 1, 0}, cam.fovYDeg = 30;
  for (bool nearFirst : {true, false}) {
    Mesh m;
    MeshAttributes a;
    if (nearFirst) addSquare(m, a, {0, 0, 5}, 3, red);
    addSquare(m, a, {0, 0, -5}, 8, blue);
    if (!nearFirst) addSquare(m, a, {0, 0, 5}, 3, red);
    const Image img = renderMesh(m, a, cam, flat(100, 100));
    SCOPED_TRACE(nearFirst);
    EXPECT_EQ(img.at(50, 50), red);   // the near square covers the far one
    EXPECT_EQ(img.at(50, 30), blue);  // outside the near square the far one shows
    EXPECT_EQ(img.at(2, 2), kBlack);  // outside both: background
  }
}

TEST(Render, ColoursTakeTheirShareOfTheVisibleArea) {
  // A 30 × 20 rectangle: the left 9 units red, the rest green (30% / 70%), seen head on.
  Mesh m;
  MeshAttributes a;
  auto strip = [&](double x0, double x1, Rgb c) {
    const int b = int(m.vertices.size());
    for (Vec3 v : {Vec3{x0, -10, 0}, {x1, -10, 0}, {x1, 10, 0}, {x0, 10, 0}}) m.vertices.push_back(v);
    m.triangles.push_back({b, b + 1, b + 2}), m.triangles.push_back({b, b + 2, b + 3});
    a.faceColors.insert(a.faceColors.end(), 2, c);
  };
  strip(-15, -6, {200, 0, 0});
  strip(-6, 15, {0, 200, 0});
  Camera cam;
  cam.eye = {0, 0, 40}, cam.target = {}, cam.up = {0, 1, 0}, cam.fovYDeg = 0, cam.orthoHeight = 40;
  const Image img = renderMesh(m, a, cam, flat(200, 200));
  double red = 0, green = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) red += img.at(x, y)[0] / 200.0, green += img.at(x, y)[1] / 200.0;
  const double px = 200.0 / 40;  // pixels per unit
  EXPECT_NEAR(red, 9 * 20 * px * px, 0.01 * 9 * 20 * px * px);
  EXPECT_NEAR(green, 21 * 20 * px * px, 0.01 * 21 * 20 * px * px);
}

TEST(Render, DeterministicAcrossThreadCounts) {
  const Mesh s = icosphere(10, 4);
  MeshAttributes a = uniform(s, colors::kPocketWall);
  for (std::size_t t = 0; t < s.triangles.size(); t += 7) a.faceColors[t] = colors::kTunnelMouth;
  const Camera cam = autoCamera(s, autoView(s, a));
  RenderOptions o;
  o.width = 150, o.height = 120;
  const Image many = renderMesh(s, a, cam, o);
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const Image single = renderMesh(s, a, cam, o);
  EXPECT_EQ(many.rgb, single.rgb);
}

TEST(Render, AutoCameraFramesTheWholeSurface) {
  const Mesh s = icosphere(10, 3);
  for (double az : {0.0, 70.0, 200.0})
    for (double el : {0.0, 45.0, -80.0}) {
      ViewOptions vo;
      vo.azimuthDeg = az, vo.elevationDeg = el, vo.aspect = 2;
      const Camera cam = autoCamera(s, autoView(s, {}), vo);
      const Image img = renderMesh(s, uniform(s, {200, 200, 200}), cam, flat(200, 100));
      SCOPED_TRACE(std::to_string(az) + " " + std::to_string(el));
      double border = 0;
      for (int x = 0; x < 200; ++x) border += img.at(x, 0)[1] + img.at(x, 99)[1];
      for (int y = 0; y < 100; ++y) border += img.at(0, y)[1] + img.at(199, y)[1];
      EXPECT_EQ(border, 0);  // nothing cut off
      // ... and it is not tiny: the sphere fills most of the height (frame fill 0.92).
      EXPECT_GT(coveredPixels(img), 0.5 * std::numbers::pi * 40 * 40);
    }
}

/// The through-hole block of DESIGN.md §8 (hole of radius 5 Å along z), analysed as the CLI does.
struct Block {
  Shape shape;
  SurfaceAnalysis a;
  ColoredMesh cm;
};
const Block& block() {
  static const Block b = [] {
    ShapeOptions so;
    so.kind = ShapeKind::ThroughHoleBlock;
    Block r{makeShape(so), {}, {}};
    r.a = analyzeSurface(padVolume(r.shape.volume), r.shape.isovalue, {});
    r.cm = featureMesh(r.a.restricted, r.a.features);
    return r;
  }();
  return b;
}

bool reddish(Rgb c) { return c[0] > 120 && c[0] > 2 * c[1] && c[0] > 2 * c[2]; }
bool yellowish(Rgb c) { return c[0] > 100 && c[1] > 0.6 * c[0] && c[2] < 0.3 * c[1]; }

TEST(Render, ThroughHoleBlockIsSeenDownItsHole) {
  const Block& b = block();
  ASSERT_TRUE(b.a.restricted.report.ok());
  const View v = autoView(b.cm.mesh, b.cm.attributes);
  EXPECT_EQ(v.feature, 1);
  EXPECT_EQ(v.mouths, 2);
  EXPECT_GT(std::fabs(v.direction.z), 0.97);  // along the hole's axis
  const Vec3 hole = b.shape.truth.features.at(0).center;
  EXPECT_LT(std::hypot(v.target.x - hole.x, v.target.y - hole.y), 1.0);
  const Camera cam = autoCamera(b.cm.mesh, v);
  RenderOptions o;
  o.width = 200, o.height = 160;
  o.mouthOpacity = 1;  // opaque mouth patches: red at the centre
  const Image opaque = renderMesh(b.cm.mesh, b.cm.attributes, cam, o);
  for (int dy = -4; dy <= 4; dy += 4)
    for (int dx = -4; dx <= 4; dx += 4) EXPECT_TRUE(reddish(opaque.at(100 + dx, 80 + dy))) << dx << " " << dy;
  EXPECT_FALSE(reddish(opaque.at(100, 20)));  // the block's face above the hole is not a mouth
  // Mouths hidden: the hole is open, the background shows at the very centre, and the yellow
  // tunnel wall is seen in perspective around it.
  o.mouthOpacity = 0;
  const Image open = renderMesh(b.cm.mesh, b.cm.attributes, cam, o);
  EXPECT_EQ(open.at(100, 80), o.background);
  int yellow = 0, yellowFar = 0;
  for (int y = 0; y < open.height; ++y)
    for (int x = 0; x < open.width; ++x)
      if (yellowish(open.at(x, y))) ++yellow, yellowFar += std::hypot(x - 100, y - 80) > 30;
  EXPECT_GT(yellow, 15);     // a thin ring at a 30° field of view
  EXPECT_EQ(yellowFar, 0);   // only around the hole
  // Half transparent: between the two.
  o.mouthOpacity = 0.5;
  const Rgb half = renderMesh(b.cm.mesh, b.cm.attributes, cam, o).at(100, 80);
  EXPECT_GT(half[0], 200);
  EXPECT_GT(half[1], 60);
  EXPECT_LT(half[1], 200);
}

TEST(Render, ThroughHoleMouthTakesItsShareOfThePicture) {
  // Orthographic, head on: the opening (π r², r = 5 Å) over the block's face (40 × 40 Å with
  // edges rounded by 2 Å) is ≈ 4.9% of the surface's pixels; the jagged patch projects to
  // about the disc.
  const Block& b = block();
  ViewOptions vo;
  vo.fovYDeg = 0, vo.aspect = 1;
  const Camera cam = autoCamera(b.cm.mesh, autoView(b.cm.mesh, b.cm.attributes), vo);
  RenderOptions o;
  o.width = o.height = 300, o.mouthOpacity = 1, o.outlines = false, o.background = kBlack;
  const Image img = renderMesh(b.cm.mesh, b.cm.attributes, cam, o);
  int fg = 0, red = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) fg += img.at(x, y) != kBlack, red += reddish(img.at(x, y));
  const double r = 0.25 * 20, face = 40.0 * 40.0 - (4 - std::numbers::pi) * 2 * 2;
  const double expected = std::numbers::pi * r * r / face;
  EXPECT_NEAR(double(red) / fg, expected, 0.15 * expected);
}

TEST(Render, BeforeAfterUsesTheSameViewAndShowsTheFills) {
  // Noisy block: curation fills the little bump pockets blue; the hole stays.
  ShapeOptions so;
  so.kind = ShapeKind::ThroughHoleBlock, so.noise = 1;
  const Shape sh = makeShape(so);
  const SurfaceAnalysis a = analyzeSurface(padVolume(sh.volume), sh.isovalue, {});
  const ColoredMesh before = featureMesh(a.restricted, a.features);
  const Curation cu = fillFeatures(a.restricted, a.features, noiseFeatureIds(a.features));
  ASSERT_GT(cu.filledCells, 0);
  const ColoredMesh after = curatedMesh(cu);
  ViewOptions vo;
  vo.elevationDeg = 35, vo.azimuthDeg = 30;
  const Camera cam = autoCamera(before.mesh, autoView(before.mesh, before.attributes), vo);
  RenderOptions o;
  o.width = 160, o.height = 120;
  const Image pair = sideBySide(renderMesh(before.mesh, before.attributes, cam, o),
                                renderMesh(after.mesh, after.attributes, cam, o), kWhite, 8);
  EXPECT_EQ(pair.width, 2 * 160 + 8);
  EXPECT_EQ(pair.height, 120);
  auto bluish = [](Rgb c) { return c[2] > 100 && c[2] > 1.5 * c[0] && c[2] > 1.3 * c[1]; };
  int blueLeft = 0, blueRight = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) blueLeft += bluish(pair.at(x, y)), blueRight += bluish(pair.at(168 + x, y));
  EXPECT_EQ(blueLeft, 0);
  EXPECT_GT(blueRight, 0);
}

TEST(Render, RejectsBadInput) {
  const Mesh s = icosphere(10, 1);
  Camera cam;
  RenderOptions o;
  o.width = 0;
  EXPECT_THROW(renderMesh(s, {}, cam, o), std::invalid_argument);
  MeshAttributes a;
  a.faceColors.resize(3);
  EXPECT_THROW(renderMesh(s, a, cam, {}), std::invalid_argument);
  cam.eye = cam.target;
  EXPECT_THROW(renderMesh(s, {}, cam, {}), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// PNG files and the CLI.

TEST(Png, RoundTripAndAtomicFailure) {
  TempDir dir;
  Image img;
  img.width = 7, img.height = 5;
  for (int i = 0; i < 7 * 5 * 3; ++i) img.rgb.push_back(std::uint8_t(i * 37));
  writePng(dir / "a.png", img.width, img.height, img.rgb);
  int w = 0, h = 0;
  EXPECT_EQ(readPng(dir / "a.png", w, h), img.rgb);
  EXPECT_EQ(w, 7);
  EXPECT_EQ(h, 5);
  EXPECT_THROW(writePng(dir / "missing" / "b.png", 7, 5, img.rgb), InputError);
  EXPECT_FALSE(fs::exists(dir / "missing"));
  EXPECT_THROW(writePng(dir / "c.png", 8, 5, img.rgb), InputError);
  EXPECT_FALSE(fs::exists(dir / "c.png"));
  std::ofstream(dir / "bad.png") << "not a png";
  EXPECT_THROW(readPng(dir / "bad.png", w, h), InputError);
}

/// Exit status of `isocurate ARGS`; its standard output in *out.
int exitStatus(const std::string& args, const TempDir& dir, std::string* out = nullptr) {
  const testing::RunResult r = testing::runCli(args, dir);
  if (out) *out = r.out;
  return r.status;
}

TEST(RenderCommand, GramicidinChannelPicture) {
  TempDir dir;
  const fs::path pdb = fs::path(ISOCURATE_SAMPLE_DIR) / "1GRM.pdb", png = dir / "x.png";
  std::string out;
  ASSERT_EQ(exitStatus("render " + pdb.string() + " -o " + png.string() + " --size 320x240 --json", dir, &out), 0);
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["feature"], 1);
  EXPECT_EQ(j["mouths"], 2);  // the channel (DESIGN.md §9): looked down from one of its mouths
  ASSERT_TRUE(fs::exists(png));
  std::ifstream in(png, std::ios::binary);
  char sig[8];
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  int w = 0, h = 0;
  const std::vector<std::uint8_t> rgb = readPng(png, w, h);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 240);
  Image img{w, h, rgb};
  int bg = 0, red = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) bg += img.at(x, y) == kWhite, red += reddish(img.at(x, y));
  EXPECT_GT(bg, w * h / 10);
  EXPECT_LT(bg, w * h * 9 / 10);
  EXPECT_GT(red, 20);  // the channel mouth faces the camera

  // The PLY the features command writes renders with the same automatic view.
  const fs::path ply = dir / "s.ply", png2 = dir / "y.png";
  ASSERT_EQ(exitStatus("features " + pdb.string() + " --ply " + ply.string() + " -q", dir), 0);
  ASSERT_EQ(exitStatus("render " + ply.string() + " -o " + png2.string() + " --size 320x240 --json", dir, &out), 0);
  const auto j2 = nlohmann::json::parse(out);
  EXPECT_EQ(j2["feature"], 1);
  EXPECT_EQ(j2["mouths"], 2);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(j2["eye"][k].get<double>(), j["eye"][k].get<double>(), 0.01);
}

TEST(RenderCommand, BadInputLeavesNoFile) {
  TempDir dir;
  const fs::path pdb = fs::path(ISOCURATE_SAMPLE_DIR) / "1GRM.pdb";
  EXPECT_NE(exitStatus("render " + pdb.string() + " -o " + (dir / "x.jpg").string(), dir), 0);
  EXPECT_NE(exitStatus("render " + pdb.string() + " -o " + (dir / "x.png").string() + " --size 10", dir), 0);
  EXPECT_NE(exitStatus("render " + (dir / "none.pdb").string() + " -o " + (dir / "x.png").string(), dir), 0);
  EXPECT_FALSE(fs::exists(dir / "x.jpg"));
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

}  // namespace
}  // namespace isocurate
