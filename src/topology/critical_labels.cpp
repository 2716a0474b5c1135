// The labelling of the samples that are PL-regular (not in C') after the contour tree was merged
// on C' (contour_tree.cpp): each is placed on its arc of the minimal tree from the two C' heads
// the sweeps left it, by a cached search in the rooted minimal tree.
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <bit>
#include <stdexcept>

#include "topology/detail_contour_tree.hpp"
#include "topology/topology.hpp"

namespace isocurate::detail {
namespace {

// The minimal tree rooted at the merge's last node (numberTree), for the labelling's searches, in
// final arc ids. Per node,
// in one 32-byte record, what a search step out of it towards the parent needs (its key, its
// parent's key and arc, its preorder interval: ancestor tests in O(1)); the child arcs as Links
// carrying their far end's key and preorder interval, so that choosing the way towards a target
// reads the node record and, when the target is below, one run of links. The parents and Myers'
// skew-binary jump pointers (reaching the last ancestor with a property that holds on a prefix of
// the root path in O(log depth) steps) sit apart: only the rare long searches climb.
struct RootedTree {
  struct alignas(32) Node {
    std::uint64_t key = 0;        // (value, padded index); Outside's is 0, below everything
    std::uint64_t parentKey = 0;  // the root's: 0 (it has no parent arc)
    std::uint32_t tin = 0, tout = 0, parentArc = kNone;
    std::uint32_t link = 0;  // its child links: [link, next node's link)
  };
  struct Link {
    std::uint64_t farKey;
    std::uint32_t tin, tout, arc;
  };
  struct Climb {
    std::uint32_t parent, jump;
  };
  struct ArcEnds {
    std::uint32_t child, parent;
  };
  // The way out of a node towards a target: the arc and the key at its far end.
  struct Way {
    std::uint64_t farKey;
    std::uint32_t arc;
  };
  // Mapped Buffers, not vectors: the searches read them at random, and from 4 KiB pages nearly
  // every read also missed the TLB (mapPages asks for huge pages).
  Buffer<Node> node;  // one per node, and a sentinel closing the last node's links
  Buffer<Link> link;  // the child links: one per arc
  Buffer<Climb> climb;
  Buffer<ArcEnds> arc;  // per final arc
  bool isAncestor(std::uint32_t u, std::uint32_t w) const {
    return node[u].tin <= node[w].tin && node[w].tin <= node[u].tout;
  }
  // From x (which has the property), the farthest ancestor that still has it.
  template <class Property>
  std::uint32_t lastWith(std::uint32_t x, Property&& has) const {
    for (;;) {
      if (has(climb[x].jump)) x = climb[x].jump;
      else if (has(climb[x].parent)) x = climb[x].parent;
      else return x;
    }
  }
  // The way out of `from` towards the node with preorder number `targetTin` (!= from).
  Way towards(std::uint32_t from, std::uint32_t targetTin) const {
    const Node& f = node[from];
    if (targetTin < f.tin || targetTin > f.tout) return {f.parentKey, f.parentArc};
    for (std::uint32_t q = f.link; q < node[from + 1].link; ++q) {
      const Link& l = link[q];
      if (l.tin <= targetTin && targetTin <= l.tout) return {l.farKey, l.arc};
    }
    return {0, kNone};
  }
};

// rootTree's per-node state in its two serial passes: the subtree size, replaced by the next
// free preorder number among the node's children once the node is numbered; its depth (its
// child count in the first pass), its jump pointer and that jump's depth (so that the
// skew-binary rule reads two records, not four).
struct RootPass {
  std::uint32_t sizeOrCursor = 1, depthOrChildren = 0, jump = 0, jumpDepth = 0;
};

// The merge peels leaves, and the arc a node opens when it is peeled (raw[a].start before
// resolveArcEnds) leads towards what is left: rooted at the merge's last node, each node's
// parent arc is the one it opened (an arc opened at its lower end, `upward`, has its child
// below), and raw arcs are in peeling order, so every arc comes after the arcs of its child's
// subtree. Two serial passes in that order and its reverse give subtree sizes and child counts,
// then preorder intervals, depths, jump pointers and each child's slot among its parent's links:
// no incidence lists, no depth-first search (that search and its counting sort were ~0.15-0.2 s
// serial at 0.9M nodes, a fifth of the labels). The searches need some root, not a particular
// one (arcOfRegularVertex walks the tree path a -> lca -> b).
inline std::uint32_t childEnd(const RawArc& r) { return r.upward ? r.end : r.start; }
inline std::uint32_t parentEnd(const RawArc& r) { return r.upward ? r.start : r.end; }

// A child link before its far end's key is known: the child and the arc's final id.
struct ChildSlot {
  std::uint32_t child, arc;
};

// Subtree sizes and child counts (peeling order: children first), then, from the root down
// (reverse order), preorder intervals, depths, Myers' skew-binary jump pointers, and the child
// links: t.node[q].link = the first of q's links, which hold its children in raw arc order
// (slots handed out downwards from the end of q's range, in reverse raw order). Until stop 20
// a parallel counting sort with atomic counters grouped them beside this pass, with the keys:
// that side took 12-19 ms against the numbering's 5.4-8 (band-noise GroEL 128³, with 4 KiB
// page faults; the labels' tree 23-25 -> 21 ms without it, 6-7 ms once its arrays were mapped).
// `rec`: nn default records; `slots`: nn - 1 entries.
void numberTree(const RawArcs& raw, const std::uint32_t* newId, std::size_t nn, RootedTree& t,
                PagedVector<RootPass>& rec, PagedVector<ChildSlot>& slots) {
  const std::size_t na = raw.size();
  constexpr std::size_t kAhead = 8;
  std::uint64_t childSum = 0;  // every node but the root is one arc's child
  for (std::size_t a = 0; a < na; ++a) {
    if (a + kAhead < na && !raw[a + kAhead].dropped) {
      __builtin_prefetch(&rec[childEnd(raw[a + kAhead])]);
      __builtin_prefetch(&rec[parentEnd(raw[a + kAhead])]);
    }
    if (const RawArc& r = raw[a]; !r.dropped) {
      RootPass& rp = rec[parentEnd(r)];
      rp.sizeOrCursor += rec[childEnd(r)].sizeOrCursor;
      ++rp.depthOrChildren;
      childSum += childEnd(r);
    }
  }
  const std::uint64_t rootId = std::uint64_t(nn) * (nn - 1) / 2 - childSum;
  if (rootId >= nn || rec[rootId].sizeOrCursor != nn)
    throw std::logic_error("contour tree: the labels' tree has no root");
  std::uint32_t linkEnd = 0;  // node q's links end where q + 1's begin; slots count down from there
  for (std::size_t q = 0; q < nn; ++q) t.node[q].link = linkEnd += rec[q].depthOrChildren;
  t.node[nn].link = linkEnd;
  const std::uint32_t root = std::uint32_t(rootId);
  RootedTree::Node& nr = t.node[root];
  nr.tin = 0;
  nr.tout = std::uint32_t(nn - 1);
  nr.parentArc = kNone;
  rec[root] = {1, 0, root, 0};
  t.climb[root] = {root, root};
  for (std::size_t a = na; a-- > 0;) {
    if (a >= kAhead && !raw[a - kAhead].dropped) {
      __builtin_prefetch(&rec[childEnd(raw[a - kAhead])]);
      __builtin_prefetch(&rec[parentEnd(raw[a - kAhead])]);
      __builtin_prefetch(&t.node[parentEnd(raw[a - kAhead])], 1);
    }
    const RawArc& r = raw[a];
    if (r.dropped) continue;
    const std::uint32_t c = childEnd(r), p = parentEnd(r);
    RootPass &rp = rec[p], &rc = rec[c];
    const std::uint32_t tin = rp.sizeOrCursor, size = rc.sizeOrCursor;
    rp.sizeOrCursor += size;
    t.node[c].tin = tin;
    t.node[c].tout = tin + size - 1;
    slots[--t.node[p].link] = {c, newId[a]};
    const RootPass& rj = rec[rp.jump];
    const bool far = rp.depthOrChildren - rp.jumpDepth == rp.jumpDepth - rj.jumpDepth;
    rc = {tin + 1, rp.depthOrChildren + 1, far ? rj.jump : p, far ? rj.jumpDepth : rp.depthOrChildren};
    t.climb[c] = {p, rc.jump};
  }
  if (rec[root].sizeOrCursor != nn) throw std::logic_error("contour tree: the labels' tree is not connected");
}

// `raw`: arc ends are node ids, upper first (resolveArcEnds); newId: final arc ids.
RootedTree rootTree(const PaddedGrid& g, const NodeVertices& nodeVertices,
                    const RawArcs& raw, const std::uint32_t* newId) {
  const std::size_t nn = nodeVertices.size() + 1;  // and Outside, whose key is 0
  RootedTree t;
  t.node = makeBuffer<RootedTree::Node>(nn + 1);  // zero: a sentinel closing the last node's links
  t.climb = makeBuffer<RootedTree::Climb>(nn);
  t.arc = makeBuffer<RootedTree::ArcEnds>(raw.size());
  t.link = makeBuffer<RootedTree::Link>(nn - 1);
  // The serial numbering beside the keys (another field of the records).
  PagedVector<RootPass> rec(nn);
  PagedVector<ChildSlot> slots(nn - 1);
  tbb::parallel_invoke([&] { numberTree(raw, newId, nn, t, rec, slots); },
                       [&] {
                         tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nodeVertices.size()), [&](const auto& range) {
                           // The nodes are in rank order, scattered over the grid: their values
                           // are prefetched kAhead nodes ahead (band noise 128³: 12-16 -> 7 ms).
                           constexpr std::size_t kAhead = 16;
                           auto valueAt = [&](std::size_t q) -> const float& {
                             const auto p = g.coords(nodeVertices[q]);
                             return g.valueRef(p[0], p[1], p[2]);
                           };
                           for (std::size_t q = range.begin(); q != range.end(); ++q) {
                             if (q + kAhead < range.end()) __builtin_prefetch(&valueAt(q + kAhead));
                             t.node[q].key = simulationKey(valueAt(q), nodeVertices[q]);
                           }
                         });
                       });
  // Each child's parent arc and key, each arc's ends and the links' far ends, node by node: the
  // children are the random accesses, prefetched kAhead links ahead.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nn), [&](const auto& range) {
    constexpr std::uint32_t kAhead = 8;
    const std::uint32_t end = t.node[range.end()].link;
    for (std::uint32_t p = std::uint32_t(range.begin()); p != range.end(); ++p) {
      const std::uint64_t key = t.node[p].key;
      for (std::uint32_t q = t.node[p].link; q != t.node[p + 1].link; ++q) {
        if (q + kAhead < end) {
          __builtin_prefetch(&t.node[slots[q + kAhead].child], 1);
          __builtin_prefetch(&t.arc[slots[q + kAhead].arc], 1);
        }
        const auto [c, f] = slots[q];
        RootedTree::Node& nc = t.node[c];
        nc.parentKey = key;
        nc.parentArc = f;
        t.arc[f] = {c, p};
        t.link[q] = {nc.key, nc.tin, nc.tout, f};
      }
    }
  });
  return t;
}

// Where a C' vertex sits in the minimal tree: a node, or inside a final arc; `tin`: the preorder
// number of the node, or of the arc's child end (the way towards it from outside the arc).
struct TreePlace {
  std::uint32_t id;
  bool node;
  std::uint32_t tin;
};

// The final arc holding a PL-regular vertex v of order key `vKey`, given its heads: a below v, b
// above, such that the tree path from a to b crosses v's level once, at v (see labelRegularSamples:
// the path from a stays below v's level until v, the path on to b above it). v's arc is the one
// edge of that path that spans v's level. The path may cross much of the tree (on a noisy map
// the trunk contour meets a join at almost every level), so it is searched, not walked: it is
// a → lca → b, rising along the root path of a and falling along that of b; whichever part
// holds the crossing is a prefix of a root path on which "still on the near side of v's level"
// holds on a prefix, found with the jump pointers.
std::uint32_t arcOfRegularVertex(const RootedTree& t, TreePlace a, TreePlace b, std::uint64_t vKey) {
  if (!a.node && !b.node && a.id == b.id) return a.id;
  // A head inside an arc: the path leaves that arc by the end on the other head's side; v is on
  // the arc itself when that end lies beyond v's level.
  auto exitTowards = [&](std::uint32_t e, std::uint32_t target) {
    const RootedTree::ArcEnds ends = t.arc[e];
    const RootedTree::Node& c = t.node[ends.child];
    return c.tin <= target && target <= c.tout ? ends.child : ends.parent;
  };
  if (!a.node) {
    const std::uint32_t x = exitTowards(a.id, b.tin);
    if (t.node[x].key > vKey) return a.id;
    a = {x, true, t.node[x].tin};
  }
  if (!b.node) {
    const std::uint32_t y = exitTowards(b.id, a.tin);
    if (t.node[y].key < vKey) return b.id;
    b = {y, true, t.node[y].tin};
  }
  // Most often v's arc is incident to a head (measured: 99.8% of the samples of betaGal, 99% of
  // the searches of GroEL with band-limited noise): the first arc of the path out of b, if it
  // falls past v's level, or the last one into a. Each test alone identifies the one crossing
  // edge, so their order is free: the parent arcs first, read from the two node records the
  // caller prefetched (GroEL with band noise 256³: 74% out of b's parent, 18% into a's parent).
  const RootedTree::Node &nb = t.node[b.id], &na = t.node[a.id];
  const bool aBelowB = nb.tin <= a.tin && a.tin <= nb.tout, bBelowA = na.tin <= b.tin && b.tin <= na.tout;
  if (!aBelowB && nb.parentArc != kNone && nb.parentKey < vKey) return nb.parentArc;
  if (!bBelowA && na.parentArc != kNone && na.parentKey > vKey) return na.parentArc;
  if (aBelowB)
    if (const RootedTree::Way w = t.towards(b.id, a.tin); w.arc != kNone && w.farKey < vKey) return w.arc;
  if (bBelowA)
    if (const RootedTree::Way w = t.towards(a.id, b.tin); w.arc != kNone && w.farKey > vKey) return w.arc;
  if (!t.isAncestor(b.id, a.id)) {  // b's side of the lca: falling towards v
    const std::uint32_t x = t.lastWith(b.id, [&](std::uint32_t y) { return t.node[y].key > vKey && !t.isAncestor(y, a.id); });
    if (t.node[x].parentKey < vKey) return t.node[x].parentArc;
  }
  if (!t.isAncestor(a.id, b.id)) {  // a's side: rising towards v
    const std::uint32_t x = t.lastWith(a.id, [&](std::uint32_t y) { return t.node[y].key < vKey && !t.isAncestor(y, b.id); });
    if (t.node[x].parentKey > vKey) return t.node[x].parentArc;
  }
  throw std::logic_error("contour tree: no arc for a regular vertex");
}

}  // namespace

// Per sample: kNodeLabel | node id, or the (final) id of the arc holding it; the PL-regular samples
// are added to their arcs' vertex counts (the merge counted the regular C' vertices).
//
// A PL-regular sample's heads are the extremes of C' in its two components at its level: J, the
// lowest C' vertex of its superlevel component, and S, the highest of its sublevel component. The
// pair (J, S) determines the arc. Two samples with the same pair, at levels t1 < t2, are joined by
// tree paths that stay above t1 (through J) and below t2 (through S); so the tree path between
// them stays within [t1, t2], and a node on it would be a C' vertex of the lower sample's
// superlevel component between t1 and J's level, which J's choice excludes. Each pair is thus
// searched once (arcOfRegularVertex) and then looked up: first as the previous sample's pair (runs
// along a row), then in a per-thread table of pairs sized to stay in L3 (betaGal 256³, direct-
// mapped: 16.6M regular samples, 1.3M searches with 2^20 entries, 8.2M with 2^14), whose entries
// also count their samples: one increment in the line just read instead of a scattered one per
// sample. The table slot and the two heads' places of the sample sixteen ahead in the row are
// prefetched (for a C' sample, its place); six ahead, when its slot holds another pair, the evicted
// entry's count and both heads' node records (the first steps of the search). GroEL with band noise
// 256³, label CPU min under load 6-9: 1.12-1.18 -> 1.01-1.06 s with the parent tests first in
// arcOfRegularVertex and both node records; 1.04-1.08 -> 0.91-0.98 s from distances 8 and 4 to 16
// and 6 (the table probe four samples after its prefetch stalled; 24 and 8: no better). A head's
// pair is computed once, at the first prefetch (GroEL 256³ label phase CPU 0.48-0.54 -> 0.39-0.44
// s). (GroEL with band-limited noise, 128³: 2.0M regular samples, 0.70M searches with 2^18 entries
// for 0.39M distinct pairs, 99% of them settled at a head; a row neighbour rarely shares the pair,
// and the exact "neighbour's arc spans my level" rule settled only 10% of the misses, for more than
// it saved. At 256³, 15.9M regular samples, 3.9M pairs, 7.7M searches with 2^20 entries, 4.7M with
// 2^24: a pair's ~4 samples lie on one contour near one level, spread over it, so traversing 16³
// bricks instead of rows searched as often: 13.7M with 2^16 entries either way.) Since stop 17 the
// table holds 2^20 pairs in sets of four (one cache line): 7.7M -> 6.0M searches at 256³ (0.70M
// at 128³, where the pairs outnumber the entries: capacity, not conflicts); label loop 2-5% faster.
void labelRegularSamples(const PaddedGrid& g, const CriticalHeads& sw, const NodeVertices& nodeVertices,
                         const LastJoin& joined, const std::uint32_t* newId, RawArcs& raw,
                         std::uint32_t* label) {
  const Volume& volume = *g.volume;
  const std::uint32_t outside = std::uint32_t(nodeVertices.size());  // the node after the others
  const std::uint32_t nc = sw.numCritical;
  const RootedTree tree = rootTree(g, nodeVertices, raw, newId);
  // Per C' vertex, its final label (kNodeLabel | node id, or its arc's final id) and the preorder
  // number its searches start from: 8 bytes instead of a 16-byte merge record and a node record
  // on every look-up.
  struct Place {
    std::uint32_t label, tin;
  };
  Buffer<Place> placeOf = makeBuffer<Place>(nc);
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, nc), [&](const auto& range) {
    for (std::uint32_t c = range.begin(); c != range.end(); ++c) {
      const MergeVertex& mv = sw.merge[c];
      const std::uint32_t l = (mv.flags & kPad) ? ContourTree::kNodeLabel | outside : renumbered(mergeLabel(mv, joined), newId);
      const std::uint32_t from = (l & ContourTree::kNodeLabel) ? l & ~ContourTree::kNodeLabel : tree.arc[l].child;
      placeOf[c] = {l, tree.node[from].tin};
    }
  });
  auto place = [&](std::uint32_t c) -> TreePlace {
    const Place pl = placeOf[c];
    return {pl.label & ~ContourTree::kNodeLabel, bool(pl.label & ContourTree::kNodeLabel), pl.tin};
  };
  struct PairEntry {
    std::uint64_t pair = ~std::uint64_t(0);
    std::uint32_t label = 0, count = 0;
  };
  // Four entries per cache line, newest first: a probe reads one line either way, and a pair
  // evicted by a conflict in a direct-mapped table (most of the repeated searches) now needs
  // four newer pairs in its set.
  struct alignas(64) PairSet {
    PairEntry way[4];
    PairEntry* find(std::uint64_t pair) {
      for (PairEntry& e : way)
        if (e.pair == pair) return &e;
      return nullptr;
    }
  };
  const int bits = std::clamp(int(std::bit_width(g.n / 16)), 12, 20) - 2;  // sets: 4 pairs each
  auto slot = [bits](std::uint64_t pair) { return std::size_t((pair * 0x9E3779B97F4A7C15ull) >> (64 - bits)); };
  auto pairOf = [&](std::size_t p) {
    return std::uint64_t(nc - 1 - (sw.split[p].head & kHeadIndex)) << 32 | (sw.join[p].head & kHeadIndex);
  };
  struct Local {
    Buffer<PairSet> table;  // mapped: huge pages for the random probes
    PagedVector<std::uint32_t> count;  // by final arc id (sized by the raw arcs, which are more)
  };
  tbb::enumerable_thread_specific<Local> locals([&] {
    Local l{makeBuffer<PairSet>(std::size_t(1) << bits), PagedVector<std::uint32_t>(raw.size(), 0)};
    std::fill_n(l.table.get(), std::size_t(1) << bits, PairSet{});
    return l;
  });
  tbb::parallel_for(tbb::blocked_range<int>(0, volume.dims[2]), [&](const auto& range) {
    Local& local = locals.local();
    PairSet* table = local.table.get();
    PairEntry* last = nullptr;
    for (int k = range.begin(); k != range.end(); ++k)
      for (int j = 0; j < volume.dims[1]; ++j) {
        const std::size_t base = volume.index(0, j, k), p0 = g.fromVolume(0, j, k);
        // The pairs (and slots) of the heads ahead, computed once at the first prefetch.
        std::uint64_t ahead[32];
        const int nx = volume.dims[0];
        for (int i = 0; i < std::min(16, nx); ++i) __builtin_prefetch(&table[slot(ahead[i] = pairOf(p0 + i))]);
        for (int i = 0; i < nx; ++i) {
          const std::size_t p = p0 + i, q = base + i;
          if (i + 16 < nx) {
            if (const std::uint32_t hAhead = sw.join[p + 16].head; hAhead & kHead) {
              const std::uint64_t pr = ahead[(i + 16) & 31] = pairOf(p + 16);
              __builtin_prefetch(&table[slot(pr)]);
              __builtin_prefetch(&placeOf[std::uint32_t(pr >> 32)]);
              __builtin_prefetch(&placeOf[std::uint32_t(pr)]);
            } else {
              __builtin_prefetch(&placeOf[hAhead & kHeadIndex]);  // a C' vertex: its place is its label
            }
          }
          if (i + 6 < nx && (sw.join[p + 6].head & kHead)) {
            const std::uint64_t pr = ahead[(i + 6) & 31];
            PairSet& s = table[slot(pr)];
            if (!s.find(pr)) {
              if (s.way[3].count != 0) __builtin_prefetch(&local.count[s.way[3].label]);
              const Place pa = placeOf[std::uint32_t(pr >> 32)], pb = placeOf[std::uint32_t(pr)];
              if (pb.label & ContourTree::kNodeLabel) __builtin_prefetch(&tree.node[pb.label & ~ContourTree::kNodeLabel]);
              if (pa.label & ContourTree::kNodeLabel) __builtin_prefetch(&tree.node[pa.label & ~ContourTree::kNodeLabel]);
            }
          }
          const std::uint32_t h = sw.join[p].head;
          if (!(h & kHead)) {
            label[q] = placeOf[h & kHeadIndex].label;  // a C' vertex: its own place
            continue;
          }
          const std::uint64_t pair = ahead[i & 31];
          if (last == nullptr || last->pair != pair) {
            PairSet& s = table[slot(pair)];
            last = s.find(pair);
            if (last == nullptr) {
              if (const PairEntry& old = s.way[3]; old.count != 0) local.count[old.label] += old.count;
              std::copy_backward(s.way, s.way + 3, s.way + 4);
              const std::uint64_t vKey = simulationKey(volume.values[q], p);
              const std::uint32_t a = arcOfRegularVertex(tree, place(std::uint32_t(pair >> 32)), place(std::uint32_t(pair)), vKey);
              s.way[0] = {pair, a, 0};
              last = &s.way[0];
            }
          }
          ++last->count;
          label[q] = last->label;
        }
      }
  });
  for (Local& local : locals) {
    for (std::size_t s = 0; s < std::size_t(1) << bits; ++s)
      for (const PairEntry& e : local.table[s].way)
        if (e.count != 0) local.count[e.label] += e.count;
    for (std::size_t a = 0; a < raw.size(); ++a)
      if (newId[a] != kNone) raw[a].vertices += local.count[newId[a]];
  }
}

}  // namespace isocurate::detail
