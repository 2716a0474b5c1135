// Hausdorff distance between two triangle meshes (used to check that Σ_P stays within a voxel
// of the marching-tetrahedra surface, DESIGN.md §4). CGAL's AABB tree answers the point-to-mesh
// distances; the samples are a fixed barycentric grid (not PMP's random sampling) so the
// figure is deterministic.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "isosurface/isosurface.hpp"

namespace isocurate {
namespace {

// A measurement, not a combinatorial decision: plain doubles are enough, and the filtered
// predicates of Epick made the tree's sphere/box tests the dominant cost (measured 3x).
using Kernel = CGAL::Simple_cartesian<double>;
using Triangle = Kernel::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Kernel::Point_3 toPoint(Vec3 v) { return {v.x, v.y, v.z}; }

/// The barycentric grid of every triangle of `m` with n steps per edge, each point once: the
/// vertices, the n-1 inner points of every edge, the inner points of every triangle.
std::vector<Vec3> gridSamples(const Mesh& m, int n) {
  std::vector<Vec3> out(m.vertices);
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * m.triangles.size());
  for (const auto& t : m.triangles)
    for (int j = 0; j < 3; ++j) edges.emplace_back(std::minmax(t[j], t[(j + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const auto& [a, b] : edges)
    for (int i = 1; i < n; ++i) out.push_back(m.vertices[a] + (m.vertices[b] - m.vertices[a]) * (double(i) / n));
  for (const auto& t : m.triangles)
    for (int i = 1; i < n; ++i)
      for (int j = 1; i + j < n; ++j)
        out.push_back(m.vertices[t[0]] * (double(i) / n) + m.vertices[t[1]] * (double(j) / n) +
                      m.vertices[t[2]] * (double(n - i - j) / n));
  return out;
}

/// Largest distance from the barycentric-grid samples of `from` to the triangles of `to`.
double oneSided(const Mesh& from, const Mesh& to, int subdivisions) {
  std::vector<Triangle> triangles;
  triangles.reserve(to.triangles.size());
  for (const auto& t : to.triangles)
    triangles.emplace_back(toPoint(to.vertices[t[0]]), toPoint(to.vertices[t[1]]), toPoint(to.vertices[t[2]]));
  Tree tree(triangles.begin(), triangles.end());
  tree.accelerate_distance_queries();
  const std::vector<Vec3> samples = gridSamples(from, std::max(1, subdivisions));
  const double sq = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, samples.size(), 1024), 0.0,
      [&](const tbb::blocked_range<std::size_t>& r, double best) {
        for (std::size_t k = r.begin(); k != r.end(); ++k)
          best = std::max(best, tree.squared_distance(toPoint(samples[k])));
        return best;
      },
      [](double x, double y) { return std::max(x, y); });
  return std::sqrt(sq);
}

}  // namespace

HausdorffDistance hausdorffDistance(const Mesh& a, const Mesh& b, int subdivisions) {
  if (a.triangles.empty() || b.triangles.empty())
    throw std::invalid_argument("hausdorffDistance: a mesh without triangles");
  return {oneSided(a, b, subdivisions), oneSided(b, a, subdivisions)};
}

}  // namespace isocurate
