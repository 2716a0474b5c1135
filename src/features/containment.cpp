// Whether a point lies in a feature: its region, or the lid on one of its mouths (features.hpp,
// FeatureSolid). Convex hulls by CGAL (convex_hull_3), already the triangulation's library.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "features/detail_features.hpp"

namespace isocurate {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

bool inTetrahedron(const Tetrahedralization& t, int c, Vec3 p) {
  const auto& v = t.cells[c];
  const Vec3 a = t.points[v[0]], e1 = t.points[v[1]] - a, e2 = t.points[v[2]] - a, e3 = t.points[v[3]] - a;
  const double det = dot(e1, cross(e2, e3));
  if (std::abs(det) < 1e-300) return false;
  const Vec3 q = p - a;
  const double b1 = dot(q, cross(e2, e3)) / det, b2 = dot(e1, cross(q, e3)) / det, b3 = dot(e1, cross(e2, q)) / det;
  return b1 >= 0 && b2 >= 0 && b3 >= 0 && b1 + b2 + b3 <= 1;
}

/// Whether the points have a 3-dimensional convex hull (exact predicates).
bool spansVolume(const std::vector<Point>& pts) {
  std::size_t b = 1, c = 0;
  while (b < pts.size() && pts[b] == pts[0]) ++b;
  if (b == pts.size()) return false;
  for (c = b + 1; c < pts.size() && CGAL::collinear(pts[0], pts[b], pts[c]); ++c) {}
  if (c >= pts.size()) return false;
  for (std::size_t d = c + 1; d < pts.size(); ++d)
    if (!CGAL::coplanar(pts[0], pts[b], pts[c], pts[d])) return true;
  return false;
}

}  // namespace

FeatureSolid::FeatureSolid(const RestrictedDelaunay& rd, const Feature& f) : rd_(&rd), feature_(&f) {
  const Tetrahedralization& t = rd.del;
  for (const Mouth& m : f.mouths) {
    std::vector<Point> pts;
    for (const auto& [c, i] : m.triangles)
      for (int v : detail::facetVertices(t, c, i)) pts.push_back(Point(t.points[v].x, t.points[v].y, t.points[v].z));
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    // A flat patch (all vertices coplanar) spans no slab: no lid, the region alone decides.
    if (!spansVolume(pts)) continue;
    CGAL::Surface_mesh<Point> hull;
    CGAL::convex_hull_3(pts.begin(), pts.end(), hull);
    std::vector<Plane> planes;
    for (auto face : hull.faces()) {
      std::array<Vec3, 3> p;
      int k = 0;
      for (auto v : CGAL::vertices_around_face(hull.halfedge(face), hull)) {
        const Point& q = hull.point(v);
        if (k < 3) p[k] = Vec3{q.x(), q.y(), q.z()};
        ++k;
      }
      const Vec3 n = cross(p[1] - p[0], p[2] - p[0]);  // outward: the hull's faces turn counterclockwise
      const double len = norm(n);
      if (len == 0) continue;
      planes.push_back({n / len, dot(n / len, p[0])});
    }
    lids_.push_back(std::move(planes));
  }
}

bool FeatureSolid::inRegion(Vec3 p) const {
  for (int c : feature_->cells)
    if (inTetrahedron(rd_->del, c, p)) return true;
  return false;
}

bool FeatureSolid::inLid(Vec3 p) const {
  for (const std::vector<Plane>& lid : lids_) {
    bool inside = true;
    for (const Plane& pl : lid)
      if (dot(pl.normal, p) > pl.offset + 1e-9) {
        inside = false;
        break;
      }
    if (inside) return true;
  }
  return false;
}

bool featureContains(const RestrictedDelaunay& rd, const Feature& f, Vec3 p) { return FeatureSolid(rd, f).contains(p); }

}  // namespace isocurate
