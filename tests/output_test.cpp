// Mesh writers: exact PLY headers, round trips through readPly and small independent parsers
// for OBJ/OFF/STL, atomicity and errors that name the file.
#include "output/output.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

#include "common/error.hpp"

using namespace isocurate;
namespace fs = std::filesystem;

namespace {

/// A fresh empty directory per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("isocurate_output_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path operator/(const std::string& name) const { return path_ / name; }
  const fs::path& path() const { return path_; }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  fs::path path_;
};

/// An irregular closed mesh (octahedron) with float-exact coordinates and random attributes.
Mesh octahedron(MeshAttributes* attr) {
  Mesh m;
  m.vertices = {{1.5, 0, 0}, {-1.25, 0, 0}, {0, 2.0625, 0}, {0, -1, 0}, {0, 0, 3.75}, {0, 0, -0.5}};
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                 {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  if (attr) {
    std::mt19937 rng(4);
    auto rgb = [&] { return Rgb{std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())}; };
    attr->vertexColors.clear();
    attr->faceColors.clear();
    attr->faceLabels.clear();
    for (std::size_t i = 0; i < m.vertices.size(); ++i) attr->vertexColors.push_back(rgb());
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      attr->faceColors.push_back(rgb());
      attr->faceLabels.push_back(int(rng() % 2000) - 1000);  // negative labels too
    }
  }
  return m;
}

/// A bigger mesh with arbitrary (non-float) coordinates: written in single precision.
Mesh randomMesh(int nv, int nt) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-100, 100);
  Mesh m;
  for (int i = 0; i < nv; ++i) m.vertices.push_back({u(rng), u(rng), u(rng)});
  for (int t = 0; t < nt; ++t)
    m.triangles.push_back({int(rng() % nv), int(rng() % nv), int(rng() % nv)});
  return m;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void expectSameGeometry(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(float(a.vertices[i][k]), float(b.vertices[i][k]));
  EXPECT_EQ(a.triangles, b.triangles);
}

const char* kFullHeader =
    "ply\n"
    "format binary_little_endian 1.0\n"
    "comment written by isocurate\n"
    "element vertex 6\n"
    "property float x\n"
    "property float y\n"
    "property float z\n"
    "property uchar red\n"
    "property uchar green\n"
    "property uchar blue\n"
    "element face 8\n"
    "property list uchar int vertex_indices\n"
    "property int label\n"
    "property uchar red\n"
    "property uchar green\n"
    "property uchar blue\n"
    "end_header\n";

}  // namespace

TEST(MeshFormat, FromExtension) {
  EXPECT_EQ(meshFormatFromPath("a/b.ply"), MeshFormat::PlyBinary);
  EXPECT_EQ(meshFormatFromPath("b.PLY", true), MeshFormat::PlyAscii);
  EXPECT_EQ(meshFormatFromPath("b.obj"), MeshFormat::Obj);
  EXPECT_EQ(meshFormatFromPath("b.Off"), MeshFormat::Off);
  EXPECT_EQ(meshFormatFromPath("b.stl"), MeshFormat::Stl);
  EXPECT_FALSE(meshFormatFromPath("b.vtk"));
  EXPECT_FALSE(meshFormatFromPath("ply"));
}

TEST(Ply, BinaryHeaderAndLayoutAreExact) {
  TempDir dir;
  MeshAttributes attr;
  const Mesh m = octahedron(&attr);
  writeMesh(m, dir / "m.ply", MeshFormat::PlyBinary, attr);
  const std::string bytes = slurp(dir / "m.ply");
  const std::string header = kFullHeader;
  ASSERT_EQ(bytes.substr(0, header.size()), header);
  // Body: 6 × (3 floats + 3 uchar) + 8 × (uchar count + 3 int + int label + 3 uchar).
  EXPECT_EQ(bytes.size(), header.size() + 6 * 15 + 8 * 20);
  // Little-endian floats in place: vertex 2's y is 2.0625, then its colour.
  float y;
  std::memcpy(&y, bytes.data() + header.size() + 2 * 15 + 4, 4);
  if constexpr (std::endian::native == std::endian::little) {
    EXPECT_EQ(y, 2.0625f);
    std::int32_t label;
    std::memcpy(&label, bytes.data() + header.size() + 6 * 15 + 3 * 20 + 13, 4);
    EXPECT_EQ(label, attr.faceLabels[3]);
  }
  EXPECT_EQ(std::uint8_t(bytes[header.size() + 2 * 15 + 12]), attr.vertexColors[2][0]);
  EXPECT_EQ(std::uint8_t(bytes[header.size() + 6 * 15]), 3);  // first face's count
}

TEST(Ply, HeaderCarriesOnlyTheGivenAttributes) {
  TempDir dir;
  MeshAttributes attr;
  const Mesh m = octahedron(&attr);
  attr.vertexColors.clear();
  attr.faceColors.clear();
  writeMesh(m, dir / "labels.ply", MeshFormat::PlyAscii, attr);
  const std::string text = slurp(dir / "labels.ply");
  const std::string expected =
      "ply\n"
      "format ascii 1.0\n"
      "comment written by isocurate\n"
      "element vertex 6\n"
      "property float x\n"
      "property float y\n"
      "property float z\n"
      "element face 8\n"
      "property list uchar int vertex_indices\n"
      "property int label\n"
      "end_header\n"
      "1.5 0 0\n";
  EXPECT_EQ(text.substr(0, expected.size()), expected);
  EXPECT_NE(text.find("\n3 0 2 4 " + std::to_string(attr.faceLabels[0]) + "\n"), std::string::npos);
}

TEST(Ply, RoundTripsWithAttributesInBothEncodings) {
  TempDir dir;
  for (MeshFormat f : {MeshFormat::PlyBinary, MeshFormat::PlyAscii}) {
    MeshAttributes attr;
    const Mesh m = octahedron(&attr);
    writeMesh(m, dir / "m.ply", f, attr);
    MeshAttributes back;
    const Mesh r = readPly(dir / "m.ply", &back);
    expectSameGeometry(m, r);
    EXPECT_EQ(back.vertexColors, attr.vertexColors);
    EXPECT_EQ(back.faceLabels, attr.faceLabels);
    EXPECT_EQ(back.faceColors, attr.faceColors);
    // Without attributes nothing comes back.
    writeMesh(m, dir / "bare.ply", f);
    MeshAttributes none;
    expectSameGeometry(m, readPly(dir / "bare.ply", &none));
    EXPECT_TRUE(none.vertexColors.empty() && none.faceLabels.empty() && none.faceColors.empty());
  }
}

TEST(Ply, AsciiAndBinaryCarryTheSameFloats) {
  // Arbitrary double coordinates are stored as the nearest float in both encodings.
  TempDir dir;
  const Mesh m = randomMesh(3000, 5000);
  writeMesh(m, dir / "b.ply", MeshFormat::PlyBinary);
  writeMesh(m, dir / "a.ply", MeshFormat::PlyAscii);
  const Mesh b = readPly(dir / "b.ply"), a = readPly(dir / "a.ply");
  expectSameGeometry(m, b);
  expectSameGeometry(b, a);
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    EXPECT_EQ(a.vertices[i], b.vertices[i]);  // bit-identical after reading
}

TEST(Ply, ReaderAcceptsOtherWritersConventions) {
  // Quads (fan-triangulated), double coordinates, float colours, extra properties/elements,
  // CRLF line ends, and vertex_index as the list name.
  TempDir dir;
  const std::string text =
      "ply\r\nformat ascii 1.0\r\ncomment other tool\r\n"
      "element vertex 4\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\n"
      "property float nx\r\nproperty float red\r\nproperty float green\r\nproperty float blue\r\n"
      "element face 1\r\nproperty list uint8 int32 vertex_index\r\n"
      "element edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\n"
      "end_header\r\n"
      "0 0 0 1 1 0 0\r\n1 0 0 1 0 1 0\r\n1 1 0 1 0 0 1\r\n0 1 0.125 1 0.5 0.5 0.5\r\n"
      "4 0 1 2 3\r\n0 1\r\n";
  std::ofstream(dir / "q.ply", std::ios::binary) << text;
  MeshAttributes attr;
  const Mesh m = readPly(dir / "q.ply", &attr);
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[3], (Vec3{0, 1, 0.125}));
  EXPECT_EQ(m.triangles, (std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}}));
  ASSERT_EQ(attr.vertexColors.size(), 4u);
  EXPECT_EQ(attr.vertexColors[0], (Rgb{255, 0, 0}));
  EXPECT_EQ(attr.vertexColors[3], (Rgb{128, 128, 128}));
}

TEST(Ply, ReaderRejectsBadFilesNamingThem) {
  TempDir dir;
  MeshAttributes attr;
  const Mesh m = octahedron(&attr);
  writeMesh(m, dir / "good.ply", MeshFormat::PlyBinary, attr);
  const std::string good = slurp(dir / "good.ply");
  // `problem`: a fragment the message must hold ('|' separates alternatives).
  auto expectError = [&](const std::string& name, const std::string& bytes,
                         const std::string& problem) {
    const fs::path p = dir / name;
    std::ofstream(p, std::ios::binary) << bytes;
    try {
      readPly(p);
      ADD_FAILURE() << name << ": no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(p.string()), std::string::npos) << what;
      bool found = false;
      std::istringstream alternatives(problem);
      for (std::string a; std::getline(alternatives, a, '|');)
        found |= what.find(a) != std::string::npos;
      EXPECT_TRUE(found) << what;
    }
  };
  expectError("truncated.ply", good.substr(0, good.size() - 7), "truncated");
  std::string lying = good;
  lying.replace(lying.find("element vertex 6"), 16, "element vertex 9");
  // More vertices than stored: the faces are read as vertices, then the body runs out or the
  // misread indices point nowhere.
  expectError("lying.ply", lying, "truncated|refers to vertex");
  std::string fewer = good;
  fewer.replace(fewer.find("element face 8"), 14, "element face 7");
  expectError("fewer.ply", fewer, "20 bytes beyond");
  expectError("trailing.ply", good + "junk", "4 bytes beyond");
  std::string absurd = good;
  absurd.replace(absurd.find("element face 8"), 14, "element face 800000000000");
  expectError("absurd.ply", absurd, "declares");
  expectError("notply.ply", "solid x\nfacet\n", "not a PLY");
  expectError("noend.ply", "ply\nformat ascii 1.0\nelement vertex 1\n", "end_header");
  expectError("bigendian.ply", "ply\nformat binary_big_endian 1.0\nelement vertex 0\nend_header\n",
              "unsupported");
  const std::string asciiHead =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  expectError("index.ply", asciiHead + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "refers to vertex 3");
  expectError("nan.ply", asciiHead + "0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", "non-finite");
  expectError("word.ply", asciiHead + "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", "bad number");
  EXPECT_THROW(readPly(dir / "missing.ply"), InputError);
}

TEST(Obj, ParsesBackWithAnIndependentReader) {
  TempDir dir;
  const Mesh m = randomMesh(200, 300);
  writeMesh(m, dir / "m.obj", MeshFormat::Obj);
  std::ifstream in(dir / "m.obj");
  Mesh r;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::string key;
    w >> key;
    if (key == "v") {
      Vec3 p;
      w >> p.x >> p.y >> p.z;
      r.vertices.push_back(p);
    } else if (key == "f") {
      std::array<int, 3> t;
      w >> t[0] >> t[1] >> t[2];
      r.triangles.push_back({t[0] - 1, t[1] - 1, t[2] - 1});  // OBJ is 1-based
    } else {
      EXPECT_EQ(key, "#");
    }
  }
  expectSameGeometry(m, r);
}

TEST(Off, ParsesBackWithFaceAndVertexColours) {
  TempDir dir;
  MeshAttributes attr;
  const Mesh m = octahedron(&attr);
  for (bool vertexColours : {false, true}) {
    MeshAttributes a = attr;
    if (!vertexColours) a.vertexColors.clear();
    writeMesh(m, dir / "m.off", MeshFormat::Off, a);
    std::ifstream in(dir / "m.off");
    std::string magic;
    std::size_t nv, nf, ne;
    in >> magic >> nv >> nf >> ne;
    EXPECT_EQ(magic, vertexColours ? "COFF" : "OFF");
    ASSERT_EQ(nv, m.vertices.size());
    ASSERT_EQ(nf, m.triangles.size());
    EXPECT_EQ(ne, 0u);
    Mesh r;
    for (std::size_t i = 0; i < nv; ++i) {
      Vec3 p;
      in >> p.x >> p.y >> p.z;
      r.vertices.push_back(p);
      if (vertexColours) {
        int c[4];
        in >> c[0] >> c[1] >> c[2] >> c[3];
        for (int k = 0; k < 3; ++k) EXPECT_EQ(c[k], a.vertexColors[i][k]);
        EXPECT_EQ(c[3], 255);
      }
    }
    for (std::size_t t = 0; t < nf; ++t) {
      int n, rgb[3];
      std::array<int, 3> tri;
      in >> n >> tri[0] >> tri[1] >> tri[2] >> rgb[0] >> rgb[1] >> rgb[2];
      EXPECT_EQ(n, 3);
      r.triangles.push_back(tri);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(rgb[k], a.faceColors[t][k]);
    }
    ASSERT_TRUE(in);
    std::string rest;
    in >> rest;
    EXPECT_TRUE(rest.empty());
    expectSameGeometry(m, r);
  }
}

TEST(Stl, BinaryLayoutCountsAndNormals) {
  TempDir dir;
  const Mesh m = octahedron(nullptr);
  writeMesh(m, dir / "m.stl", MeshFormat::Stl);
  const std::string bytes = slurp(dir / "m.stl");
  const std::size_t n = m.triangles.size();
  ASSERT_EQ(bytes.size(), 84 + 50 * n);
  EXPECT_NE(bytes.compare(0, 5, "solid"), 0);  // would be mistaken for ASCII STL
  if constexpr (std::endian::native != std::endian::little) GTEST_SKIP();
  std::uint32_t count;
  std::memcpy(&count, bytes.data() + 80, 4);
  EXPECT_EQ(count, n);
  for (std::size_t t = 0; t < n; ++t) {
    float f[12];
    std::memcpy(f, bytes.data() + 84 + 50 * t, sizeof f);
    const Vec3 normal{f[0], f[1], f[2]};
    const auto& tri = m.triangles[t];
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ((Vec3{f[3 + 3 * k], f[4 + 3 * k], f[5 + 3 * k]}), m.vertices[tri[k]]);
    // The octahedron is oriented outward: normals point away from its interior point 0.
    const Vec3 a = m.vertices[tri[0]], b = m.vertices[tri[1]], c = m.vertices[tri[2]];
    EXPECT_NEAR(norm(normal), 1, 1e-6);
    EXPECT_NEAR(norm(normal - normalized(cross(b - a, c - a))), 0, 1e-6);
    EXPECT_GT(dot(normal, a), 0);
  }
}

TEST(WriteMesh, FailsCleanlyAndAtomically) {
  TempDir dir;
  const Mesh m = octahedron(nullptr);
  // A parent that is a regular file: no process (root included) can create the output.
  std::ofstream(dir / "plain") << "x";
  const fs::path bad = dir / "plain" / "m.ply";
  for (MeshFormat f : {MeshFormat::PlyBinary, MeshFormat::Obj, MeshFormat::Stl}) {
    try {
      writeMesh(m, bad, f);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(writeMesh(m, dir.path() / "nowhere" / "m.off", MeshFormat::Off), InputError);
  EXPECT_EQ(dir.files(), std::vector<std::string>{"plain"});
  // Bad attributes are refused before anything is written; an existing file stays intact.
  writeMesh(m, dir / "keep.ply", MeshFormat::PlyBinary);
  const std::string before = slurp(dir / "keep.ply");
  MeshAttributes wrong;
  wrong.faceLabels = {1, 2, 3};
  EXPECT_THROW(writeMesh(m, dir / "keep.ply", MeshFormat::PlyBinary, wrong), std::invalid_argument);
  Mesh broken = m;
  broken.triangles.push_back({0, 1, 6});
  EXPECT_THROW(writeMesh(broken, dir / "keep.ply", MeshFormat::Stl), std::invalid_argument);
  EXPECT_EQ(slurp(dir / "keep.ply"), before);
  EXPECT_EQ(dir.files(), (std::vector<std::string>{"keep.ply", "plain"}));
}
