// The labelling of the samples that are PL-regular (not in C') after the contour tree was merged
// on C' (contour_tree.cpp): each is placed on its arc of the minimal tree from the two C' heads
// the sweeps left it, by a cached search in the tree rooted at Outside.
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <stdexcept>

#include "topology/detail_contour_tree.hpp"
#include "topology/topology.hpp"

namespace isocurate::detail {
namespace {

// The minimal tree rooted at Outside, for the labelling's searches: each node's parent (node and
// arc), preorder interval (ancestor tests in O(1)), order key, one jump pointer (Myers'
// skew-binary scheme: reaching the last ancestor with a property that holds on a prefix of the
// root path takes O(log depth) steps, with one extra word per node), and its arcs as Links that
// carry what choosing the way towards a target needs, so that a step reads one node record and
// one run of links instead of chasing arc and node records.
struct RootedTree {
  struct alignas(32) Node {
    std::uint64_t key = 0;  // (value, padded index); Outside is below everything
    std::uint32_t tin = 0, tout = 0, parent = 0, jump = 0, parentArc = kNone;
    std::uint32_t link = 0;  // its links: [link, next node's link)
  };
  // An arc at a node: the far end's key and the preorder interval of the far side (for the arc
  // to the parent, the node's own interval: the far side is everything outside it).
  struct Link {
    std::uint64_t farKey;
    std::uint32_t tin, tout, arc, toParent;
  };
  struct ArcEnds {
    std::uint32_t child, parent;
  };
  std::vector<Node> node;  // one per node, and a sentinel closing the last node's links
  std::vector<Link> link;
  std::vector<ArcEnds> arc;  // per raw arc
  bool isAncestor(std::uint32_t u, std::uint32_t w) const {
    return node[u].tin <= node[w].tin && node[w].tin <= node[u].tout;
  }
  // From x (which has the property), the farthest ancestor that still has it.
  template <class Property>
  std::uint32_t lastWith(std::uint32_t x, Property&& has) const {
    for (;;) {
      if (has(node[x].jump)) x = node[x].jump;
      else if (has(node[x].parent)) x = node[x].parent;
      else return x;
    }
  }
  // The link out of `from` on the way to the node with preorder number `targetTin` (!= from).
  const Link* towards(std::uint32_t from, std::uint32_t targetTin) const {
    const Node& f = node[from];
    const bool below = f.tin <= targetTin && targetTin <= f.tout;
    for (std::uint32_t q = f.link; q < node[from + 1].link; ++q) {
      const Link& l = link[q];
      if (l.toParent ? !below : (l.tin <= targetTin && targetTin <= l.tout)) return &l;
    }
    return nullptr;
  }
};

// `raw`: arc ends are node ids, upper first (resolveArcEnds).
RootedTree rootTree(const PaddedGrid& g, const std::vector<std::uint32_t>& nodeVertices,
                    const std::vector<RawArc>& raw) {
  const std::size_t nn = nodeVertices.size() + 1;
  const std::uint32_t outside = std::uint32_t(nn - 1);
  RootedTree t;
  t.node.resize(nn + 1);
  for (std::size_t q = 0; q < nodeVertices.size(); ++q) {
    const auto p = g.coords(nodeVertices[q]);
    t.node[q].key = simulationKey(g.value(p[0], p[1], p[2]), nodeVertices[q]);
  }
  for (auto& nd : t.node) nd.parent = nd.jump = outside;
  // Each node's incident arcs by arc id (a counting sort by node, serial like the search after
  // it: a bucket per node, not the in-order compaction of scatterInBlocks).
  std::vector<std::uint32_t> first(nn + 1, 0);
  for (const RawArc& r : raw)
    if (!r.dropped) ++first[r.start + 1], ++first[r.end + 1];
  for (std::size_t q = 0; q < nn; ++q) first[q + 1] += first[q];
  std::vector<std::uint32_t> incident(first[nn]);
  std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
  for (std::size_t a = 0; a < raw.size(); ++a)
    if (!raw[a].dropped) {
      incident[fill[raw[a].start]++] = std::uint32_t(a);
      incident[fill[raw[a].end]++] = std::uint32_t(a);
    }
  // Iterative depth-first search from Outside: a node is numbered, and gets its jump pointer,
  // when first reached (its parent's is set by then); tout when its last arc is done.
  std::vector<std::uint32_t> depth(nn, 0);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{outside, first[outside]}};
  std::uint32_t clock = 0;
  t.node[outside].tin = clock++;
  while (!stack.empty()) {
    auto& [u, at] = stack.back();
    if (at == first[u + 1]) {
      t.node[u].tout = clock - 1;
      stack.pop_back();
      continue;
    }
    const std::uint32_t a = incident[at++];
    if (a == t.node[u].parentArc) continue;
    const std::uint32_t w = raw[a].start == u ? raw[a].end : raw[a].start;
    RootedTree::Node& nw = t.node[w];
    const std::uint32_t j = t.node[u].jump;
    nw.parent = u;
    nw.parentArc = a;
    depth[w] = depth[u] + 1;
    nw.jump = depth[u] - depth[j] == depth[j] - depth[t.node[j].jump] ? t.node[j].jump : u;
    nw.tin = clock++;
    stack.emplace_back(w, first[w]);
  }
  t.arc.assign(raw.size(), {kNone, kNone});
  t.link.resize(first[nn]);
  for (std::uint32_t u = 0; u < nn; ++u) {
    t.node[u].link = first[u];
    for (std::uint32_t q = first[u]; q < first[u + 1]; ++q) {
      const std::uint32_t a = incident[q], w = raw[a].start == u ? raw[a].end : raw[a].start;
      const bool toParent = a == t.node[u].parentArc;
      const RootedTree::Node& side = toParent ? t.node[u] : t.node[w];
      t.link[q] = {t.node[w].key, side.tin, side.tout, a, toParent};
      if (!toParent) t.arc[a] = {w, u};
    }
  }
  t.node[nn].link = first[nn];
  return t;
}

// Where a C' vertex sits in the minimal tree: a node, or inside a raw arc.
struct TreePlace {
  std::uint32_t id;
  bool node;
};

// The raw arc holding a PL-regular vertex v of order key `vKey`, given its heads: a below v, b
// above, such that the tree path from a to b crosses v's level once, at v (see labelRegularSamples:
// the path from a stays below v's level until v, the path on to b above it). v's arc is the one
// edge of that path that spans v's level. The path may cross much of the tree (on a noisy map
// the trunk contour meets a join at almost every level), so it is searched, not walked: it is
// a → lca → b, rising along the root path of a and falling along that of b; whichever part
// holds the crossing is a prefix of a root path on which "still on the near side of v's level"
// holds on a prefix, found with the jump pointers.
std::uint32_t arcOfRegularVertex(const RootedTree& t, TreePlace a, TreePlace b, std::uint64_t vKey) {
  if (!a.node && !b.node && a.id == b.id) return a.id;
  // A head inside a raw arc: the path leaves that arc by the end on the other head's side; v is
  // on the arc itself when that end lies beyond v's level.
  auto tinOf = [&](TreePlace p) { return t.node[p.node ? p.id : t.arc[p.id].child].tin; };
  auto exitTowards = [&](std::uint32_t e, TreePlace to) {
    const RootedTree::ArcEnds ends = t.arc[e];
    const RootedTree::Node& c = t.node[ends.child];
    const std::uint32_t target = tinOf(to);
    return c.tin <= target && target <= c.tout ? ends.child : ends.parent;
  };
  if (!a.node) {
    const std::uint32_t x = exitTowards(a.id, b);
    if (t.node[x].key > vKey) return a.id;
    a = {x, true};
  }
  if (!b.node) {
    const std::uint32_t y = exitTowards(b.id, a);
    if (t.node[y].key < vKey) return b.id;
    b = {y, true};
  }
  // Most often v's arc is incident to a head (measured: 99.8% of the samples of betaGal): the
  // first arc of the path out of b, if it falls past v's level, or the last one into a.
  if (const RootedTree::Link* l = t.towards(b.id, t.node[a.id].tin); l && l->farKey < vKey) return l->arc;
  if (const RootedTree::Link* l = t.towards(a.id, t.node[b.id].tin); l && l->farKey > vKey) return l->arc;
  if (!t.isAncestor(b.id, a.id)) {  // b's side of the lca: falling towards v
    const std::uint32_t x = t.lastWith(b.id, [&](std::uint32_t y) { return t.node[y].key > vKey && !t.isAncestor(y, a.id); });
    if (t.node[t.node[x].parent].key < vKey) return t.node[x].parentArc;
  }
  if (!t.isAncestor(a.id, b.id)) {  // a's side: rising towards v
    const std::uint32_t x = t.lastWith(a.id, [&](std::uint32_t y) { return t.node[y].key < vKey && !t.isAncestor(y, b.id); });
    if (t.node[t.node[x].parent].key > vKey) return t.node[x].parentArc;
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
// along a row), then in a per-thread direct-mapped table of pairs sized to stay in L3 (betaGal
// 256³: 16.6M regular samples, 1.3M searches with 2^20 entries, 8.2M with 2^14), whose entries
// also count their samples: one increment in the line just read instead of a scattered one per
// sample. The table slot of the sample eight ahead in the row is prefetched.
void labelRegularSamples(const PaddedGrid& g, const CriticalHeads& sw, const std::vector<std::uint32_t>& nodeVertices,
                         const LastJoin& joined, std::uint32_t outside, const std::uint32_t* newId,
                         std::vector<RawArc>& raw, std::uint32_t* label) {
  const Volume& volume = *g.volume;
  const std::uint32_t nc = sw.numCritical;
  const RootedTree tree = rootTree(g, nodeVertices, raw);
  // Per C' vertex, where it sits, as its label: kNodeLabel | node id, or its raw arc (4 bytes
  // instead of a 16-byte merge record on every look-up).
  std::vector<std::uint32_t> placeOf(nc);
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, nc), [&](const auto& range) {
    for (std::uint32_t c = range.begin(); c != range.end(); ++c) {
      const MergeVertex& mv = sw.merge[c];
      placeOf[c] = (mv.flags & kPad) ? ContourTree::kNodeLabel | outside : mergeLabel(mv, joined);
    }
  });
  auto place = [&](std::uint32_t c) -> TreePlace {
    return {placeOf[c] & ~ContourTree::kNodeLabel, bool(placeOf[c] & ContourTree::kNodeLabel)};
  };
  struct PairEntry {
    std::uint64_t pair = ~std::uint64_t(0);
    std::uint32_t label = 0, count = 0;
  };
  const int bits = std::clamp(int(std::bit_width(g.n / 16)), 12, 20);
  auto slot = [bits](std::uint64_t pair) { return std::size_t((pair * 0x9E3779B97F4A7C15ull) >> (64 - bits)); };
  auto pairOf = [&](std::size_t p) {
    return std::uint64_t(nc - 1 - (sw.split[p].rank & kHeadIndex)) << 32 | (sw.join[p].rank & kHeadIndex);
  };
  struct Local {
    std::vector<PairEntry> table;
    std::vector<std::uint32_t> count;  // by final arc id (sized by the raw arcs, which are more)
  };
  tbb::enumerable_thread_specific<Local> locals([&] {
    return Local{std::vector<PairEntry>(std::size_t(1) << bits), std::vector<std::uint32_t>(raw.size(), 0)};
  });
  tbb::parallel_for(tbb::blocked_range<int>(0, volume.dims[2]), [&](const auto& range) {
    Local& local = locals.local();
    PairEntry* table = local.table.data();
    PairEntry* last = nullptr;
    for (int k = range.begin(); k != range.end(); ++k)
      for (int j = 0; j < volume.dims[1]; ++j) {
        const std::size_t base = volume.index(0, j, k), p0 = g.fromVolume(0, j, k);
        for (int i = 0; i < volume.dims[0]; ++i) {
          const std::size_t p = p0 + i, q = base + i;
          if (i + 8 < volume.dims[0] && (sw.join[p + 8].rank & kHead)) __builtin_prefetch(&table[slot(pairOf(p + 8))]);
          const std::uint32_t h = sw.join[p].rank;
          if (!(h & kHead)) {
            label[q] = renumbered(placeOf[h & kHeadIndex], newId);  // a C' vertex: its own place
            continue;
          }
          const std::uint64_t pair = pairOf(p);
          if (last == nullptr || last->pair != pair) {
            PairEntry& e = table[slot(pair)];
            if (e.pair != pair) {
              if (e.count != 0) local.count[e.label] += e.count;
              const std::uint64_t vKey = simulationKey(volume.values[q], p);
              const std::uint32_t a = arcOfRegularVertex(tree, place(std::uint32_t(pair >> 32)), place(std::uint32_t(pair)), vKey);
              e = {pair, newId[a], 0};
            }
            last = &e;
          }
          ++last->count;
          label[q] = last->label;
        }
      }
  });
  for (Local& local : locals) {
    for (const PairEntry& e : local.table)
      if (e.count != 0) local.count[e.label] += e.count;
    for (std::size_t a = 0; a < raw.size(); ++a)
      if (newId[a] != kNone) raw[a].vertices += local.count[newId[a]];
  }
}

}  // namespace isocurate::detail
