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

// Union-find with randomized linking (the root of higher pseudo-random priority wins) and path
// halving: expected near-constant depth whatever the merge order. Linking the newest vertex as
// root, the obvious choice for a sweep, builds long chains on noisy maps (4x slower measured).
inline std::uint32_t linkPriority(std::uint32_t x) { return x * 2654435761u; }

inline std::uint32_t findRoot(SweepSlot* s, std::uint32_t x) {
  for (;;) {
    const std::uint32_t p = s[x].uf;
    if (p & kRoot) return x;
    const std::uint32_t pp = s[p].uf;
    if (pp & kRoot) return p;
    s[x].uf = pp;
    x = pp;
  }
}

// The sweep body shared by the join and split sweeps. Going through `order` (descending for the
// join sweep), each vertex v merges the components of its already-swept neighbours; each such
// component's extreme vertex (lowest so far for the join sweep) gets v as tree parent.
// The neighbourhoods a few steps ahead in the order are prefetched: the sweep is bound by the
// latency of these scattered loads (prefetching measured 1.3-2x faster).
template <bool kDescending, class Extra>
void sweep(const PaddedGrid& g, const VertexOrder& ord, SweepSlot* s, std::uint32_t* parent,
           std::uint8_t* degree, Extra&& extra) {
  constexpr std::size_t kAhead = 12;
  const std::uint32_t* order = ord.order.get();
  const std::size_t n = g.n;
  for (std::size_t step = 0; step < n; ++step) {
    const std::size_t r = kDescending ? n - 1 - step : step;
    if (step + kAhead < n) {
      const std::size_t ra = kDescending ? r - kAhead : r + kAhead;
      if (ra >= ord.numPad) {
        const std::int64_t w = order[ra];
        for (int q = 0; q < 14; ++q) __builtin_prefetch(&s[w + g.offset[q]]);
      }
    }
    const std::uint32_t v = order[r];
    s[v].uf = kRoot | v;
    parent[v] = kNone;
    std::uint32_t rv = v;  // root of v's component
    unsigned count = 0, mask = 0;
    forNeighbours(g, v, r < ord.numPad, [&](std::uint32_t u, int q) {
      if (kDescending ? s[u].rank <= r : s[u].rank >= r) return;
      mask |= 1u << q;
      const std::uint32_t ru = findRoot(s, u);
      if (ru == rv) return;
      parent[s[ru].uf & ~kRoot] = v;
      ++count;
      if (linkPriority(ru) > linkPriority(rv)) {
        s[rv].uf = ru;
        rv = ru;
      } else {
        s[ru].uf = rv;
      }
      s[rv].uf = kRoot | v;  // the merged component's extreme vertex is now v
    });
    degree[v] = std::uint8_t(count);
    extra(v, r, count, mask);
  }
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

void initSweepSlots(const VertexOrder& ord, std::size_t n, SweepSlot* slots) {
  const std::uint32_t* rank = ord.rank.get();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& range) {
    for (std::size_t v = range.begin(); v != range.end(); ++v) slots[v].rank = rank[v];
  });
}

void joinSweep(const PaddedGrid& g, const VertexOrder& ord, SweepSlot* slots,
               std::uint32_t* parent, std::uint8_t* upDegree, std::int8_t* linkEuler,
               std::vector<std::uint32_t>* candidates) {
  const auto& table = linkEulerTable();
  sweep<true>(g, ord, slots, parent, upDegree,
              [&](std::uint32_t v, std::size_t r, unsigned count, unsigned mask) {
                if (!linkEuler) return;
                const std::int8_t chi = table[mask];
                linkEuler[v] = chi;
                if (candidates && r >= ord.numPad && (count != 1 || chi != 1))
                  candidates->push_back(v);
              });
}

void splitSweep(const PaddedGrid& g, const VertexOrder& ord, SweepSlot* slots,
                std::uint32_t* parent, std::uint8_t* downDegree,
                std::vector<std::uint32_t>* candidates) {
  sweep<false>(g, ord, slots, parent, downDegree,
               [&](std::uint32_t v, std::size_t r, unsigned count, unsigned) {
                 if (candidates && r >= ord.numPad && count != 1) candidates->push_back(v);
               });
}

namespace {

// Per-vertex state of the merge, packed so that one cache line serves every test on a vertex.
struct MergeInfo {
  std::uint8_t up, down;  // remaining join-tree children, split-tree children
  std::uint8_t flags;
  std::int8_t linkEuler;
};
constexpr std::uint8_t kGone = 1, kNode = 2, kPad = 4;

struct RawArc {
  std::uint32_t start = kNone, end = kNone;  // padded vertices: where opened, where it ends
  std::int64_t vertices = 0;
  int chi = 0;  // χ of the contour at the arc's frontier (it changes at regular vertices by δ)
  int top = 0;  // χ just below the upper end: the arc's Euler characteristic
  bool upward = false;          // opened at its lower end
  bool outsideAtStart = false;  // the part of the tree peeled before the start holds Outside
};

struct NodeSums {
  int top = 0, bottom = 0;  // Σ χ of the attached arcs below / above the node, at the node
  bool outside = false;     // an attached arc brought Outside
};

inline int delta(std::int8_t linkEuler) { return 2 * (1 - linkEuler); }

// Carr–Snoeyink–Axen merge of the augmented join and split trees: repeatedly remove a leaf of
// the contour tree (an upper leaf: no join-tree children and one split-tree child; or the
// mirror) and emit its edge. Deleted vertices are skipped lazily, union-find style, when a parent
// pointer is followed, which splices them out of the other tree. Leaves wait in a FIFO whose
// upcoming entries are prefetched (the merge is bound by the latency of scattered loads).
//
// The minimal tree is built on the fly. A vertex's contour-tree degrees are its join-tree
// up-degree and split-tree down-degree, known before the merge, so nodes are known; a regular
// vertex is removed as a leaf after exactly one neighbour was attached to it, so it continues
// that neighbour's arc, and a node opens a new arc once all its other arcs have reached it.
// Removal order is thus a leaf peeling of the tree, the order in which the Euler
// characteristics of the contours follow from the node equations (Pascucci & Cole-McLaughlin):
// passing a vertex v downwards adds its upper star to the superlevel set K, changing χ(K) by
// 1 - χ(upper link); χ(∂K) = 2χ(K) for a compact 3-manifold K, so at a node
//   Σ χ(contours just below) = Σ χ(contours just above) + δ(v),  δ(v) = 2 (1 - χ(UL(v))).
// The padding is one Outside node whose only arc carries the sphere around the whole box
// (χ = 2), so its boundary links (not spheres) never enter.
std::vector<RawArc> mergeTrees(std::size_t n, std::uint32_t* jParent, std::uint32_t* sParent,
                               MergeInfo* info, SweepSlot* slot, SweepSlot* label,
                               std::vector<NodeSums>& sums, std::uint32_t& last) {
  // slot[v].rank: rank; slot[v].uf: the open arc of a regular vertex, the node id of a node.
  auto skip = [&](std::uint32_t* parent, std::uint32_t x) {
    std::uint32_t r = x;
    while (r != kNone && (info[r].flags & kGone)) r = parent[r];
    while (x != r) {
      const std::uint32_t p = parent[x];
      parent[x] = r;
      x = p;
    }
    return r;
  };
  auto isLeaf = [&](const MergeInfo& m) {
    return (m.up == 0 && m.down == 1) || (m.down == 0 && m.up == 1);
  };
  // The FIFO of leaves is a plain array of n entries: a vertex enters it at most once, when it
  // becomes a leaf (its degrees only decrease, and a leaf's next decrement leaves it with none).
  // Its pages become resident only as it fills, and a growing std::vector would copy itself
  // (a transient 3x its size on noisy maps, where most vertices pass through the queue).
  const auto queue = std::make_unique_for_overwrite<std::uint32_t[]>(n);
  std::size_t tail = 0;
  for (std::size_t v = 0; v < n; ++v)
    if (isLeaf(info[v])) queue[tail++] = std::uint32_t(v);
  std::vector<RawArc> arcs;
  arcs.reserve(sums.size() + 2);  // one arc per node opened, one from the padding: no regrowth
  std::size_t head = 0, remaining = n;
  while (remaining > 1) {
    if (head == tail) throw std::logic_error("contour tree merge: no leaf left");
    // Two-stage prefetch: a leaf's own state 16 steps ahead, then, 8 steps ahead, the state of
    // the parent it will attach to (its parent pointers are in cache by then).
    if (head + 16 < tail) {
      const std::uint32_t a = queue[head + 16];
      __builtin_prefetch(&info[a]);
      __builtin_prefetch(&jParent[a]);
      __builtin_prefetch(&sParent[a]);
      __builtin_prefetch(&slot[a]);
    }
    if (head + 8 < tail) {
      const std::uint32_t a = queue[head + 8];
      const std::uint32_t p = info[a].up == 0 ? jParent[a] : sParent[a];
      if (p != kNone) {
        __builtin_prefetch(&info[p]);
        __builtin_prefetch(&slot[p]);
      }
    }
    const std::uint32_t v = queue[head++];
    MergeInfo& mv = info[v];
    if ((mv.flags & kGone) || !isLeaf(mv)) continue;
    std::uint32_t w;
    if (mv.up == 0) {  // upper leaf: its edge goes down the join tree
      w = skip(jParent, jParent[v]);
      if (w == kNone) throw std::logic_error("contour tree merge: upper leaf without parent");
      --info[w].up;
    } else {  // lower leaf: up the split tree
      w = skip(sParent, sParent[v]);
      if (w == kNone) throw std::logic_error("contour tree merge: lower leaf without parent");
      --info[w].down;
    }
    mv.flags |= kGone;
    --remaining;
    MergeInfo& mw = info[w];
    if (isLeaf(mw)) {
      if (tail == n) throw std::logic_error("contour tree merge: a vertex became a leaf twice");
      queue[tail++] = w;
    }

    // The edge (v, w) of the augmented tree: which arc it belongs to.
    std::uint32_t a;
    if (mv.flags & kPad) {
      if (mw.flags & kPad) continue;  // inside the padding
      a = std::uint32_t(arcs.size());  // the one edge from the padding into the data
      RawArc& arc = arcs.emplace_back();
      arc.start = v;
      arc.upward = true;
      arc.chi = 2;
      arc.outsideAtStart = true;
    } else if (mv.flags & kNode) {
      const NodeSums& ns = sums[slot[v].uf];
      a = std::uint32_t(arcs.size());
      RawArc& arc = arcs.emplace_back();
      arc.start = v;
      arc.upward = slot[w].rank > slot[v].rank;
      arc.outsideAtStart = ns.outside;
      if (arc.upward) {
        arc.chi = ns.top - delta(mv.linkEuler) - ns.bottom;
      } else {
        arc.chi = ns.bottom + delta(mv.linkEuler) - ns.top;
        arc.top = arc.chi;
      }
    } else {
      a = slot[v].uf;
      RawArc& arc = arcs[a];
      label[v].uf = a;
      ++arc.vertices;
      arc.chi += arc.upward ? -delta(mv.linkEuler) : delta(mv.linkEuler);
    }
    RawArc& arc = arcs[a];
    arc.end = w;
    if (mw.flags & kNode) {
      NodeSums& ns = sums[slot[w].uf];
      if (arc.upward) {
        ns.top += arc.chi;
        arc.top = arc.chi;
      } else {
        ns.bottom += arc.chi;
      }
      ns.outside |= arc.outsideAtStart;
    } else if (mw.flags & kPad) {
      if (arc.chi != 2)
        throw std::logic_error("contour tree: the contour around the box is not a sphere");
    } else {
      slot[w].uf = a;
    }
  }
  last = kNone;
  for (std::size_t v = 0; v < n && last == kNone; ++v)
    if (!(info[v].flags & kGone)) last = std::uint32_t(v);
  return arcs;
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
  if (padded > double(kMaxSweepVertices))
    throw std::invalid_argument("contour tree: the volume has too many samples (more than 2^31 padded)");

  const PaddedGrid g(volume, defaultPadValue(stats.min, stats.max));
  const std::size_t n = g.n;
  report(opt.progress, "contour tree", 0.0);

  VertexOrder ord = sortVertices(g);
  auto slotsJ = std::make_unique_for_overwrite<SweepSlot[]>(n);
  auto slotsS = std::make_unique_for_overwrite<SweepSlot[]>(n);
  initSweepSlots(ord, n, slotsJ.get());
  initSweepSlots(ord, n, slotsS.get());
  ord.rank.reset();
  report(opt.progress, "contour tree", 0.2);

  auto jParent = std::make_unique_for_overwrite<std::uint32_t[]>(n);
  auto sParent = std::make_unique_for_overwrite<std::uint32_t[]>(n);
  std::unique_ptr<MergeInfo[]> info;
  std::vector<std::uint32_t> joinCritical, splitCritical;
  {
    auto upDeg = std::make_unique_for_overwrite<std::uint8_t[]>(n);
    auto downDeg = std::make_unique_for_overwrite<std::uint8_t[]>(n);
    auto linkEuler = std::make_unique_for_overwrite<std::int8_t[]>(n);
    // The two sweeps are independent: one per core. Each lists the data vertices that may be
    // nodes, in its sweep order.
    tbb::parallel_invoke(
        [&] {
          joinSweep(g, ord, slotsJ.get(), jParent.get(), upDeg.get(), linkEuler.get(),
                    &joinCritical);
        },
        [&] { splitSweep(g, ord, slotsS.get(), sParent.get(), downDeg.get(), &splitCritical); });
    ord.order.reset();  // before the merge state: peak memory stays at the sweeps' ~31 bytes
    info = std::make_unique_for_overwrite<MergeInfo[]>(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& range) {
      for (std::size_t v = range.begin(); v != range.end(); ++v)
        info[v] = {upDeg[v], downDeg[v], std::uint8_t(slotsJ[v].rank < ord.numPad ? kPad : 0),
                   linkEuler[v]};
    });
  }
  report(opt.progress, "contour tree", 0.6);
  auto rank = [&](std::uint32_t v) { return slotsJ[v].rank; };

  // Nodes, by decreasing rank: the vertices critical in the join or split tree (contour-tree
  // up-degree = join-tree up-degree, down-degree = split-tree down-degree) and, optionally,
  // regular vertices where the contour's genus changes (δ ≠ 0). Both lists are sorted already.
  std::vector<std::uint32_t> nodeVertices;
  {
    nodeVertices.reserve(joinCritical.size() + splitCritical.size());
    std::size_t a = 0, b = splitCritical.size();
    auto isNode = [&](std::uint32_t v) {
      const MergeInfo& m = info[v];
      return m.up != 1 || m.down != 1 || (opt.genusNodes && m.linkEuler != 1);
    };
    while (a < joinCritical.size() || b > 0) {
      std::uint32_t v;
      if (b == 0 || (a < joinCritical.size() && rank(joinCritical[a]) > rank(splitCritical[b - 1])))
        v = joinCritical[a++];
      else
        v = splitCritical[--b];
      if (!nodeVertices.empty() && nodeVertices.back() == v) continue;
      if (isNode(v)) nodeVertices.push_back(v);
    }
    std::vector<std::uint32_t>().swap(joinCritical);
    std::vector<std::uint32_t>().swap(splitCritical);
  }
  for (std::uint32_t v : nodeVertices) info[v].flags |= kNode;

  // slotsJ.uf: the node id of each node (the open arc of other vertices during the merge);
  // slotsS.uf: the arc of each regular vertex.
  for (std::size_t q = 0; q < nodeVertices.size(); ++q) slotsJ[nodeVertices[q]].uf = std::uint32_t(q);
  std::vector<NodeSums> sums(nodeVertices.size());
  std::uint32_t last = kNone;
  std::vector<RawArc> raw = mergeTrees(n, jParent.get(), sParent.get(), info.get(), slotsJ.get(),
                                       slotsS.get(), sums, last);
  jParent.reset();
  sParent.reset();
  // Check the equation left over at the last vertex (Σ of every δ), and if the last vertex is
  // regular, join the two arcs that met there.
  std::vector<std::uint32_t> alias(raw.size());
  std::iota(alias.begin(), alias.end(), 0u);
  if (last != kNone && (info[last].flags & kNode)) {
    const NodeSums& ns = sums[slotsJ[last].uf];
    if (ns.top != ns.bottom + delta(info[last].linkEuler))
      throw std::logic_error("contour tree: Euler characteristics do not balance at the last node");
  } else if (last != kNone && !(info[last].flags & kPad)) {
    int found[2] = {-1, -1}, m = 0;
    for (std::size_t a = 0; a < raw.size(); ++a)
      if (raw[a].end == last && m < 2) found[m++] = int(a);
    if (m != 2) throw std::logic_error("contour tree: regular last vertex without two arcs");
    if (raw[found[0]].upward) std::swap(found[0], found[1]);  // found[0] comes from above
    RawArc& keep = raw[found[0]];
    RawArc& drop = raw[found[1]];
    if (keep.upward || !drop.upward || drop.chi != keep.chi + delta(info[last].linkEuler) ||
        keep.outsideAtStart == drop.outsideAtStart)
      throw std::logic_error("contour tree: the two arcs meeting at the last vertex disagree");
    keep.end = drop.start;
    keep.vertices += drop.vertices + 1;
    slotsS[last].uf = std::uint32_t(found[0]);
    alias[found[1]] = std::uint32_t(found[0]);
    drop.vertices = -1;  // dropped
  }
  report(opt.progress, "contour tree", 0.8);

  ContourTree t;
  t.dims = volume.dims;
  t.minValue = stats.min;
  t.maxValue = stats.max;
  t.outside = int(nodeVertices.size());
  auto nodeId = [&](std::uint32_t v) {
    return (info[v].flags & kPad) ? std::uint32_t(t.outside) : slotsJ[v].uf;
  };
  // From here on an arc's ends are node ids, upper (smaller id) first: looked up once, not in
  // every comparison of the sort (two scattered loads each, the bulk of this step on noisy maps).
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, raw.size()), [&](const auto& range) {
    for (std::size_t a = range.begin(); a != range.end(); ++a) {
      RawArc& r = raw[a];
      if (r.vertices < 0) continue;
      const std::uint32_t s0 = nodeId(r.start), s1 = nodeId(r.end);
      r.start = std::min(s0, s1);
      r.end = std::max(s0, s1);
    }
  });
  // Arcs by (upper, lower): counting sort by upper node, then each node's few down-arcs.
  const std::size_t numNodes = nodeVertices.size() + 1;
  std::vector<std::uint32_t> start(numNodes + 1, 0);
  std::size_t kept = 0;
  for (const RawArc& r : raw) {
    if (r.vertices < 0) continue;
    ++start[r.start + 1];
    ++kept;
  }
  if (kept != nodeVertices.size())
    throw std::logic_error("contour tree: " + std::to_string(kept) + " arcs for " +
                           std::to_string(numNodes) + " nodes");
  for (std::size_t q = 0; q < numNodes; ++q) start[q + 1] += start[q];
  std::vector<std::uint32_t> sorted(kept), newId(raw.size());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t a = 0; a < raw.size(); ++a)
      if (raw[a].vertices >= 0)
        sorted[fill[raw[a].start]++] = std::uint32_t(a);
  }
  auto lowerOf = [&](std::uint32_t a) { return raw[a].end; };
  for (std::size_t q = 0; q + 1 < start.size(); ++q)
    std::sort(sorted.begin() + start[q], sorted.begin() + start[q + 1],
              [&](std::uint32_t x, std::uint32_t y) { return lowerOf(x) < lowerOf(y); });
  t.arcs.resize(kept);
  for (std::size_t q = 0; q < kept; ++q) {
    const RawArc& r = raw[sorted[q]];
    newId[sorted[q]] = std::uint32_t(q);
    ContourTreeArc& arc = t.arcs[q];
    arc.upper = int(r.start);
    arc.lower = int(r.end);
    arc.vertices = r.vertices;
    arc.euler = r.top;
    // The contour encloses the side of the tree that does not hold Outside.
    arc.enclosesUpper = r.outsideAtStart ? r.upward : !r.upward;
    if (arc.euler > 2 || (arc.euler & 1))
      throw std::logic_error("contour tree: arc " + std::to_string(q) +
                             " has an impossible Euler characteristic " + std::to_string(arc.euler));
  }
  for (std::size_t a = 0; a < raw.size(); ++a) newId[a] = newId[alias[a]];
  // Free the merge's leftovers before the per-sample labels and the node list are allocated.
  std::vector<RawArc>().swap(raw);
  std::vector<NodeSums>().swap(sums);
  std::vector<std::uint32_t>().swap(sorted);
  std::vector<std::uint32_t>().swap(start);
  std::vector<std::uint32_t>().swap(alias);
  report(opt.progress, "contour tree", 0.9);

  if (opt.labelVertices) {
    t.vertexLabel.resize(volume.size());
    tbb::parallel_for(0, volume.dims[2], [&](int k) {
      for (int j = 0; j < volume.dims[1]; ++j)
        for (int i = 0; i < volume.dims[0]; ++i) {
          const std::uint32_t v = std::uint32_t(g.fromVolume(i, j, k));
          t.vertexLabel[volume.index(i, j, k)] =
              (info[v].flags & kNode) ? (ContourTree::kNodeLabel | slotsJ[v].uf)
                                      : newId[slotsS[v].uf];
        }
    });
  }

  std::vector<std::uint32_t>().swap(newId);
  slotsS.reset();
  slotsJ.reset();
  info.reset();
  t.nodes.resize(numNodes);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nodeVertices.size()), [&](const auto& range) {
    for (std::size_t q = range.begin(); q != range.end(); ++q) {
      const auto c = g.coords(nodeVertices[q]);
      ContourTreeNode& node = t.nodes[q];
      node.grid = {c[0] - 1, c[1] - 1, c[2] - 1};
      node.vertex = std::int64_t(volume.index(node.grid[0], node.grid[1], node.grid[2]));
      node.value = volume.values[node.vertex];
      node.position = volume.position(node.grid[0], node.grid[1], node.grid[2]);
    }
  });
  ContourTreeNode& root = t.nodes[t.outside];
  root.kind = NodeKind::Outside;
  root.value = g.padValue;
  root.vertex = -1;
  root.grid = {-1, -1, -1};
  root.position = volume.position(-1, -1, -1);
  for (const auto& arc : t.arcs) {
    ++t.nodes[arc.upper].downDegree;
    ++t.nodes[arc.lower].upDegree;
  }
  for (int q = 0; q < t.outside; ++q)
    t.nodes[q].kind = kindOf(t.nodes[q].upDegree, t.nodes[q].downDegree);
  buildAdjacency(t);
  report(opt.progress, "contour tree", 1.0);
  return t;
}

}  // namespace isocurate
