// The topology spectrum: per isovalue, the counts read off the contour tree and the area and
// enclosed volume of the level set (the contour spectrum of Bajaj, Pascucci & Schikore 1997),
// for the whole level set and for its largest contour, computed by one sweep over the
// tetrahedra instead of extracting a surface per isovalue.
//
// In a tetrahedron with vertices sorted v0 < v1 < v2 < v3 (simulation of simplicity), the piece
// of the level set at t is a triangle, a quad, a triangle on the three intervals between
// consecutive vertex values; its vertices move linearly with t, so its area is a quadratic and
// its divergence-theorem volume (1/3) ∫ x·n dA a cubic polynomial q_k(t) on interval k. Writing
// the tetrahedron's contribution as Σ over vertices above t of (q_{k-1} - q_k) at vertex v_k
// (q_{-1} = q_3 = 0) telescopes to q_k on interval k. So the total at t is a sum over the
// vertices above t of per-vertex polynomials: binned by isovalue and prefix-summed. Per contour,
// the same per-vertex polynomials summed along arcs and balanced at nodes (Σ below = Σ above +
// node's own, as for the Euler characteristic) give each arc's polynomial.
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "topology/detail_grid.hpp"
#include "topology/topology.hpp"

namespace isocurate {
namespace {

using detail::PaddedGrid;

// Area (a0 + a1 s + a2 s²) and volume (v0 + v1 s + v2 s² + v3 s³) in the normalized isovalue s.
struct Poly {
  double c[7] = {0, 0, 0, 0, 0, 0, 0};
  Poly& operator+=(const Poly& o) {
    for (int q = 0; q < 7; ++q) c[q] += o.c[q];
    return *this;
  }
  Poly& operator-=(const Poly& o) {
    for (int q = 0; q < 7; ++q) c[q] -= o.c[q];
    return *this;
  }
  double area(double s) const { return c[0] + s * (c[1] + s * c[2]); }
  double volume(double s) const { return c[3] + s * (c[4] + s * (c[5] + s * c[6])); }
};
Poly operator+(Poly a, const Poly& b) { return a += b; }
Poly operator-(Poly a, const Poly& b) { return a -= b; }

struct Linear {  // A + B s, a point moving with the isovalue
  Vec3 a, b;
};

// Point on edge (i, j) of the tetrahedron at normalized isovalue s.
Linear edgePoint(const Vec3* p, const double* s, int i, int j) {
  const Vec3 b = (p[j] - p[i]) / (s[j] - s[i]);
  return {p[i] - b * s[i], b};
}

// The level-set piece of interval k (s[k] < s[k+1]) of a tetrahedron sorted by value.
Poly piece(const Vec3* p, const double* s, int k) {
  Linear q[4];
  int m;
  if (k == 0) {
    q[0] = edgePoint(p, s, 0, 1), q[1] = edgePoint(p, s, 0, 2), q[2] = edgePoint(p, s, 0, 3);
    m = 3;
  } else if (k == 1) {  // cyclic order around the quad
    q[0] = edgePoint(p, s, 0, 2), q[1] = edgePoint(p, s, 0, 3), q[2] = edgePoint(p, s, 1, 3);
    q[3] = edgePoint(p, s, 1, 2);
    m = 4;
  } else {
    q[0] = edgePoint(p, s, 0, 3), q[1] = edgePoint(p, s, 1, 3), q[2] = edgePoint(p, s, 2, 3);
    m = 3;
  }
  // Vector area ½ d1 × d2: edge vectors of the triangle, diagonals of the quad.
  Linear d1, d2;
  if (m == 3) {
    d1 = {q[1].a - q[0].a, q[1].b - q[0].b};
    d2 = {q[2].a - q[0].a, q[2].b - q[0].b};
  } else {
    d1 = {q[2].a - q[0].a, q[2].b - q[0].b};
    d2 = {q[3].a - q[1].a, q[3].b - q[1].b};
  }
  const Vec3 w0 = cross(d1.a, d2.a) * 0.5;
  const Vec3 w1 = (cross(d1.a, d2.b) + cross(d1.b, d2.a)) * 0.5;
  const Vec3 w2 = cross(d1.b, d2.b) * 0.5;
  // The pieces are parallel (the gradient is constant in the tetrahedron), so the area is the
  // projection of the vector area on their common unit normal: a polynomial.
  const double sm = 0.5 * (s[k] + s[k + 1]);
  Vec3 n = w0 + w1 * sm + w2 * (sm * sm);
  const double len = norm(n);
  Poly out;
  if (!(len > 0)) return out;
  n = n / len;  // along the vector area: n·(vector area) is the (positive) area
  const double a0 = dot(n, w0), a1 = dot(n, w1), a2 = dot(n, w2);
  // Divergence theorem: (1/3) ∫ x·n_out dA = (1/3) (n_out·x0(s)) area(s) for any point x0 of the
  // plane, n_out pointing out of {f >= t}, towards the lowest vertex.
  if (dot(n, p[0] - p[3]) < 0) n = -n;
  const double b0 = dot(n, q[0].a) / 3.0, b1 = dot(n, q[0].b) / 3.0;
  out.c[0] = a0, out.c[1] = a1, out.c[2] = a2;
  out.c[3] = b0 * a0;
  out.c[4] = b0 * a1 + b1 * a0;
  out.c[5] = b0 * a2 + b1 * a1;
  out.c[6] = b1 * a2;
  return out;
}

struct Targets {
  // Per-isovalue bins (totals), per-node, per-arc totals, per-(arc, isovalue) slots.
  std::vector<Poly> bins, nodes, arcs, slots;
};

struct SpectrumSetup {
  const PaddedGrid* grid;
  const ContourTree* tree;
  std::vector<double> levels;  // descending
  double centre, halfRange;    // s = (t - centre) / halfRange
  Vec3 origin;                 // positions are taken relative to the box centre
  std::vector<std::int64_t> slotStart;  // per arc, -1 when it crosses no level
  std::vector<int> firstLevel, lastLevel;  // per arc: the levels it crosses
  bool perArc = false;
};

// bin(v): the first level (descending) at or below f(v); levels.size() when none.
int binOf(const std::vector<double>& levels, double f) {
  // levels descending: the first index with levels[i] <= f.
  return int(std::partition_point(levels.begin(), levels.end(), [&](double t) { return t > f; }) -
             levels.begin());
}

void accumulate(const SpectrumSetup& S, int k0, int k1, Targets& out) {
  const PaddedGrid& g = *S.grid;
  const ContourTree& t = *S.tree;
  const int J = int(S.levels.size());
  const Volume& vol = *g.volume;
  const std::uint32_t outsideLabel = ContourTree::kNodeLabel | std::uint32_t(t.outside);
  for (int k = k0; k < k1; ++k)
    for (int j = 0; j + 1 < g.ny; ++j)
      for (int i = 0; i + 1 < g.nx; ++i) {
        // The cube's 8 corners: value, padded index, bin, contour-tree label.
        double f[8];
        std::uint64_t idx[8];
        int bin[8];
        std::uint32_t label[8];
        for (int c = 0; c < 8; ++c) {
          const int a = i + (c & 1), b = j + (c >> 1 & 1), d = k + (c >> 2 & 1);
          const bool pad = g.isPad(a, b, d);
          f[c] = pad ? g.padValue : vol.at(a - 1, b - 1, d - 1);
          idx[c] = g.index(a, b, d);
          bin[c] = pad ? J : binOf(S.levels, f[c]);
          label[c] = pad ? outsideLabel : t.vertexLabel[vol.index(a - 1, b - 1, d - 1)];
        }
        for (const auto& tet : kFreudenthalTetrahedra) {
          // No level between the vertices' values: every piece is 0 (see below), skip.
          const int b0 = bin[tet[0]];
          if (bin[tet[1]] == b0 && bin[tet[2]] == b0 && bin[tet[3]] == b0) continue;

          int o[4] = {tet[0], tet[1], tet[2], tet[3]};
          std::sort(o, o + 4, [&](int x, int y) {  // simulation of simplicity
            return f[x] != f[y] ? f[x] < f[y] : idx[x] < idx[y];
          });
          Vec3 p[4];
          double s[4];
          for (int q = 0; q < 4; ++q) {
            const int c = o[q];
            p[q] = g.position(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1)) - S.origin;
            s[q] = (f[c] - S.centre) / S.halfRange;
          }
          // Interval q's piece is only ever evaluated at the levels inside it, (f(v_q),
          // f(v_q+1)]; with none (bin(v_q) == bin(v_q+1), which includes empty intervals), its
          // +q and -q always enter a sum together, so any polynomial does: 0. This is exact, and
          // it drops the nearly flat pieces (values one float apart) whose huge coefficients
          // would otherwise cancel inexactly.
          Poly qk[3];
          for (int q = 0; q < 3; ++q)
            if (bin[o[q + 1]] < bin[o[q]]) qk[q] = piece(p, s, q);
          for (int q = 0; q < 4; ++q) {
            const Poly contrib = (q > 0 ? qk[q - 1] : Poly{}) - (q < 3 ? qk[q] : Poly{});
            const int c = o[q];
            if (bin[c] < J) out.bins[bin[c]] += contrib;
            if (!S.perArc) continue;
            const std::uint32_t l = label[c];
            if (l & ContourTree::kNodeLabel) {
              out.nodes[l & ~ContourTree::kNodeLabel] += contrib;
              continue;
            }
            out.arcs[l] += contrib;
            // Slots of the levels the arc crosses: a regular vertex counts for the levels at or
            // below its value.
            if (S.slotStart[l] >= 0 && bin[c] >= S.firstLevel[l] && bin[c] <= S.lastLevel[l])
              out.slots[std::size_t(S.slotStart[l] + (bin[c] - S.firstLevel[l]))] += contrib;
          }
        }
      }
}

}  // namespace

std::vector<double> spectrumSamples(const ContourTree& tree, int samples) {
  if (samples < 1) throw std::invalid_argument("spectrum: the number of samples must be positive");
  std::vector<double> out;
  const double lo = tree.minValue, hi = tree.maxValue;
  for (int q = 0; q < samples; ++q) out.push_back(hi - (hi - lo) * (q + 0.5) / samples);
  return out;
}

std::vector<double> criticalIsovalues(const ContourTree& tree, const SimplifiedTree* simplified) {
  std::vector<double> out;
  auto add = [&](int node) {
    if (node != tree.outside) out.push_back(tree.nodes[node].value);
  };
  if (simplified)
    for (int node : simplified->nodes) add(node);
  else
    for (int node = 0; node < tree.outside; ++node) add(node);
  std::sort(out.begin(), out.end(), std::greater<>());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<SpectrumRow> topologySpectrum(const Volume& volume, const ContourTree& tree,
                                          std::span<const double> isovalues,
                                          const SpectrumOptions& opt) {
  if (tree.dims != volume.dims || tree.vertexLabel.size() != volume.size())
    throw std::invalid_argument(
        "spectrum: the contour tree does not belong to this volume or has no vertex labels");
  for (double iso : isovalues)
    if (!(iso >= tree.minValue && iso <= tree.maxValue))
      throw std::invalid_argument("spectrum: isovalue " + std::to_string(iso) +
                                  " is outside the data range [" + std::to_string(tree.minValue) +
                                  ", " + std::to_string(tree.maxValue) + "]");
  std::vector<SpectrumRow> rows(isovalues.size());
  if (isovalues.empty()) return rows;

  SpectrumSetup S;
  const PaddedGrid g(volume, float(tree.nodes[tree.outside].value));
  S.grid = &g;
  S.tree = &tree;
  S.levels.assign(isovalues.begin(), isovalues.end());
  std::sort(S.levels.begin(), S.levels.end(), std::greater<>());
  S.levels.erase(std::unique(S.levels.begin(), S.levels.end()), S.levels.end());
  const int J = int(S.levels.size());
  S.centre = 0.5 * (tree.minValue + tree.maxValue);
  S.halfRange = tree.maxValue > tree.minValue ? 0.5 * (tree.maxValue - tree.minValue) : 1.0;
  S.origin = volume.toWorld(Vec3{0.5 * (volume.dims[0] - 1), 0.5 * (volume.dims[1] - 1),
                                 0.5 * (volume.dims[2] - 1)});
  const int A = int(tree.arcs.size());

  // Counts by a sweep down the nodes (sorted by decreasing value).
  std::vector<int> components(J), solids(J), voids(J), genus(J);
  {
    int nodesAbove = 0, upperPassed = 0, lowerPassed = 0, genusSum = 0;
    int node = 0;
    for (int j = 0; j < J; ++j) {
      for (; node < tree.outside && tree.nodes[node].value >= S.levels[j]; ++node) {
        ++nodesAbove;
        for (int a : tree.arcsAt(node)) {
          if (tree.arcs[a].upper == node) {
            ++upperPassed;
            genusSum += tree.arcs[a].genus();
          } else {
            ++lowerPassed;
            genusSum -= tree.arcs[a].genus();
          }
        }
      }
      components[j] = upperPassed - lowerPassed;
      genus[j] = genusSum;
      solids[j] = nodesAbove - lowerPassed;
      voids[j] = (int(tree.nodes.size()) - nodesAbove) - (A - upperPassed) - 1;
    }
  }

  // Per-arc slots for the largest-component columns: arc a crosses levels [first, last].
  S.perArc = opt.largestComponent;
  std::int64_t slotCount = 0;
  if (S.perArc) {
    S.slotStart.assign(A, -1);
    S.firstLevel.assign(A, 0);
    S.lastLevel.assign(A, -1);
    std::int64_t total = 0;
    for (int a = 0; a < A; ++a) {
      const int first = binOf(S.levels, tree.upperValue(a));
      int last = J - 1;
      if (tree.arcs[a].lower != tree.outside) last = binOf(S.levels, tree.lowerValue(a)) - 1;
      // binOf gives the first level <= value; levels strictly above the lower value end before.
      if (first > last) continue;
      S.slotStart[a] = total;
      S.firstLevel[a] = first;
      S.lastLevel[a] = last;
      total += last - first + 1;
    }
    slotCount = total;
    if (std::size_t(total) > opt.maxArcSlots)
      throw std::invalid_argument(
          "spectrum: the largest-component columns need " + std::to_string(total) +
          " (arc, isovalue) accumulators, more than the limit of " +
          std::to_string(opt.maxArcSlots) + "; use fewer isovalues or a simplified tree");
  }
  report(opt.progress, "spectrum", 0.1);

  // One pass over the tetrahedra, the two halves of the grid in parallel (fixed split: the
  // floating-point sums do not depend on the number of threads).
  auto makeTargets = [&] {
    Targets tg;
    tg.bins.resize(J);
    if (S.perArc) {
      tg.nodes.resize(tree.nodes.size());
      tg.arcs.resize(A);
      tg.slots.resize(std::size_t(slotCount));
    }
    return tg;
  };
  Targets lo = makeTargets(), hi = makeTargets();
  const int cubesZ = g.nz - 1, mid = cubesZ / 2;
  tbb::parallel_invoke([&] { accumulate(S, 0, mid, lo); }, [&] { accumulate(S, mid, cubesZ, hi); });
  for (int j = 0; j < J; ++j) lo.bins[j] += hi.bins[j];
  if (S.perArc) {
    for (std::size_t q = 0; q < lo.nodes.size(); ++q) lo.nodes[q] += hi.nodes[q];
    for (int a = 0; a < A; ++a) lo.arcs[a] += hi.arcs[a];
    for (std::size_t q = 0; q < lo.slots.size(); ++q) lo.slots[q] += hi.slots[q];
  }
  report(opt.progress, "spectrum", 0.8);

  std::vector<SpectrumRow> sorted(J);
  {
    Poly prefix;
    for (int j = 0; j < J; ++j) {
      prefix += lo.bins[j];
      const double s = (S.levels[j] - S.centre) / S.halfRange;
      SpectrumRow& r = sorted[j];
      r.isovalue = S.levels[j];
      r.components = components[j];
      r.solids = solids[j];
      r.voids = voids[j];
      r.genus = genus[j];
      r.area = prefix.area(s);
      r.volume = prefix.volume(s);
    }
  }

  if (S.perArc) {
    // Each arc's polynomial just below its upper node, from its side away from Outside (leaves
    // first): Σ_down top = Σ_up bottom + node's own, bottom = top + the arc's vertices.
    const int N = int(tree.nodes.size());
    std::vector<int> parentArc(N, -1), order{tree.outside};
    std::vector<char> seen(N, 0);
    seen[tree.outside] = 1;
    for (std::size_t q = 0; q < order.size(); ++q)
      for (int a : tree.arcsAt(order[q])) {
        const int y = tree.arcs[a].upper == order[q] ? tree.arcs[a].lower : tree.arcs[a].upper;
        if (seen[y]) continue;
        seen[y] = 1;
        parentArc[y] = a;
        order.push_back(y);
      }
    std::vector<Poly> top(A), bottom(A);
    for (int q = N - 1; q >= 1; --q) {
      const int x = order[q], p = parentArc[x];
      Poly sumTop, sumBottom;
      for (int a : tree.arcsAt(x)) {
        if (a == p) continue;
        if (tree.arcs[a].upper == x) sumTop += top[a];
        else sumBottom += bottom[a];
      }
      if (tree.arcs[p].upper == x) {
        top[p] = sumBottom + lo.nodes[x] - sumTop;
        bottom[p] = top[p] + lo.arcs[p];
      } else {
        bottom[p] = sumTop - lo.nodes[x] - sumBottom;
        top[p] = bottom[p] - lo.arcs[p];
      }
    }
    std::vector<double> bestVolume(J, -1.0);
    for (int a = 0; a < A; ++a) {
      if (S.slotStart[a] < 0) continue;
      Poly acc = top[a];
      for (int j = S.firstLevel[a]; j <= S.lastLevel[a]; ++j) {
        acc += lo.slots[S.slotStart[a] + (j - S.firstLevel[a])];
        const double s = (S.levels[j] - S.centre) / S.halfRange;
        const double enclosed = std::abs(acc.volume(s));
        if (enclosed > bestVolume[j]) {
          bestVolume[j] = enclosed;
          SpectrumRow& r = sorted[j];
          r.largestArc = a;
          r.largestGenus = tree.arcs[a].genus();
          r.largestArea = acc.area(s);
          r.largestVolume = enclosed;
        }
      }
    }
  }
  report(opt.progress, "spectrum", 1.0);

  for (std::size_t q = 0; q < isovalues.size(); ++q) {
    const int j = int(std::lower_bound(S.levels.begin(), S.levels.end(), isovalues[q],
                                       std::greater<>()) -
                      S.levels.begin());
    rows[q] = sorted[j];
  }
  return rows;
}

}  // namespace isocurate
