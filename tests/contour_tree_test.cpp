// The contour tree against analytic fields and against a brute-force level-set computation
// (tests/level_set_oracle.hpp: no sort, no trees) on hand-made and random fields.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <filesystem>
#include <cmath>
#include <functional>
#include <random>
#include <set>

#include "level_set_oracle.hpp"
#include "topology/detail_contour_tree.hpp"
#include "topology/detail_grid.hpp"
#include "topology/topology.hpp"

using namespace isocurate;

namespace {

Volume sampled(std::array<int, 3> dims, const std::function<double(Vec3)>& f, double h = 1.0) {
  Volume v = makeVolume(dims, {h, h, h});
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) v.at(i, j, k) = float(f(v.position(i, j, k)));
  return v;
}

double gauss(Vec3 p, Vec3 c, double s) { return std::exp(-squaredNorm(p - c) / (2 * s * s)); }

// Gaussian bumps of growing weight at random centres in [lo, hi)³ plus a spherical shell: a
// field with joins, splits and a cavity.
struct BumpsAndShell {
  unsigned seed;
  int bumps;
  double lo, hi, sigma;
  Vec3 shellCentre;
  double shellRadius, shellWeight;
};
Volume sampled(std::array<int, 3> dims, const BumpsAndShell& f) {
  std::mt19937 rng(f.seed);
  std::uniform_real_distribution<double> u(f.lo, f.hi);
  std::vector<Vec3> centres;
  for (int q = 0; q < f.bumps; ++q) centres.push_back({u(rng), u(rng), u(rng)});
  return sampled(dims, [&](Vec3 p) {
    double v = 0;
    for (std::size_t q = 0; q < centres.size(); ++q) v += (1 + 0.1 * q) * gauss(p, centres[q], f.sigma);
    return v + f.shellWeight * std::exp(-std::pow(norm(p - f.shellCentre) - f.shellRadius, 2) / 2.0);
  });
}

Volume paddedLikeTree(const Volume& v) {
  const ValueStats s = computeStats(v);
  return padVolume(v, detail::defaultPadValue(s.min, s.max));
}

std::vector<int> crossingEulers(const ContourTree& t, double iso) {
  std::vector<int> e;
  for (int a : t.arcsCrossing(iso)) e.push_back(t.arcs[a].euler);
  std::sort(e.begin(), e.end());
  return e;
}

// Structural invariants every tree must satisfy.
void expectWellFormed(const ContourTree& t, const Volume& v) {
  ASSERT_EQ(t.arcs.size() + 1, t.nodes.size());
  ASSERT_EQ(t.outside, int(t.nodes.size()) - 1);
  EXPECT_EQ(t.nodes[t.outside].kind, NodeKind::Outside);
  EXPECT_EQ(t.nodes[t.outside].upDegree, 1);  // one contour below the data minimum: the box
  std::int64_t carried = 0;
  for (const auto& a : t.arcs) {
    EXPECT_LT(a.upper, a.lower);  // nodes are sorted by decreasing (value, vertex)
    EXPECT_GE(t.nodes[a.upper].value, t.nodes[a.lower].value);
    EXPECT_LE(a.euler, 2);
    EXPECT_EQ(a.euler % 2, 0);
    carried += a.vertices;
  }
  // Every sample is a node or inside exactly one arc.
  EXPECT_EQ(carried + std::int64_t(t.nodes.size()) - 1, std::int64_t(v.size()));
  for (int q = 0; q + 1 < int(t.nodes.size()); ++q) {
    const auto& n = t.nodes[q];
    EXPECT_EQ(double(v.values[n.vertex]), n.value);
    if (q > 0) {
      const auto& p = t.nodes[q - 1];
      EXPECT_TRUE(p.value > n.value || (p.value == n.value && p.vertex > n.vertex));
    }
  }
  // enclosesUpper: the contour bounds the side of the tree away from Outside (rooted by BFS).
  {
    std::vector<int> parentArc(t.nodes.size(), -2), queue{t.outside};
    parentArc[t.outside] = -1;
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (int a : t.arcsAt(queue[q])) {
        const int y = t.arcs[a].upper == queue[q] ? t.arcs[a].lower : t.arcs[a].upper;
        if (parentArc[y] != -2) continue;
        parentArc[y] = a;
        queue.push_back(y);
      }
    ASSERT_EQ(queue.size(), t.nodes.size());
    for (std::size_t a = 0; a < t.arcs.size(); ++a)
      EXPECT_EQ(t.arcs[a].enclosesUpper, parentArc[t.arcs[a].upper] == int(a));
  }
  if (!t.vertexLabel.empty()) {
    std::vector<std::int64_t> count(t.arcs.size(), 0);
    for (std::size_t q = 0; q < v.size(); ++q) {
      const std::uint32_t l = t.vertexLabel[q];
      if (l & ContourTree::kNodeLabel) {
        EXPECT_EQ(t.nodes[l & ~ContourTree::kNodeLabel].vertex, std::int64_t(q));
      } else {
        ASSERT_LT(l, t.arcs.size());
        ++count[l];
        // A regular vertex's value lies within its arc's range.
        EXPECT_LE(double(v.values[q]), t.upperValue(int(l)));
        if (t.arcs[l].lower != t.outside) {
          EXPECT_GE(double(v.values[q]), t.lowerValue(int(l)));
        }
      }
    }
    for (std::size_t a = 0; a < t.arcs.size(); ++a) EXPECT_EQ(count[a], t.arcs[a].vertices);
  }
}

// The tree's topology of the level set equals the brute-force one.
void expectMatchesOracle(const ContourTree& t, const Volume& padded, double iso) {
  const oracle::LevelSet ls = oracle::levelSet(padded, iso);
  const LevelSetTopology top = levelSetTopology(t, iso);
  EXPECT_EQ(top.components, ls.contours) << "iso " << iso;
  EXPECT_EQ(top.solids, ls.solids) << "iso " << iso;
  EXPECT_EQ(top.voids, ls.voids()) << "iso " << iso;
  EXPECT_EQ(top.genus, ls.genus()) << "iso " << iso;
  EXPECT_EQ(crossingEulers(t, iso), ls.euler) << "iso " << iso;
  // Each solid component has one outer contour; every other contour bounds a cavity.
  int outer = 0, cavity = 0;
  for (int a : t.arcsCrossing(iso)) (t.arcs[a].enclosesUpper ? outer : cavity)++;
  EXPECT_EQ(outer, ls.solids) << "iso " << iso;
  EXPECT_EQ(cavity, ls.voids()) << "iso " << iso;
}

}  // namespace

TEST(FreudenthalLink, IsATriangulatedSphere) {
  const auto& L = detail::kLink;
  // 14 vertices, 36 edges, 24 triangles: χ = 2; every edge in exactly two triangles.
  std::set<std::pair<int, int>> edges;
  for (const auto& e : L.edges) {
    EXPECT_GE(e[0], 0);
    EXPECT_LT(e[0], e[1]);
    edges.insert({e[0], e[1]});
  }
  EXPECT_EQ(edges.size(), 36u);
  for (const auto& e : L.edges) {
    int uses = 0;
    for (const auto& f : L.triangles) {
      int hit = 0;
      for (int x : f) hit += (x == e[0]) + (x == e[1]);
      uses += hit == 2;
    }
    EXPECT_EQ(uses, 2);
  }
  const auto& chi = detail::linkEulerTable();
  EXPECT_EQ(chi[(1 << 14) - 1], 2);
  EXPECT_EQ(chi[0], 0);
  // Complementary full subcomplexes of a 2-sphere have Euler characteristics summing to 2
  // (Alexander duality): the upper and lower links of any vertex.
  for (unsigned m = 0; m < (1u << 14); ++m) ASSERT_EQ(chi[m] + chi[~m & ((1u << 14) - 1)], 2) << m;
  // A single neighbour or a half-space is a disk.
  for (int s = 0; s < 14; ++s) EXPECT_EQ(chi[1u << s], 1);
}

TEST(ContourTree, SingleBumpIsOneArc) {
  const Volume v = sampled({13, 11, 12}, [](Vec3 p) { return gauss(p, {6.3, 5.1, 5.7}, 2.5); });
  const ContourTree t = computeContourTree(v);
  expectWellFormed(t, v);
  ASSERT_EQ(t.nodes.size(), 2u);
  EXPECT_EQ(t.nodes[0].kind, NodeKind::Maximum);
  EXPECT_EQ(t.grid(0), (std::array<int, 3>{6, 5, 6}));
  EXPECT_EQ(t.arcs[0].genus(), 0);
  EXPECT_TRUE(t.arcs[0].enclosesUpper);
  EXPECT_EQ(t.arcs[0].vertices, std::int64_t(v.size()) - 1);
}

TEST(ContourTree, TwoBumpsJoinAtTheirSaddle) {
  // Two Gaussians of different heights: two maxima joined at the saddle on the segment between.
  const Vec3 a{5.2, 6.1, 6.3}, b{14.7, 6.4, 5.8};
  auto f = [&](Vec3 p) { return gauss(p, a, 2.2) + 0.8 * gauss(p, b, 2.2); };
  const Volume v = sampled({21, 13, 13}, f);
  const ContourTree t = computeContourTree(v);
  expectWellFormed(t, v);
  ASSERT_EQ(t.nodes.size(), 4u);
  EXPECT_EQ(t.nodes[0].kind, NodeKind::Maximum);
  EXPECT_EQ(t.nodes[1].kind, NodeKind::Maximum);
  EXPECT_EQ(t.nodes[2].kind, NodeKind::Join);
  EXPECT_EQ(t.grid(0), (std::array<int, 3>{5, 6, 6}));
  EXPECT_EQ(t.grid(1), (std::array<int, 3>{15, 6, 6}));
  // The saddle lies between the bumps, near the minimum of f along the segment.
  double best = INFINITY, xs = 0;
  for (double s = 0; s <= 1; s += 1e-4) {
    const double val = f(a + (b - a) * s);
    if (val < best) best = val, xs = (a + (b - a) * s).x;
  }
  EXPECT_NEAR(t.position(2).x, xs, 1.01);
  EXPECT_NEAR(t.nodes[2].value, best, 0.02 * best);
  const double mid = 0.5 * (t.nodes[2].value + t.nodes[1].value);
  EXPECT_EQ(t.arcsCrossing(mid).size(), 2u);
  EXPECT_EQ(t.arcsCrossing(0.5 * t.nodes[2].value).size(), 1u);
}

TEST(ContourTree, HollowBallHasACavity) {
  // A thick spherical shell: at mid level the solid has one cavity, two contours.
  const Vec3 c{10.3, 10.1, 9.8};
  const Volume v = sampled({21, 21, 21}, [&](Vec3 p) {
    const double r = norm(p - c);
    return 3.0 - std::abs(r - 6.0) + 0.01 * p.x;
  });
  const ContourTree t = computeContourTree(v);
  expectWellFormed(t, v);
  const double iso = 1.5;
  const LevelSetTopology top = levelSetTopology(t, iso);
  EXPECT_EQ(top.components, 2);
  EXPECT_EQ(top.solids, 1);
  EXPECT_EQ(top.voids, 1);
  EXPECT_EQ(top.genus, 0);
  int cavities = 0;
  for (int a : t.arcsCrossing(iso)) cavities += !t.arcs[a].enclosesUpper;
  EXPECT_EQ(cavities, 1);
  expectMatchesOracle(t, paddedLikeTree(v), iso);
}

TEST(ContourTree, TorusCarriesGenusOne) {
  // Solid torus (tube radius 2.5 around a circle of radius 6), tilted so the ridge is not flat.
  const Vec3 c{10.2, 10.4, 6.1};
  const Volume v = sampled({21, 21, 13}, [&](Vec3 p) {
    const Vec3 d = p - c;
    const double rho = std::hypot(d.x, d.y) - 6.0;
    return 2.5 - std::hypot(rho, d.z) + 0.02 * d.x;
  });
  const ContourTree t = computeContourTree(v);
  expectWellFormed(t, v);
  const LevelSetTopology top = levelSetTopology(t, 0.0);
  EXPECT_EQ(top.components, 1);
  EXPECT_EQ(top.genus, 1);
  EXPECT_EQ(top.voids, 0);
  bool hasGenusNode = false;
  for (const auto& n : t.nodes) hasGenusNode |= n.kind == NodeKind::Genus;
  EXPECT_TRUE(hasGenusNode);
  expectMatchesOracle(t, paddedLikeTree(v), 0.0);
  // Deep enough the hole fills: a ball again.
  EXPECT_EQ(levelSetTopology(t, -5.5).genus, 0);
}

TEST(ContourTree, RandomFieldsMatchBruteForceAtRandomIsovalues) {
  // Both merges against the oracle: on random fields C' is dense and Auto merges every sample.
  for (const ContourTreeMerge merge : {ContourTreeMerge::AllSamples, ContourTreeMerge::CriticalSamples}) {
  std::mt19937 rng(11);
  ContourTreeOptions opt;
  opt.merge = merge;
  for (int trial = 0; trial < 4; ++trial) {
    const std::array<int, 3> dims{7 + trial, 8, 6 + 2 * trial};
    Volume v = makeVolume(dims, {1, 1, 1});
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (float& x : v.values) x = u(rng);
    const ContourTree t = computeContourTree(v, opt);
    expectWellFormed(t, v);
    const Volume padded = paddedLikeTree(v);
    std::uniform_real_distribution<double> iso(-1.0, 1.0);
    for (int q = 0; q < 60; ++q) expectMatchesOracle(t, padded, iso(rng));
    // Exactly at node values (the level includes the node).
    for (int q = 0; q < 10 && q < t.outside; ++q) expectMatchesOracle(t, padded, t.nodes[q].value);
  }
  }
}

// The merge on C' with the PL-regular samples labelled by search, and the merge over every
// sample: two computations of the same tree, which must agree in every node, arc, count, Euler
// characteristic and label. Fields: smooth bumps and a shell (sparse C'), integer noise with
// heavy ties (simulation of simplicity everywhere), a torus, and a real cryo-EM map.
void expectSameTree(const Volume& v, bool genusNodes) {
  ContourTreeOptions all, critical;
  all.merge = ContourTreeMerge::AllSamples;
  critical.merge = ContourTreeMerge::CriticalSamples;
  all.genusNodes = critical.genusNodes = genusNodes;
  const ContourTree a = computeContourTree(v, all), c = computeContourTree(v, critical);
  ASSERT_EQ(a.nodes.size(), c.nodes.size());
  ASSERT_EQ(a.arcs.size(), c.arcs.size());
  for (std::size_t q = 0; q < a.nodes.size(); ++q) {
    EXPECT_EQ(a.nodes[q].vertex, c.nodes[q].vertex);
    EXPECT_EQ(a.nodes[q].kind, c.nodes[q].kind);
  }
  std::size_t differentArcs = 0, differentLabels = 0;
  for (std::size_t q = 0; q < a.arcs.size(); ++q) {
    const ContourTreeArc &x = a.arcs[q], &y = c.arcs[q];
    differentArcs += x.upper != y.upper || x.lower != y.lower || x.vertices != y.vertices || x.euler != y.euler ||
                     x.enclosesUpper != y.enclosesUpper;
  }
  ASSERT_EQ(a.vertexLabel.size(), c.vertexLabel.size());
  for (std::size_t q = 0; q < a.vertexLabel.size(); ++q) differentLabels += a.vertexLabel[q] != c.vertexLabel[q];
  EXPECT_EQ(differentArcs, 0u);
  EXPECT_EQ(differentLabels, 0u);
  EXPECT_EQ(a.adjacency, c.adjacency);
}

TEST(ContourTree, MergeOnCriticalSamplesEqualsMergeOnAll) {
  const Volume bumps = sampled({33, 31, 32}, BumpsAndShell{5, 10, 4.0, 28.0, 2.5, {16.3, 15.2, 16.1}, 8.0, 1.2});
  std::mt19937 rng(5);
  Volume noise = makeVolume({23, 19, 17}, {1, 1, 1});
  std::uniform_int_distribution<int> d(0, 12);
  for (float& x : noise.values) x = float(d(rng));
  const Volume torus = sampled({40, 40, 24}, [](Vec3 p) {
    const double q = std::hypot(p[0] - 19.5, p[1] - 19.7) - 11.0;
    return -std::hypot(q, p[2] - 11.6);
  });
  for (const bool genusNodes : {true, false}) {
    SCOPED_TRACE(genusNodes ? "with Genus nodes" : "without Genus nodes");
    expectSameTree(bumps, genusNodes);
    expectSameTree(noise, genusNodes);
    expectSameTree(torus, genusNodes);
    expectSameTree(readMap(std::filesystem::path(ISOCURATE_DATA_DIR) / "emd_1832.map"), genusNodes);
  }
}

TEST(ContourTree, UpperMasksGiveThePlainSweepsJoinTree) {
  // The upper-neighbour masks (one key comparison per neighbour, in the sort's key pass) against the
  // sweep that learns its swept neighbours from their slots: the same order and the same join tree
  // by rank, on integer noise (ties broken by index) and on a field whose rows end inside the data.
  std::mt19937 rng(11);
  Volume noise = makeVolume({23, 19, 17}, {1, 1, 1});
  std::uniform_int_distribution<int> d(0, 6);
  for (float& x : noise.values) x = float(d(rng));
  const Volume bumps = sampled({17, 13, 11}, BumpsAndShell{3, 6, 2.0, 14.0, 1.8, {8.3, 6.2, 5.1}, 4.0, 1.1});
  for (const Volume* v : {static_cast<const Volume*>(&noise), &bumps}) {
    const ValueStats st = computeStats(*v);
    const detail::PaddedGrid g(*v, detail::defaultPadValue(st.min, st.max));
    std::vector<std::uint32_t> order[2], parent[2];
    std::vector<std::uint8_t> degree[2];
    for (const bool masked : {false, true}) {
      const detail::VertexOrder ord = detail::sortVertices(g, masked);
      ASSERT_EQ(bool(ord.upper), masked);
      auto slots = detail::makeBuffer<detail::RankSlot>(g.n);
      auto up = detail::makeBuffer<std::uint32_t>(g.n);
      auto deg = detail::makeBuffer<std::uint8_t>(g.n);
      detail::floorJoinSweep(g, ord, slots.get(), up.get(), deg.get());
      order[masked].assign(ord.order.get(), ord.order.get() + g.n);
      parent[masked].assign(up.get(), up.get() + g.n);
      degree[masked].assign(deg.get(), deg.get() + g.n);
    }
    EXPECT_EQ(order[0], order[1]);
    EXPECT_EQ(parent[0], parent[1]);
    EXPECT_EQ(degree[0], degree[1]);
  }
}

TEST(ContourTree, LargerFieldWithBumpsAndShells) {
  // Big enough that the merge reaches nodes from the padding side too.
  const Volume v = sampled({37, 35, 36}, BumpsAndShell{21, 12, 4.0, 32.0, 2.0, {18.2, 17.1, 17.9}, 9.0, 1.5});
  const ContourTree t = computeContourTree(v);
  expectWellFormed(t, v);
  const Volume padded = paddedLikeTree(v);
  for (double iso : {0.05, 0.2, 0.5, 0.8, 1.2}) expectMatchesOracle(t, padded, iso);
}

TEST(ContourTree, DominantBumpWithSmallSideBump) {
  // One wide bump filling the box and a small one low on its flank: the arc of the wide bump is
  // so long that the merge reaches the join from the padding side first (the Outside side of a
  // node must then be carried through it).
  const Volume v = sampled({41, 41, 41}, [](Vec3 p) {
    return gauss(p, {20.3, 20.1, 19.8}, 12.0) + 0.3 * gauss(p, {6.2, 5.9, 6.1}, 1.5);
  });
  const ContourTree t = computeContourTree(v);
  expectWellFormed(t, v);  // includes enclosesUpper against a BFS from Outside
  EXPECT_EQ(t.nodes[0].kind, NodeKind::Maximum);
  EXPECT_EQ(t.nodes[1].kind, NodeKind::Maximum);
  // (The sampled join of the small bump is not clean: a handle and a tiny cavity appear and
  // vanish below it, real features of the PL interpolant at this resolution.)
  const Volume padded = paddedLikeTree(v);
  for (int q = 0; q < t.outside; ++q) expectMatchesOracle(t, padded, t.nodes[q].value);
  expectMatchesOracle(t, padded, 0.1);
}

TEST(ContourTree, RampWithCavityNearTheLowFace) {
  // A tilted ramp (one arc from its top corner holds almost every sample) with a dimple near the
  // low face that becomes a cavity: the merge peels the padding and the short bottom arc before
  // the ramp's arc, so the split node is reached from the Outside side.
  const Volume v = sampled({41, 41, 41}, [](Vec3 p) {
    return p.x + 0.013 * p.y + 0.007 * p.z - 3.0 * gauss(p, {4.2, 20.3, 19.7}, 1.6);
  });
  const ContourTree t = computeContourTree(v);
  expectWellFormed(t, v);
  int splits = 0, minima = 0;
  for (const auto& n : t.nodes) {
    splits += n.kind == NodeKind::Split;
    minima += n.kind == NodeKind::Minimum;
  }
  EXPECT_EQ(splits, 1);
  EXPECT_EQ(minima, 1);
  const Volume padded = paddedLikeTree(v);
  for (int q = 0; q < t.outside; ++q) expectMatchesOracle(t, padded, t.nodes[q].value);
}

TEST(ContourTree, PlateausFollowSimulationOfSimplicity) {
  // Integer values 0..3: large plateaus; every tie is broken by index. At isovalues equal to a
  // value every sample equal to it is inside, as effectiveIsovalue assumes.
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> u(0, 3);
  Volume v = makeVolume({9, 7, 8}, {1, 1, 1});
  for (float& x : v.values) x = float(u(rng));
  const ContourTree t = computeContourTree(v);
  expectWellFormed(t, v);
  const Volume padded = paddedLikeTree(v);
  for (double iso : {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0}) expectMatchesOracle(t, padded, iso);
  // Smooth but quantized: a bump rounded to 8 levels.
  Volume q = sampled({15, 14, 13}, [](Vec3 p) {
    return std::round(8 * (gauss(p, {7.1, 6.6, 6.2}, 3.0) + 0.6 * gauss(p, {3, 3, 3}, 1.5)));
  });
  const ContourTree tq = computeContourTree(q);
  expectWellFormed(tq, q);
  const Volume pq = paddedLikeTree(q);
  for (int level = 0; level <= 9; ++level) expectMatchesOracle(tq, pq, level);
}

TEST(ContourTree, ObliqueAxesAndNegativeValues) {
  Volume v = makeVolume({6, 7, 5}, {1, 1, 1}, {-3, 2, 1});
  v.axes = Mat3{{Vec3{1.1, 0, 0}, Vec3{-0.55, 0.95, 0}, Vec3{0, 0, 0.9}}};
  std::mt19937 rng(2);
  std::normal_distribution<float> nd(-5.0f, 2.0f);
  for (float& x : v.values) x = nd(rng);
  v.values[3] = -0.0f;
  v.values[4] = 0.0f;
  const ContourTree t = computeContourTree(v);
  expectWellFormed(t, v);
  const Volume padded = paddedLikeTree(v);
  for (int q = 0; q < 30; ++q) expectMatchesOracle(t, padded, -9.0 + 0.3 * q);
  expectMatchesOracle(t, padded, 0.0);
  EXPECT_EQ(t.position(0), v.position(t.grid(0)[0], t.grid(0)[1], t.grid(0)[2]));
}

TEST(ContourTree, DegenerateInputs) {
  // One voxel: a maximum and the outside.
  const Volume one = makeVolume({1, 1, 1}, {1, 1, 1}, {}, 2.5f);
  const ContourTree t1 = computeContourTree(one);
  expectWellFormed(t1, one);
  ASSERT_EQ(t1.nodes.size(), 2u);
  EXPECT_EQ(t1.nodes[0].value, 2.5);
  EXPECT_EQ(levelSetTopology(t1, 2.5).components, 1);
  EXPECT_EQ(levelSetTopology(t1, 2.6).components, 0);
  // Constant volume: simulation of simplicity makes it one growing contour.
  const Volume flat = makeVolume({5, 4, 3}, {1, 1, 1}, {}, 1.0f);
  const ContourTree tf = computeContourTree(flat);
  expectWellFormed(tf, flat);
  EXPECT_EQ(tf.nodes.size(), 2u);
  // Thin slabs (one sample thick) are fine too.
  Volume slab = makeVolume({9, 1, 7}, {1, 1, 1});
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (float& x : slab.values) x = u(rng);
  const ContourTree ts = computeContourTree(slab);
  expectWellFormed(ts, slab);
  const Volume ps = paddedLikeTree(slab);
  for (int q = 1; q < 20; ++q) expectMatchesOracle(ts, ps, q / 20.0);
  // Non-finite samples and empty volumes are refused with a message.
  Volume bad = makeVolume({3, 3, 3}, {1, 1, 1});
  bad.values[13] = NAN;
  EXPECT_THROW(computeContourTree(bad), std::invalid_argument);
  bad.values[13] = INFINITY;
  EXPECT_THROW(computeContourTree(bad), std::invalid_argument);
  Volume empty;
  EXPECT_THROW(computeContourTree(empty), std::invalid_argument);
}
