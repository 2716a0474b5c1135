// The topology spectrum against a direct computation at each isovalue (tests/level_set_oracle.hpp:
// the level-set pieces and the cut tetrahedra measured at that isovalue, no polynomials) and
// against analytic areas and volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "level_set_oracle.hpp"
#include "topology/detail_grid.hpp"
#include "topology/topology.hpp"

using namespace isocurate;

namespace {

Volume sampled(std::array<int, 3> dims, const std::function<double(Vec3)>& f, Vec3 h = {1, 1, 1}) {
  Volume v = makeVolume(dims, h, {-3.0, 2.0, 1.0});
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) v.at(i, j, k) = float(f(v.position(i, j, k)));
  return v;
}

double gauss(Vec3 p, Vec3 c, double s) { return std::exp(-squaredNorm(p - c) / (2 * s * s)); }

Volume paddedLikeTree(const Volume& v) {
  const ValueStats s = computeStats(v);
  return padVolume(v, detail::defaultPadValue(s.min, s.max));
}

void expectRowMatchesOracle(const SpectrumRow& r, const Volume& padded) {
  const oracle::LevelSet ls = oracle::levelSet(padded, r.isovalue);
  const double scale = std::max(1.0, ls.area);
  EXPECT_NEAR(r.area, ls.area, 1e-7 * scale) << "iso " << r.isovalue;
  EXPECT_NEAR(r.volume, ls.volume, 1e-7 * std::max(1.0, ls.volume)) << "iso " << r.isovalue;
  EXPECT_EQ(r.components, ls.contours);
  EXPECT_EQ(r.solids, ls.solids);
  EXPECT_EQ(r.voids, ls.voids());
  EXPECT_EQ(r.genus, ls.genus());
  if (ls.perContour.empty()) {
    EXPECT_EQ(r.largestArc, -1);
    return;
  }
  const oracle::Contour& big = ls.perContour.front();
  EXPECT_NEAR(r.largestVolume, std::abs(big.volume), 1e-7 * std::max(1.0, std::abs(big.volume)))
      << "iso " << r.isovalue;
  EXPECT_NEAR(r.largestArea, big.area, 1e-7 * std::max(1.0, big.area)) << "iso " << r.isovalue;
  EXPECT_EQ(2 - 2 * r.largestGenus, big.euler);
}

}  // namespace

TEST(Spectrum, SphereAreaAndVolumeAreAnalytic) {
  // f = 10 - |x - c|: the level set at t is a sphere of radius 10 - t.
  const Vec3 c{9.1, 11.3, 10.7};
  const Volume v = sampled({25, 25, 25}, [&](Vec3 p) { return 10.0 - norm(p - c); });
  const ContourTree t = computeContourTree(v);
  const std::vector<double> iso{2.0, 3.0, 4.0};
  const auto rows = topologySpectrum(v, t, iso);
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& r : rows) {
    const double radius = 10.0 - r.isovalue;
    EXPECT_EQ(r.components, 1);
    EXPECT_EQ(r.genus, 0);
    // The PL surface is inscribed in the sphere: a little smaller, by O(h²/r²) (measured about
    // 0.5 (h/r)² for the volume at r = 4).
    const double tol = 1.0 / (radius * radius);
    const double area = 4 * std::numbers::pi * radius * radius;
    const double volume = 4.0 / 3 * std::numbers::pi * std::pow(radius, 3);
    EXPECT_NEAR(r.area, area, tol * area);
    EXPECT_NEAR(r.volume, volume, tol * volume);
    EXPECT_LE(r.area, area);
    EXPECT_LE(r.volume, volume);
    EXPECT_NEAR(r.largestArea, r.area, 1e-9 * r.area);
    EXPECT_NEAR(r.largestVolume, r.volume, 1e-9 * r.volume);
  }
  EXPECT_EQ(rows[0].isovalue, 2.0);  // rows come back in the order asked
  expectRowMatchesOracle(rows[1], paddedLikeTree(v));
}

TEST(Spectrum, MatchesDirectMeasurementOnBumpsAndShells) {
  const Volume v = sampled({23, 19, 21}, [](Vec3 p) {
    const double shell = std::exp(-std::pow(norm(p - Vec3{8.2, 11.1, 10.9}) - 5.0, 2) / 2.0);
    return gauss(p, {1.3, 6.1, 5.8}, 2.0) + 0.7 * gauss(p, {12.7, 15.4, 16.1}, 1.8) + shell;
  }, {1.0, 0.9, 1.1});
  const ContourTree t = computeContourTree(v);
  const Volume padded = paddedLikeTree(v);
  std::vector<double> iso = spectrumSamples(t, 12);
  iso.push_back(t.nodes[1].value);  // exactly at a node value
  const auto rows = topologySpectrum(v, t, iso);
  for (const auto& r : rows) expectRowMatchesOracle(r, padded);
}

TEST(Spectrum, RandomFieldAtEveryCriticalValue) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Volume v = makeVolume({7, 6, 8}, {1.0, 1.2, 0.8}, {2, 3, 4});
  v.axes = Mat3{{Vec3{1.0, 0, 0}, Vec3{0.4, 1.1, 0}, Vec3{0, -0.2, 0.8}}};  // oblique
  for (float& x : v.values) x = u(rng);
  const ContourTree t = computeContourTree(v);
  const std::vector<double> iso = criticalIsovalues(t);
  ASSERT_GT(iso.size(), 20u);
  const auto rows = topologySpectrum(v, t, iso);
  const Volume padded = paddedLikeTree(v);
  for (const auto& r : rows) {
    expectRowMatchesOracle(r, padded);
    const LevelSetTopology top = levelSetTopology(t, r.isovalue);
    EXPECT_EQ(r.components, top.components);
    EXPECT_EQ(r.voids, top.voids);
  }
}

TEST(Spectrum, PlateausAndExactValues) {
  // A quantized field: ties everywhere, isovalues exactly at the values and between them.
  const Volume v = sampled({14, 13, 12}, [](Vec3 p) {
    return std::round(6 * (gauss(p, {2.1, 8.6, 6.2}, 3.0) + 0.8 * gauss(p, {-1.0, 5.0, 4.0}, 2.0)));
  });
  const ContourTree t = computeContourTree(v);
  std::vector<double> iso;
  for (double x = t.minValue; x <= t.maxValue; x += 0.5) iso.push_back(x);
  const auto rows = topologySpectrum(v, t, iso);
  const Volume padded = paddedLikeTree(v);
  for (const auto& r : rows) expectRowMatchesOracle(r, padded);
}

TEST(Spectrum, LargestComponentColumnsAreOptional) {
  const Volume v = sampled({15, 15, 15}, [](Vec3 p) { return gauss(p, {4, 5, 6}, 2.0); });
  const ContourTree t = computeContourTree(v);
  SpectrumOptions opt;
  opt.largestComponent = false;
  const std::vector<double> iso{0.5};
  const auto rows = topologySpectrum(v, t, iso, opt);
  EXPECT_EQ(rows[0].largestArc, -1);
  EXPECT_GT(rows[0].area, 0);
  opt.largestComponent = true;
  opt.maxArcSlots = 0;
  EXPECT_THROW(topologySpectrum(v, t, iso, opt), std::invalid_argument);
}

TEST(Spectrum, RefusesIsovaluesOutsideTheDataAndForeignTrees) {
  const Volume v = sampled({6, 6, 6}, [](Vec3 p) { return p.x; });
  const ContourTree t = computeContourTree(v);
  const std::vector<double> above{t.maxValue + 1}, below{t.minValue - 1};
  EXPECT_THROW(topologySpectrum(v, t, above), std::invalid_argument);
  EXPECT_THROW(topologySpectrum(v, t, below), std::invalid_argument);
  const Volume other = sampled({5, 6, 6}, [](Vec3 p) { return p.y; });
  const std::vector<double> mid{0.0};
  EXPECT_THROW(topologySpectrum(other, t, mid), std::invalid_argument);
  EXPECT_THROW(spectrumSamples(t, 0), std::invalid_argument);
}
