// Simplification by persistence and by volume, and the branch decomposition, against analytic
// fields and against 0-dimensional persistence computed independently (elder rule, union-find on
// the Freudenthal graph of the padded grid, no contour tree).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>
#include <set>

#include "level_set_oracle.hpp"
#include "topology/detail_grid.hpp"
#include "topology/topology.hpp"

using namespace isocurate;

namespace {

Volume sampled(std::array<int, 3> dims, const std::function<double(Vec3)>& f) {
  Volume v = makeVolume(dims, {1, 1, 1});
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) v.at(i, j, k) = float(f(v.position(i, j, k)));
  return v;
}

double gauss(Vec3 p, Vec3 c, double s) { return std::exp(-squaredNorm(p - c) / (2 * s * s)); }

// Elder-rule pairs (extremum vertex, saddle vertex) of the superlevel (up = true) or sublevel
// sweep, vertices as Volume indices; the padding is one vertex below everything.
std::set<std::pair<std::int64_t, std::int64_t>> elderPairs(const Volume& v, bool up) {
  const Volume p = padVolume(v, -1e30f);
  const std::size_t n = p.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  // Simulation of simplicity: (value, index); padded index order equals volume index order.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return p.values[a] != p.values[b] ? p.values[a] < p.values[b] : a < b;
  });
  if (up) std::reverse(order.begin(), order.end());
  std::vector<std::size_t> rank(n);
  for (std::size_t r = 0; r < n; ++r) rank[order[r]] = r;
  oracle::UnionFind uf(n);
  std::vector<std::size_t> birth(n);  // per root: the extremum that started the component
  std::iota(birth.begin(), birth.end(), 0);
  auto toVolume = [&](std::size_t q) -> std::int64_t {
    const int nx = p.dims[0], ny = p.dims[1];
    const int i = int(q % nx), j = int(q / nx % ny), k = int(q / (std::size_t(nx) * ny));
    if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == p.dims[2] - 1) return -1;
    return std::int64_t(v.index(i - 1, j - 1, k - 1));
  };
  std::set<std::pair<std::int64_t, std::int64_t>> pairs;
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t x = order[r];
    const int nx = p.dims[0], ny = p.dims[1];
    const int i = int(x % nx), j = int(x / nx % ny), k = int(x / (std::size_t(nx) * ny));
    for (const auto& d : kFreudenthalNeighbours) {
      const int a = i + d[0], b = j + d[1], c = k + d[2];
      if (a < 0 || b < 0 || c < 0 || a >= nx || b >= ny || c >= p.dims[2]) continue;
      const std::size_t y = p.index(a, b, c);
      if (rank[y] >= r) continue;
      const auto rx = uf.find(std::int64_t(x)), ry = uf.find(std::int64_t(y));
      if (rx == ry) continue;
      if (rx == std::int64_t(x) && birth[rx] == x) {  // x joins its first component
        uf.p[rx] = ry;
        continue;
      }
      // Two components meet at x: the younger one (later extremum) dies.
      const std::size_t bx = birth[rx], by = birth[ry];
      const bool xYounger = rank[bx] > rank[by];
      const auto dead = xYounger ? rx : ry, live = xYounger ? ry : rx;
      const std::int64_t e = toVolume(birth[dead]), s = toVolume(x);
      if (e >= 0 && s >= 0) pairs.insert({e, s});
      uf.p[dead] = live;
    }
  }
  return pairs;
}

}  // namespace

TEST(Simplify, PersistencePrunesTheSmallBumpOnly) {
  // Two big bumps and a small one (height 0.05) off the line between them.
  const Volume v = sampled({30, 16, 16}, [](Vec3 p) {
    return gauss(p, {7.2, 8.1, 7.9}, 2.5) + 0.9 * gauss(p, {21.6, 7.7, 8.3}, 2.5) +
           0.05 * gauss(p, {14.4, 3.1, 7.6}, 1.2);
  });
  const ContourTree t = computeContourTree(v);
  int maxima = 0;
  for (const auto& n : t.nodes) maxima += n.kind == NodeKind::Maximum;
  ASSERT_EQ(maxima, 3);
  SimplificationOptions opt;
  opt.minPersistence = 0.1;
  const SimplifiedTree s = simplifyContourTree(t, 1.0, opt);
  EXPECT_EQ(s.arcs.size() + 1, s.nodes.size());
  EXPECT_EQ(s.prunedBranches, 1);
  int keptMaxima = 0;
  for (int n : s.nodes) keptMaxima += t.nodes[n].kind == NodeKind::Maximum;
  EXPECT_EQ(keptMaxima, 2);
  // Each original arc lies in exactly one kept chain or is pruned; samples are all accounted for.
  std::vector<int> seen(t.arcs.size(), 0);
  std::int64_t samples = 0;
  for (std::size_t a = 0; a < s.arcs.size(); ++a) {
    samples += s.arcs[a].vertices;
    for (int c : s.arcs[a].chain) {
      ++seen[c];
      EXPECT_EQ(s.arcOf[c], int(a));
    }
  }
  for (std::size_t a = 0; a < t.arcs.size(); ++a) EXPECT_EQ(seen[a] > 0, s.arcOf[a] >= 0);
  samples += std::int64_t(s.nodes.size()) - 1;  // nodes except Outside
  EXPECT_EQ(samples, std::int64_t(v.size()));
  // Between the big bumps' saddle and the smaller big maximum: two significant contours.
  const double mid = 0.5 * (t.nodes[1].value + 0.3);
  EXPECT_EQ(s.arcsCrossing(t, mid).size(), 2u);
  // No threshold: nothing pruned.
  const SimplifiedTree none = simplifyContourTree(t, 1.0, {});
  EXPECT_EQ(none.arcs.size(), t.arcs.size() - 2 * 0 - [&] {
    int genus = 0;
    for (const auto& n : t.nodes) genus += n.kind == NodeKind::Genus;
    return genus;  // Genus nodes sit inside superarcs
  }());
}

TEST(Simplify, VolumePrunesASharpSpikeThatPersistenceKeeps) {
  Volume v = sampled({20, 20, 20}, [](Vec3 p) { return gauss(p, {9.7, 10.2, 9.9}, 4.0); });
  v.at(3, 3, 3) = 5.0f;  // one hot voxel: high persistence, one sample of volume
  const ContourTree t = computeContourTree(v);
  SimplificationOptions byPersistence;
  byPersistence.minPersistence = 0.5;
  EXPECT_EQ(simplifyContourTree(t, 2.0, byPersistence).prunedBranches, 0);
  SimplificationOptions byVolume;
  byVolume.minVolume = 4.0;  // Å³: two samples of 2 Å³
  const SimplifiedTree s = simplifyContourTree(t, 2.0, byVolume);
  EXPECT_EQ(s.prunedBranches, 1);
  ASSERT_EQ(s.arcs.size(), 1u);
  EXPECT_EQ(t.grid(s.arcs[0].upper), (std::array<int, 3>{10, 10, 10}));
  EXPECT_THROW(simplifyContourTree(t, 0.0, byVolume), std::invalid_argument);
}

TEST(BranchDecomposition, PairsExtremaLikeTheElderRule) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 5; ++trial) {
    Volume v = makeVolume({7 + trial % 2, 6, 7}, {1, 1, 1});
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (float& x : v.values) x = u(rng);
    const ContourTree t = computeContourTree(v, {.labelVertices = false, .genusNodes = false});
    const std::vector<Branch> branches = branchDecomposition(t);
    ASSERT_FALSE(branches.empty());
    EXPECT_EQ(branches[0].parent, -1);
    EXPECT_EQ(branches[0].extremum, 0);  // the global maximum
    EXPECT_EQ(branches[0].saddle, t.outside);
    EXPECT_EQ(branches[0].vertices, std::int64_t(v.size()));
    int leaves = 0;
    for (const auto& n : t.nodes) leaves += n.upDegree + n.downDegree == 1;
    EXPECT_EQ(int(branches.size()), leaves - 1);
    std::set<std::pair<std::int64_t, std::int64_t>> maxPairs, minPairs;
    for (std::size_t b = 1; b < branches.size(); ++b) {
      const Branch& br = branches[b];
      EXPECT_GE(br.parent, 0);
      EXPECT_LT(br.parent, int(b));  // parents come first (they persist longer)
      EXPECT_LE(br.persistence, branches[br.parent].persistence);
      EXPECT_NEAR(br.persistence, std::abs(t.nodes[br.extremum].value - t.nodes[br.saddle].value), 0);
      const auto pair = std::pair{t.nodes[br.extremum].vertex, t.nodes[br.saddle].vertex};
      (t.nodes[br.extremum].kind == NodeKind::Maximum ? maxPairs : minPairs).insert(pair);
    }
    EXPECT_EQ(maxPairs, elderPairs(v, true));
    EXPECT_EQ(minPairs, elderPairs(v, false));
  }
}
