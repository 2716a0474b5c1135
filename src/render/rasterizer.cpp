// The z-buffer rasterizer of render.hpp. The picture is cut into tiles of kTile × kTile pixels;
// each tile renders its binned triangles (in mesh order, so the result does not depend on the
// thread count) into its own supersampled buffers with an apron of `outline width` samples, so
// outlines need no neighbouring tile. Per sample: the nearest opaque fragment, and the two
// nearest mouth fragments, composited over it when they are in front (nearest two in front of
// the opaque surface = nearest two overall that are in front, so the order of arrival is free).
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "render/render.hpp"

namespace isocurate {
namespace {

constexpr int kTile = 32;  // output pixels per tile side
constexpr float kInf = std::numeric_limits<float>::infinity();
/// A depth jump larger than this fraction of the mesh radius is an outline (occluding contour).
constexpr double kDepthJump = 0.02;
constexpr float kOutlineShade = 0.18f;  // outline colour = shaded colour × this

struct F3 {
  float x = 0, y = 0, z = 0;
};
F3 toF3(Vec3 v) { return {float(v.x), float(v.y), float(v.z)}; }

/// Everything a tile needs: vertices in sample coordinates and view depth, view-space normals.
struct Frame {
  int width = 0, height = 0, s = 1, apron = 0;  // s: samples per pixel side
  std::vector<F3> screen;                        // (sx, sy, view depth) per vertex
  std::vector<F3> normal[2];                     // per vertex: from surface faces, mouth faces
  std::vector<std::uint8_t> layer;               // per face: 0 surface, 1 mouth
  std::vector<Rgb> color;                        // per face
  bool ortho = false;
  F3 light{}, eyeDir{0, 0, -1};  // view space: towards the light; towards the eye (ortho)
  float depthJump = 0;
  float scale = 1;  // perspective: samples per unit of x/z
  float nearZ = 0;  // perspective: triangles with a vertex nearer than this are skipped
};

/// View basis: x right, y up, z forward.
struct Basis {
  Vec3 r, u, f;
};
Basis viewBasis(const Camera& c) {
  const Vec3 f = normalized(c.target - c.eye);
  Vec3 up = c.up;
  if (norm(cross(f, up)) < 1e-9 * norm(up)) up = std::fabs(f.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{0, 1, 0};
  const Vec3 r = normalized(cross(f, up));
  return {r, cross(r, f), f};
}
Vec3 toView(const Basis& b, Vec3 v) { return {dot(v, b.r), dot(v, b.u), dot(v, b.f)}; }

void accumulateNormals(const Mesh& mesh, Frame& fr, const Basis& b) {
  std::vector<Vec3> n[2];
  for (auto& v : n) v.assign(mesh.vertices.size(), Vec3{});
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 a = mesh.vertices[tri[0]];
    const Vec3 fn = cross(mesh.vertices[tri[1]] - a, mesh.vertices[tri[2]] - a);  // 2 × area-weighted
    for (int v : tri) n[fr.layer[t]][v] += fn;
  }
  for (int l = 0; l < 2; ++l) {
    fr.normal[l].resize(mesh.vertices.size());
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) fr.normal[l][v] = toF3(toView(b, normalized(n[l][v])));
  }
}

Frame makeFrame(const Mesh& mesh, const MeshAttributes& attr, const Camera& cam, const RenderOptions& o) {
  Frame fr;
  fr.s = o.supersample, fr.width = o.width * fr.s, fr.height = o.height * fr.s;
  fr.apron = o.outlines ? fr.s : 0;
  fr.ortho = cam.orthographic();
  const Basis b = viewBasis(cam);
  const std::size_t nt = mesh.triangles.size();
  fr.layer.assign(nt, 0);
  fr.color.assign(nt, colors::kRest);
  for (std::size_t t = 0; t < nt; ++t) {
    if (!attr.faceLabels.empty() && attr.faceLabels[t] < 0) fr.layer[t] = 1;
    if (!attr.faceColors.empty()) fr.color[t] = attr.faceColors[t];
  }
  const double halfH = 0.5 * fr.height;
  const double scale = fr.ortho ? fr.height / cam.orthoHeight : halfH / std::tan(0.5 * cam.fovYDeg * M_PI / 180);
  fr.scale = float(scale);
  fr.screen.resize(mesh.vertices.size());
  Box3 box;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    box.add(mesh.vertices[v]);
    const Vec3 p = toView(b, mesh.vertices[v] - cam.eye);
    const double k = fr.ortho ? scale : scale / p.z;  // p.z ≤ 0 is caught per triangle
    fr.screen[v] = {float(0.5 * fr.width + k * p.x), float(halfH - k * p.y), float(p.z)};
  }
  accumulateNormals(mesh, fr, b);
  fr.light = toF3(normalized(Vec3{-0.3, 0.35, -1}));  // above-left of the eye
  fr.depthJump = float(kDepthJump * 0.5 * norm(box.hi - box.lo));
  fr.nearZ = float(1e-6 * norm(box.hi - box.lo));
  return fr;
}

F3 normalizedF(F3 v) {
  const float n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return n > 0 ? F3{v.x / n, v.y / n, v.z / n} : F3{0, 0, -1};
}
float dotF(F3 a, F3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

/// Blinn-Phong, two-sided (the normal is turned towards the eye). The specular power comes
/// from a table over cos ∈ [0, 1] (pow per sample was a third of the frame time).
struct Shader {
  static constexpr int kSpecular = 1024;
  std::vector<float> specular;
  explicit Shader(const RenderOptions& o) : specular(kSpecular + 1) {
    for (int i = 0; i <= kSpecular; ++i) specular[i] = float(255 * o.specular * std::pow(double(i) / kSpecular, o.shininess));
  }
  Rgb operator()(Rgb base, F3 n, F3 toEye, const Frame& fr, const RenderOptions& o) const {
    n = normalizedF(n);
    if (dotF(n, toEye) < 0) n = {-n.x, -n.y, -n.z};
    const float d = std::max(0.f, dotF(n, fr.light));
    const F3 h = normalizedF({fr.light.x + toEye.x, fr.light.y + toEye.y, fr.light.z + toEye.z});
    const float sp = d > 0 ? specular[int(std::clamp(dotF(n, h), 0.f, 1.f) * kSpecular + 0.5f)] : 0.f;
    const float k = float(o.ambient + o.diffuse * d);
    Rgb c;
    for (int i = 0; i < 3; ++i) c[i] = std::uint8_t(std::clamp(base[i] * k + sp, 0.f, 255.f) + 0.5f);
    return c;
  }
};

/// What a sample saw: depth, the triangle, and its perspective-correct weights of vertices 1, 2.
struct Hit {
  float z = kInf;
  int tri = -1;
  float q1 = 0, q2 = 0;
};

/// One tile's supersampled buffers over [x0 − apron, x0 + n + apron) × (the same in y).
/// Deferred shading: samples keep their hit, and only the visible ones are shaded.
struct TileBuffer {
  int x0 = 0, y0 = 0, side = 0;  // origin (samples, without the apron) and side with apron
  std::vector<Hit> opaque, mouth[2];
};

void drawTriangle(const Mesh& mesh, int t, const Frame& fr, const RenderOptions& o, TileBuffer& tb) {
  const auto& tri = mesh.triangles[t];
  const F3 a = fr.screen[tri[0]], b = fr.screen[tri[1]], c = fr.screen[tri[2]];
  const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (area == 0 || !std::isfinite(area)) return;
  if (!fr.ortho && std::min({a.z, b.z, c.z}) <= fr.nearZ) return;
  const int lo = tb.x0 - fr.apron, top = tb.y0 - fr.apron;
  const int xmin = std::max(lo, int(std::floor(std::min({a.x, b.x, c.x}))));
  const int xmax = std::min(lo + tb.side - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
  const int ymin = std::max(top, int(std::floor(std::min({a.y, b.y, c.y}))));
  const int ymax = std::min(top + tb.side - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
  const float inv = 1.f / area;
  const bool translucent = fr.layer[t] == 1 && o.mouthOpacity < 1;
  for (int y = ymin; y <= ymax; ++y) {
    const float py = y + 0.5f;
    for (int x = xmin; x <= xmax; ++x) {
      const float px = x + 0.5f;
      // Barycentrics by edge functions; ≥ 0 on all three keeps shared edges crack-free.
      const float w0 = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) * inv;
      const float w1 = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) * inv;
      const float w2 = 1.f - w0 - w1;
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      // Perspective: 1/z is linear on the screen; attribute weights are corrected by it.
      Hit h{0, t, w1, w2};
      if (fr.ortho) {
        h.z = w0 * a.z + w1 * b.z + w2 * c.z;
      } else {
        h.z = 1.f / (w0 / a.z + w1 / b.z + w2 / c.z);
        h.q1 = w1 / b.z * h.z, h.q2 = w2 / c.z * h.z;
      }
      const std::size_t i = std::size_t(y - top) * tb.side + (x - lo);
      if (!translucent) {
        if (h.z < tb.opaque[i].z) tb.opaque[i] = h;
      } else if (h.z < tb.mouth[0][i].z) {
        tb.mouth[1][i] = tb.mouth[0][i], tb.mouth[0][i] = h;
      } else if (h.z < tb.mouth[1][i].z) {
        tb.mouth[1][i] = h;
      }
    }
  }
}

Rgb shadeHit(const Mesh& mesh, const Hit& h, float px, float py, const Frame& fr, const Shader& shader,
             const RenderOptions& o) {
  const auto& tri = mesh.triangles[h.tri];
  const auto& nrm = fr.normal[fr.layer[h.tri]];
  const F3 na = nrm[tri[0]], nb = nrm[tri[1]], nc = nrm[tri[2]];
  const float q0 = 1 - h.q1 - h.q2;
  const F3 n{q0 * na.x + h.q1 * nb.x + h.q2 * nc.x, q0 * na.y + h.q1 * nb.y + h.q2 * nc.y,
             q0 * na.z + h.q1 * nb.z + h.q2 * nc.z};
  // Towards the eye: the sample's view ray reversed (perspective), the view axis (ortho).
  const F3 toEye = fr.ortho ? fr.eyeDir
                            : normalizedF({(0.5f * fr.width - px) / fr.scale, (py - 0.5f * fr.height) / fr.scale, -1.f});
  return shader(fr.color[h.tri], n, toEye, fr, o);
}

/// Silhouettes (a neighbour within the apron is background) and the near side of occluding
/// contours: the depth's second difference across the sample exceeds the jump (positive: the
/// sample is nearer than the line through its neighbours). A plain depth difference would also
/// mark smooth surfaces seen at grazing angles.
bool isOutline(const Frame& fr, const TileBuffer& tb, std::size_t i) {
  const float z = tb.opaque[i].z;
  if (z == kInf) return false;
  for (const std::size_t step : {std::size_t(1), std::size_t(tb.side)})
    for (int k = 1; k <= fr.apron; ++k) {
      const float zp = tb.opaque[i + k * step].z, zm = tb.opaque[i - k * step].z;
      if (zp == kInf || zm == kInf || zp + zm - 2 * z > fr.depthJump) return true;
    }
  return false;
}

/// A sample's colour: the opaque hit shaded (darkened on outlines), then the mouth hits in
/// front of it over it, the farther first.
Rgb sampleColor(const Mesh& mesh, const TileBuffer& tb, std::size_t i, float px, float py, const Frame& fr,
                const Shader& shader, const RenderOptions& o) {
  const Hit& h = tb.opaque[i];
  Rgb c = h.tri < 0 ? o.background : shadeHit(mesh, h, px, py, fr, shader, o);
  if (o.outlines && isOutline(fr, tb, i))
    for (auto& ch : c) ch = std::uint8_t(ch * kOutlineShade);
  const float alpha = float(o.mouthOpacity);
  for (int l = 1; l >= 0; --l) {
    const Hit& m = tb.mouth[l][i];
    if (!(m.z < h.z)) continue;
    const Rgb mc = shadeHit(mesh, m, px, py, fr, shader, o);
    for (int k = 0; k < 3; ++k) c[k] = std::uint8_t((1 - alpha) * c[k] + alpha * mc[k] + 0.5f);
  }
  return c;
}

void renderTile(const Mesh& mesh, const std::vector<int>& bin, const Frame& fr, const Shader& shader,
                const RenderOptions& o, int tx, int ty, Image& img) {
  TileBuffer tb;
  tb.x0 = tx * kTile * fr.s, tb.y0 = ty * kTile * fr.s, tb.side = kTile * fr.s + 2 * fr.apron;
  const std::size_t n = std::size_t(tb.side) * tb.side;
  tb.opaque.assign(n, Hit{});
  for (auto& m : tb.mouth) m.assign(n, Hit{});
  for (int t : bin) drawTriangle(mesh, t, fr, o, tb);
  // Box filter of the s × s samples of each pixel.
  const int s = fr.s;
  for (int py = ty * kTile; py < std::min(o.height, (ty + 1) * kTile); ++py)
    for (int px = tx * kTile; px < std::min(o.width, (tx + 1) * kTile); ++px) {
      int sum[3] = {0, 0, 0};
      for (int j = 0; j < s; ++j)
        for (int i = 0; i < s; ++i) {
          const int sx = (px - tx * kTile) * s + i, sy = (py - ty * kTile) * s + j;
          const std::size_t k = std::size_t(fr.apron + sy) * tb.side + fr.apron + sx;
          const Rgb c = sampleColor(mesh, tb, k, tb.x0 + sx + 0.5f, tb.y0 + sy + 0.5f, fr, shader, o);
          for (int ch = 0; ch < 3; ++ch) sum[ch] += c[ch];
        }
      std::uint8_t* out = &img.rgb[3 * (std::size_t(py) * o.width + px)];
      for (int k = 0; k < 3; ++k) out[k] = std::uint8_t((sum[k] + s * s / 2) / (s * s));
    }
}

void validate(const Mesh& mesh, const MeshAttributes& attr, const Camera& cam, const RenderOptions& o) {
  if (o.width < 1 || o.height < 1 || o.width > 16384 || o.height > 16384)
    throw std::invalid_argument("render: picture size must be 1..16384 pixels per side");
  if (o.supersample < 1 || o.supersample > 8) throw std::invalid_argument("render: supersample must be 1..8");
  if (!(o.mouthOpacity >= 0 && o.mouthOpacity <= 1)) throw std::invalid_argument("render: mouth opacity must be in [0, 1]");
  const std::size_t nt = mesh.triangles.size();
  if ((!attr.faceColors.empty() && attr.faceColors.size() != nt) || (!attr.faceLabels.empty() && attr.faceLabels.size() != nt))
    throw std::invalid_argument("render: face colors/labels do not match the triangles");
  for (const auto& tri : mesh.triangles)
    for (int v : tri)
      if (v < 0 || v >= int(mesh.vertices.size())) throw std::invalid_argument("render: triangle with a bad vertex index");
  if (cam.orthographic() ? !(cam.orthoHeight > 0) : !(cam.fovYDeg < 179))
    throw std::invalid_argument("render: bad camera (field of view or orthographic height)");
  if (!(norm(cam.target - cam.eye) > 0)) throw std::invalid_argument("render: camera eye and target coincide");
}

}  // namespace

Image renderMesh(const Mesh& mesh, const MeshAttributes& attr, const Camera& cam, const RenderOptions& o) {
  validate(mesh, attr, cam, o);
  const Frame fr = makeFrame(mesh, attr, cam, o);
  // Bin the triangles (in mesh order) into the tiles their box, grown by the apron, touches.
  const int tilesX = (o.width + kTile - 1) / kTile, tilesY = (o.height + kTile - 1) / kTile;
  const int ts = kTile * fr.s;
  std::vector<std::vector<int>> bins(std::size_t(tilesX) * tilesY);
  for (int t = 0; t < int(mesh.triangles.size()); ++t) {
    if (o.mouthOpacity == 0 && attr.faceLabels.size() && attr.faceLabels[t] < 0) continue;
    float x0 = kInf, x1 = -kInf, y0 = kInf, y1 = -kInf;
    for (int v : mesh.triangles[t]) {
      const F3 p = fr.screen[v];
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    if (!(x1 >= -fr.apron && x0 <= fr.width + fr.apron && y1 >= -fr.apron && y0 <= fr.height + fr.apron)) continue;
    const auto tile = [&](float v, int count) { return std::clamp(int(std::floor(v / ts)), 0, count - 1); };
    for (int ty = tile(y0 - fr.apron, tilesY); ty <= tile(y1 + fr.apron, tilesY); ++ty)
      for (int tx = tile(x0 - fr.apron, tilesX); tx <= tile(x1 + fr.apron, tilesX); ++tx)
        bins[std::size_t(ty) * tilesX + tx].push_back(t);
  }
  Image img;
  img.width = o.width, img.height = o.height;
  img.rgb.assign(3 * std::size_t(o.width) * o.height, 0);
  const Shader shader(o);
  tbb::parallel_for(0, tilesX * tilesY,
                    [&](int k) { renderTile(mesh, bins[k], fr, shader, o, k % tilesX, k / tilesX, img); });
  return img;
}

Image sideBySide(const Image& a, const Image& b, Rgb gap, int gapWidth) {
  if (a.height != b.height) throw std::invalid_argument("render: side by side needs images of the same height");
  Image out;
  out.width = a.width + gapWidth + b.width, out.height = a.height;
  out.rgb.resize(3 * std::size_t(out.width) * out.height);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const Rgb c = x < a.width ? a.at(x, y) : x < a.width + gapWidth ? gap : b.at(x - a.width - gapWidth, y);
      std::copy(c.begin(), c.end(), &out.rgb[3 * (std::size_t(y) * out.width + x)]);
    }
  return out;
}

}  // namespace isocurate
