// The interpolant of DESIGN.md §3 and the Volume helpers.
#include <gtest/gtest.h>

#include <random>

#include "volume/volume.hpp"

using namespace isocurate;

namespace {

Volume affineField(Vec3 grad, double c, Mat3 axes) {
  Volume v = makeVolume({5, 6, 7}, {1, 1, 1}, {2.0, -3.0, 1.5});
  v.axes = axes;
  for (int k = 0; k < 7; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 5; ++i) v.at(i, j, k) = float(dot(grad, v.position(i, j, k)) + c);
  return v;
}

}  // namespace

TEST(Interpolant, ReproducesAffineFunctionsOnObliqueGrids) {
  // A PL interpolant is exact on affine functions, whatever the (oblique) grid.
  const Mat3 axes{{Vec3{1.2, 0, 0}, Vec3{-0.5, 0.9, 0}, Vec3{0.1, 0.2, 0.8}}};
  const Vec3 grad{0.3, -0.7, 0.25};
  const Volume v = affineField(grad, 0.5, axes);
  const Interpolant f(v);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 2000; ++n) {
    const Vec3 g{u(rng) * 4, u(rng) * 5, u(rng) * 6};
    const Vec3 w = v.toWorld(g);
    EXPECT_NEAR(f(w), dot(grad, w) + 0.5, 1e-5);
  }
}

TEST(Interpolant, MatchesSamplesAndIsContinuousAcrossCells) {
  Volume v = makeVolume({4, 4, 4}, {0.7, 1.1, 0.9});
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (float& x : v.values) x = u(rng);
  const Interpolant f(v);
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) EXPECT_NEAR(f(v.position(i, j, k)), v.at(i, j, k), 1e-6);
  // Approach a cell face from both sides: the values must agree (continuity).
  std::uniform_real_distribution<double> w(0.0, 3.0);
  for (int n = 0; n < 500; ++n) {
    const Vec3 g{1.0, w(rng), w(rng)};
    EXPECT_NEAR(f.atGrid({1.0 - 1e-9, g.y, g.z}), f.atGrid({1.0 + 1e-9, g.y, g.z}), 1e-6);
  }
  // Inside one Freudenthal tetrahedron the interpolant is linear: the midpoint of two points in
  // the same tetrahedron (u_x >= u_y >= u_z in cell 0) has the mean value.
  const Vec3 a{0.9, 0.5, 0.1}, b{0.6, 0.4, 0.3};
  EXPECT_NEAR(f.atGrid((a + b) / 2), (f.atGrid(a) + f.atGrid(b)) / 2, 1e-6);
  EXPECT_EQ(f.atGrid({-0.1, 1, 1}), -INFINITY);
  EXPECT_EQ(f.atGrid({1, 1, 3.01}), -INFINITY);
}

TEST(Volume, PadAddsOneLayerBelowTheData) {
  Volume v = makeVolume({3, 2, 2}, {2, 2, 2}, {10, 0, 0}, 5.0f);
  v.at(1, 1, 1) = 7.0f;
  const Volume p = padVolume(v);
  EXPECT_EQ(p.dims, (std::array<int, 3>{5, 4, 4}));
  EXPECT_EQ(p.position(1, 1, 1), v.position(0, 0, 0));
  EXPECT_EQ(p.at(2, 2, 2), 7.0f);
  EXPECT_LT(p.at(0, 0, 0), 5.0f);
  EXPECT_LT(p.at(4, 3, 3), 5.0f);
}

TEST(Volume, EffectiveIsovalueKeepsTheSuperlevelSet) {
  Volume v = makeVolume({2, 2, 2}, {1, 1, 1});
  v.values = {0, 1, 2, 3, 3, 4, 5, 6};
  EXPECT_EQ(effectiveIsovalue(v, 2.5), 2.5);   // no sample equals it
  EXPECT_EQ(effectiveIsovalue(v, 3.0), 2.5);   // midpoint to the next lower sample
  EXPECT_EQ(effectiveIsovalue(v, 0.0), -1.0);  // nothing below
  const ValueStats s = computeStats(v);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.max, 6.0);
}
