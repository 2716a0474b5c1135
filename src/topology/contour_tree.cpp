// The contour tree (paper §2.1; Carr, Snoeyink & Axen 2003) on the Freudenthal triangulation of
// the padded grid, reduced to its critical nodes, augmented with the Euler characteristic of the
// contour each arc carries (Pascucci & Cole-McLaughlin 2003). Two merges give the same tree: on
// C' (the samples that are not PL-regular; the others labelled in critical_labels.cpp) when C' is
// sparse, over every sample when it is dense.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/scatter.hpp"
#include "common/union_find.hpp"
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
void radixSortHighWord(std::uint64_t* a, std::size_t n) {
  constexpr int kBits = 11, kBuckets = 1 << kBits;
  if (n < 2) return;
  const Buffer<std::uint64_t> tmp = makeBuffer<std::uint64_t>(n);
  std::uint64_t* src = a;
  std::uint64_t* dst = tmp.get();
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
  if (src != a) std::memcpy(a, src, n * sizeof(std::uint64_t));
}

// Union-find with randomized linking (the root of higher pseudo-random priority wins) and path
// halving: expected near-constant depth whatever the merge order. Linking the newest vertex as
// root, the obvious choice for a sweep, builds long chains on noisy maps (4x slower measured).
inline std::uint32_t linkPriority(std::uint32_t x) { return x * 2654435761u; }

// The root of x, halving the path. A root holds kRoot | its component's extreme, a non-root its
// parent + kBias: 1 in the RankSlots of the merge over every sample (0 is kUnswept there), 0 in
// the union-find of the sweeps on C' (over C' indices, only ever read for swept vertices).
template <std::uint32_t kBias>
inline std::uint32_t findRoot(std::uint32_t* s, std::uint32_t x) {
  for (;;) {
    const std::uint32_t p = s[x];
    if (p & kRoot) return x;
    const std::uint32_t pp = s[p - kBias];
    if (pp & kRoot) return p - kBias;
    s[x] = pp;
    x = pp - kBias;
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

// What the vertex kAhead steps further in the order will read, prefetched: the sweeps are bound
// by the latency of these scattered loads (prefetching measured 1.3-2x faster). `order` is
// passed as a raw pointer: read through the Buffer, the C' sweeps ran 1.7x slower. The sweep of
// the merge over every sample (rankSweep, also the benchmark's floor) keeps its own inline copy
// of this and of linkRoots: calling these from the (since removed) grid-indexed sweep had
// measured 1.45-1.7x slower; not re-measured on rankSweep.
constexpr std::size_t kAhead = 12;

// The neighbours of the data vertex of rank r that a sweep has swept when it reaches it, from the
// rank-ordered upper masks (sortVertices): the upper ones for the join sweep, the others for the
// split sweep.
template <bool kDescending>
inline unsigned sweptMask(const std::uint16_t* upper, std::size_t r) {
  return kDescending ? upper[r] : ~unsigned(upper[r]) & 0x3FFFu;
}

template <bool kDescending>
inline void prefetchAhead(const PaddedGrid& g, const std::uint32_t* order, std::size_t numPad,
                          const std::uint16_t* upper, const SweepSlot* s, std::size_t step, std::size_t r,
                          const std::array<bool, 1 << 14>& regular) {
  // Two stages: 2 kAhead steps ahead the vertex's own slot (written when it is swept), kAhead
  // ahead only the neighbour slots its mask (rank-ordered: streamed) says the sweep will read:
  // the first swept one for a PL-regular vertex, every swept one otherwise.
  if (step + 2 * kAhead < g.n) {
    const std::size_t ra = kDescending ? r - 2 * kAhead : r + 2 * kAhead;
    if (ra >= numPad) __builtin_prefetch(&s[order[ra]], 1);
  }
  if (step + kAhead >= g.n) return;
  const std::size_t ra = kDescending ? r - kAhead : r + kAhead;
  if (ra < numPad) return;
  const std::int64_t w = order[ra];
  const unsigned mask = sweptMask<kDescending>(upper, ra);
  if (mask == 0) return;
  if (regular[mask]) {
    __builtin_prefetch(&s[w + g.offset[std::countr_zero(mask)]]);
    return;
  }
  for (unsigned bits = mask; bits != 0; bits &= bits - 1) __builtin_prefetch(&s[w + g.offset[std::countr_zero(bits)]]);
}

// Links the C' union-find roots ru and rv; returns the new root.
inline std::uint32_t linkRoots(std::uint32_t* uf, std::uint32_t ru, std::uint32_t rv) {
  if (linkPriority(ru) > linkPriority(rv)) {
    uf[rv] = ru;
    return ru;
  }
  uf[ru] = rv;
  return rv;
}

// The Freudenthal neighbours one step along x in direction `dx` (+1 or -1), as mask bits: a row's
// first and last vertex have those in the padding.
constexpr unsigned neighboursAlongX(int dx) {
  unsigned m = 0;
  for (int q = 0; q < 14; ++q)
    if (kFreudenthalNeighbours[q][0] == dx) m |= 1u << q;
  return m;
}
// The masks break ties of equal values by padded index with >= for even q and > for odd q: the
// even neighbours must be the ones at a larger index (their offset is positive).
constexpr bool evenNeighboursFollow() {
  for (int q = 0; q < 14; ++q) {
    const auto& d = kFreudenthalNeighbours[q];
    const bool later = d[2] != 0 ? d[2] > 0 : d[1] != 0 ? d[1] > 0 : d[0] > 0;
    if (later != (q % 2 == 0)) return false;
  }
  return true;
}
static_assert(evenNeighboursFollow(), "upperMaskRow's tie-break needs even neighbours at positive offsets");

// The masks of one row (j, k) from the signed order keys of slabs k - 1..k + 1 (keys(k): row j at
// + j dx). Neighbours in the padding are below: their bits are cleared after the fact, so the
// inner loop is 14 branch-free comparisons.
template <class Keys>
inline void upperMaskRow(Keys&& keys, int k, int j, int dx, int dy, int dz, std::uint16_t* out) {
  const std::int32_t* c = keys(k) + std::size_t(j) * dx;
  std::array<const std::int32_t*, 14> p{};
  unsigned valid = 0;
  for (int q = 0; q < 14; ++q) {
    const auto& d = kFreudenthalNeighbours[q];
    const int b = j + d[1], z = k + d[2];
    const bool in = b >= 0 && z >= 0 && b < dy && z < dz;
    p[q] = (in ? keys(z) + std::size_t(b) * dx : c) + d[0];
    valid |= unsigned(in) << q;
  }
  for (int i = 0; i < dx; ++i) {
    const std::int32_t x = c[i];
    unsigned m = 0;
    for (int q = 0; q < 14; q += 2) {
      m |= unsigned(p[q][i] >= x) << q;
      m |= unsigned(p[q + 1][i] > x) << (q + 1);
    }
    out[i] = std::uint16_t(m & valid);
  }
  out[0] &= std::uint16_t(~neighboursAlongX(-1));
  out[dx - 1] &= std::uint16_t(~neighboursAlongX(1));
}

// Slab k's simulation-of-simplicity keys (kKeys: high word the value's order key, low the padded
// index) and/or its signed order keys (kRing: the masks compare them signed).
template <bool kKeys, bool kRing>
void slabKeys(const PaddedGrid& g, int k, std::uint64_t* keys, std::int32_t* ring) {
  const Volume& vol = *g.volume;
  const int dx = vol.dims[0], dy = vol.dims[1];
  const float* v = &vol.values[vol.index(0, 0, k)];
  for (int j = 0; j < dy; ++j) {
    const std::uint64_t p0 = g.fromVolume(0, j, k);
    const std::size_t row = std::size_t(j) * dx;
    for (int i = 0; i < dx; ++i) {
      if constexpr (kKeys) keys[row + i] = simulationKey(v[row + i], p0 + i);
      if constexpr (kRing) ring[row + i] = std::int32_t(orderedKey(v[row + i]) ^ 0x80000000u);
    }
  }
}

// The simulation-of-simplicity keys of the data (high word: the value's order key, low: the
// padded index) in Volume order. With `upper` (one entry per padded vertex), also each data
// vertex's upper-neighbour mask from the same read of the values: bit q set iff Freudenthal
// neighbour q is above it (key(u) > key(v); the padding is below every sample). The join sweep
// has swept exactly these neighbours when it reaches v and the split sweep exactly the others,
// so neither sweep loads 14 neighbour slots to learn its mask. Slabs go through a ring of three
// signed key slabs (k - 1..k + 1), the mask rows of slab k computed while they are in cache.
void orderKeys(const PaddedGrid& g, std::uint64_t* keys, std::uint16_t* upper) {
  const Volume& vol = *g.volume;
  const int dx = vol.dims[0], dy = vol.dims[1], dz = vol.dims[2];
  const std::size_t slab = std::size_t(dx) * dy;
  if (!upper) {
    tbb::parallel_for(0, dz, [&](int k) { slabKeys<true, false>(g, k, keys + slab * k, nullptr); });
    return;
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, dz), [&](const auto& range) {
    // One spare key either side of each slab: rows read one past their ends (bits masked off).
    std::vector<std::int32_t> ring(3 * (slab + 2));
    auto ringKeys = [&](int k) { return ring.data() + std::size_t(k % 3) * (slab + 2) + 1; };
    // The slabs either side of the range are read for the masks only: their keys are another range's.
    auto fill = [&](int k) {
      if (k < 0 || k >= dz) return;
      if (k < range.begin() || k >= range.end()) return slabKeys<false, true>(g, k, nullptr, ringKeys(k));
      slabKeys<true, true>(g, k, keys + slab * k, ringKeys(k));
    };
    fill(range.begin() - 1);
    fill(range.begin());
    for (int k = range.begin(); k != range.end(); ++k) {
      fill(k + 1);
      for (int j = 0; j < dy; ++j)
        upperMaskRow(ringKeys, k, j, dx, dy, dz, &upper[g.fromVolume(0, j, k)]);
    }
  });
}

}  // namespace

VertexOrder sortVertices(const PaddedGrid& g, bool masks) {
  const Volume& vol = *g.volume;
  VertexOrder out;
  out.order = makeBuffer<std::uint32_t>(g.n);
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
    const Buffer<std::uint64_t> keys = makeBuffer<std::uint64_t>(vol.size());
    Buffer<std::uint16_t> byVertex = masks ? makeBuffer<std::uint16_t>(g.n) : Buffer<std::uint16_t>();
    orderKeys(g, keys.get(), byVertex.get());
    radixSortHighWord(keys.get(), vol.size());
    std::uint32_t* order = out.order.get() + out.numPad;
    const std::uint64_t* sorted = keys.get();
    if (!masks) {
      tbb::parallel_for(std::size_t(0), vol.size(), [&](std::size_t q) { order[q] = std::uint32_t(sorted[q]); });
      return out;
    }
    // The masks gathered into rank order: each sweep then streams its vertices' masks instead of
    // missing on one per vertex (independent loads here, overlapped by the core).
    out.upper = makeBuffer<std::uint16_t>(g.n);
    std::uint16_t* upper = out.upper.get() + out.numPad;
    const std::uint16_t* mask = byVertex.get();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vol.size()), [&](const auto& range) {
      for (std::size_t q = range.begin(); q != range.end(); ++q) {
        const std::uint32_t v = std::uint32_t(sorted[q]);
        order[q] = v;
        upper[q] = mask[v];
      }
    });
  }
  return out;
}

const std::array<bool, 1 << 14>& plRegularTable() {
  static const std::array<bool, 1 << 14> table = [] {
    auto components = [](unsigned mask) {
      UnionFind uf(14);
      int count = std::popcount(mask);
      for (const auto& e : kLink.edges)
        if ((mask >> e[0] & 1) && (mask >> e[1] & 1)) count -= uf.unite(e[0], e[1]);
      return count;
    };
    const auto& chi = linkEulerTable();
    std::array<bool, 1 << 14> t{};
    for (unsigned mask = 0; mask < (1u << 14); ++mask) {
      t[mask] = components(mask) == 1 && components(~mask & 0x3FFFu) == 1;
      if (t[mask] && chi[mask] != 1) throw std::logic_error("contour tree: a PL-regular link with χ != 1");
    }
    return t;
  }();
  return table;
}

namespace {

struct NodeSums {
  int top = 0, bottom = 0;  // Σ χ of the attached arcs below / above the node, at the node
  bool outside = false;     // an attached arc brought Outside
};

inline int delta(std::int8_t linkEuler) { return 2 * (1 - linkEuler); }
inline bool isLeaf(const MergeVertex& m) { return (m.up == 0 && m.down == 1) || (m.down == 0 && m.up == 1); }

// The first vertex not yet removed from x on down the join tree (kJoin) or up the split tree,
// with path compression: removed vertices are spliced out of both trees lazily.
template <bool kJoin>
std::uint32_t skipRemoved(MergeVertex* m, std::uint32_t x) {
  auto parent = [&](std::uint32_t y) -> std::uint32_t& { return kJoin ? m[y].jParent : m[y].sParent; };
  std::uint32_t r = x;
  while (r != kNone && (m[r].flags & kGone)) r = parent(r);
  while (x != r) {
    const std::uint32_t p = parent(x);
    parent(x) = r;
    x = p;
  }
  return r;
}

// The block size of the passes over every merge record: 64 blocks.
std::size_t sixtyFourth(std::size_t n) { return std::max<std::size_t>(1, (n + 63) / 64); }

// The FIFO of leaves is a plain array of n entries: a vertex enters it at most once, when it
// becomes a leaf (its degrees only decrease, and a leaf's next decrement leaves it with none).
// Its pages become resident only as it fills, and a growing std::vector would copy itself
// (a transient 3x its size on noisy maps, where most vertices pass through the queue). The
// initial leaves are gathered per chunk in parallel, in index order (deterministic).
std::size_t initialLeaves(std::size_t n, const MergeVertex* m, std::uint32_t* queue) {
  return scatterSetBits(
      n, sixtyFourth(n), [&](std::size_t v) { return isLeaf(m[v]); }, [](std::size_t) {},
      [&](std::size_t v, int, std::size_t at) { queue[at] = std::uint32_t(v); });
}

// The tree parent a leaf attaches to (before skipping removed vertices): down the join tree for
// an upper leaf, up the split tree for a lower one.
inline std::uint32_t attachParent(const MergeVertex& a) { return a.up == 0 ? a.jParent : a.sParent; }

// Carr–Snoeyink–Axen merge of the augmented join and split trees: repeatedly remove a leaf of
// the contour tree (an upper leaf: no join-tree children and one split-tree child; or the
// mirror) and emit its edge. Deleted vertices are skipped lazily, union-find style, when a parent
// pointer is followed, which splices them out of the other tree. Leaves wait in a FIFO whose
// upcoming entries are prefetched.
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
RawArcs mergeTrees(std::size_t n, MergeVertex* m, std::size_t numNodes, NodeSums* sums, std::uint32_t& last) {
  const auto queue = makeBuffer<std::uint32_t>(n);
  std::size_t tail = initialLeaves(n, m, queue.get());
  RawArcs arcs;
  arcs.reserve(numNodes + 2);  // one arc per node opened, one from the padding: no regrowth
  std::size_t head = 0, remaining = n;
  // The FIFO's consumed front is handed back as the head advances (the queue's pages are
  // mmapped): only the window of waiting leaves stays resident, not 4 bytes per sample.
  constexpr std::size_t kReleaseEvery = std::size_t(1) << 18;
  while (remaining > 1) {
    if (head == tail) throw std::logic_error("contour tree merge: no leaf left");
    if ((head & (kReleaseEvery - 1)) == 0 && head > 0) releasePages(queue.get(), (head - 64) * sizeof(std::uint32_t));
    // Three-stage prefetch: a leaf's record 16 steps ahead, then, 8 steps ahead, the record of
    // the parent it will attach to (its parent pointers are in cache by then), then, 4 ahead,
    // that parent's node sums if it is a node (on noisy maps 45% of the vertices are nodes: the
    // sums' misses were a third of the merge, which this prefetch makes ~35% faster).
    if (head + 16 < tail) __builtin_prefetch(&m[queue[head + 16]]);
    if (head + 8 < tail) {
      if (const std::uint32_t p = attachParent(m[queue[head + 8]]); p != kNone) __builtin_prefetch(&m[p]);
    }
    if (head + 4 < tail) {
      const std::uint32_t p = attachParent(m[queue[head + 4]]);
      if (p != kNone && (m[p].flags & kNode)) __builtin_prefetch(&sums[m[p].id]);
    }
    const std::uint32_t v = queue[head++];
    MergeVertex& mv = m[v];
    if ((mv.flags & kGone) || !isLeaf(mv)) continue;
    const bool upperLeaf = mv.up == 0;  // its edge goes down the join tree, else up the split tree
    const std::uint32_t w = upperLeaf ? skipRemoved<true>(m, mv.jParent) : skipRemoved<false>(m, mv.sParent);
    if (w == kNone) throw std::logic_error("contour tree merge: a leaf without parent");
    MergeVertex& mw = m[w];
    if (upperLeaf) --mw.up; else --mw.down;
    mv.flags |= kGone;
    --remaining;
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
      const NodeSums& ns = sums[mv.id];
      a = std::uint32_t(arcs.size());
      RawArc& arc = arcs.emplace_back();
      arc.start = v;
      arc.upward = !upperLeaf;
      arc.outsideAtStart = ns.outside;
      if (arc.upward) {
        arc.chi = ns.top - delta(mv.linkEuler) - ns.bottom;
      } else {
        arc.chi = ns.bottom + delta(mv.linkEuler) - ns.top;
        arc.top = arc.chi;
      }
    } else {
      a = mv.id;
      RawArc& arc = arcs[a];
      ++arc.vertices;
      arc.chi += arc.upward ? -delta(mv.linkEuler) : delta(mv.linkEuler);
    }
    RawArc& arc = arcs[a];
    arc.end = w;
    if (mw.flags & kNode) {
      NodeSums& ns = sums[mw.id];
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
      mw.id = a;
    }
  }
  last = kNone;
  for (std::size_t v = 0; v < n && last == kNone; ++v)
    if (!(m[v].flags & kGone)) last = std::uint32_t(v);
  return arcs;
}

// ---------------------------------------------------------------------------------------------
// The sweeps on C'. The Carr–Snoeyink–Axen merge needs the join and split trees augmented with
// one common vertex set holding every critical vertex; the full vertex set costs a merge step per
// sample (the merge was 1.2x the benchmark's floor by itself). C' = the padding plus the
// data vertices that are not PL-regular (plRegularTable) is such a set, decided locally from the
// vertex's upper-neighbour mask (sortVertices, read by both sweeps), so they agree on it. A
// PL-regular vertex merges exactly one component: it only records that component's extreme C'
// vertex (its head) and is labelled after the merge (labelRegularSamples).
//
// Each sweep numbers the C' vertices in its own order: the join sweep from the top (index c =
// position by decreasing rank, the order of the nodes), the split sweep from the bottom.
struct JoinRecord {
  std::uint32_t vertex, parent;  // parent: the C' vertex below in the join tree (kNone at the root)
  std::uint8_t degree;           // superlevel components joined
  std::int8_t linkEuler;         // χ of the upper link
};
struct SplitRecord {
  std::uint32_t parent;  // the C' vertex above in the split tree, in split order
  std::uint8_t degree;
};

// One sweep over every vertex (descending = the join sweep), building the tree on C'. s: one
// SweepSlot per vertex, zero before the sweep, its head once swept: kSwept | v's own C' index,
// or, for a PL-regular v, kSwept | kHead | the extreme C' index of the one component it joins
// (found with a single find). Either index is a C' vertex of v's component, so the union-find
// runs over C' indices (uf: n entries, of which only the C' ones are touched), small enough to
// stay mostly in cache. A data vertex's swept neighbours come from its mask (ord.upper, by rank:
// streamed with the order), so per vertex the sweep misses on its slot and on the neighbour
// slots it reads: one for a PL-regular vertex (the padding, swept first or last, tests its
// neighbours' slots). Records are written in index order into a buffer of n entries whose
// untouched pages never become resident.
template <bool kDescending, class Record, class Fill>
std::uint32_t criticalSweep(const PaddedGrid& g, const VertexOrder& ord, SweepSlot* s, std::uint32_t* uf, Record* rec,
                            Fill&& fill) {
  const auto& regular = plRegularTable();
  const std::size_t n = g.n, numPad = ord.numPad;
  const std::uint32_t* order = ord.order.get();
  const std::uint16_t* upper = ord.upper.get();
  auto component = [&](std::uint32_t u) { return findRoot<0>(uf, s[u].head & kHeadIndex); };
  std::uint32_t numCritical = 0;
  for (std::size_t step = 0; step < n; ++step) {
    const std::size_t r = kDescending ? n - 1 - step : step;
    prefetchAhead<kDescending>(g, order, numPad, upper, s, step, r, regular);
    const std::uint32_t v = order[r];
    const bool pad = r < numPad;
    unsigned mask = 0;  // the neighbours already swept
    if (pad) {
      forNeighbours(g, v, pad, [&](std::uint32_t u, int q) {
        if (s[u].head != 0) mask |= 1u << q;
      });
    } else {
      mask = sweptMask<kDescending>(upper, r);
    }
    if (!pad && regular[mask]) {
      // Its swept neighbours are one component already (they are joined through its connected
      // upper link), so one find suffices; the component's extreme stays.
      const std::uint32_t ru = component(std::uint32_t(std::int64_t(v) + g.offset[std::countr_zero(mask)]));
      s[v].head = kSwept | kHead | (uf[ru] & ~kRoot);
      continue;
    }
    const std::uint32_t c = numCritical++;
    rec[c].parent = kNone;
    std::uint32_t rv = c;
    unsigned merged = 0;
    uf[c] = kRoot | c;
    for (unsigned bits = mask; bits != 0; bits &= bits - 1) {
      const std::uint32_t ru = component(std::uint32_t(std::int64_t(v) + g.offset[std::countr_zero(bits)]));
      if (ru == rv) continue;
      rec[uf[ru] & ~kRoot].parent = c;
      ++merged;
      rv = linkRoots(uf, ru, rv);
      uf[rv] = kRoot | c;
    }
    fill(rec[c], v, mask, merged);
    s[v].head = kSwept | c;
  }
  return numCritical;
}

// What the sweeps leave for the merge and the labelling.
struct CriticalSweeps {
  std::uint32_t numCritical = 0;  // |C'|
  std::size_t numPad = 0;         // the padding: the last numPad C' indices
  Buffer<JoinRecord> join;
  Buffer<SplitRecord> split;
  Buffer<SweepSlot> joinSlots, splitSlots;  // per vertex: its head
};

// Sorts the vertices and runs the join and split sweeps, one per core. Peak memory is the
// sweeps' state: order, the upper masks and two sweeps' heads (14 bytes/sample), the union-find
// of C' and its records (28 bytes per C' vertex). No initializing pass: fresh pages read as zero
// (unswept).
CriticalSweeps sweepCritical(const PaddedGrid& g, const ProgressFn& progress) {
  const std::size_t n = g.n;
  VertexOrder ord = sortVertices(g, true);
  CriticalSweeps out;
  out.joinSlots = makeBuffer<SweepSlot>(n);
  out.splitSlots = makeBuffer<SweepSlot>(n);
  auto ufJ = makeBuffer<std::uint32_t>(n), ufS = makeBuffer<std::uint32_t>(n);
  report(progress, "contour tree", 0.2);

  out.numPad = ord.numPad;
  out.join = makeBuffer<JoinRecord>(n);
  out.split = makeBuffer<SplitRecord>(n);
  const auto& chi = linkEulerTable();
  std::uint32_t numJoin = 0, numSplit = 0;
  tbb::parallel_invoke(
      [&] {
        numJoin = criticalSweep<true>(g, ord, out.joinSlots.get(), ufJ.get(), out.join.get(),
                                      [&](JoinRecord& rec, std::uint32_t v, unsigned mask, unsigned merged) {
                                        rec.vertex = v;
                                        rec.degree = std::uint8_t(merged);
                                        rec.linkEuler = chi[mask];
                                      });
      },
      [&] {
        numSplit = criticalSweep<false>(g, ord, out.splitSlots.get(), ufS.get(), out.split.get(),
                                        [&](SplitRecord& rec, std::uint32_t, unsigned, unsigned merged) {
                                          rec.degree = std::uint8_t(merged);
                                        });
      });
  if (numJoin != numSplit) throw std::logic_error("contour tree: the sweeps disagree on C'");
  out.numCritical = numJoin;
  return out;
}

// The merge records of C' (indexed by join order), with the nodes (by decreasing rank) flagged
// and numbered; nodeVertices receives their vertices.
Buffer<MergeVertex> mergeRecords(const CriticalSweeps& sw, bool genusNodes, NodeVertices& nodeVertices) {
  const std::size_t nc = sw.numCritical, firstPad = nc - sw.numPad;
  auto merge = makeBuffer<MergeVertex>(nc);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nc), [&](const auto& range) {
    for (std::size_t c = range.begin(); c != range.end(); ++c) {
      const JoinRecord& j = sw.join[c];
      const SplitRecord& s = sw.split[nc - 1 - c];
      const bool pad = c >= firstPad;
      merge[c] = {j.parent, s.parent == kNone ? kNone : std::uint32_t(nc - 1 - s.parent), kNone, j.degree,
                  s.degree, std::uint8_t(pad ? kPad : 0), j.linkEuler};
    }
  });
  for (std::size_t c = 0; c < firstPad; ++c) {
    MergeVertex& m = merge[c];
    if (isContourNode(m.up, m.down, m.linkEuler, genusNodes)) {
      m.flags |= kNode;
      m.id = std::uint32_t(nodeVertices.size());
      nodeVertices.push_back(sw.join[c].vertex);
    }
  }
  return merge;
}

// ---------------------------------------------------------------------------------------------
// The merge over every sample (used when C' is dense: noisy maps).

// The merge records are indexed by rank, not by grid vertex: a vertex's join-tree parent is
// mostly the next vertex its (large) superlevel component takes in, a few ranks below, and its
// split-tree parent a few ranks above, so the merge's parent chases and the sweeps' parent writes
// mostly hit lines already in cache (grid-indexed records: one miss per step, the merge 2x slower).

// One sweep over every vertex (descending = the join sweep), its tree indexed by rank:
// parent[r] = the rank of the vertex below (join) / above (split) in the augmented tree,
// degree[r] = components merged, linkEuler[r] (join only) = χ of the upper link. s: one
// RankSlot per vertex, kUnswept before the sweep; union-find roots carry kRoot | the extreme
// RANK of their component. Separate compact arrays, not the merge records: two sweeps filling
// one record array each paid the write-allocate of every 16-byte record (measured ~25% slower
// sweeps). kLinkEuler false: the benchmark's floor.
template <bool kDescending, bool kLinkEuler = kDescending, bool kMasks = false>
void rankSweep(const PaddedGrid& g, const VertexOrder& ord, RankSlot* s, std::uint32_t* parent,
               std::uint8_t* degree, std::int8_t* linkEuler) {
  const auto& chi = linkEulerTable();
  const std::uint32_t* order = ord.order.get();
  const std::size_t n = g.n;
  // kMasks: with ord's rank-ordered upper masks (sortVertices), a data vertex's swept neighbours
  // are known without loading the unswept ones' slots: only the swept ones are prefetched and
  // visited. The plain floor (kMasks false) tests all 14.
  const std::uint16_t* upper = ord.upper.get();
  for (std::size_t step = 0; step < n; ++step) {
    const std::size_t r = kDescending ? n - 1 - step : step;
    if constexpr (kMasks) {
      if (step + 2 * kAhead < n) {
        const std::size_t ra = kDescending ? r - 2 * kAhead : r + 2 * kAhead;
        if (ra >= ord.numPad) __builtin_prefetch(&s[order[ra]], 1);
      }
      if (step + kAhead < n) {
        const std::size_t ra = kDescending ? r - kAhead : r + kAhead;
        if (ra >= ord.numPad) {
          const std::int64_t w = order[ra];
          for (unsigned bits = sweptMask<kDescending>(upper, ra); bits != 0; bits &= bits - 1)
            __builtin_prefetch(&s[w + g.offset[std::countr_zero(bits)]]);
        }
      }
    } else if (step + kAhead < n) {
      const std::size_t ra = kDescending ? r - kAhead : r + kAhead;
      if (ra >= ord.numPad) {
        const std::int64_t w = order[ra];
        for (int q = 0; q < 14; ++q) __builtin_prefetch(&s[w + g.offset[q]]);
      }
    }
    const std::uint32_t v = order[r];
    s[v] = kRoot | std::uint32_t(r);
    parent[r] = kNone;
    std::uint32_t rv = v;  // root of v's component
    unsigned count = 0, mask = 0;
    auto visit = [&](std::uint32_t u, int q) {
      mask |= 1u << q;
      const std::uint32_t ru = findRoot<1>(s, u);
      if (ru == rv) return;
      parent[s[ru] & ~kRoot] = std::uint32_t(r);
      ++count;
      if (linkPriority(ru) > linkPriority(rv)) {
        s[rv] = ru + 1;
        rv = ru;
      } else {
        s[ru] = rv + 1;
      }
      s[rv] = kRoot | std::uint32_t(r);
    };
    if (kMasks && r >= ord.numPad) {
      for (unsigned bits = sweptMask<kDescending>(upper, r); bits != 0; bits &= bits - 1) {
        const int q = std::countr_zero(bits);
        visit(std::uint32_t(std::int64_t(v) + g.offset[q]), q);
      }
    } else {
      forNeighbours(g, v, r < ord.numPad, [&](std::uint32_t u, int q) {
        if (s[u] != kUnswept) visit(u, q);
      });
    }
    degree[r] = std::uint8_t(count);
    if constexpr (kLinkEuler) linkEuler[r] = chi[mask];
  }
}

// The trees of both sweeps by rank.
struct RankTrees {
  Buffer<std::uint32_t> jParent, sParent;
  Buffer<std::uint8_t> up, down;
  Buffer<std::int8_t> linkEuler;
};

// The rank-indexed merge records with the padding (the lowest numPad ranks) and the nodes
// flagged, the nodes numbered by decreasing rank: the data vertices critical in the join or split
// tree (contour-tree up-degree = join-tree up-degree, down-degree = split-tree down-degree) and,
// optionally, regular vertices where the contour's genus changes (δ ≠ 0). nodeVertices
// receives their vertices.
Buffer<MergeVertex> rankRecords(const VertexOrder& ord, std::size_t n, const RankTrees& t, bool genusNodes,
                                NodeVertices& nodeVertices) {
  auto isNode = [&](std::size_t r) {
    return r >= ord.numPad && isContourNode(t.up[r], t.down[r], t.linkEuler[r], genusNodes);
  };
  auto m = makeBuffer<MergeVertex>(n);
  // Block index i stands for rank n - 1 - i: the blocks go down the ranks, as the node ids do.
  scatterInBlocks(
      n, sixtyFourth(n),
      [&](std::size_t lo, std::size_t hi) {
        std::size_t count = 0;
        for (std::size_t i = lo; i < hi; ++i) count += isNode(n - 1 - i);
        return count;
      },
      [&](std::size_t nodes) { nodeVertices.resize(nodes); },
      [&](std::size_t lo, std::size_t hi, std::size_t id) {
        for (std::size_t i = lo; i < hi; ++i) {
          const std::size_t r = n - 1 - i;
          const bool node = isNode(r);
          m[r] = {t.jParent[r], t.sParent[r], node ? std::uint32_t(id) : kNone, t.up[r], t.down[r],
                  std::uint8_t((r < ord.numPad ? kPad : 0) | (node ? kNode : 0)), t.linkEuler[r]};
          if (node) nodeVertices[id++] = ord.order[r];
        }
      });
  return m;
}

}  // namespace

void floorJoinSweep(const PaddedGrid& g, const VertexOrder& ord, RankSlot* slots, std::uint32_t* parent,
                    std::uint8_t* upDegree) {
  if (!ord.upper) return rankSweep<true, false>(g, ord, slots, parent, upDegree, nullptr);
  rankSweep<true, false, true>(g, ord, slots, parent, upDegree, nullptr);
}

namespace {

// Sorts the vertices, runs the join and split sweeps (one per core) and returns the rank-indexed
// merge records. `ord` keeps the order (the labels need it). Peak memory is the sweeps' state:
// order, two sweeps' RankSlots and the trees (23 bytes/sample), then trees, order and records.
Buffer<MergeVertex> sweepAllSamples(const PaddedGrid& g, bool genusNodes, const ProgressFn& progress,
                                    VertexOrder& ord, NodeVertices& nodeVertices) {
  const std::size_t n = g.n;
  ord = sortVertices(g, true);
  auto slotsJ = makeBuffer<RankSlot>(n);  // kUnswept
  auto slotsS = makeBuffer<RankSlot>(n);
  report(progress, "contour tree", 0.2);

  RankTrees t{makeBuffer<std::uint32_t>(n), makeBuffer<std::uint32_t>(n), makeBuffer<std::uint8_t>(n),
              makeBuffer<std::uint8_t>(n), makeBuffer<std::int8_t>(n)};
  tbb::parallel_invoke(
      [&] { rankSweep<true, true, true>(g, ord, slotsJ.get(), t.jParent.get(), t.up.get(), t.linkEuler.get()); },
      [&] { rankSweep<false, false, true>(g, ord, slotsS.get(), t.sParent.get(), t.down.get(), nullptr); });
  ord.upper.reset();  // freed before the records: not in the peak
  slotsJ.reset();
  slotsS.reset();
  return rankRecords(ord, n, t, genusNodes, nodeVertices);
}

// Padded vertex -> Volume::index of a data vertex, with the two divisions by the row and slab
// sizes done by multiplication with a 64-bit reciprocal (Lemire, Kaser & Kurz 2019: exact for
// 32-bit numerators). The labels and the node list convert one vertex per sample / node (24M on
// noisy GroEL 256³): 3.8 ns per vertex against 8.5 with the two divisions.
class VolumeIndexer {
 public:
  explicit VolumeIndexer(const PaddedGrid& g)
      : nx_(std::uint32_t(g.nx)), ny_(std::uint32_t(g.ny)), dx_(g.volume->dims[0]), dy_(g.volume->dims[1]),
        invX_(~std::uint64_t(0) / nx_ + 1), invY_(~std::uint64_t(0) / ny_ + 1) {}
  std::size_t operator()(std::uint32_t p) const {
    const std::uint32_t row = divide(p, invX_), i = p - row * nx_;  // row = j + ny k
    const std::uint32_t k = divide(row, invY_), j = row - k * ny_;
    return std::size_t(i - 1) + dx_ * (std::size_t(j - 1) + dy_ * std::size_t(k - 1));
  }

 private:
  static std::uint32_t divide(std::uint32_t a, std::uint64_t inverse) {
    return std::uint32_t((static_cast<unsigned __int128>(inverse) * a) >> 64);
  }
  std::uint32_t nx_, ny_;  // > 2: the reciprocals fit
  std::size_t dx_, dy_;
  std::uint64_t invX_, invY_;
};

// Per sample: kNodeLabel | node id, or the final id of the arc holding it (records by rank).
UninitializedVector<std::uint32_t> sampleLabels(const PaddedGrid& g, const VertexOrder& ord, const MergeVertex* m,
                                                const LastJoin& joined, const std::uint32_t* newId) {
  UninitializedVector<std::uint32_t> label(g.volume->size());  // every sample written below
  const VolumeIndexer toVolume(g);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(ord.numPad, g.n), [&](const auto& range) {
    for (std::size_t r = range.begin(); r != range.end(); ++r) {
      label[toVolume(ord.order[r])] = renumbered(mergeLabel(m[r], joined), newId);
    }
  });
  return label;
}

// Up to this fraction of the samples in C', the merge runs on C' (see computeContourTree).
constexpr double kCriticalMergeMaxFraction = 0.20;

// The fraction of the data samples in C' (not PL-regular), estimated from every 61st sample by
// comparing (value, index) keys with its 14 neighbours directly (no sort needed).
double estimateCriticalFraction(const PaddedGrid& g) {
  const Volume& vol = *g.volume;
  const auto& regular = plRegularTable();
  const std::size_t n = vol.size(), stride = 61;
  std::atomic<std::size_t> irregular = 0;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, (n + stride - 1) / stride), [&](const auto& range) {
    std::size_t count = 0;
    for (std::size_t t = range.begin(); t != range.end(); ++t) {
      const std::size_t q = t * stride;
      const int i = int(q % vol.dims[0]), j = int(q / vol.dims[0] % vol.dims[1]), k = int(q / (std::size_t(vol.dims[0]) * vol.dims[1]));
      const std::uint64_t key = simulationKey(vol.values[q], g.fromVolume(i, j, k));
      unsigned mask = 0;
      for (int s = 0; s < 14; ++s) {
        const auto& d = kFreudenthalNeighbours[s];
        const int a = i + d[0], b = j + d[1], c = k + d[2];
        if (a < 0 || b < 0 || c < 0 || a >= vol.dims[0] || b >= vol.dims[1] || c >= vol.dims[2]) continue;  // padding: below
        if (simulationKey(vol.values[vol.index(a, b, c)], g.fromVolume(a, b, c)) > key) mask |= 1u << s;
      }
      count += !regular[mask];
    }
    irregular += count;
  });
  return double(irregular.load()) * stride / double(n);
}

// Checks the equation left over at the last vertex (Σ of every δ), and if the last vertex is
// regular, joins the two arcs that met there.
LastJoin closeLastVertex(MergeVertex* m, std::uint32_t last, const NodeSums* sums,
                         RawArcs& raw) {
  if (last == kNone || (m[last].flags & kPad)) return {};
  MergeVertex& ml = m[last];
  if (ml.flags & kNode) {
    const NodeSums& ns = sums[ml.id];
    if (ns.top != ns.bottom + delta(ml.linkEuler))
      throw std::logic_error("contour tree: Euler characteristics do not balance at the last node");
    return {};
  }
  std::uint32_t found[2] = {kNone, kNone};
  int count = 0;
  for (std::size_t a = 0; a < raw.size(); ++a)
    if (raw[a].end == last && count < 2) found[count++] = std::uint32_t(a);
  if (count != 2) throw std::logic_error("contour tree: regular last vertex without two arcs");
  if (raw[found[0]].upward) std::swap(found[0], found[1]);  // found[0] comes from above
  RawArc& keep = raw[found[0]];
  RawArc& drop = raw[found[1]];
  if (keep.upward || !drop.upward || drop.chi != keep.chi + delta(ml.linkEuler) ||
      keep.outsideAtStart == drop.outsideAtStart)
    throw std::logic_error("contour tree: the two arcs meeting at the last vertex disagree");
  keep.end = drop.start;
  keep.vertices += drop.vertices + 1;
  drop.dropped = true;
  ml.id = found[0];
  return {found[1], found[0]};
}

// Replaces each arc's end vertices by node ids (the padding is the Outside node), upper first.
void resolveArcEnds(const MergeVertex* m, std::uint32_t outside, RawArcs& raw) {
  auto nodeId = [&](std::uint32_t v) { return (m[v].flags & kPad) ? outside : m[v].id; };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, raw.size()), [&](const auto& range) {
    for (std::size_t a = range.begin(); a != range.end(); ++a) {
      RawArc& r = raw[a];
      if (r.dropped) continue;
      const std::uint32_t s0 = nodeId(r.start), s1 = nodeId(r.end);
      r.start = std::min(s0, s1);
      r.end = std::max(s0, s1);
    }
  });
}

// The final id of each raw arc (kNone for a dropped one): the kept arcs in (upper, lower) order,
// a counting sort by upper node, then each node's few down-arcs by (lower node, raw id). Counts
// and scatter in parallel with atomic counters; the sort fixes the order within a node
// (deterministic). It runs before the labels, while the merge records are alive (the peak of
// the merge over every sample), so its temporaries are one array per arc and one per node (the
// scatter's cursors are the prefix sums themselves, which end as the next node's start), mapped
// pages handed back when freed, like the node sums' (heap blocks freed around here stayed
// resident under the labels: noisy GroEL 128³ peaked at 42.8-44 B/voxel, 39.2 with both mapped).
Buffer<std::uint32_t> arcOrder(const RawArcs& raw, std::size_t numNodes) {
  auto newId = makeBuffer<std::uint32_t>(raw.size());
  auto next = makeBuffer<std::uint32_t>(numNodes + 1);  // zero
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, raw.size()), [&](const auto& range) {
    for (std::size_t a = range.begin(); a != range.end(); ++a)
      if (!raw[a].dropped) fetchAdd(next[raw[a].start]);
  });
  const std::size_t kept = exclusiveScan(next.get(), numNodes + 1);
  if (kept + 1 != numNodes)
    throw std::logic_error("contour tree: " + std::to_string(kept) + " arcs for " +
                           std::to_string(numNodes) + " nodes");
  auto sorted = makeBuffer<std::uint32_t>(kept);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, raw.size()), [&](const auto& range) {
    for (std::size_t a = range.begin(); a != range.end(); ++a)
      if (raw[a].dropped) newId[a] = kNone;
      else sorted[fetchAdd(next[raw[a].start])] = std::uint32_t(a);
  });
  // Node q's down-arcs are now [next[q - 1], next[q]).
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, numNodes), [&](const auto& range) {
    for (std::size_t q = range.begin(); q != range.end(); ++q)
      std::sort(sorted.get() + (q == 0 ? 0 : next[q - 1]), sorted.get() + next[q],
                [&](std::uint32_t x, std::uint32_t y) { return raw[x].end != raw[y].end ? raw[x].end < raw[y].end : x < y; });
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, kept), [&](const auto& range) {
    for (std::size_t q = range.begin(); q != range.end(); ++q) newId[sorted[q]] = std::uint32_t(q);
  });
  return newId;
}

// The arcs by final id, with their Euler characteristics checked.
void buildArcs(const RawArcs& raw, const std::uint32_t* newId, std::size_t kept,
               PagedVector<ContourTreeArc>& arcs) {
  arcs.resize(kept);
  std::atomic<bool> impossible = false;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, raw.size()), [&](const auto& range) {
    for (std::size_t a = range.begin(); a != range.end(); ++a) {
      const RawArc& r = raw[a];
      if (r.dropped) continue;
      ContourTreeArc& arc = arcs[newId[a]];
      arc.upper = int(r.start);
      arc.lower = int(r.end);
      arc.vertices = r.vertices;
      arc.euler = r.top;
      // The contour encloses the side of the tree that does not hold Outside.
      arc.enclosesUpper = r.outsideAtStart ? r.upward : !r.upward;
      if (arc.euler > 2 || (arc.euler & 1)) impossible = true;
    }
  });
  if (impossible)
    for (std::size_t q = 0; q < kept; ++q)
      if (arcs[q].euler > 2 || (arcs[q].euler & 1))
        throw std::logic_error("contour tree: arc " + std::to_string(q) +
                               " has an impossible Euler characteristic " + std::to_string(arcs[q].euler));
}

NodeKind kindOf(int up, int down) {
  if (up == 0) return NodeKind::Maximum;
  if (down == 0) return NodeKind::Minimum;
  if (up == 1 && down == 1) return NodeKind::Genus;
  if (down == 1) return NodeKind::Join;
  if (up == 1) return NodeKind::Split;
  return NodeKind::Saddle;
}

// Node degrees, kinds and incidence lists, in parallel. Arcs are sorted by (upper, lower), so a
// node's down-arcs are one contiguous range; its up-arcs (fewer than 15) are gathered with atomic
// counters and then sorted: each list ascends by arc id, as a sequential pass would give.
void buildIncidence(ContourTree& t) {
  const std::size_t nn = t.nodes.size(), na = t.arcs.size();
  PagedVector<int> upCount(nn, 0), downCount(nn, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, na), [&](const auto& range) {
    for (std::size_t a = range.begin(); a != range.end(); ++a) {
      fetchAdd(upCount[std::size_t(t.arcs[a].lower)]);
      fetchAdd(downCount[std::size_t(t.arcs[a].upper)]);
    }
  });
  t.adjacencyStart.assign(nn + 1, 0);
  PagedVector<int> downFirst(nn + 1, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nn), [&](const auto& range) {
    for (std::size_t q = range.begin(); q != range.end(); ++q) {
      t.adjacencyStart[q] = upCount[q] + downCount[q];
      downFirst[q] = downCount[q];
    }
  });
  exclusiveScan(t.adjacencyStart);
  exclusiveScan(downFirst);
  t.adjacency.assign(std::size_t(t.adjacencyStart[nn]), -1);
  PagedVector<int> upFill(nn, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, na), [&](const auto& range) {
    for (std::size_t a = range.begin(); a != range.end(); ++a) {
      const std::size_t lower = std::size_t(t.arcs[a].lower);
      t.adjacency[std::size_t(t.adjacencyStart[lower] + fetchAdd(upFill[lower]))] = int(a);
    }
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nn), [&](const auto& range) {
    for (std::size_t q = range.begin(); q != range.end(); ++q) {
      int* list = t.adjacency.data() + t.adjacencyStart[q];
      std::sort(list, list + upCount[q]);
      for (int i = 0; i < downCount[q]; ++i) list[upCount[q] + i] = downFirst[q] + i;
      ContourTreeNode& node = t.nodes[q];
      node.upDegree = std::uint8_t(upCount[q]);
      node.downDegree = std::uint8_t(downCount[q]);
      if (int(q) != t.outside) node.kind = kindOf(upCount[q], downCount[q]);
    }
  });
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
  report(opt.progress, "contour tree", 0.0);
  // Merge on C' when it is sparse enough: smooth maps (~2% of the samples of GroEL and betaGal
  // at 256³) and real maps at their native sampling (betaGal 18%, emd_1832 15%: 20-40% faster
  // than the merge over every sample, +10 bytes/voxel); over every sample when it is dense
  // (GroEL with 3% noise: 45%, where C' costs as much time and twice the memory).
  const bool onCritical = g.n <= kHeadIndex && (opt.merge == ContourTreeMerge::CriticalSamples ||
                                                (opt.merge == ContourTreeMerge::Auto &&
                                                 estimateCriticalFraction(g) <= kCriticalMergeMaxFraction));
  NodeVertices nodeVertices;
  CriticalSweeps sweeps;
  VertexOrder order;  // the merge over every sample: rank -> vertex, for the labels
  Buffer<MergeVertex> merge;
  std::size_t merged = g.n;
  if (onCritical) {
    sweeps = sweepCritical(g, opt.progress);
    merge = mergeRecords(sweeps, opt.genusNodes, nodeVertices);
    sweeps.join.reset();
    sweeps.split.reset();
    merged = sweeps.numCritical;
  } else {
    merge = sweepAllSamples(g, opt.genusNodes, opt.progress, order, nodeVertices);
  }
  report(opt.progress, "contour tree", 0.6);

  // Mapped (zero: no sums yet), so that its pages are handed back after the merge: from the
  // heap, they stayed resident under the labels at 128³ (peak +5 B/voxel).
  Buffer<NodeSums> sums = makeBuffer<NodeSums>(nodeVertices.size());
  std::uint32_t last = kNone;
  RawArcs raw = mergeTrees(merged, merge.get(), nodeVertices.size(), sums.get(), last);
  const LastJoin joined = closeLastVertex(merge.get(), last, sums.get(), raw);
  sums.reset();
  report(opt.progress, "contour tree", 0.7);

  ContourTree t;
  t.dims = volume.dims;
  t.origin = volume.origin;
  t.axes = volume.axes;
  t.minValue = stats.min;
  t.maxValue = stats.max;
  t.outside = int(nodeVertices.size());
  // From here on an arc's ends are node ids, upper (smaller id) first: looked up once, not in
  // every comparison of the sort. The arcs are ordered first, so that the labels, which need
  // the merge records, are written once with the final arc ids.
  resolveArcEnds(merge.get(), std::uint32_t(t.outside), raw);
  Buffer<std::uint32_t> newId = arcOrder(raw, nodeVertices.size() + 1);
  // The output's node records (and the arcs' pages) are written beside the labels, whose tree
  // numbering is serial: that core would otherwise idle while the other faults them in later.
  auto startOutput = [&] {
    t.nodes.resize(nodeVertices.size() + 1);
    t.arcs.resize(nodeVertices.size());
    const VolumeIndexer toVolume(g);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nodeVertices.size()), [&](const auto& range) {
      for (std::size_t q = range.begin(); q != range.end(); ++q) {
        ContourTreeNode& node = t.nodes[q];
        node.vertex = std::int32_t(toVolume(nodeVertices[q]));
        node.value = volume.values[std::size_t(node.vertex)];
      }
    });
  };
  if (onCritical) {
    // Also when labels are not asked for: the PL-regular samples' arc counts come from them.
    t.vertexLabel.resize(volume.size());
    tbb::parallel_invoke(
        [&] {
          labelRegularSamples(g, {sweeps.joinSlots.get(), sweeps.splitSlots.get(), sweeps.numCritical, merge.get()},
                              nodeVertices, joined, newId.get(), raw, t.vertexLabel.data());
        },
        startOutput);
    sweeps = {};
    if (!opt.labelVertices) decltype(t.vertexLabel)().swap(t.vertexLabel);
  } else if (opt.labelVertices) {
    t.vertexLabel = sampleLabels(g, order, merge.get(), joined, newId.get());
  }
  merge.reset();
  order = {};
  if (!onCritical) startOutput();  // after the merge records: here up to half the samples are nodes
  report(opt.progress, "contour tree", 0.8);
  buildArcs(raw, newId.get(), nodeVertices.size(), t.arcs);
  RawArcs().swap(raw);
  newId.reset();
  report(opt.progress, "contour tree", 0.9);

  ContourTreeNode& root = t.nodes[t.outside];
  root.kind = NodeKind::Outside;
  root.value = g.padValue;
  root.vertex = -1;
  buildIncidence(t);
  report(opt.progress, "contour tree", 1.0);
  return t;
}
}  // namespace isocurate
