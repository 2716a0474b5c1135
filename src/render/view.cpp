// The automatic viewpoint of render.hpp: look at the most important feature (issue 6) from
// where it can be seen, then back off until the whole surface is in the frame.
#include <algorithm>
#include <cmath>
#include <limits>

#include "render/render.hpp"

namespace isocurate {
namespace {

/// The whole surface when there is no feature: obliquely from the front-right, above (z up).
const Vec3 kDefaultDirection = normalized(Vec3{0.433, -0.75, 0.5});
constexpr double kFrameFill = 0.92;  // the surface's extent over the picture's (a margin)

struct Patch {
  double area = 0;
  Vec3 vectorArea{}, centroid{};  // vector area points where the faces' normals do
};

Patch patchOf(const Mesh& mesh, const std::vector<int>& faces) {
  Patch p;
  Vec3 weighted{};
  for (int t : faces) {
    const auto& tri = mesh.triangles[t];
    const Vec3 a = mesh.vertices[tri[0]], b = mesh.vertices[tri[1]], c = mesh.vertices[tri[2]];
    const Vec3 n = 0.5 * cross(b - a, c - a);
    p.vectorArea += n, p.area += norm(n), weighted += norm(n) * ((a + b + c) / 3.0);
  }
  if (p.area > 0) p.centroid = weighted / p.area;
  return p;
}

/// The mouth patches (connected through shared edges, as Mouth is defined), largest first.
std::vector<Patch> mouthPatches(const Mesh& mesh, const std::vector<int>& mouthFaces) {
  Mesh sub;
  sub.vertices = mesh.vertices;
  for (int t : mouthFaces) sub.triangles.push_back(mesh.triangles[t]);
  const std::vector<int> label = triangleComponents(sub);
  const int count = label.empty() ? 0 : *std::max_element(label.begin(), label.end()) + 1;
  std::vector<std::vector<int>> faces(count);
  for (std::size_t k = 0; k < label.size(); ++k) faces[label[k]].push_back(mouthFaces[k]);
  std::vector<Patch> out;
  for (const auto& f : faces) out.push_back(patchOf(mesh, f));
  std::stable_sort(out.begin(), out.end(), [](const Patch& a, const Patch& b) { return a.area > b.area; });
  return out;
}

Vec3 rotateAbout(Vec3 v, Vec3 axis, double rad) {  // Rodrigues, axis unit
  return std::cos(rad) * v + std::sin(rad) * cross(axis, v) + (1 - std::cos(rad)) * dot(axis, v) * axis;
}

/// The picture's up: world z, as molecular viewers and the synth shapes have it, unless the view
/// is nearly along z; then y, or x.
Vec3 worldUp(Vec3 dir) {
  if (std::fabs(dir.z) < 0.8) return {0, 0, 1};
  return std::fabs(dir.y) < 0.8 ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
}

}  // namespace

View autoView(const Mesh& mesh, const MeshAttributes& attr) {
  View v;
  Box3 box;
  for (const Vec3& p : mesh.vertices) box.add(p);
  if (!box.empty()) v.target = 0.5 * (box.lo + box.hi);
  v.direction = kDefaultDirection;
  int top = std::numeric_limits<int>::max();
  for (int l : attr.faceLabels)
    if (l != 0) top = std::min(top, std::abs(l));
  if (top == std::numeric_limits<int>::max() || attr.faceLabels.size() != mesh.triangles.size()) return v;
  std::vector<int> all, mouths;
  for (int t = 0; t < int(attr.faceLabels.size()); ++t) {
    if (std::abs(attr.faceLabels[t]) == top) all.push_back(t);
    if (attr.faceLabels[t] == -top) mouths.push_back(t);
  }
  const Patch feature = patchOf(mesh, all);
  const std::vector<Patch> mp = mouthPatches(mesh, mouths);
  v.feature = top, v.mouths = int(mp.size()), v.target = feature.centroid;
  if (mp.size() >= 2) {
    // A tunnel: along the line from its centroid out through its largest mouth (the axis of a
    // straight tunnel), so the picture looks down the channel.
    const Vec3 d = mp[0].centroid - feature.centroid;
    v.direction = norm(d) > 1e-9 ? normalized(d) : normalized(mp[0].vectorArea);
  } else if (mp.size() == 1) {
    // A pocket: straight into its opening. The mouth's facets face out of the feature's region;
    // the check against the centroid only guards against a mouth given the other way round.
    v.direction = normalized(mp[0].vectorArea);
    if (dot(v.direction, mp[0].centroid - feature.centroid) < 0) v.direction = -v.direction;
  } else if (norm(feature.vectorArea) > 0.2 * feature.area) {
    v.direction = normalized(feature.vectorArea);  // a patch that faces one way (a filled pocket)
  }
  if (!(norm(v.direction) > 0.5)) v.direction = kDefaultDirection;
  return v;
}

Camera autoCamera(const Mesh& mesh, const View& view, const ViewOptions& o) {
  const Vec3 d0 = normalized(view.direction);
  const Vec3 up0 = worldUp(d0);
  const Vec3 d1 = rotateAbout(d0, up0, o.azimuthDeg * M_PI / 180);
  // Elevation tilts the eye towards up0 in the plane of d1 and up0; the picture's up tilts with it.
  const Vec3 upPerp = normalized(up0 - dot(up0, d1) * d1);
  const double el = o.elevationDeg * M_PI / 180;
  const Vec3 dir = std::cos(el) * d1 + std::sin(el) * upPerp;
  Camera cam;
  cam.target = view.target;
  cam.up = std::cos(el) * upPerp - std::sin(el) * d1;
  cam.fovYDeg = o.fovYDeg;
  const Vec3 f = -dir, r = normalized(cross(f, cam.up)), u = cross(r, f);
  double radius = 0;
  for (const Vec3& p : mesh.vertices) radius = std::max(radius, distance(p, view.target));
  if (!(radius > 0)) radius = 1;
  const double tanV = std::tan(0.5 * std::max(o.fovYDeg, 1.0) * M_PI / 180) * kFrameFill, tanH = tanV * o.aspect;
  double eyeDistance = 0, halfHeight = 0, nearest = -radius;
  for (const Vec3& p : mesh.vertices) {
    const Vec3 q = p - view.target;
    const double x = std::fabs(dot(q, r)), y = std::fabs(dot(q, u)), z = dot(q, dir);  // z: towards the eye
    eyeDistance = std::max({eyeDistance, z + x / tanH, z + y / tanV, z + 0.05 * radius});
    halfHeight = std::max({halfHeight, y / kFrameFill, x / (kFrameFill * o.aspect)});
    nearest = std::max(nearest, z);
  }
  if (o.fovYDeg <= 0) {
    cam.orthoHeight = 2 * std::max(halfHeight, 1e-9 * radius);
    eyeDistance = nearest + radius;
  }
  cam.eye = view.target + std::max(eyeDistance, 1e-9 * radius) * dir;
  return cam;
}

}  // namespace isocurate
