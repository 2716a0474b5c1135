// Betti numbers of a set of cells of the triangulated 3-sphere (DESIGN.md §7 invariants).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <numeric>

#include "common/union_find.hpp"
#include "flow/flow.hpp"

namespace isocurate {
namespace {

/// The edges {lo, hi} of the cells in the set, bucketed by lo (compressed rows), each bucket
/// sorted and without repeats: sorting small buckets in parallel beats one global sort.
struct EdgeRows {
  std::vector<int> start, hi;
};

EdgeRows uniqueEdges(const Tetrahedralization& t, const std::vector<std::uint8_t>& inSet, int nVertices,
                     auto&& vid) {
  EdgeRows e;
  e.start.assign(nVertices + 1, 0);
  auto forEdges = [&](auto&& fn) {
    for (int c = 0; c < t.cellCount(); ++c) {
      if (!inSet[c]) continue;
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
          const int a = vid(t.cells[c][i]), b = vid(t.cells[c][j]);
          fn(std::min(a, b), std::max(a, b));
        }
    }
  };
  forEdges([&](int lo, int) { ++e.start[lo + 1]; });
  std::partial_sum(e.start.begin(), e.start.end(), e.start.begin());
  std::vector<int> all(e.start.back()), fill(e.start.begin(), e.start.end() - 1);
  forEdges([&](int lo, int hi) { all[fill[lo]++] = hi; });
  std::vector<int> count(nVertices, 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, nVertices, 4096), [&](const tbb::blocked_range<int>& r) {
    for (int v = r.begin(); v != r.end(); ++v) {
      const auto first = all.begin() + e.start[v], last = all.begin() + e.start[v + 1];
      std::sort(first, last);
      count[v] = int(std::unique(first, last) - first);
    }
  });
  e.hi.reserve(std::accumulate(count.begin(), count.end(), std::size_t(0)));
  for (int v = 0; v < nVertices; ++v) {
    e.hi.insert(e.hi.end(), all.begin() + e.start[v], all.begin() + e.start[v] + count[v]);
    e.start[v] = int(e.hi.size()) - count[v];
  }
  e.start[nVertices] = int(e.hi.size());
  return e;
}

}  // namespace

CellSetHomology cellSetHomology(const Tetrahedralization& t, const std::vector<std::uint8_t>& inSet) {
  const int nPoints = int(t.points.size());
  const int infinite = nPoints;  // the infinite vertex as an ordinary vertex of S³
  auto vid = [&](int v) { return v < 0 ? infinite : v; };
  std::vector<std::uint8_t> vertexUsed(nPoints + 1, 0);
  long long cells = 0, nt = 0;
  bool complementEmpty = true;
  for (int c = 0; c < t.cellCount(); ++c) {
    if (!inSet[c]) {
      complementEmpty = false;
      continue;
    }
    ++cells;
    for (int i = 0; i < 4; ++i) {
      vertexUsed[vid(t.cells[c][i])] = 1;
      // Each triangle of Del(P) bounds exactly two cells: count it from the lower one in the set.
      const int n = t.neighbors[c][i];
      if (!inSet[n] || c < n) ++nt;
    }
  }
  CellSetHomology h;
  if (cells == 0) return h;
  const long long nv = std::count(vertexUsed.begin(), vertexUsed.end(), 1);
  const EdgeRows edges = uniqueEdges(t, inSet, nPoints + 1, vid);
  const long long ne = edges.hi.size();
  h.euler = nv - ne + nt - cells;
  UnionFind uf(nPoints + 1);
  int components = int(nv);
  for (int lo = 0; lo <= nPoints; ++lo)
    for (int k = edges.start[lo]; k < edges.start[lo + 1]; ++k)
      if (uf.unite(lo, edges.hi[k])) --components;
  h.b0 = components;
  if (complementEmpty) {  // the whole 3-sphere: b3 = 1, χ = 0
    h.b1 = 0;
    h.b2 = 0;
    return h;
  }
  UnionFind cuf(t.cellCount());
  int complementParts = 0;
  for (int c = 0; c < t.cellCount(); ++c) {
    if (inSet[c]) continue;
    ++complementParts;
    for (int i = 0; i < 4; ++i) {
      const int n = t.neighbors[c][i];
      if (!inSet[n] && n < c && cuf.unite(c, n)) --complementParts;
    }
  }
  h.b2 = complementParts - 1;
  h.b1 = int(h.b0 + h.b2 - h.euler);
  return h;
}

}  // namespace isocurate
