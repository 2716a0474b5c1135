// Stable-manifold patches of index-2 saddles, blue edges, index-1 saddles (DESIGN.md §6).
#include <tbb/parallel_for.h>

#include <algorithm>
#include <deque>

#include "delaunay/detail_cgal.hpp"
#include "flow/detail_manifolds.hpp"

namespace isocurate {
namespace {

struct InterfaceTriangle {
  int cell, facet;  // cell is on the side of the lower basin
  std::array<int, 3> v;
};

/// Triangles between cells of different basins, each once.
std::vector<InterfaceTriangle> interfaceTriangles(const Tetrahedralization& t, const std::vector<int>& basin) {
  std::vector<InterfaceTriangle> out;
  for (int c = 0; c < t.cellCount(); ++c)
    for (int i = 0; i < 4; ++i) {
      const int n = t.neighbors[c][i];
      if (basin[c] == basin[n] || basin[c] > basin[n]) continue;
      InterfaceTriangle tri{c, i, {}};
      for (int k = 0; k < 3; ++k) tri.v[k] = t.cells[c][kOutwardFacet[i][k]];
      out.push_back(tri);
    }
  return out;
}

/// For each interface triangle, the triangles of the same basin pair sharing an edge with it.
std::vector<std::vector<int>> interfaceAdjacency(const Tetrahedralization& t, const std::vector<int>& basin,
                                                 const std::vector<InterfaceTriangle>& tris) {
  struct EdgeUse {
    int lo, hi, a, b, tri;
    auto key() const { return std::tie(lo, hi, a, b); }
  };
  std::vector<EdgeUse> uses;
  uses.reserve(3 * tris.size());
  for (int k = 0; k < int(tris.size()); ++k) {
    const int lo = basin[tris[k].cell], hi = basin[t.neighbors[tris[k].cell][tris[k].facet]];
    for (int j = 0; j < 3; ++j) {
      const auto [a, b] = std::minmax(tris[k].v[j], tris[k].v[(j + 1) % 3]);
      uses.push_back({lo, hi, a, b, k});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.key() < y.key() || (x.key() == y.key() && x.tri < y.tri);
  });
  std::vector<std::vector<int>> adj(tris.size());
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key() == uses[i].key()) ++j;
    for (std::size_t p = i; p < j; ++p)
      for (std::size_t q = i; q < j; ++q)
        if (p != q) adj[uses[p].tri].push_back(uses[q].tri);
    i = j;
  }
  return adj;
}

void addBlueEdges(FlowComplex& fc) {
  std::vector<std::pair<int, int>> vertexSaddle;  // (sample, saddle)
  for (const StableManifoldPatch& p : fc.patches)
    for (int v : p.vertices) vertexSaddle.emplace_back(v, p.saddle);
  std::sort(vertexSaddle.begin(), vertexSaddle.end());
  vertexSaddle.erase(std::unique(vertexSaddle.begin(), vertexSaddle.end()), vertexSaddle.end());
  std::vector<std::array<int, 2>> blue;
  for (std::size_t i = 0; i < vertexSaddle.size();) {
    std::size_t j = i;
    while (j < vertexSaddle.size() && vertexSaddle[j].first == vertexSaddle[i].first) ++j;
    for (std::size_t p = i; p < j; ++p)
      for (std::size_t q = p + 1; q < j; ++q) blue.push_back({vertexSaddle[p].second, vertexSaddle[q].second});
    i = j;
  }
  std::sort(blue.begin(), blue.end());
  blue.erase(std::unique(blue.begin(), blue.end()), blue.end());
  fc.graph.blue = std::move(blue);
}

}  // namespace

void computePatches(const RestrictedDelaunay& rd, FlowComplex& fc) {
  const Tetrahedralization& t = rd.del;
  const std::vector<InterfaceTriangle> tris = interfaceTriangles(t, fc.basin);
  const std::vector<std::vector<int>> adj = interfaceAdjacency(t, fc.basin, tris);
  // Index of each interface triangle by (cell, facet) of either side.
  std::vector<int> byFacet(4 * t.cells.size(), -1);  // 4 × cell + facet -> interface triangle
  for (int k = 0; k < int(tris.size()); ++k) byFacet[4 * std::size_t(tris[k].cell) + tris[k].facet] = k;
  std::vector<int> owner(tris.size(), -1);
  std::deque<int> queue;
  fc.patches.assign(fc.saddles.size(), {});
  for (int s = 0; s < int(fc.saddles.size()); ++s) {
    IndexTwoSaddle& sd = fc.saddles[s];
    sd.patch = s;
    fc.patches[s].saddle = s;
    int c = sd.cell, f = sd.facet;
    const int n = t.neighbors[c][f];
    if (fc.basin[c] > fc.basin[n]) f = t.mirrorIndex(c, f), c = n;
    const int k = byFacet[4 * std::size_t(c) + f];
    if (k < 0 || owner[k] >= 0) {
      // Both sides in one basin (or a shared triangle): the patch is the saddle's triangle.
      fc.patches[s].triangles.push_back({c, f});
      continue;
    }
    owner[k] = s;
    queue.push_back(k);
  }
  // Breadth-first growth from all saddles at once: each triangle joins the first saddle to reach it.
  while (!queue.empty()) {
    const int k = queue.front();
    queue.pop_front();
    for (int m : adj[k])
      if (owner[m] < 0) owner[m] = owner[k], queue.push_back(m);
  }
  for (int k = 0; k < int(tris.size()); ++k)
    if (owner[k] >= 0) fc.patches[owner[k]].triangles.push_back({tris[k].cell, tris[k].facet});
  for (StableManifoldPatch& p : fc.patches) {
    for (const auto& [c, f] : p.triangles)
      for (int j = 0; j < 3; ++j) p.vertices.push_back(t.cells[c][kOutwardFacet[f][j]]);
    std::sort(p.vertices.begin(), p.vertices.end());
    p.vertices.erase(std::unique(p.vertices.begin(), p.vertices.end()), p.vertices.end());
  }
  addBlueEdges(fc);
}

std::vector<IndexOneSaddle> findIndexOneSaddles(const RestrictedDelaunay& rd) {
  const Tetrahedralization& t = rd.del;
  constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  // Walks the ring of cells around edge (a, b) starting in cell c; calls visit(cell) on each.
  auto walkRing = [&](int c, int a, int b, auto&& visit) {
    int cur = c;
    // Leave c across the facet opposite one of its two non-edge vertices.
    int cross = -1;
    for (int k = 0; k < 4; ++k)
      if (t.cells[c][k] != a && t.cells[c][k] != b) { cross = t.cells[c][k]; break; }
    for (int guard = 0; guard < 10000; ++guard) {
      visit(cur);
      int local = -1, keep = -1;
      for (int k = 0; k < 4; ++k) {
        const int v = t.cells[cur][k];
        if (v == a || v == b) continue;
        if (v == cross) local = k; else keep = v;
      }
      const int next = t.neighbors[cur][local];
      cross = keep;  // in the next cell, move away from the vertex shared with cur
      cur = next;
      if (cur == c) break;
    }
  };
  std::vector<std::vector<IndexOneSaddle>> perBlock((t.cellCount() + 4095) / 4096);
  tbb::parallel_for(0, int(perBlock.size()), [&](int blk) {
    const auto side = detail::Kernel().side_of_bounded_sphere_3_object();
    for (int c = blk * 4096; c < std::min(t.cellCount(), (blk + 1) * 4096); ++c) {
      for (const auto& e : kEdges) {
        const int a = t.cells[c][e[0]], b = t.cells[c][e[1]];
        if (a < 0 || b < 0) continue;
        int minCell = c;
        walkRing(c, a, b, [&](int x) { minCell = std::min(minCell, x); });
        if (minCell != c) continue;
        bool gabriel = true, anyIn = false, anyOut = false;
        const auto pa = detail::toPoint(t.points[a]), pb = detail::toPoint(t.points[b]);
        walkRing(c, a, b, [&](int x) {
          (rd.inside[x] ? anyIn : anyOut) = true;
          for (int v : t.cells[x])
            if (v >= 0 && v != a && v != b && side(pa, pb, detail::toPoint(t.points[v])) == CGAL::ON_BOUNDED_SIDE)
              gabriel = false;
        });
        if (!gabriel) continue;
        IndexOneSaddle s;
        s.vertices = {std::min(a, b), std::max(a, b)};
        s.h = 0.5 * distance(t.points[a], t.points[b]);
        s.location = anyIn && anyOut ? Location::Straddling : (anyIn ? Location::Interior : Location::Exterior);
        perBlock[blk].push_back(s);
      }
    }
  });
  std::vector<IndexOneSaddle> all;
  for (auto& v : perBlock) all.insert(all.end(), v.begin(), v.end());
  return all;
}

}  // namespace isocurate
