// The flow complex of h_P against brute force in exact arithmetic, Morse relations, and the
// known answers of DESIGN.md §5–§7 on sampled analytic surfaces.
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>


#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "common/union_find.hpp"
#include "delaunay/delaunay.hpp"
#include "flow/detail_predicates.hpp"
#include "flow/flow.hpp"

using namespace isocurate;
using EK = CGAL::Exact_predicates_exact_constructions_kernel;

namespace {

EK::Point_3 exact(Vec3 p) { return EK::Point_3(p.x, p.y, p.z); }

/// A volume holding a field sampled from f over a box, for labels.
template <class F>
Volume sampleField(F f, Vec3 lo, Vec3 hi, double h) {
  std::array<int, 3> dims;
  for (int a = 0; a < 3; ++a) dims[a] = int(std::ceil((hi[a] - lo[a]) / h)) + 1;
  Volume v = makeVolume(dims, {h, h, h}, lo);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) v.at(i, j, k) = float(f(v.position(i, j, k)));
  return v;
}

std::vector<Vec3> randomPoints(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::vector<Vec3> p(n);
  for (auto& x : p) x = {u(rng), u(rng), u(rng)};
  return p;
}

RestrictedDelaunay triangulateRandom(int n, unsigned seed) {
  const Volume v = padVolume(sampleField([](Vec3 p) { return 5.0 - norm(p); }, {-11, -11, -11}, {11, 11, 11}, 1.0));
  return triangulateAndLabel(v, 0.0, randomPoints(n, seed));
}

void sortedTriangle(std::array<int, 3> v, std::set<std::array<int, 3>>& s) {
  std::sort(v.begin(), v.end());
  s.insert(v);

}

}  // namespace

// The semi-static filters must give exactly CGAL's answer, ties included: on grid points
// (full of co-spherical and co-circular configurations, where the exact value is 0) and on
// near-ties one ulp away from them, where the double value is dominated by rounding. Every lane
// of the four-lane tests is checked on its own (lanes of different kinds side by side, so a
// lane's fallback must use its own inputs), and a call of fewer lanes sets no bit beyond them.
TEST(FlowComplex, DiametralFiltersMatchExactPredicates) {
  const auto side = detail::Kernel().side_of_bounded_sphere_3_object();
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> grid(-3, 3);
  std::uniform_real_distribution<double> uni(-50.0, 50.0);
  std::uniform_int_distribution<int> kind(0, 2);
  auto point = [&](int k) {
    Vec3 p{double(grid(rng)), double(grid(rng)), double(grid(rng))};
    if (k == 1) p = p * 0.5 + Vec3{17.25, -3.5, 40.0};  // grid ties away from the origin
    if (k == 2) p = Vec3{uni(rng), uni(rng), uni(rng)};
    return p;
  };
  auto nudge = [&](Vec3 p) {  // one ulp in a random coordinate, sometimes
    const int c = int(rng() % 4);
    if (c < 3) p[c] = std::nextafter(p[c], rng() % 2 ? 1e300 : -1e300);
    return p;
  };
  using detail::toPoint;
  std::array<int, 4> ballInside{}, ballTies{}, sphereInside{}, sphereTies{};  // per lane
  for (int trial = 0; trial < 200000; ++trial) {
    Vec3 p[4], q[4], r[4], x[4];
    unsigned ball = 0, sphere = 0;  // the exact answers, bit per lane
    for (int k = 0; k < 4; ++k) {
      do {  // the sphere test needs a circle pqr
        const int kd = kind(rng);
        p[k] = point(kd), q[k] = point(kd), r[k] = point(kd), x[k] = point(kd);
        if (rng() % 2) x[k] = nudge(x[k]), p[k] = nudge(p[k]);
      } while (CGAL::collinear(toPoint(p[k]), toPoint(q[k]), toPoint(r[k])));
      const auto b = side(toPoint(p[k]), toPoint(q[k]), toPoint(x[k]));
      const auto s = side(toPoint(p[k]), toPoint(q[k]), toPoint(r[k]), toPoint(x[k]));
      ball |= unsigned(b == CGAL::ON_BOUNDED_SIDE) << k;
      sphere |= unsigned(s == CGAL::ON_BOUNDED_SIDE) << k;
      ballInside[k] += b == CGAL::ON_BOUNDED_SIDE, ballTies[k] += b == CGAL::ON_BOUNDARY;
      sphereInside[k] += s == CGAL::ON_BOUNDED_SIDE, sphereTies[k] += s == CGAL::ON_BOUNDARY;
      ASSERT_EQ(detail::insideDiametralBall(p[k], q[k], x[k]), bool(ball >> k & 1)) << trial;
      ASSERT_EQ(detail::insideDiametralSphere(p[k], q[k], r[k], x[k]), bool(sphere >> k & 1)) << trial;
    }
    const Vec3 *pp[4], *qq[4], *rr[4], *xx[4];
    for (int k = 0; k < 4; ++k) pp[k] = &p[k], qq[k] = &q[k], rr[k] = &r[k], xx[k] = &x[k];
    for (int lanes = 1; lanes <= 4; ++lanes) {
      const unsigned mask = (1u << lanes) - 1;
      ASSERT_EQ(detail::insideDiametralBalls(pp, qq, xx, lanes), ball & mask) << trial << " " << lanes;
      ASSERT_EQ(detail::insideDiametralSpheres(pp, qq, rr, xx, lanes), sphere & mask) << trial << " " << lanes;
    }
  }
  // The inputs exercised both answers and the ties in every lane.
  for (int k = 0; k < 4; ++k) {
    EXPECT_GT(ballInside[k], 1000) << k;
    EXPECT_GT(ballTies[k], 1000) << k;
    EXPECT_GT(sphereInside[k], 1000) << k;
    EXPECT_GT(sphereTies[k], 1000) << k;
  }
}

TEST(FlowComplex, CriticalPointsMatchExactBruteForce) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const RestrictedDelaunay rd = triangulateRandom(400, seed);
    const Tetrahedralization& t = rd.del;
    FlowOptions raw;
    raw.cutAtSurface = false;
    const FlowComplex fc = computeFlow(rd, raw);

    // Maxima: Voronoi vertices inside their dual tetrahedra (paper §2.3), exactly.
    std::set<int> bruteMax, flowMax;
    for (int c = 0; c < t.cellCount(); ++c) {
      if (t.isInfinite(c)) continue;
      const auto& v = t.cells[c];
      const EK::Tetrahedron_3 tet(exact(t.points[v[0]]), exact(t.points[v[1]]), exact(t.points[v[2]]),
                                  exact(t.points[v[3]]));
      const EK::Point_3 cc = CGAL::circumcenter(tet[0], tet[1], tet[2], tet[3]);
      if (tet.has_on_bounded_side(cc)) bruteMax.insert(c);
    }
    for (const Maximum& m : fc.maxima)
      if (!m.atInfinity) flowMax.insert(m.cell);
    EXPECT_EQ(bruteMax, flowMax) << "seed " << seed;

    // Index-2 saddles: Voronoi edges crossing their dual triangles, exactly.
    std::set<std::array<int, 3>> bruteSaddle, flowSaddle;
    for (int c = 0; c < t.cellCount(); ++c) {
      if (t.isInfinite(c)) continue;
      for (int i = 0; i < 4; ++i) {
        const int n = t.neighbors[c][i];
        if (!t.isInfinite(n) && n < c) continue;
        std::array<int, 3> tri;
        for (int k = 0; k < 3; ++k) tri[k] = t.cells[c][kOutwardFacet[i][k]];
        const EK::Triangle_3 T(exact(t.points[tri[0]]), exact(t.points[tri[1]]), exact(t.points[tri[2]]));
        const auto& v = t.cells[c];
        const EK::Point_3 a = CGAL::circumcenter(exact(t.points[v[0]]), exact(t.points[v[1]]),
                                                 exact(t.points[v[2]]), exact(t.points[v[3]]));
        bool crosses;
        if (t.isInfinite(n)) {
          const EK::Vector_3 out = CGAL::cross_product(T[1] - T[0], T[2] - T[0]);
          crosses = CGAL::do_intersect(EK::Ray_3(a, out), T);
        } else {
          const auto& w = t.cells[n];
          const EK::Point_3 b = CGAL::circumcenter(exact(t.points[w[0]]), exact(t.points[w[1]]),
                                                   exact(t.points[w[2]]), exact(t.points[w[3]]));
          crosses = CGAL::do_intersect(EK::Segment_3(a, b), T);
        }
        if (crosses) sortedTriangle(tri, bruteSaddle);
      }
    }
    for (const IndexTwoSaddle& s : fc.saddles) sortedTriangle(s.vertices, flowSaddle);
    EXPECT_EQ(bruteSaddle, flowSaddle) << "seed " << seed;

    // Morse relation for h_P on R³ (general position): #min − #index1 + #index2 − #max = χ(R³) = 1.
    const long long euler = fc.minima - (long long)fc.indexOneSaddles.size() + (long long)fc.saddles.size() -
                            (long long)(fc.maxima.size() - 1);
    EXPECT_EQ(euler, 1) << "seed " << seed;

    // The flow is acyclic because the circumradius grows strictly along it.
    EXPECT_EQ(fc.stats.brokenCycles, 0);
    EXPECT_EQ(fc.stats.equalRadiusSteps, 0);
    EXPECT_EQ(fc.stats.threeFacetCells, 0);
    EXPECT_GT(fc.stats.twoFacetCells, 0);
    for (int c = 0; c < t.cellCount(); ++c) {
      const int n = fc.flowTo[c];
      if (n < 0 || t.isInfinite(n)) continue;
      EXPECT_GT(distance(circumcenter(t, n), t.points[t.cells[n][0]]),
                distance(circumcenter(t, c), t.points[t.cells[c][0]]));
    }
  }
}

// Index-1 saddles against a reference built from scratch: every finite edge of Del(P) with the
// link vertices of all its cells (a map from the edge to its cells), Gabriel by CGAL's exact
// predicate, the location from the labels of those cells, listed from the lowest cell of each
// edge in cell, then edge order. Enough points for many blocks of cells, so the parallel walks
// meet rings that cross blocks.
TEST(FlowComplex, IndexOneSaddlesMatchReferenceInOrder) {
  constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  auto edge = [](int a, int b) { return std::pair{std::min(a, b), std::max(a, b)}; };
  for (unsigned seed : {4u, 5u}) {
    const RestrictedDelaunay rd = triangulateRandom(6000, seed);
    const Tetrahedralization& t = rd.del;
    ASSERT_GT(t.cellCount(), 8 * 4096);
    std::map<std::pair<int, int>, std::vector<int>> cellsOf;
    for (int c = 0; c < t.cellCount(); ++c)
      for (const auto& e : kEdges) {
        const int a = t.cells[c][e[0]], b = t.cells[c][e[1]];
        if (a >= 0 && b >= 0) cellsOf[edge(a, b)].push_back(c);
      }
    std::vector<std::pair<std::pair<int, int>, IndexOneSaddle>> ordered;  // ((lowest cell, edge), saddle)
    for (const auto& [ab, cells] : cellsOf) {
      bool gabriel = true, anyIn = false, anyOut = false;
      for (int c : cells) {
        (rd.inside[c] ? anyIn : anyOut) = true;
        for (int v : t.cells[c])
          if (v >= 0 && v != ab.first && v != ab.second &&
              EK().side_of_bounded_sphere_3_object()(exact(t.points[ab.first]), exact(t.points[ab.second]),
                                                     exact(t.points[v])) == CGAL::ON_BOUNDED_SIDE)
            gabriel = false;
      }
      if (!gabriel) continue;
      const int c = cells.front();  // cells were listed in increasing order
      int local = -1;
      for (int e = 0; e < 6; ++e)
        if (edge(t.cells[c][kEdges[e][0]], t.cells[c][kEdges[e][1]]) == ab) local = e;
      IndexOneSaddle s;
      s.vertices = {ab.first, ab.second};
      s.location = anyIn && anyOut ? Location::Straddling : (anyIn ? Location::Interior : Location::Exterior);
      ordered.push_back({{c, local}, s});
    }
    std::sort(ordered.begin(), ordered.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    const FlowComplex fc = computeFlow(rd);
    ASSERT_EQ(fc.indexOneSaddles.size(), ordered.size()) << "seed " << seed;
    for (std::size_t k = 0; k < ordered.size(); ++k) {
      EXPECT_EQ(fc.indexOneSaddles[k].vertices, ordered[k].second.vertices) << k;
      EXPECT_EQ(fc.indexOneSaddles[k].location, ordered[k].second.location) << k;
    }
  }
}

TEST(FlowComplex, DuplicatePointIsOneMinimum) {
  // CGAL keeps one vertex for a point inserted twice (refinement can produce an exact duplicate
  // of a sample): the flow complex must be that of the distinct points, minima included.
  const std::vector<Vec3> distinct = randomPoints(200, 11);
  std::vector<Vec3> pts = distinct;
  pts.push_back(pts[17]);
  pts.push_back(pts[42]);
  const Volume v = sampleField([](Vec3 p) { return 6.0 - norm(p); }, {-12, -12, -12}, {12, 12, 12}, 1.0);
  const FlowComplex once = computeFlow(triangulateAndLabel(v, 0.0, distinct));
  const FlowComplex twice = computeFlow(triangulateAndLabel(v, 0.0, pts));
  EXPECT_EQ(once.minima, 200);
  EXPECT_EQ(twice.minima, once.minima);
  EXPECT_EQ(twice.indexOneSaddles.size(), once.indexOneSaddles.size());
  EXPECT_EQ(twice.saddles.size(), once.saddles.size());
  EXPECT_EQ(twice.maxima.size(), once.maxima.size());
}

TEST(FlowComplex, BasinsPartitionTheCellsAndSaddlesJoinTheirBasins) {
  const RestrictedDelaunay rd = triangulateRandom(300, 11);
  const FlowComplex fc = computeFlow(rd);
  const Tetrahedralization& t = rd.del;
  for (int c = 0; c < t.cellCount(); ++c) {
    ASSERT_GE(fc.basin[c], 0);
    ASSERT_LT(fc.basin[c], int(fc.maxima.size()));
    if (t.isInfinite(c)) EXPECT_EQ(fc.basin[c], FlowComplex::kInfinityMaximum);
  }
  for (int m = 1; m < int(fc.maxima.size()); ++m) EXPECT_EQ(fc.basin[fc.maxima[m].cell], m);
  // With the flow cut at Σ, every basin lies on one side of Σ.
  for (int c = 0; c < t.cellCount(); ++c) {
    const Maximum& m = fc.maxima[fc.basin[c]];
    EXPECT_EQ(rd.inside[c] != 0, m.location == Location::Interior);
  }
  ASSERT_EQ(fc.patches.size(), int(fc.saddles.size()));
  for (const IndexTwoSaddle& s : fc.saddles) {
    EXPECT_EQ(s.maxima[0], fc.basin[s.cell]);
    EXPECT_EQ(s.maxima[1], fc.basin[t.neighbors[s.cell][s.facet]]);
  }
  EXPECT_EQ(fc.graph.red.size() + fc.graph.green.size() > 0, !fc.saddles.empty());
}

// The stable-manifold patches against their definition (DESIGN.md §6), checked from scratch: each
// patch holds its saddle's triangle and only triangles between the saddle's two basins, connected
// through shared edges; no triangle is in two patches; a patch's vertices are its triangles'
// samples; and the blue edges are exactly the pairs of patches that share a sample.
TEST(FlowComplex, PatchesAndBlueEdgesMatchTheirDefinition) {
  const RestrictedDelaunay rd = triangulateRandom(300, 11);
  const FlowComplex fc = computeFlow(rd);
  const Tetrahedralization& t = rd.del;
  auto corners = [&](std::array<int, 2> tri) {
    std::array<int, 3> v{};
    for (int j = 0, k = 0; j < 4; ++j)
      if (j != tri[1]) v[k++] = t.cells[tri[0]][j];
    std::sort(v.begin(), v.end());
    return v;
  };
  ASSERT_EQ(fc.patches.size(), int(fc.saddles.size()));
  std::set<std::array<int, 3>> used;
  std::size_t patchTriangles = 0;
  for (int p = 0; p < fc.patches.size(); ++p) {
    const IndexTwoSaddle& s = fc.saddles[p];
    const std::set<int> sides{s.maxima[0], s.maxima[1]};
    std::vector<std::array<int, 3>> tris;
    std::set<int> vertices;
    for (const auto& tri : fc.patches.triangles(p)) {
      EXPECT_EQ((std::set<int>{fc.basin[tri[0]], fc.basin[t.neighbors[tri[0]][tri[1]]]}), sides);
      tris.push_back(corners(tri));
      vertices.insert(tris.back().begin(), tris.back().end());
    }
    patchTriangles += tris.size();
    used.insert(tris.begin(), tris.end());
    EXPECT_NE(std::find(tris.begin(), tris.end(), corners({s.cell, s.facet})), tris.end());
    EXPECT_EQ(std::vector<int>(vertices.begin(), vertices.end()),
              std::vector<int>(fc.patches.vertices(p).begin(), fc.patches.vertices(p).end()));
    // Connected through shared edges: grow from the first triangle.
    std::vector<bool> reached(tris.size(), false);
    std::vector<int> stack{0};
    reached[0] = true;
    while (!stack.empty()) {
      const auto a = tris[stack.back()];
      stack.pop_back();
      for (std::size_t b = 0; b < tris.size(); ++b) {
        int shared = 0;
        for (int x : a) shared += std::count(tris[b].begin(), tris[b].end(), x);
        if (!reached[b] && shared == 2) reached[b] = true, stack.push_back(int(b));
      }
    }
    EXPECT_EQ(std::count(reached.begin(), reached.end(), true), std::ptrdiff_t(tris.size())) << "patch " << p;
  }
  EXPECT_EQ(used.size(), patchTriangles);  // no triangle in two patches
  EXPECT_GT(patchTriangles, fc.saddles.size());  // not only the saddles' own triangles
  std::vector<std::array<int, 2>> blue;
  for (int p = 0; p < fc.patches.size(); ++p)
    for (int q = p + 1; q < fc.patches.size(); ++q) {
      const auto a = fc.patches.vertices(p), b = fc.patches.vertices(q);
      bool touch = false;
      for (int v : a) touch = touch || std::binary_search(b.begin(), b.end(), v);
      if (touch) blue.push_back({p, q});
    }
  EXPECT_FALSE(blue.empty());
  EXPECT_EQ(fc.graph.blue, blue);
}

namespace {

/// Points on a torus (major R, minor r) about the z axis, a regular parameter grid with jitter.
std::vector<Vec3> torusSamples(double R, double r, int nu, int nv, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> j(-0.2, 0.2);
  std::vector<Vec3> p;
  for (int a = 0; a < nu; ++a)
    for (int b = 0; b < nv; ++b) {
      const double u = 2 * M_PI * (a + j(rng)) / nu, v = 2 * M_PI * (b + j(rng)) / nv;
      p.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  return p;
}

/// Fibonacci points on a sphere of radius r about c.
std::vector<Vec3> sphereSamples(double r, Vec3 c, int n) {
  std::vector<Vec3> p;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, rho = std::sqrt(1.0 - z * z);
    p.push_back(c + Vec3{rho * std::cos(golden * i), rho * std::sin(golden * i), z} * r);
  }
  return p;
}

std::vector<std::uint8_t> outsideCells(const RestrictedDelaunay& rd) {
  std::vector<std::uint8_t> out(rd.inside.size());
  for (std::size_t c = 0; c < out.size(); ++c) out[c] = !rd.inside[c];
  return out;
}

/// A hollow ball: outer sphere radius 10, cavity radius 5, sampled on both spheres.
RestrictedDelaunay hollowBall() {
  const Volume v = padVolume(sampleField([](Vec3 p) { return std::min(10.0 - norm(p), norm(p) - 5.0); },
                                         {-11, -11, -11}, {11, 11, 11}, 0.5));
  std::vector<Vec3> pts = sphereSamples(10, {}, 3000);
  const std::vector<Vec3> inner = sphereSamples(5, {}, 800);
  pts.insert(pts.end(), inner.begin(), inner.end());
  return triangulateAndLabel(v, 0.0, pts);
}

}  // namespace

TEST(FlowComplex, OutsideComplexOfTorusHasOneLoop) {
  // Alexander duality: b1 of the outside complex (with the infinite cells) = genus of Σ.
  const double R = 8, r = 3;
  const Volume v = padVolume(sampleField(
      [&](Vec3 p) { return r - std::hypot(std::hypot(p.x, p.y) - R, p.z); }, {-13, -13, -5}, {13, 13, 5}, 0.5));
  const RestrictedDelaunay rd = triangulateAndLabel(v, 0.0, torusSamples(R, r, 120, 40, 5));
  UnionFind skeleton(0);
  const std::vector<std::uint8_t> outside = outsideCells(rd);
  const CellSetHomology out = cellSetHomology(rd.del, outside, &skeleton);
  EXPECT_EQ(out.b0, 1);
  EXPECT_EQ(out.b1, 1);
  EXPECT_EQ(out.b2, 0);
  // The vertex partition handed back: the set's vertices fall into b0 classes.
  std::set<int> roots;
  for (int c = 0; c < rd.del.cellCount(); ++c)
    if (outside[c])
      for (int v : rd.del.cells[c]) roots.insert(skeleton.find(v < 0 ? int(rd.del.points.size()) : v));
  EXPECT_EQ(int(roots.size()), out.b0);
  const CellSetHomology in = cellSetHomology(rd.del, rd.inside);
  EXPECT_EQ(in.b0, 1);
  EXPECT_EQ(in.b1, 1);
  // The torus hole: either exterior saddles whose two sides reach m∞ (a chamber-less tunnel)
  // or exterior maxima in the hole; either way m∞'s basin or a finite exterior region holds it.
  const FlowComplex fc = computeFlow(rd);
  int throughHole = 0;
  for (const IndexTwoSaddle& s : fc.saddles)
    if (s.location == Location::Exterior && s.h > 3.0) ++throughHole;
  EXPECT_GT(throughHole, 0);
}

TEST(FlowComplex, HollowBallCavityCannotReachInfinity) {
  // Outer sphere radius 10, cavity radius 5: the cavity's outside cells flow to finite maxima.
  const RestrictedDelaunay rd = hollowBall();
  const FlowComplex fc = computeFlow(rd);
  const CellSetHomology out = cellSetHomology(rd.del, outsideCells(rd));
  EXPECT_EQ(out.b0, 2);  // the cavity and the unbounded outside
  EXPECT_EQ(out.b1, 0);
  int cavityCells = 0;
  for (int c = 0; c < rd.del.cellCount(); ++c) {
    if (rd.inside[c] || rd.del.isInfinite(c)) continue;
    if (norm(circumcenter(rd.del, c)) < 4.9) {
      ++cavityCells;
      EXPECT_NE(fc.basin[c], FlowComplex::kInfinityMaximum);
    }
  }
  EXPECT_GT(cavityCells, 100);
  // The cavity's deepest maximum is near its center with h close to the cavity radius.
  double best = 0;
  for (const Maximum& m : fc.maxima)
    if (!m.atInfinity && m.location == Location::Exterior && norm(m.position) < 5) best = std::max(best, m.h);
  EXPECT_NEAR(best, 5.0, 0.3);
}

TEST(FlowComplex, SubsetHomologyExtendsTheOutsideComplement) {
  // Subsets of the outside of a hollow ball: their complement's components, extended from the
  // outside's (the inside cells joined once), give the homology computed afresh.
  const RestrictedDelaunay rd = hollowBall();
  const std::vector<std::uint8_t> outside = outsideCells(rd);
  ComplementComponents insideParts;
  cellSetHomology(rd.del, outside, nullptr, &insideParts);
  auto radius = [&](int c) { return rd.del.isInfinite(c) ? 1e9 : norm(circumcenter(rd.del, c)); };
  auto subset = [&](auto&& keep) {
    std::vector<std::uint8_t> s(outside.size(), 0);
    for (int c = 0; c < rd.del.cellCount(); ++c) s[c] = outside[c] && keep(c);
    return s;
  };
  const std::vector<std::uint8_t> noCavity = subset([&](int c) { return radius(c) > 7.5; });
  const std::vector<std::uint8_t> half = subset([&](int c) { return (std::uint32_t(c) * 2654435761u) >> 31; });
  const std::vector<std::uint8_t> most = subset([&](int c) { return (std::uint32_t(c) * 2246822519u) >> 29 != 0; });
  for (const std::vector<std::uint8_t>* s : {&noCavity, &half, &most}) {
    ComplementComponents parts = insideParts;  // an extension changes the record
    const CellSetHomology extended = cellSetHomology(rd.del, *s, nullptr, &parts, &rd.inside);
    const CellSetHomology fresh = cellSetHomology(rd.del, *s);
    EXPECT_EQ(extended.b0, fresh.b0);
    EXPECT_EQ(extended.b1, fresh.b1);
    EXPECT_EQ(extended.b2, fresh.b2);
    EXPECT_EQ(extended.euler, fresh.euler);
  }
  // Without the cavity the complement is the shell and the cavity, one ball: no enclosed void.
  EXPECT_EQ(cellSetHomology(rd.del, noCavity).b2, 0);
  // Scattered cells enclose voids (single complement cells), which the extension must count.
  EXPECT_GT(cellSetHomology(rd.del, most).b2, 0);
}

TEST(FlowComplex, SphereHasNoSignificantExteriorMaximum) {
  const Volume v = padVolume(sampleField([](Vec3 p) { return 10.0 - norm(p); }, {-11, -11, -11}, {11, 11, 11}, 0.5));
  const RestrictedDelaunay rd = triangulateAndLabel(v, 0.0, sphereSamples(10, {}, 3000));
  const FlowComplex fc = computeFlow(rd);
  // Samples ~0.65 apart: any finite exterior maximum is sampling noise, far smaller than the ball.
  for (const Maximum& m : fc.maxima)
    if (!m.atInfinity && m.location == Location::Exterior) EXPECT_LT(m.h, 1.0);
  // The interior has a big maximum near the center.
  double best = 0;
  for (const Maximum& m : fc.maxima)
    if (m.location == Location::Interior) best = std::max(best, m.h);
  EXPECT_NEAR(best, 10.0, 0.2);
  const CellSetHomology out = cellSetHomology(rd.del, outsideCells(rd));
  EXPECT_EQ(out.b0, 1);
  EXPECT_EQ(out.b1, 0);
  EXPECT_EQ(out.b2, 0);
}
