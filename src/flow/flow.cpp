// Critical points of h_P, the discrete flow and its basins (paper §2.3, §3.2; DESIGN.md §5–§6).
#include "flow/flow.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "common/bit_count.hpp"
#include "common/scatter.hpp"
#include "common/uninitialized.hpp"
#include "common/cgal_kernel.hpp"
#include "flow/detail_manifolds.hpp"
#include "flow/detail_predicates.hpp"

namespace isocurate {
namespace {

using detail::toPoint;

/// Bit i set: the circumcenter of the cell lies strictly beyond the facet opposite vertex i.
/// Infinite cells have kInfiniteCell instead, so a neighbour's byte answers both questions
/// with one load (the cells' rows of random neighbours are the cache misses here).
constexpr std::uint8_t kInfiniteCell = 1u << 4;

/// The beyond bits of finite cell c.
/// Cloned for AVX2 like cellSaddleBits (no FMA: the same bits on every machine).
__attribute__((target_clones("avx2", "default")))
std::uint8_t beyondBits(const Tetrahedralization& t, int c) {
  const auto& v = t.cells[c];
  const Vec3 *p[4], *q[4], *s[4], *o[4];  // facet i's vertices and the vertex opposite it
  for (int i = 0; i < 4; ++i) {
    const auto& f = kOutwardFacet[i];
    p[i] = &t.points[v[f[0]]], q[i] = &t.points[v[f[1]]], s[i] = &t.points[v[f[2]]], o[i] = &t.points[v[i]];
  }
  return std::uint8_t(detail::insideDiametralSpheres(p, q, s, o));
}

/// Signed distance of x beyond the plane of facet i of cell c (positive: outside the cell), and
/// whether the projection of x onto that plane falls inside the facet triangle.
std::pair<double, bool> beyondFacet(const Tetrahedralization& t, int c, int i, Vec3 x) {
  const auto& v = t.cells[c];
  const Vec3 a = t.points[v[kOutwardFacet[i][0]]], b = t.points[v[kOutwardFacet[i][1]]],
             d = t.points[v[kOutwardFacet[i][2]]];
  const Vec3 n = normalized(cross(b - a, d - a));
  const double dist = dot(x - a, n);
  const Vec3 p = x - n * dist;
  const bool in = dot(cross(b - a, p - a), n) >= 0 && dot(cross(d - b, p - b), n) >= 0 &&
                  dot(cross(a - d, p - d), n) >= 0;
  return {dist, in};
}

/// The facet a cell flows across, given its beyond bits (see computeFlow for the rule).
/// x is the cell's circumcenter.
int chooseFlowFacet(const Tetrahedralization& t, int c, std::uint8_t bits, Vec3 x) {
  int count = 0, only = -1;
  for (int i = 0; i < 4; ++i)
    if (bits >> i & 1) ++count, only = i;
  if (count <= 1) return only;
  int best = -1, driverFacet = -1, drivers = 0;
  double bestDist = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    if (!(bits >> i & 1)) continue;
    const auto [dist, in] = beyondFacet(t, c, i, x);
    if (in) ++drivers, driverFacet = i;
    if (dist > bestDist) bestDist = dist, best = i;
  }
  return drivers == 1 ? driverFacet : best;
}

/// What computeFlow learns from each cell's own geometry, in one parallel pass (its points are
/// loaded and its circumcenter constructed once).
struct CellPass {
  std::vector<std::uint8_t> beyond;
  std::vector<double> r2;  // squared circumradius, infinite for infinite cells
  std::vector<std::uint16_t> saddleBits;  // cellSaddleBits
};

/// Also sets flowTo to the neighbour across the facet each cell flows over before any cut (-1: a
/// maximum or an infinite cell).
CellPass cellPass(const RestrictedDelaunay& rd, std::vector<int>& flowTo) {
  const Tetrahedralization& t = rd.del;
  CellPass out{std::vector<std::uint8_t>(t.cells.size()), std::vector<double>(t.cells.size()),
               std::vector<std::uint16_t>(t.cells.size())};
  flowTo.assign(t.cells.size(), -1);
  tbb::parallel_for(tbb::blocked_range<int>(0, t.cellCount(), 4096), [&](const tbb::blocked_range<int>& r) {
    for (int c = r.begin(); c != r.end(); ++c) {
      // The points are the random reads here: fetch those of a cell kAhead cells on.
      if (constexpr int kAhead = 8; c + kAhead < r.end())
        for (int v : t.cells[c + kAhead])
          if (v >= 0) __builtin_prefetch(&t.points[v]);
      out.saddleBits[c] = cellSaddleBits(t, c, rd.inside[c]);
      if (t.isInfinite(c)) {
        out.beyond[c] = kInfiniteCell;
        out.r2[c] = std::numeric_limits<double>::infinity();
        continue;
      }
      out.beyond[c] = beyondBits(t, c);
      const Vec3 x = circumcenter(t, c);
      out.r2[c] = squaredNorm(x - t.points[t.cells[c][0]]);
      if (const int f = chooseFlowFacet(t, c, out.beyond[c], x); f >= 0) flowTo[c] = t.neighbors[c][f];
    }
  });
  return out;
}

/// Redirects flows that cross Σ (see computeFlow). Returns the new target, -1 for a cut maximum.
int cutTarget(const Tetrahedralization& t, const std::vector<std::uint8_t>& inside, int c,
              const std::vector<double>& r2) {
  int best = -1;
  double bestR2 = r2[c];
  for (int i = 0; i < 4; ++i) {
    const int n = t.neighbors[c][i];
    if (inside[n] != inside[c]) continue;
    if (r2[n] > bestR2) bestR2 = r2[n], best = n;
  }
  return best;
}

constexpr int kOnPath = -4, kInfinity = -2, kDeferred = -5;

/// An unknown end holds the cell's step instead, below every other code: a walk step then reads
/// one array, not `end` and flowTo (two random misses per step).
constexpr int kFirstStep = -6;
constexpr int stepCode(int next) { return kFirstStep - next; }
constexpr bool isStepCode(int e) { return e <= kFirstStep; }

/// The ends known before any walk: kInfinity for infinite cells, c for a maximum c, else the
/// step code of flowTo[c].
UninitializedVector<int> initialEnds(const std::vector<std::uint8_t>& beyond, const std::vector<int>& flowTo) {
  UninitializedVector<int> end(flowTo.size());  // written once, in parallel: no serial fill
  tbb::parallel_for(tbb::blocked_range<int>(0, int(flowTo.size()), 1 << 14), [&](const tbb::blocked_range<int>& r) {
    for (int c = r.begin(); c != r.end(); ++c)
      end[c] = beyond[c] & kInfiniteCell ? kInfinity : (flowTo[c] < 0 ? c : stepCode(flowTo[c]));
  });
  return end;
}

/// The parallel part of followFlow: each chain that reaches a maximum or m∞ within kMaxSteps
/// gets its end, memoized in `end` (one answer per cell, so racing walks write equal values; a
/// walk that reads a step code or an answer goes to the same end). A longer chain, or one that
/// runs into a cycle, marks its cells kDeferred (walks reaching them stop) and is left to the
/// sequential pass.
void followFlowParallel(UninitializedVector<int>& end) {
  constexpr int kMaxSteps = 4096;
  auto load = [&](int c) { return std::atomic_ref<int>(end[c]).load(std::memory_order_relaxed); };
  auto store = [&](int c, int v) { std::atomic_ref<int>(end[c]).store(v, std::memory_order_relaxed); };
  tbb::parallel_for(tbb::blocked_range<int>(0, int(end.size()), 4096), [&](const tbb::blocked_range<int>& r) {
    std::vector<int> path;
    for (int c0 = r.begin(); c0 != r.end(); ++c0) {
      int e = load(c0);
      if (!isStepCode(e)) continue;
      path.clear();
      int result = kDeferred;
      for (int c = c0, steps = 0; steps < kMaxSteps; ++steps) {
        if (!isStepCode(e)) {
          result = e;
          break;
        }
        path.push_back(c);
        c = kFirstStep - e;
        e = load(c);
      }
      for (int p : path) store(p, result);
    }
  });
}

/// Follows flowTo to the maxima; returns per cell the index of its maximum cell (or -2 for
/// m∞). Cycles (impossible when the circumradius grows strictly) are broken at their first
/// cell, which becomes a maximum, and counted. The chains that end are followed in parallel
/// first (their ends do not depend on the order); the rest sequentially in cell order, as if
/// alone (they may run into ends found in parallel).
UninitializedVector<int> followFlow(const std::vector<std::uint8_t>& beyond, std::vector<int>& flowTo,
                                   int& brokenCycles) {
  const int n = int(flowTo.size());
  UninitializedVector<int> end = initialEnds(beyond, flowTo);
  followFlowParallel(end);
  // Every chain left is deferred (kDeferred, read as unknown here: no pass to reset them).
  std::vector<int> path;
  for (int c0 = 0; c0 < n; ++c0) {
    if (end[c0] != kDeferred) continue;
    path.clear();
    int c = c0;
    int result;
    for (;;) {
      if (end[c] >= 0 || end[c] == kInfinity) {
        result = end[c];
        break;
      }
      if (end[c] == kOnPath) {  // cycle: make c a maximum
        ++brokenCycles;
        flowTo[c] = -1;
        result = c;
        break;
      }
      end[c] = kOnPath;
      path.push_back(c);
      c = flowTo[c];
    }
    if (end[c] == kOnPath) end[c] = result;  // the cycle's new maximum
    for (int p : path) end[p] = result;
  }
  return end;
}

Location locationOf(bool insideA, bool insideB) {
  if (insideA && insideB) return Location::Interior;
  if (!insideA && !insideB) return Location::Exterior;
  return Location::Straddling;
}

/// The index-2 saddles counted from cell c: bit i for facet i (a finite triangle that contains
/// its circumcenter and that neither cell's circumcenter lies beyond, each once: from its lower
/// finite cell), and bit 4 + i the label of the cell across it (so the fill pass of
/// findIndexTwoSaddles reads no neighbour again).
unsigned saddleFacets(const RestrictedDelaunay& rd, const std::vector<std::uint8_t>& beyond, unsigned saddleBits,
                      int c) {
  const Tetrahedralization& t = rd.del;
  if (beyond[c] & kInfiniteCell) return 0;
  unsigned out = 0;
  for (int i = 0; i < 4; ++i) {
    if ((beyond[c] >> i & 1) || !(saddleBits >> (kFacetCentreShift + i) & 1)) continue;
    const int n = t.neighbors[c][i];
    const unsigned bn = beyond[n];
    const bool nInfinite = bn & kInfiniteCell;
    if (!nInfinite && n < c) continue;
    if (!nInfinite && (bn & 15u) && (bn >> t.mirrorIndex(c, i) & 1)) continue;
    out |= (1u | unsigned(rd.inside[n] != 0) << 4) << i;
  }
  return out;
}

/// The saddles in (cell, facet) order, written straight into place (scatterInBlocks: no
/// per-block vectors to grow and copy, whose fresh pages cost as much as the test).
std::vector<IndexTwoSaddle> findIndexTwoSaddles(const RestrictedDelaunay& rd, const std::vector<std::uint8_t>& beyond,
                                                const std::vector<std::uint16_t>& saddleBits) {
  const Tetrahedralization& t = rd.del;
  std::vector<std::uint8_t> facets(t.cells.size());
  std::vector<IndexTwoSaddle> out;
  scatterInBlocks(
      t.cells.size(), 4096,
      [&](std::size_t lo, std::size_t hi) {
        std::size_t count = 0;
        for (std::size_t c = lo; c < hi; ++c) {
          // The neighbours' bytes and rows are random reads behind a long loop body: fetch those
          // of a cell kAhead cells on while this one is tested.
          if (constexpr std::size_t kAhead = 8; c + kAhead < hi)
            for (int n : t.neighbors[c + kAhead]) {
              __builtin_prefetch(&beyond[n]);
              __builtin_prefetch(&t.neighbors[n]);
            }
          facets[c] = std::uint8_t(saddleFacets(rd, beyond, saddleBits[c], int(c)));
          count += std::size_t(bitCount(facets[c] & 15u));
        }
        return count;
      },
      [&](std::size_t total) { out.resize(total); },
      [&](std::size_t lo, std::size_t hi, std::size_t k) {
        for (std::size_t c = lo; c < hi; ++c)
          for (unsigned bits = facets[c] & 15u; bits != 0; bits &= bits - 1) {
            const int i = std::countr_zero(bits);
            IndexTwoSaddle& s = out[k++];
            s.cell = int(c);
            s.facet = i;
            for (int j = 0; j < 3; ++j) s.vertices[j] = t.cells[c][kOutwardFacet[i][j]];
            const auto& p = s.vertices;
            s.position = detail::toVec(CGAL::circumcenter(toPoint(t.points[p[0]]), toPoint(t.points[p[1]]),
                                                          toPoint(t.points[p[2]])));
            s.h = distance(s.position, t.points[p[0]]);
            s.location = locationOf(rd.inside[c], facets[c] >> (4 + i) & 1);
          }
      });
  return out;
}

/// fc.flowTo of every finite cell, from the uncut step cellPass left there, and the counts of
/// fc.stats that go with it, per block of cells in parallel (each cell's step reads only its own
/// and its neighbours' data).
void flowDirections(const RestrictedDelaunay& rd, const std::vector<std::uint8_t>& beyond,
                    const std::vector<double>& r2, const FlowOptions& opt, FlowComplex& fc) {
  const Tetrahedralization& t = rd.del;
  constexpr int kBlock = 4096;
  std::vector<FlowStatistics> perBlock((t.cellCount() + kBlock - 1) / kBlock);
  tbb::parallel_for(0, int(perBlock.size()), [&](int b) {
    FlowStatistics& st = perBlock[b];
    for (int c = b * kBlock, end = std::min(t.cellCount(), (b + 1) * kBlock); c < end; ++c) {
      // The targets' radii and labels are the random reads here: fetch those of a cell kAhead
      // cells on.
      if (constexpr int kAhead = 8; c + kAhead < end)
        if (const int n = fc.flowTo[c + kAhead]; n >= 0) {
          __builtin_prefetch(&r2[n]);
          __builtin_prefetch(&rd.inside[n]);
        }
      if (beyond[c] & kInfiniteCell) continue;
      const int bits = bitCount(beyond[c]);
      if (bits == 2) ++st.twoFacetCells;
      if (bits == 3) ++st.threeFacetCells;
      int target = fc.flowTo[c];
      if (target < 0) continue;
      if (opt.cutAtSurface && rd.inside[target] != rd.inside[c]) {
        (rd.inside[c] ? st.cutInsideToOutside : st.cutOutsideToInside)++;
        target = cutTarget(t, rd.inside, c, r2);
        if (target < 0) ++st.cutMaxima;
      }
      if (target >= 0 && !(r2[target] > r2[c])) ++st.equalRadiusSteps;
      fc.flowTo[c] = target;
    }
  });
  for (const FlowStatistics& st : perBlock) {
    fc.stats.twoFacetCells += st.twoFacetCells;
    fc.stats.threeFacetCells += st.threeFacetCells;
    fc.stats.cutInsideToOutside += st.cutInsideToOutside;
    fc.stats.cutOutsideToInside += st.cutOutsideToInside;
    fc.stats.cutMaxima += st.cutMaxima;
    fc.stats.equalRadiusSteps += st.equalRadiusSteps;
  }
}

/// The red (or green) edges of the saddles' codes (see computeFlow), in saddle order.
void graphEdges(const std::vector<IndexTwoSaddle>& saddles, const std::vector<std::uint8_t>& edges, bool red,
                std::vector<IncidenceGraph::Edge>& out) {
  auto mine = [&](std::size_t s) { return edges[s] & (red ? edges[s] >> 2 : ~edges[s] >> 2) & 3u; };
  scatterSetBits(
      saddles.size(), 1 << 14, mine, [&](std::size_t total) { out.resize(total); },
      [&](std::size_t s, int side, std::size_t k) { out[k] = {int(s), saddles[s].maxima[side]}; });
}

}  // namespace

const char* locationName(Location l) {
  switch (l) {
    case Location::Interior: return "interior";
    case Location::Exterior: return "exterior";
    case Location::Straddling: return "straddling";
  }
  return "?";
}


FlowComplex computeFlow(const RestrictedDelaunay& rd, const FlowOptions& opt) {
  const Tetrahedralization& t = rd.del;
  const int n = t.cellCount();
  FlowComplex fc;
  // Minima are the vertices of Del(P): a point inserted twice (refinement can produce an exact
  // duplicate of a sample) is one vertex, so count the points the cells use, not t.points.
  {
    std::vector<std::uint8_t> used(t.points.size(), 0);
    tbb::parallel_for(tbb::blocked_range<int>(0, n, 4096), [&](const tbb::blocked_range<int>& r) {
      for (int c = r.begin(); c != r.end(); ++c)
        for (int v : t.cells[c])
          if (v >= 0) std::atomic_ref<std::uint8_t>(used[std::size_t(v)]).store(1, std::memory_order_relaxed);
    });
    fc.minima = int(std::count(used.begin(), used.end(), std::uint8_t(1)));
  }
  CellPass cells = cellPass(rd, fc.flowTo);
  const std::vector<std::uint8_t>& beyond = cells.beyond;
  const std::vector<double>& r2 = cells.r2;
  flowDirections(rd, beyond, r2, opt, fc);

  const UninitializedVector<int> end = followFlow(beyond, fc.flowTo, fc.stats.brokenCycles);
  // Maxima: m∞ first, then finite maxima in cell order (deterministic numbering). A maximum
  // cell's basin entry holds its number first; the other cells take it from there (a maximum
  // cell is its own end, so the second pass reads only entries it does not write).
  fc.maxima.push_back(Maximum{-1, {}, std::numeric_limits<double>::infinity(), Location::Exterior, true, false});
  fc.basin.resize(n);
  auto isMaximum = [&](std::size_t c) { return !(beyond[c] & kInfiniteCell) && fc.flowTo[c] < 0; };
  scatterSetBits(
      std::size_t(n), 4096, isMaximum, [&](std::size_t total) { fc.maxima.resize(1 + total); },
      [&](std::size_t c, int, std::size_t k) {
        Maximum& m = fc.maxima[1 + k];  // number 1 + its rank: m∞ is 0
        m.cell = int(c);
        m.position = circumcenter(t, int(c));
        m.h = std::sqrt(r2[c]);
        m.location = rd.inside[c] ? Location::Interior : Location::Exterior;
        m.cut = beyond[c] != 0;  // finite: no kInfiniteCell bit
        fc.basin[c] = int(1 + k);
      });
  tbb::parallel_for(0, n, [&](int c) {
    if (end[c] != c) fc.basin[c] = end[c] < 0 ? FlowComplex::kInfinityMaximum : fc.basin[end[c]];
  });

  fc.saddles = findIndexTwoSaddles(rd, beyond, cells.saddleBits);
  // The basins on both sides (random reads) in parallel, with which of the graph's edges each
  // saddle has (bit k: an edge to maxima[k], bit 2 + k: red); the edges in saddle order.
  std::vector<std::uint8_t> edges(fc.saddles.size());
  tbb::parallel_for(0, int(fc.saddles.size()), [&](int s) {
    IndexTwoSaddle& sd = fc.saddles[s];
    sd.maxima = {fc.basin[sd.cell], fc.basin[t.neighbors[sd.cell][sd.facet]]};
    for (int k = 0; k < (sd.maxima[0] == sd.maxima[1] ? 1 : 2); ++k)
      edges[s] |= (1u | unsigned(fc.maxima[sd.maxima[k]].location == Location::Interior) << 2) << k;
  });
  graphEdges(fc.saddles, edges, true, fc.graph.red);
  graphEdges(fc.saddles, edges, false, fc.graph.green);
  if (opt.computePatches) computePatches(rd, fc);
  if (opt.computeIndexOneSaddles) fc.indexOneSaddles = findIndexOneSaddles(rd, std::move(cells.saddleBits));
  return fc;
}

}  // namespace isocurate
