// Betti numbers of a set of cells of the triangulated 3-sphere (DESIGN.md §7 invariants).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <bit>
#include <functional>
#include <atomic>
#include <tuple>

#include "common/rows.hpp"
#include "common/union_find.hpp"
#include "flow/detail_manifolds.hpp"

namespace isocurate {
namespace {

constexpr int kGrain = 1 << 14;

/// Sums over the cells of the set, and over the others.
struct CellCounts {
  long long cells = 0, triangles = 0, complement = 0;
};

/// Counts the cells and triangles; marks the vertices used; per cell of the set, `listed` gets
/// bit e when edge e is listed from it: unless a cell of the set across one of its two facets
/// through the edge has a lower index. The set's lowest cell around an edge lists it, so every
/// edge is listed, and only from the local minima around it (about 2 cells of 5, not all 5).
CellCounts scanCells(const Tetrahedralization& t, const std::vector<std::uint8_t>& inSet, auto&& vid,
                     std::vector<std::uint8_t>& vertexUsed, std::vector<std::uint8_t>& listed) {
  return tbb::parallel_reduce(
      tbb::blocked_range<int>(0, t.cellCount(), kGrain), CellCounts{},
      [&](const tbb::blocked_range<int>& r, CellCounts s) {
        for (int c = r.begin(); c != r.end(); ++c) {
          if (!inSet[c]) {
            ++s.complement;
            continue;
          }
          ++s.cells;
          int lower = 0;  // bit i: the neighbour across facet i is in the set and lower
          for (int i = 0; i < 4; ++i) {
            std::atomic_ref<std::uint8_t>(vertexUsed[vid(t.cells[c][i])]).store(1, std::memory_order_relaxed);
            // Each triangle of Del(P) bounds exactly two cells: count it from the lower one in the set.
            const int n = t.neighbors[c][i];
            if (!inSet[n] || c < n) ++s.triangles;
            else lower |= 1 << i;
          }
          int mask = 0;
          for (int e = 0; e < 6; ++e)
            if (!(lower >> kOffEdge[e][0] & 1) && !(lower >> kOffEdge[e][1] & 1)) mask |= 1 << e;
          listed[c] = std::uint8_t(mask);
        }
        return s;
      },
      [](CellCounts a, const CellCounts& b) {
        a.cells += b.cells, a.triangles += b.triangles, a.complement += b.complement;
        return a;
      });
}

/// The listed edges {lo, hi}: hi in the row of lo, each row sorted.
Rows<int> listedEdges(const Tetrahedralization& t, const std::vector<std::uint8_t>& listed, int nVertices,
                      auto&& vid) {
  return buildRows<int>(
      std::size_t(nVertices), t.cellCount(),
      [&](int c, auto&& put) {
        for (unsigned bits = listed[c]; bits != 0; bits &= bits - 1) {
          const int e = std::countr_zero(bits);
          const int a = vid(t.cells[c][kEdges[e][0]]), b = vid(t.cells[c][kEdges[e][1]]);
          put(std::min(a, b), std::max(a, b));
        }
      },
      std::less<>{});
}

/// Distinct edges of the rows; joins their ends in `uf` and returns (edges, merges).
std::pair<long long, long long> distinctEdges(const Rows<int>& rows, UnionFind& uf) {
  long long edges = 0, merges = 0;
  for (int v = 0; v + 1 < int(rows.start.size()); ++v)
    for (int k = rows.start[v]; k < rows.start[v + 1]; ++k)
      if (k == rows.start[v] || rows.entries[k] != rows.entries[k - 1]) ++edges, merges += uf.unite(v, rows.entries[k]);
  return {edges, merges};
}

/// Joins in `uf` the complement's cells through their shared facets; returns the merges. With
/// `joined` (cells already joined: the complement of a superset), only the other cells are visited
/// and joined to every neighbour in the complement: a joined neighbour is not visited, so its
/// pair is joined from this side whatever the order.
long long complementMerges(const Tetrahedralization& t, const std::vector<std::uint8_t>& inSet, UnionFind& uf,
                           const std::vector<std::uint8_t>* joined) {
  long long merges = 0;
  for (int c = 0; c < t.cellCount(); ++c) {
    if (inSet[c] || (joined && (*joined)[c])) continue;
    for (int i = 0; i < 4; ++i) {
      const int n = t.neighbors[c][i];
      if (!inSet[n] && (n < c || (joined && (*joined)[n]))) merges += uf.unite(c, n);
    }
  }
  return merges;
}

}  // namespace

CellSetHomology cellSetHomology(const Tetrahedralization& t, const std::vector<std::uint8_t>& inSet,
                                UnionFind* components, ComplementComponents* complement,
                                const std::vector<std::uint8_t>* joined) {
  const int nPoints = int(t.points.size());
  const int infinite = nPoints;  // the infinite vertex as an ordinary vertex of S³
  auto vid = [&](int v) { return v < 0 ? infinite : v; };
  std::vector<std::uint8_t> vertexUsed(nPoints + 1, 0), listed(t.cells.size(), 0);
  const CellCounts counts = scanCells(t, inSet, vid, vertexUsed, listed);
  UnionFind uf(nPoints + 1);
  ComplementComponents local;
  ComplementComponents& outer = complement ? *complement : local;
  if (!joined) outer = ComplementComponents{};
  CellSetHomology h;
  // The 1-skeleton and the complement's components are independent.
  long long ne = 0, merges = 0;
  tbb::parallel_invoke(
      [&] { if (counts.cells > 0) std::tie(ne, merges) = distinctEdges(listedEdges(t, listed, nPoints + 1, vid), uf); },
      [&] {
        if (counts.complement == 0 || (counts.cells == 0 && !complement)) return;
        if (outer.uf.parent.empty()) outer.uf = UnionFind(t.cells.size());
        outer.merges += complementMerges(t, inSet, outer.uf, joined);
      });
  if (counts.cells > 0) {
    const long long nv = std::count(vertexUsed.begin(), vertexUsed.end(), 1);
    h.euler = nv - ne + counts.triangles - counts.cells;
    h.b0 = int(nv - merges);
    if (counts.complement == 0) {  // the whole 3-sphere: b3 = 1, χ = 0
      h.b1 = h.b2 = 0;
    } else {
      h.b2 = int(counts.complement - outer.merges) - 1;
      h.b1 = int(h.b0 + h.b2 - h.euler);
    }
  }
  if (components) *components = std::move(uf);
  return h;
}

}  // namespace isocurate
