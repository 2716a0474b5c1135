// Stable-manifold patches of index-2 saddles, blue edges, index-1 saddles (DESIGN.md §6).
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "common/concatenate.hpp"
#include "common/rows.hpp"
#include "common/scatter.hpp"
#include "common/uninitialized.hpp"
#include "flow/detail_manifolds.hpp"
#include "flow/detail_predicates.hpp"

namespace isocurate {
namespace {

struct InterfaceTriangle {
  int cell, facet;  // cell is on the side of the lower basin
  std::array<int, 3> v;
};

/// Triangles between cells of different basins, each once, in (cell, facet) order (per block of
/// cells in parallel, concatenated in block order).
std::vector<InterfaceTriangle> interfaceTriangles(const Tetrahedralization& t, const std::vector<int>& basin) {
  constexpr int kBlock = 8192;
  std::vector<std::vector<InterfaceTriangle>> perBlock((t.cellCount() + kBlock - 1) / kBlock);
  tbb::parallel_for(0, int(perBlock.size()), [&](int blk) {
    for (int c = blk * kBlock; c < std::min(t.cellCount(), (blk + 1) * kBlock); ++c)
      for (int i = 0; i < 4; ++i) {
        const int n = t.neighbors[c][i];
        if (basin[c] >= basin[n]) continue;
        InterfaceTriangle tri{c, i, {}};
        for (int k = 0; k < 3; ++k) tri.v[k] = t.cells[c][kOutwardFacet[i][k]];
        perBlock[blk].push_back(tri);
      }
  });
  return concatenate(perBlock);
}

/// An interface triangle's edge (a, b), a < b, in the row of a: (b << 32 | tri), the
/// triangle's basin pair and the edge's rank among the triangle's three edges in (a, b) order
/// (packed with hi: 16 bytes, the rows are memory-bound).
struct EdgeUse {
  std::uint64_t key;
  int lo, hiRank;  // hi << 2 | rank
  int tri() const { return int(key & 0xffffffffu); }
  int b() const { return int(key >> 32); }
  int rank() const { return hiRank & 3; }
  bool samePair(const EdgeUse& o) const { return lo == o.lo && (hiRank >> 2) == (o.hiRank >> 2); }
};

/// The edges of the interface triangles per lower vertex, rows sorted by (b, tri).
Rows<EdgeUse> edgeRows(const Tetrahedralization& t, const std::vector<int>& basin,
                       const std::vector<InterfaceTriangle>& tris) {
  return buildRows<EdgeUse>(
      t.points.size(), int(tris.size()),
      [&](int k, auto&& put) {
        std::array<std::pair<int, int>, 3> e;
        for (int j = 0; j < 3; ++j) e[j] = std::minmax(tris[k].v[j], tris[k].v[(j + 1) % 3]);
        std::sort(e.begin(), e.end());
        const int lo = basin[tris[k].cell], hi = basin[t.neighbors[tris[k].cell][tris[k].facet]];
        for (int r = 0; r < 3; ++r)
          put(e[r].first, EdgeUse{std::uint64_t(e[r].second) << 32 | unsigned(k), lo, hi << 2 | r});
      },
      [](const EdgeUse& x, const EdgeUse& y) { return x.key < y.key; });
}

/// For each interface triangle, the triangles of the same basin pair sharing an edge with it
/// (compressed rows: the neighbours of k are list[start[k] .. start[k+1])), by edge in (a, b)
/// order, then by triangle.
struct InterfaceAdjacency {
  std::vector<int> start, list;
};

InterfaceAdjacency interfaceAdjacency(const Tetrahedralization& t, const std::vector<int>& basin,
                                      const std::vector<InterfaceTriangle>& tris) {
  const Rows<EdgeUse> rows = edgeRows(t, basin, tris);
  // Visits, per use p, the uses q != p of the same edge and basin pair (groups of equal b in a
  // row), rows in parallel.
  auto forGroups = [&](auto&& visit) {
    tbb::parallel_for(tbb::blocked_range<int>(0, int(rows.start.size()) - 1, 1024),
                      [&](const tbb::blocked_range<int>& r) {
      for (int v = r.begin(); v != r.end(); ++v)
        for (int i = rows.start[v], end = rows.start[v + 1]; i < end;) {
          int j = i;
          while (j < end && rows.entries[j].b() == rows.entries[i].b()) ++j;
          for (int p = i; p < j; ++p) visit(rows.entries[p], [&](auto&& each) {
            for (int q = i; q < j; ++q)
              if (q != p && rows.entries[q].samePair(rows.entries[p]))
                each(rows.entries[q]);
          });
          i = j;
        }
    });
  };
  // Neighbours per (triangle, edge rank), then rows per triangle; each use writes its own slot.
  std::vector<int> count(3 * tris.size(), 0);
  forGroups([&](const EdgeUse& p, auto&& partners) {
    int n = 0;
    partners([&](const EdgeUse&) { ++n; });
    count[3 * std::size_t(p.tri()) + p.rank()] = n;
  });
  InterfaceAdjacency adj;
  adj.start.assign(tris.size() + 1, 0);
  for (std::size_t k = 0; k < tris.size(); ++k)
    adj.start[k + 1] = adj.start[k] + count[3 * k] + count[3 * k + 1] + count[3 * k + 2];
  adj.list.resize(adj.start.back());
  forGroups([&](const EdgeUse& p, auto&& partners) {
    const std::size_t k = std::size_t(p.tri());
    int at = adj.start[k];
    for (int r = 0; r < p.rank(); ++r) at += count[3 * k + r];
    partners([&](const EdgeUse& q) { adj.list[at++] = q.tri(); });
  });
  return adj;
}

void addBlueEdges(FlowComplex& fc, int samples) {
  // The saddles per sample, sorted; then per saddle p the saddles q > p met at its vertices,
  // each once (a per-thread stamp), sorted: the pairs come out sorted and unique.
  const int patches = fc.patches.size();  // patch s is saddle s's
  const Rows<int> at = buildRows<int>(
      std::size_t(samples), patches,
      [&](int s, auto&& put) {
        for (int v : fc.patches.vertices(s)) put(v, s);
      });
  // Per block of patches in parallel, concatenated in order.
  constexpr int kBlock = 1024;
  std::vector<std::vector<std::array<int, 2>>> perBlock((patches + kBlock - 1) / kBlock);
  tbb::enumerable_thread_specific<std::vector<int>> stamps(std::vector<int>(fc.saddles.size(), -1));
  tbb::parallel_for(0, int(perBlock.size()), [&](int blk) {
    std::vector<int>& stamp = stamps.local();
    std::vector<int> partners;
    for (int s = blk * kBlock; s < std::min(patches, (blk + 1) * kBlock); ++s) {
      partners.clear();
      for (int v : fc.patches.vertices(s))
        for (int k = at.start[v + 1] - 1; k >= at.start[v] && at.entries[k] > s; --k)
          if (const int q = at.entries[k]; stamp[q] != s) stamp[q] = s, partners.push_back(q);
      std::sort(partners.begin(), partners.end());
      for (int q : partners) perBlock[blk].push_back({s, q});
    }
  });
  fc.graph.blue = concatenate(perBlock);
}

constexpr int kEdgeOf[4][4] = {{-1, 0, 1, 2}, {0, -1, 3, 4}, {1, 3, -1, 5}, {2, 4, 5, -1}};

/// The walks' per-cell state is cellSaddleBits with bits 8-13 reused for the edges already
/// walked (the facet bits there are cleared first).
constexpr int kWalkedShift = kFacetCentreShift;

/// A cell's vertices and neighbours side by side: a walk step reads both, so one cache line
/// (and one page) per step instead of two.
struct alignas(32) WalkRow {
  std::array<int, 4> v, n;
};

/// Ring walks around the edges of a range of cells (see findIndexOneSaddles), kLanes at a time.
/// A walk that goes round sets, in `found` of its lowest ring cell, bit e of that cell's edge e if
/// the ring holds an inside cell and bit 8 + e if it holds an outside one.
class RingWalks {
 public:
  RingWalks(const UninitializedVector<WalkRow>& rows, std::vector<std::uint16_t>& state,
            std::vector<std::uint16_t>& found)
      : rows_(rows), state_(state), found_(found) {}

  void run(int lo, int hi) {
    cell_ = lo, hi_ = hi;
    int active = 0;
    while (active < kLanes && start(lane_[active])) ++active;
    while (active > 0)
      for (int i = 0; i < active;)
        if (!step(lane_[i]) && !start(lane_[i])) lane_[i] = lane_[--active];
        else ++i;
  }

 private:
  static constexpr int kLanes = 8;
  struct Walk {
    int c, a, b, cur, cross, steps;
    bool anyIn, anyOut;
    int low, lowEdge;  // lowest ring cell so far and the edge's index there
  };

  std::uint16_t load(int c) const {
    return std::atomic_ref<std::uint16_t>(state_[c]).load(std::memory_order_relaxed);
  }

  /// The next (cell, edge) of the range with its Gabriel bit and not yet walked.
  bool start(Walk& w) {
    for (; cell_ < hi_; ++cell_, todo_ = -1) {
      if (todo_ < 0) {
        const unsigned st = load(cell_);
        todo_ = int(st & ~(st >> kWalkedShift) & 63u);
      }
      if (todo_ == 0) continue;
      const int ei = std::countr_zero(unsigned(todo_));
      todo_ &= todo_ - 1;
      const auto& cv = rows_[cell_].v;
      w = Walk{cell_, cv[kEdges[ei][0]], cv[kEdges[ei][1]], cell_, cv[kOffEdge[ei][0]], 0, false, false,
               std::numeric_limits<int>::max(), 0};
      return true;
    }
    return false;
  }

  /// One cell of w's ring (leaving it across the facet opposite `cross`, away from the vertex
  /// shared with the previous cell); false when the walk is over (recorded if it went round).
  bool step(Walk& w) {
    int local = -1, keep = -1, ia = -1, ib = -1;
    const WalkRow& row = rows_[w.cur];
    for (int k = 0; k < 4; ++k) {
      const int v = row.v[k];
      if (v == w.a) ia = k;
      else if (v == w.b) ib = k;
      else if (v == w.cross) local = k;
      else keep = v;
    }
    const int ex = kEdgeOf[ia][ib];
    // The walked mark is a hint (a lost one costs a second walk of the same result), so a
    // relaxed load and store suffice: the other bits of the word never change. A cell without
    // the edge's Gabriel bit never starts its walk: no mark (no dirty line).
    const unsigned st = load(w.cur);
    if ((st >> ex & 1) && !(st >> (kWalkedShift + ex) & 1))
      std::atomic_ref<std::uint16_t>(state_[w.cur]).store(std::uint16_t(st | 1u << (kWalkedShift + ex)),
                                                          std::memory_order_relaxed);
    (st >> kInsideBit & 1 ? w.anyIn : w.anyOut) = true;
    if (w.cur < w.low) w.low = w.cur, w.lowEdge = ex;
    if (!(st >> ex & 1)) return false;  // a link vertex inside the ball
    w.cross = keep;
    w.cur = row.n[local];
    if (w.cur == w.c) return record(w), false;
    // A ring visits each cell at most once, so a longer walk means a broken triangulation (the
    // step cap used to record such a walk as closed, from whichever cell it started).
    if (std::size_t(++w.steps) > rows_.size())
      throw std::logic_error("flow: a ring walk around a Delaunay edge does not close");
    __builtin_prefetch(&rows_[w.cur]);
    __builtin_prefetch(&state_[w.cur]);
    return true;
  }

  void record(const Walk& w) {
    const unsigned bits = (w.anyIn ? 1u << w.lowEdge : 0u) | (w.anyOut ? 1u << (8 + w.lowEdge) : 0u);
    std::atomic_ref<std::uint16_t>(found_[w.low]).fetch_or(std::uint16_t(bits), std::memory_order_relaxed);
  }

  const UninitializedVector<WalkRow>& rows_;
  std::vector<std::uint16_t>& state_;
  std::vector<std::uint16_t>& found_;
  Walk lane_[kLanes];
  int cell_ = 0, hi_ = 0, todo_ = -1;
};

/// For each vertex u of a cell and each edge (a, b) of the other three (lane u of angle j),
/// u inside the edge's diametral ball is the angle at u of triangle uab being obtuse.
constexpr int kAngleEdge[3][4][2] = {{{1, 2}, {0, 2}, {0, 1}, {0, 1}},
                                     {{1, 3}, {0, 3}, {0, 3}, {0, 2}},
                                     {{2, 3}, {2, 3}, {1, 3}, {1, 2}}};

}  // namespace

// Compiled twice, for AVX2 (chosen at load time where the CPU has it) and for the portable
// baseline: the four-lane predicates in one 256-bit register instead of two SSE halves and
// stack spills (GroEL 256 flow, three idle pairs: CPU 12.7-13.4 -> 11.0-12.8 s). No FMA is
// enabled, so both clones round every operation alike: the same bits on every machine.
__attribute__((target_clones("avx2", "default")))
std::uint16_t cellSaddleBits(const Tetrahedralization& t, int c, bool inside) {
  const auto& cv = t.cells[c];
  unsigned inBall = 0;  // bit e: a vertex off edge e inside its ball
  unsigned facets = 0;  // bit i: facet i contains its circumcenter
  if (t.isInfinite(c)) {
    for (int e = 0; e < 6; ++e) {
      const int a = cv[kEdges[e][0]], b = cv[kEdges[e][1]];
      if (a < 0 || b < 0) inBall |= 1u << e;
      for (int j = 0; j < 2 && a >= 0 && b >= 0; ++j)
        if (const int v = cv[kOffEdge[e][j]];
            v >= 0 && detail::insideDiametralBall(t.points[a], t.points[b], t.points[v]))
          inBall |= 1u << e;
    }
  } else {
    // The twelve angles of the four facets, four lanes at a time.
    const Vec3* p[4] = {&t.points[cv[0]], &t.points[cv[1]], &t.points[cv[2]], &t.points[cv[3]]};
    unsigned obtuse = 0;  // facet i has an obtuse angle
    for (int j = 0; j < 3; ++j) {
      const auto& e = kAngleEdge[j];
      const Vec3* a[4] = {p[e[0][0]], p[e[1][0]], p[e[2][0]], p[e[3][0]]};
      const Vec3* b[4] = {p[e[0][1]], p[e[1][1]], p[e[2][1]], p[e[3][1]]};
      for (unsigned in = detail::insideDiametralBalls(a, b, p); in != 0; in &= in - 1) {
        const int u = std::countr_zero(in), ea = e[u][0], eb = e[u][1];
        inBall |= 1u << kEdgeOf[ea][eb];
        obtuse |= 1u << (6 - u - ea - eb);
      }
    }
    facets = ~obtuse & 15u;
  }
  return std::uint16_t((~inBall & 63u) | (inside ? 1u << kInsideBit : 0u) | facets << kFacetCentreShift);
}

void computePatches(const RestrictedDelaunay& rd, FlowComplex& fc) {
  const Tetrahedralization& t = rd.del;
  const std::vector<InterfaceTriangle> tris = interfaceTriangles(t, fc.basin);
  const InterfaceAdjacency adj = interfaceAdjacency(t, fc.basin, tris);
  // Each saddle's triangle as (cell, facet) on the lower basin's side, and the interface
  // triangle it is (-1: none), by a merge of the sorted keys with tris (in (cell, facet) order):
  // sequential reads instead of a binary search or a 4-per-cell index.
  const int saddles = int(fc.saddles.size());
  std::vector<std::pair<long long, int>> keyOf(saddles);
  tbb::parallel_for(0, saddles, [&](int s) {
    int c = fc.saddles[s].cell, f = fc.saddles[s].facet;
    const int n = t.neighbors[c][f];
    if (fc.basin[c] > fc.basin[n]) f = t.mirrorIndex(c, f), c = n;
    keyOf[s] = {4ll * c + f, s};
  });
  std::vector<std::pair<long long, int>> sorted = keyOf;
  tbb::parallel_sort(sorted.begin(), sorted.end());
  std::vector<int> triOf(saddles, -1);
  for (std::size_t i = 0, k = 0; i < sorted.size(); ++i) {
    while (k < tris.size() && 4ll * tris[k].cell + tris[k].facet < sorted[i].first) ++k;
    if (k < tris.size() && 4ll * tris[k].cell + tris[k].facet == sorted[i].first) triOf[sorted[i].second] = int(k);
  }
  std::vector<int> owner(tris.size(), -1);
  std::vector<int> queue;  // breadth-first: read from `head`, append at the back
  for (int s = 0; s < saddles; ++s)
    if (const int k = triOf[s]; k >= 0 && owner[k] < 0) owner[k] = s, queue.push_back(k);
  // Breadth-first growth from all saddles at once: each triangle joins the first saddle to reach it.
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int k = queue[head];
    for (int e = adj.start[k]; e < adj.start[k + 1]; ++e)
      if (const int m = adj.list[e]; owner[m] < 0) owner[m] = owner[k], queue.push_back(m);
  }
  // Each patch's triangles in interface order: rows by owner, then per patch.
  const Rows<int> owned = buildRows<int>(
      std::size_t(saddles), int(tris.size()),
      [&](int k, auto&& put) {
        if (owner[k] >= 0) put(owner[k], k);
      });
  // A saddle that owns no triangle (both sides in one basin, or its triangle reached first from
  // another saddle) has its own triangle as patch. Triangle rows are sized up front; vertex rows
  // per block of saddles, concatenated in saddle order.
  StableManifoldPatches& out = fc.patches;
  out.triangleStart_.assign(std::size_t(saddles) + 1, 0);
  for (int s = 0; s < saddles; ++s)
    out.triangleStart_[s + 1] = out.triangleStart_[s] + std::max(1, owned.start[s + 1] - owned.start[s]);
  out.triangles_.resize(std::size_t(out.triangleStart_.back()));
  out.vertexStart_.assign(std::size_t(saddles) + 1, 0);
  constexpr int kBlock = 512;
  std::vector<std::vector<int>> perBlock((saddles + kBlock - 1) / kBlock);
  tbb::parallel_for(0, int(perBlock.size()), [&](int blk) {
    std::vector<int> vs;
    for (int s = blk * kBlock; s < std::min(saddles, (blk + 1) * kBlock); ++s) {
      std::array<int, 2>* tri = out.triangles_.data() + out.triangleStart_[s];
      vs.clear();
      if (owned.start[s] == owned.start[s + 1]) {
        const int c = int(keyOf[s].first / 4), f = int(keyOf[s].first % 4);
        *tri++ = {c, f};
        for (int j = 0; j < 3; ++j) vs.push_back(t.cells[c][kOutwardFacet[f][j]]);
      }
      for (int r = owned.start[s]; r < owned.start[s + 1]; ++r) {
        const InterfaceTriangle& it = tris[owned.entries[r]];
        *tri++ = {it.cell, it.facet};
        vs.insert(vs.end(), it.v.begin(), it.v.end());
      }
      std::sort(vs.begin(), vs.end());
      const auto last = std::unique(vs.begin(), vs.end());
      out.vertexStart_[s + 1] = int(last - vs.begin());  // a count until the prefix sum below
      perBlock[blk].insert(perBlock[blk].end(), vs.begin(), last);
    }
  });
  for (int s = 0; s < saddles; ++s) out.vertexStart_[s + 1] += out.vertexStart_[s];
  out.vertices_ = concatenate(perBlock);
  addBlueEdges(fc, int(t.points.size()));
}

std::vector<IndexOneSaddle> findIndexOneSaddles(const RestrictedDelaunay& rd, std::vector<std::uint16_t> state) {
  const Tetrahedralization& t = rd.del;
  // The Gabriel bit of edge e of cell c: both its link vertices in c (off the edge) lie outside
  // its diametral ball. The edge is Gabriel (no sample strictly inside) iff the bit is set in
  // every cell of its ring; most edges fail in their first cell, without a walk.
  std::vector<std::uint16_t> found(t.cells.size(), 0);
  UninitializedVector<WalkRow> rows(t.cells.size());
  tbb::parallel_for(tbb::blocked_range<int>(0, t.cellCount(), 1 << 16), [&](const tbb::blocked_range<int>& r) {
    for (int c = r.begin(); c != r.end(); ++c) {
      state[c] &= (1u << kWalkedShift) - 1;
      rows[c] = {t.cells[c], t.neighbors[c]};
    }
  });
  // Each ring is walked about once: a walk marks the edge in the cells it visits and the cells
  // skip marked edges. That is safe: a walk stops early only at a cell without the Gabriel bit,
  // otherwise it goes round and records the edge in `found` under its lowest ring cell and that
  // cell's edge index. Reading `found` in cell order then gives the order of a sequential scan,
  // whatever the schedule, and the rare second walk of a ring (started before the marks
  // arrived) sets the same bit.
  // The walks are memory-bound chains of dependent loads (cell row -> neighbour -> next row):
  // each task keeps kLanes walks in flight, stepping them in turn and prefetching the next cell
  // of each, so the misses of different walks overlap.
  constexpr int kBlock = 4096;
  const int blocks = (t.cellCount() + kBlock - 1) / kBlock;
  tbb::parallel_for(0, blocks, [&](int blk) {
    RingWalks(rows, state, found).run(blk * kBlock, std::min(t.cellCount(), (blk + 1) * kBlock));
  });
  // The saddles in (cell, edge) order.
  auto edges = [&](std::size_t c) { return unsigned(found[c] | found[c] >> 8) & 63u; };
  std::vector<IndexOneSaddle> all;
  scatterSetBits(
      t.cells.size(), kBlock, edges, [&](std::size_t total) { all.resize(total); },
      [&](std::size_t c, int e, std::size_t k) {
        const int a = t.cells[c][kEdges[e][0]], b = t.cells[c][kEdges[e][1]];
        const bool in = found[c] >> e & 1, out = found[c] >> (8 + e) & 1;
        IndexOneSaddle& s = all[k];
        s.vertices = {std::min(a, b), std::max(a, b)};
        s.h = 0.5 * distance(t.points[a], t.points[b]);
        s.location = in && out ? Location::Straddling : (in ? Location::Interior : Location::Exterior);
      });
  return all;
}

}  // namespace isocurate
