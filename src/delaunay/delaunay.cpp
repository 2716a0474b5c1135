// Del(P), labels, Σ_P and the refinement loop of DESIGN.md §4.
#include "delaunay/delaunay.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "delaunay/detail_cgal.hpp"

namespace isocurate {
namespace detail {

/// Inserts the points (spatially sorted by CGAL's range insertion); vertex info = point index.
void insertPoints(Delaunay& dt, const std::vector<Vec3>& points, int firstIndex) {
  std::vector<std::pair<Point, int>> batch;
  batch.reserve(points.size() - firstIndex);
  for (int i = firstIndex; i < int(points.size()); ++i) batch.emplace_back(detail::toPoint(points[i]), i);
  dt.insert(batch.begin(), batch.end());
}

Tetrahedralization exportTriangulation(Delaunay& dt, const std::vector<Vec3>& points,
                                       std::vector<int>* previous, const Tetrahedralization* last,
                                       std::vector<std::uint8_t>* kept) {
  Tetrahedralization t;
  t.points = points;
  // Number the cells in CGAL's order first; then each cell's row only reads those numbers.
  std::vector<int> before;  // each cell's index in `last`
  std::vector<Delaunay::Cell_handle> cells;
  cells.reserve(dt.tds().number_of_cells());
  before.reserve(dt.tds().number_of_cells());
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) {
    before.push_back(c->info().index);
    c->info().index = int(cells.size());
    cells.push_back(c);
  }
  const int n = int(cells.size());
  std::vector<int> now;  // index in `last` -> index now (−1: gone)
  // Inserting a point that is already a vertex gives that vertex the new index: an index of
  // `last` that no vertex carries any more must be read again.
  std::vector<std::uint8_t> carried;
  if (last) {
    now.assign(last->cells.size(), -1);
    for (int id = 0; id < n; ++id)
      if (before[id] >= 0) now[before[id]] = id;
    carried.assign(points.size(), 0);
    for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) carried[v->info()] = 1;
  }
  t.cells.resize(n);
  t.neighbors.resize(n);
  if (kept) kept->assign(n, 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 4096), [&](const tbb::blocked_range<int>& r) {
    for (int id = r.begin(); id != r.end(); ++id) {
      const Delaunay::Cell_handle c = cells[id];
      const int p = last ? before[id] : -1;
      std::uint8_t same = 0;
      for (int i = 0; i < 4; ++i) {
        const int k = p >= 0 ? now[last->neighbors[p][i]] : -1;
        if (k >= 0) same |= std::uint8_t(1u << i);
        t.neighbors[id][i] = k >= 0 ? k : c->neighbor(i)->info().index;
      }
      if (kept) (*kept)[id] = same;
      for (int i = 0; i < 4; ++i) {
        const int kept = p >= 0 ? last->cells[p][i] : -1;
        if (p >= 0 && (kept == Tetrahedralization::kInfinite || carried[kept])) {
          t.cells[id][i] = kept;
          continue;
        }
        const auto v = c->vertex(i);
        t.cells[id][i] = dt.is_infinite(v) ? Tetrahedralization::kInfinite : v->info();
      }
    }
  });
  if (previous) *previous = std::move(before);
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
  return relabelCells(t, padded, iso, {}, {});
}

std::vector<std::uint8_t> relabelCells(const Tetrahedralization& t, const Volume& padded, double iso,
                                       const std::vector<int>& previous, const std::vector<std::uint8_t>& old) {
  const Interpolant f(padded);
  std::vector<std::uint8_t> inside(t.cells.size(), 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, t.cellCount(), 4096), [&](const tbb::blocked_range<int>& r) {
    for (int c = r.begin(); c != r.end(); ++c) {
      if (t.isInfinite(c)) continue;
      const int p = previous.empty() ? -1 : previous[c];
      inside[c] = p >= 0 ? old[p] : f(circumcenter(t, c)) >= iso ? 1 : 0;
    }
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
  rd.facets.clear();
  for (const auto& f : perBlock) rd.facets.insert(rd.facets.end(), f.begin(), f.end());
  rd.surface = Mesh{};
  rd.surfaceSample.clear();
  std::vector<int> compact(t.points.size(), -1);
  rd.surface.triangles.reserve(rd.facets.size());
  for (const RestrictedFacet& f : rd.facets) {
    std::array<int, 3> tri;
    for (int j = 0; j < 3; ++j) {
      const int p = t.cells[f.cell][kOutwardFacet[f.facet][j]];
      if (compact[p] < 0) {
        compact[p] = int(rd.surfaceSample.size());
        rd.surfaceSample.push_back(p);
        rd.surface.vertices.push_back(t.points[p]);
      }
      tri[j] = compact[p];
    }
    rd.surface.triangles.push_back(tri);
  }
}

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
