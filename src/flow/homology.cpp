// Betti numbers of a set of cells of the triangulated 3-sphere (DESIGN.md §7 invariants).
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <numeric>

#include "common/union_find.hpp"
#include "flow/flow.hpp"

namespace isocurate {
namespace {

template <class Key>
long long countUnique(std::vector<Key>& keys) {
  tbb::parallel_sort(keys.begin(), keys.end());
  return std::unique(keys.begin(), keys.end()) - keys.begin();
}

}  // namespace

CellSetHomology cellSetHomology(const Tetrahedralization& t, const std::vector<std::uint8_t>& inSet) {
  const int nPoints = int(t.points.size());
  const int infinite = nPoints;  // the infinite vertex as an ordinary vertex of S³
  auto vid = [&](int v) { return v < 0 ? infinite : v; };
  std::vector<std::array<int, 2>> edges;
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::uint8_t> vertexUsed(nPoints + 1, 0);
  long long cells = 0;
  bool complementEmpty = true;
  for (int c = 0; c < t.cellCount(); ++c) {
    if (!inSet[c]) {
      complementEmpty = false;
      continue;
    }
    ++cells;
    std::array<int, 4> v;
    for (int i = 0; i < 4; ++i) v[i] = vid(t.cells[c][i]), vertexUsed[v[i]] = 1;
    std::sort(v.begin(), v.end());
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        edges.push_back({v[i], v[j]});
        for (int k = j + 1; k < 4; ++k) triangles.push_back({v[i], v[j], v[k]});
      }
  }
  CellSetHomology h;
  if (cells == 0) return h;
  const long long nv = std::count(vertexUsed.begin(), vertexUsed.end(), 1);
  const long long ne = countUnique(edges);
  const long long nt = countUnique(triangles);
  h.euler = nv - ne + nt - cells;
  UnionFind uf(nPoints + 1);
  int components = int(nv);
  for (long long e = 0; e < ne; ++e)
    if (uf.unite(edges[e][0], edges[e][1])) --components;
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
