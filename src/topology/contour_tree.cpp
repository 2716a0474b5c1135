// The contour tree (paper §2.1; Carr, Snoeyink & Axen 2003) on the Freudenthal triangulation of
// the padded grid, reduced to its critical nodes, augmented with the Euler characteristic of the
// contour each arc carries (Pascucci & Cole-McLaughlin 2003).
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <string>

#include "topology/detail_contour_tree.hpp"
#include "topology/topology.hpp"

namespace isocurate {

const char* nodeKindName(NodeKind kind) {
  switch (kind) {
    case NodeKind::Maximum: return "maximum";
    case NodeKind::Minimum: return "minimum";
    case NodeKind::Join: return "join";
    case NodeKind::Split: return "split";
    case NodeKind::Saddle: return "saddle";
    case NodeKind::Genus: return "genus";
    case NodeKind::Outside: return "outside";
  }
  return "?";
}

std::vector<int> ContourTree::arcsCrossing(double iso) const {
  std::vector<int> out;
  for (int a = 0; a < int(arcs.size()); ++a)
    if (crosses(a, iso)) out.push_back(a);
  return out;
}

LevelSetTopology levelSetTopology(const ContourTree& t, double iso) {
  // A vertex (or node) is above iso when value >= iso; Outside is below everything.
  auto above = [&](int node) { return node != t.outside && t.nodes[node].value >= iso; };
  int nodesAbove = 0, arcsAbove = 0, arcsBelow = 0;
  LevelSetTopology r;
  for (int q = 0; q < int(t.nodes.size()); ++q) nodesAbove += above(q);
  for (int a = 0; a < int(t.arcs.size()); ++a) {
    const bool hi = above(t.arcs[a].upper), lo = above(t.arcs[a].lower);
    if (lo) ++arcsAbove;
    if (!hi) ++arcsBelow;
    if (hi && !lo) {
      ++r.components;
      r.genus += t.arcs[a].genus();
    }
  }
  const int nodesBelow = int(t.nodes.size()) - nodesAbove;
  r.solids = nodesAbove - arcsAbove;
  r.voids = nodesBelow - arcsBelow - 1;
  return r;
}

namespace detail {

const std::array<std::int8_t, 1 << 14>& linkEulerTable() {
  static const std::array<std::int8_t, 1 << 14> table = [] {
    std::array<std::int8_t, 1 << 14> t{};
    for (unsigned mask = 0; mask < (1u << 14); ++mask) {
      int chi = std::popcount(mask);
      for (const auto& e : kLink.edges)
        if ((mask >> e[0] & 1) && (mask >> e[1] & 1)) --chi;
      for (const auto& f : kLink.triangles)
        if ((mask >> f[0] & 1) && (mask >> f[1] & 1) && (mask >> f[2] & 1)) ++chi;
      t[mask] = std::int8_t(chi);
    }
    return t;
  }();
  return table;
}

namespace {

// Stable LSD radix sort of 64-bit words by their high 32 bits (the order key of the value); the
// low 32 bits (the vertex index) are already ascending, so stability yields the (value, index)
// order of simulation of simplicity. Hand-written because neither TBB (comparison sort,
// tbb::parallel_sort: 1.3 s for 2^24 keys here) nor Boost (spreadsort: single-threaded, 0.76 s)
// matches a two-core radix pass (0.67 s) on this machine.
void radixSortHighWord(std::vector<std::uint64_t>& a) {
  constexpr int kBits = 11, kBuckets = 1 << kBits;
  const std::size_t n = a.size();
  if (n < 2) return;
  std::vector<std::uint64_t> tmp(n);
  std::uint64_t* src = a.data();
  std::uint64_t* dst = tmp.data();
  const std::size_t chunks = n < (std::size_t(1) << 16) ? 1 : 16;
  const std::size_t chunkSize = (n + chunks - 1) / chunks;
  std::vector<std::array<std::size_t, kBuckets>> count(chunks);
  for (int pass = 0; pass < 3; ++pass) {
    const int shift = 32 + kBits * pass;
    tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
      auto& h = count[c];
      h.fill(0);
      const std::size_t b = c * chunkSize, e = std::min(n, b + chunkSize);
      for (std::size_t i = b; i < e; ++i) ++h[(src[i] >> shift) & (kBuckets - 1)];
    });
    // Skip a pass in which every key has the same digit (common for the top digit).
    bool trivial = false;
    for (int d = 0; d < kBuckets && !trivial; ++d) {
      std::size_t total = 0;
      for (std::size_t c = 0; c < chunks; ++c) total += count[c][d];
      if (total == n) trivial = true;
      if (total != 0) break;
    }
    if (trivial) continue;
    std::size_t offset = 0;
    for (int d = 0; d < kBuckets; ++d)
      for (std::size_t c = 0; c < chunks; ++c) {
        const std::size_t k = count[c][d];
        count[c][d] = offset;
        offset += k;
      }
    tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
      auto& pos = count[c];
      const std::size_t b = c * chunkSize, e = std::min(n, b + chunkSize);
      for (std::size_t i = b; i < e; ++i) dst[pos[(src[i] >> shift) & (kBuckets - 1)]++] = src[i];
    });
    std::swap(src, dst);
  }
  if (src != a.data()) std::memcpy(a.data(), src, n * sizeof(std::uint64_t));
}

inline std::uint32_t findRoot(std::uint32_t* uf, std::uint32_t x) {
  // Path halving.
  while (uf[x] != x) {
    const std::uint32_t p = uf[uf[x]];
    uf[x] = p;
    x = p;
  }
  return x;
}

// Calls fn(neighbour, slot) for the in-grid Freudenthal neighbours of padded vertex v. Data
// vertices have all 14; only the padding layer needs bounds checks.
template <class Fn>
inline void forNeighbours(const PaddedGrid& g, std::uint32_t v, bool pad, Fn&& fn) {
  if (!pad) {
    for (int s = 0; s < 14; ++s) fn(std::uint32_t(std::int64_t(v) + g.offset[s]), s);
    return;
  }
  const auto c = g.coords(v);
  for (int s = 0; s < 14; ++s) {
    const auto& d = kFreudenthalNeighbours[s];
    const int i = c[0] + d[0], j = c[1] + d[1], k = c[2] + d[2];
    if (i < 0 || j < 0 || k < 0 || i >= g.nx || j >= g.ny || k >= g.nz) continue;
    fn(std::uint32_t(std::int64_t(v) + g.offset[s]), s);
  }
}

}  // namespace

VertexOrder sortVertices(const PaddedGrid& g) {
  const Volume& vol = *g.volume;
  VertexOrder out;
  out.order = std::make_unique_for_overwrite<std::uint32_t[]>(g.n);
  out.rank = std::make_unique_for_overwrite<std::uint32_t[]>(g.n);
  // Padding first, by index: it is below every sample.
  std::size_t r = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      if (k == 0 || k == g.nz - 1 || j == 0 || j == g.ny - 1) {
        for (int i = 0; i < g.nx; ++i) out.order[r++] = std::uint32_t(g.index(i, j, k));
      } else {
        out.order[r++] = std::uint32_t(g.index(0, j, k));
        out.order[r++] = std::uint32_t(g.index(g.nx - 1, j, k));
      }
    }
  out.numPad = r;
  {
    const int dx = vol.dims[0], dy = vol.dims[1], dz = vol.dims[2];
    std::vector<std::uint64_t> keys(vol.size());
    tbb::parallel_for(0, dz, [&](int k) {
      for (int j = 0; j < dy; ++j) {
        const std::size_t base = vol.index(0, j, k);
        const std::uint64_t p0 = g.fromVolume(0, j, k);
        for (int i = 0; i < dx; ++i)
          keys[base + i] = (std::uint64_t(orderedKey(vol.values[base + i])) << 32) | (p0 + i);
      }
    });
    radixSortHighWord(keys);
    tbb::parallel_for(std::size_t(0), keys.size(), [&](std::size_t q) {
      out.order[out.numPad + q] = std::uint32_t(keys[q]);
    });
  }
  tbb::parallel_for(std::size_t(0), g.n, [&](std::size_t q) {
    out.rank[out.order[q]] = std::uint32_t(q);
  });
  return out;
}

void joinSweep(const PaddedGrid& g, const VertexOrder& ord, std::uint32_t* uf,
               std::uint32_t* parent, std::uint8_t* upDegree, std::int8_t* linkEuler) {
  const std::uint32_t* order = ord.order.get();
  const std::uint32_t* rank = ord.rank.get();
  const auto& table = linkEulerTable();
  for (std::size_t r = g.n; r-- > 0;) {
    const std::uint32_t v = order[r];
    uf[v] = v;
    parent[v] = kNone;
    unsigned degree = 0, mask = 0;
    forNeighbours(g, v, r < ord.numPad, [&](std::uint32_t u, int s) {
      if (rank[u] <= r) return;
      mask |= 1u << s;
      const std::uint32_t ru = findRoot(uf, u);
      if (ru != v) {  // ru is the lowest vertex of a component not yet joined to v
        parent[ru] = v;
        uf[ru] = v;
        ++degree;
      }
    });
    upDegree[v] = std::uint8_t(degree);
    if (linkEuler) linkEuler[v] = table[mask];
  }
}

void splitSweep(const PaddedGrid& g, const VertexOrder& ord, std::uint32_t* uf,
                std::uint32_t* parent, std::uint8_t* downDegree) {
  const std::uint32_t* order = ord.order.get();
  const std::uint32_t* rank = ord.rank.get();
  for (std::size_t r = 0; r < g.n; ++r) {
    const std::uint32_t v = order[r];
    uf[v] = v;
    parent[v] = kNone;
    unsigned degree = 0;
    forNeighbours(g, v, r < ord.numPad, [&](std::uint32_t u, int) {
      if (rank[u] >= r) return;
      const std::uint32_t ru = findRoot(uf, u);
      if (ru != v) {
        parent[ru] = v;
        uf[ru] = v;
        ++degree;
      }
    });
    downDegree[v] = std::uint8_t(degree);
  }
}

namespace {

// Carr–Snoeyink–Axen merge of the augmented join and split trees: repeatedly remove a leaf of
// the contour tree (an upper leaf: no join-tree children and one split-tree child; or the
// mirror), emitting its arc. Deleted vertices are skipped lazily, union-find style, when a
// parent pointer is followed, which splices them out of the other tree. Output: next[v] = the
// contour-tree neighbour v was attached to when removed (kNone for the last vertex).
void mergeTrees(std::size_t n, std::uint32_t* jParent, std::uint32_t* sParent,
                std::uint8_t* upDeg, std::uint8_t* downDeg, std::uint32_t* next) {
  std::vector<std::uint8_t> gone(n, 0);
  auto skip = [&](std::uint32_t* parent, std::uint32_t x) {
    std::uint32_t r = x;
    while (r != kNone && gone[r]) r = parent[r];
    while (x != r) {
      const std::uint32_t p = parent[x];
      parent[x] = r;
      x = p;
    }
    return r;
  };
  auto isLeaf = [&](std::uint32_t v) {
    return (upDeg[v] == 0 && downDeg[v] == 1) || (downDeg[v] == 0 && upDeg[v] == 1);
  };
  std::vector<std::uint32_t> stack;
  for (std::size_t v = 0; v < n; ++v)
    if (isLeaf(std::uint32_t(v))) stack.push_back(std::uint32_t(v));
  std::size_t remaining = n;
  while (remaining > 1) {
    if (stack.empty()) throw std::logic_error("contour tree merge: no leaf left");
    const std::uint32_t v = stack.back();
    stack.pop_back();
    if (gone[v] || !isLeaf(v)) continue;
    std::uint32_t w;
    if (upDeg[v] == 0) {  // upper leaf: its arc goes down the join tree
      w = skip(jParent, jParent[v]);
      if (w == kNone) throw std::logic_error("contour tree merge: upper leaf without parent");
      --upDeg[w];
    } else {  // lower leaf: up the split tree
      w = skip(sParent, sParent[v]);
      if (w == kNone) throw std::logic_error("contour tree merge: lower leaf without parent");
      --downDeg[w];
    }
    next[v] = w;
    gone[v] = 1;
    --remaining;
    if (isLeaf(w)) stack.push_back(w);
  }
  for (std::size_t v = 0; v < n; ++v)
    if (!gone[v]) next[v] = kNone;
}

NodeKind kindOf(int up, int down) {
  if (up == 0) return NodeKind::Maximum;
  if (down == 0) return NodeKind::Minimum;
  if (up == 1 && down == 1) return NodeKind::Genus;
  if (down == 1) return NodeKind::Join;
  if (up == 1) return NodeKind::Split;
  return NodeKind::Saddle;
}

void buildAdjacency(ContourTree& t) {
  const int nn = int(t.nodes.size());
  t.adjacencyStart.assign(nn + 1, 0);
  for (const auto& a : t.arcs) {
    ++t.adjacencyStart[a.upper + 1];
    ++t.adjacencyStart[a.lower + 1];
  }
  for (int i = 0; i < nn; ++i) t.adjacencyStart[i + 1] += t.adjacencyStart[i];
  t.adjacency.assign(t.adjacencyStart[nn], -1);
  std::vector<int> fill(t.adjacencyStart.begin(), t.adjacencyStart.end() - 1);
  for (int a = 0; a < int(t.arcs.size()); ++a) {
    t.adjacency[fill[t.arcs[a].upper]++] = a;
    t.adjacency[fill[t.arcs[a].lower]++] = a;
  }
}

// Euler characteristic of the contour of every arc. Passing a vertex v downwards adds its upper
// star to the superlevel set K, so χ(K) changes by 1 - χ(upper link of v); the level set is ∂K of
// a compact 3-manifold, χ(∂K) = 2 χ(K), so χ of the level set changes by δ(v) = 2(1 - χ(UL)).
// At a node, Σ χ(contours just below) = Σ χ(contours just above) + δ(node). Rooting the tree at
// Outside, each arc's value follows from its child side alone (leaves first), so the padding,
// whose links are not spheres, never enters.
void computeArcEuler(ContourTree& t, const std::vector<int>& nodeDelta,
                     const std::vector<int>& arcDelta) {
  const int nn = int(t.nodes.size());
  std::vector<int> parentArc(nn, -1), orderBfs;
  orderBfs.reserve(nn);
  std::vector<char> seen(nn, 0);
  orderBfs.push_back(t.outside);
  seen[t.outside] = 1;
  for (std::size_t q = 0; q < orderBfs.size(); ++q) {
    const int x = orderBfs[q];
    for (int a : t.arcsAt(x)) {
      const int y = t.arcs[a].upper == x ? t.arcs[a].lower : t.arcs[a].upper;
      if (seen[y]) continue;
      seen[y] = 1;
      parentArc[y] = a;
      orderBfs.push_back(y);
    }
  }
  if (int(orderBfs.size()) != nn) throw std::logic_error("contour tree is not connected");
  std::vector<int> top(t.arcs.size(), 0), bottom(t.arcs.size(), 0);
  for (int q = nn - 1; q >= 1; --q) {
    const int x = orderBfs[q];
    const int p = parentArc[x];
    int sumTop = 0, sumBottom = 0;  // over the child arcs below / above x
    for (int a : t.arcsAt(x)) {
      if (a == p) continue;
      if (t.arcs[a].upper == x) sumTop += top[a];
      else sumBottom += bottom[a];
    }
    if (t.arcs[p].upper == x) {
      top[p] = sumBottom + nodeDelta[x] - sumTop;
      bottom[p] = top[p] + arcDelta[p];
    } else {
      bottom[p] = sumTop - nodeDelta[x] - sumBottom;
      top[p] = bottom[p] - arcDelta[p];
    }
    t.arcs[p].enclosesUpper = t.arcs[p].upper == x;
  }
  for (std::size_t a = 0; a < t.arcs.size(); ++a) {
    t.arcs[a].euler = top[a];
    if (top[a] > 2 || (top[a] & 1) || bottom[a] > 2 || (bottom[a] & 1))
      throw std::logic_error("contour tree: arc " + std::to_string(a) +
                             " has an impossible Euler characteristic " + std::to_string(top[a]));
  }
}

}  // namespace
}  // namespace detail

ContourTree computeContourTree(const Volume& volume, const ContourTreeOptions& opt) {
  using namespace detail;
  if (volume.dims[0] <= 0 || volume.dims[1] <= 0 || volume.dims[2] <= 0 ||
      volume.values.size() != volume.size())
    throw std::invalid_argument("contour tree: the volume is empty or its samples do not match its dimensions");
  const ValueStats stats = computeStats(volume);
  if (stats.nonFinite > 0)
    throw std::invalid_argument("contour tree: the volume has " + std::to_string(stats.nonFinite) +
                                " NaN or infinite samples");
  const double padded = double(volume.dims[0] + 2) * (volume.dims[1] + 2) * (volume.dims[2] + 2);
  if (padded > double(kNone) - 1)
    throw std::invalid_argument("contour tree: the volume has too many samples (more than 2^32 padded)");

  const PaddedGrid g(volume, defaultPadValue(stats.min, stats.max));
  const std::size_t n = g.n;
  report(opt.progress, "contour tree", 0.0);

  VertexOrder ord = sortVertices(g);
  report(opt.progress, "contour tree", 0.2);

  auto jParent = std::make_unique_for_overwrite<std::uint32_t[]>(n);
  auto sParent = std::make_unique_for_overwrite<std::uint32_t[]>(n);
  auto ufJ = std::make_unique_for_overwrite<std::uint32_t[]>(n);
  auto ufS = std::make_unique_for_overwrite<std::uint32_t[]>(n);
  auto upDeg = std::make_unique_for_overwrite<std::uint8_t[]>(n);
  auto downDeg = std::make_unique_for_overwrite<std::uint8_t[]>(n);
  auto linkEuler = std::make_unique_for_overwrite<std::int8_t[]>(n);
  // The two sweeps are independent: one per core.
  tbb::parallel_invoke(
      [&] { joinSweep(g, ord, ufJ.get(), jParent.get(), upDeg.get(), linkEuler.get()); },
      [&] { splitSweep(g, ord, ufS.get(), sParent.get(), downDeg.get()); });
  ord.order.reset();
  const std::uint32_t* rank = ord.rank.get();
  report(opt.progress, "contour tree", 0.6);

  std::uint32_t* next = ufJ.get();  // reuse: the sweeps' scratch is free
  mergeTrees(n, jParent.get(), sParent.get(), upDeg.get(), downDeg.get(), next);
  sParent.reset();
  report(opt.progress, "contour tree", 0.8);

  // Degrees in the augmented contour tree, and for regular vertices the neighbour above.
  std::uint8_t* up = upDeg.get();
  std::uint8_t* down = downDeg.get();
  std::uint32_t* above = ufS.get();
  std::memset(up, 0, n);
  std::memset(down, 0, n);
  for (std::size_t v = 0; v < n; ++v) {
    const std::uint32_t w = next[v];
    if (w == kNone) continue;
    if (rank[w] > rank[v]) {
      ++up[v];
      ++down[w];
      above[v] = w;
    } else {
      ++down[v];
      ++up[w];
      above[w] = std::uint32_t(v);
    }
  }

  // Nodes: critical vertices of the data, and (optionally) regular vertices where the genus of
  // the contour changes (δ ≠ 0). The padding collapses into one Outside node.
  std::uint32_t* nodeOf = jParent.get();  // reuse
  std::vector<std::uint32_t> nodeVertices;
  for (int k = 1; k < g.nz - 1; ++k)
    for (int j = 1; j < g.ny - 1; ++j)
      for (int i = 1; i < g.nx - 1; ++i) {
        const std::uint32_t v = std::uint32_t(g.index(i, j, k));
        const bool regular = up[v] == 1 && down[v] == 1;
        if (!regular || (opt.genusNodes && linkEuler[v] != 1)) nodeVertices.push_back(v);
      }
  std::sort(nodeVertices.begin(), nodeVertices.end(),
            [&](std::uint32_t a, std::uint32_t b) { return rank[a] > rank[b]; });
  ContourTree t;
  t.dims = volume.dims;
  t.minValue = stats.min;
  t.maxValue = stats.max;
  t.outside = int(nodeVertices.size());
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) { nodeOf[v] = kNone; });
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        if (g.isPad(i, j, k)) nodeOf[g.index(i, j, k)] = std::uint32_t(t.outside);
  for (std::size_t q = 0; q < nodeVertices.size(); ++q) nodeOf[nodeVertices[q]] = std::uint32_t(q);

  // Arcs: walk up from each node along chains of regular vertices. Every arc is found once,
  // from its lowest augmented edge; the one edge from the data into the padding gives the arc to
  // Outside, and edges inside the padding are dropped.
  if (opt.labelVertices) t.vertexLabel.resize(volume.size());
  struct RawArc {
    std::uint32_t upper, lower;
    std::int64_t vertices;
    int delta;
  };
  std::vector<RawArc> raw;
  auto dataIndex = [&](std::uint32_t v) {
    const auto c = g.coords(v);
    return volume.index(c[0] - 1, c[1] - 1, c[2] - 1);
  };
  for (std::size_t v = 0; v < n; ++v) {
    const std::uint32_t w = next[v];
    if (w == kNone) continue;
    const bool vLow = rank[v] < rank[w];
    const std::uint32_t lo = vLow ? std::uint32_t(v) : w, hi = vLow ? w : std::uint32_t(v);
    if (nodeOf[lo] == kNone || nodeOf[hi] == std::uint32_t(t.outside)) continue;
    const std::uint32_t id = std::uint32_t(raw.size());
    std::uint32_t x = hi;
    std::int64_t count = 0;
    int delta = 0;
    while (nodeOf[x] == kNone) {
      if (opt.labelVertices) t.vertexLabel[dataIndex(x)] = id;
      delta += 2 * (1 - linkEuler[x]);
      ++count;
      x = above[x];
    }
    raw.push_back({nodeOf[x], nodeOf[lo], count, delta});
  }
  if (raw.size() != nodeVertices.size())
    throw std::logic_error("contour tree: " + std::to_string(raw.size()) + " arcs for " +
                           std::to_string(nodeVertices.size() + 1) + " nodes");
  report(opt.progress, "contour tree", 0.9);

  std::vector<std::uint32_t> perm(raw.size()), newId(raw.size());
  std::iota(perm.begin(), perm.end(), 0u);
  std::sort(perm.begin(), perm.end(), [&](std::uint32_t a, std::uint32_t b) {
    return raw[a].upper != raw[b].upper ? raw[a].upper < raw[b].upper : raw[a].lower < raw[b].lower;
  });
  t.arcs.resize(raw.size());
  std::vector<int> arcDelta(raw.size());
  for (std::size_t q = 0; q < perm.size(); ++q) {
    const RawArc& r = raw[perm[q]];
    newId[perm[q]] = std::uint32_t(q);
    t.arcs[q].upper = int(r.upper);
    t.arcs[q].lower = int(r.lower);
    t.arcs[q].vertices = r.vertices;
    arcDelta[q] = r.delta;
  }
  if (opt.labelVertices)
    tbb::parallel_for(0, volume.dims[2], [&](int k) {
      for (int j = 0; j < volume.dims[1]; ++j)
        for (int i = 0; i < volume.dims[0]; ++i) {
          const std::size_t q = volume.index(i, j, k);
          const std::uint32_t node = nodeOf[g.fromVolume(i, j, k)];
          t.vertexLabel[q] =
              node == kNone ? newId[t.vertexLabel[q]] : (ContourTree::kNodeLabel | node);
        }
    });

  t.nodes.resize(nodeVertices.size() + 1);
  std::vector<int> nodeDelta(t.nodes.size(), 0);
  for (std::size_t q = 0; q < nodeVertices.size(); ++q) {
    const std::uint32_t v = nodeVertices[q];
    const auto c = g.coords(v);
    ContourTreeNode& node = t.nodes[q];
    node.grid = {c[0] - 1, c[1] - 1, c[2] - 1};
    node.vertex = std::int64_t(volume.index(node.grid[0], node.grid[1], node.grid[2]));
    node.value = volume.values[node.vertex];
    node.position = volume.position(node.grid[0], node.grid[1], node.grid[2]);
    nodeDelta[q] = 2 * (1 - linkEuler[v]);
  }
  ContourTreeNode& root = t.nodes[t.outside];
  root.kind = NodeKind::Outside;
  root.value = g.padValue;
  root.vertex = -1;
  root.grid = {-1, -1, -1};
  root.position = volume.position(-1, -1, -1);
  for (const auto& a : t.arcs) {
    ++t.nodes[a.upper].downDegree;
    ++t.nodes[a.lower].upDegree;
  }
  for (int q = 0; q < t.outside; ++q)
    t.nodes[q].kind = kindOf(t.nodes[q].upDegree, t.nodes[q].downDegree);
  buildAdjacency(t);
  computeArcEuler(t, nodeDelta, arcDelta);
  report(opt.progress, "contour tree", 1.0);
  return t;
}

}  // namespace isocurate
