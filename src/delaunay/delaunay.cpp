// Del(P), labels, Σ_P and the refinement loop of DESIGN.md §4.
#include "delaunay/delaunay.hpp"

#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "common/concatenate.hpp"
#include "delaunay/detail_cgal.hpp"
#include "delaunay/detail_sampling.hpp"

namespace isocurate {
namespace detail {

void insertPoints(Delaunay& dt, const std::vector<Vec3>& points, int firstIndex,
                  std::vector<InsertedVertex>* inserted) {
  // Delaunay_triangulation_3::insert_with_info, sequential, keeping the vertices it returns.
  std::vector<Point> batch;
  batch.reserve(points.size() - firstIndex);
  for (int i = firstIndex; i < int(points.size()); ++i) batch.push_back(toPoint(points[i]));
  std::vector<std::size_t> order(batch.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  using Traits = CGAL::Spatial_sort_traits_adapter_3<Kernel, CGAL::Pointer_property_map<Point>::type>;
  CGAL::spatial_sort<CGAL::Sequential_tag>(order.begin(), order.end(),
                                           Traits(CGAL::make_property_map(batch), dt.geom_traits()));
  Delaunay::Vertex_handle hint;
  for (std::size_t k : order) {
    const auto before = dt.number_of_vertices();
    hint = dt.insert(batch[k], hint);
    if (hint == Delaunay::Vertex_handle()) continue;
    const bool isNew = dt.number_of_vertices() > before;
    if (inserted) inserted->push_back({hint, isNew, isNew ? -1 : hint->info()});
    hint->info() = firstIndex + int(k);
  }
}

bool isVertexAt(const Delaunay& dt, const Vec3& p) {
  if (dt.number_of_vertices() == 0) return false;
  const Point q = toPoint(p);
  return dt.nearest_vertex(q)->point() == q;
}

Tetrahedralization exportTriangulation(Delaunay& dt, const std::vector<Vec3>& points) {
  Tetrahedralization t;
  t.points = points;
  // Number the cells in CGAL's order first; then each cell's row only reads those numbers.
  std::vector<Delaunay::Cell_handle> cells;
  cells.reserve(dt.tds().number_of_cells());
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) {
    c->info().index = int(cells.size());
    cells.push_back(c);
  }
  const int n = int(cells.size());
  t.cells.resize(n);
  t.neighbors.resize(n);
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 4096), [&](const tbb::blocked_range<int>& r) {
    for (int id = r.begin(); id != r.end(); ++id)
      for (int i = 0; i < 4; ++i) {
        const auto v = cells[id]->vertex(i);
        t.cells[id][i] = dt.is_infinite(v) ? Tetrahedralization::kInfinite : v->info();
        t.neighbors[id][i] = cells[id]->neighbor(i)->info().index;
      }
  });
  return t;
}

}  // namespace detail

using detail::Delaunay;

Vec3 circumcenter(const Tetrahedralization& t, int c) {
  const auto& v = t.cells[c];
  return detail::toVec(CGAL::circumcenter(detail::toPoint(t.points[v[0]]), detail::toPoint(t.points[v[1]]),
                                          detail::toPoint(t.points[v[2]]), detail::toPoint(t.points[v[3]])));
}

std::vector<std::uint8_t> labelCells(const Tetrahedralization& t, const Volume& padded, double iso) {
  const Interpolant f(padded);
  std::vector<std::uint8_t> inside(t.cells.size(), 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, t.cellCount(), 4096), [&](const tbb::blocked_range<int>& r) {
    for (int c = r.begin(); c != r.end(); ++c)
      if (!t.isInfinite(c)) inside[c] = f(circumcenter(t, c)) >= iso ? 1 : 0;
  });
  return inside;
}

void extractRestrictedSurface(RestrictedDelaunay& rd) {
  const Tetrahedralization& t = rd.del;
  // Per block of cells in parallel, concatenated in cell order.
  constexpr int kBlock = 8192;
  std::vector<std::vector<RestrictedFacet>> perBlock((t.cellCount() + kBlock - 1) / kBlock);
  tbb::parallel_for(0, int(perBlock.size()), [&](int b) {
    for (int c = b * kBlock; c < std::min(t.cellCount(), (b + 1) * kBlock); ++c) {
      if (!rd.inside[c]) continue;
      for (int i = 0; i < 4; ++i)
        if (!rd.inside[t.neighbors[c][i]]) perBlock[b].push_back({c, i});
    }
  });
  rd.facets = concatenate(perBlock);
  detail::buildSurfaceMesh(rd);
}

namespace detail {

void buildSurfaceMesh(RestrictedDelaunay& rd, std::vector<int>& slot) {
  const Tetrahedralization& t = rd.del;
  if (slot.size() < t.points.size()) slot.resize(t.points.size(), kUnusedPoint);
  // Cleared, not replaced: the memory of the last mesh, paged in already, takes the new one (a
  // fresh allocation's page faults cost more than the loop), and the vertices reserve their
  // bound (growth by doubling would page in and copy twice as much).
  rd.surface.vertices.clear();
  rd.surface.triangles.clear();
  rd.surfaceSample.clear();
  rd.surface.vertices.reserve(t.points.size());
  rd.surfaceSample.reserve(t.points.size());
  rd.surface.triangles.resize(rd.facets.size());
  auto cornerOf = [&](std::size_t k, int j) {
    const RestrictedFacet& f = rd.facets[k];
    return t.cells[f.cell][kOutwardFacet[f.facet][j]];
  };
  // Serial (numbering by first use), its time in the scattered reads of the points and their
  // slots: two stages kAhead facets apart prefetch a corner's slot, then, when it is not a
  // vertex yet, its point, so that the misses overlap.
  constexpr std::size_t kAhead = 16;
  const std::size_t n = rd.facets.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (k + 2 * kAhead < n)
      for (int j = 0; j < 3; ++j) __builtin_prefetch(&slot[cornerOf(k + 2 * kAhead, j)], 1);
    if (k + kAhead < n)
      for (int j = 0; j < 3; ++j)
        if (const int p = cornerOf(k + kAhead, j); slot[p] == kUnusedPoint) __builtin_prefetch(&t.points[p]);
    std::array<int, 3>& tri = rd.surface.triangles[k];
    for (int j = 0; j < 3; ++j) {
      const int p = cornerOf(k, j);
      if (slot[p] == kUnusedPoint) {
        slot[p] = int(rd.surfaceSample.size());
        rd.surfaceSample.push_back(p);
        rd.surface.vertices.push_back(t.points[p]);
      }
      tri[j] = slot[p];
    }
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rd.surfaceSample.size(), 1 << 15), [&](const auto& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) slot[rd.surfaceSample[v]] = kUnusedPoint;
  });
}

void buildSurfaceMesh(RestrictedDelaunay& rd) {
  std::vector<int> slot;
  buildSurfaceMesh(rd, slot);
}

}  // namespace detail

RestrictedDelaunay triangulateAndLabel(const Volume& padded, double iso, std::vector<Vec3> points) {
  Delaunay dt;
  detail::insertPoints(dt, points, 0);
  RestrictedDelaunay rd;
  rd.isovalue = iso;
  rd.del = detail::exportTriangulation(dt, points);
  rd.inside = labelCells(rd.del, padded, iso);
  extractRestrictedSurface(rd);
  return rd;
}

}  // namespace isocurate
