// The synthetic shapes (DESIGN.md §8): fields, analytic truths, invariance, determinism.
#include "synth/synth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "synth/detail_sdf.hpp"

using namespace isocurate;

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<ShapeKind> allKinds() {
  std::vector<ShapeKind> kinds;
  for (const auto& name : shapeNames()) kinds.push_back(*parseShapeKind(name));
  return kinds;
}

ShapeOptions options(ShapeKind kind, double spacing = 1.0, Vec3 rotation = {}, Vec3 offset = {}) {
  ShapeOptions o;
  o.kind = kind;
  o.spacing = spacing;
  o.rotationDeg = rotation;
  o.offset = offset;
  return o;
}

/// Volume of {f >= 0} by counting samples.
double countedVolume(const Shape& s) {
  std::size_t n = 0;
  for (float f : s.volume.values) n += f >= 0;
  return double(n) * s.volume.voxelVolume();
}

Vec3 gradient(const std::function<double(Vec3)>& f, Vec3 p, double h = 1e-4) {
  return {(f(p + Vec3{h, 0, 0}) - f(p - Vec3{h, 0, 0})) / (2 * h),
          (f(p + Vec3{0, h, 0}) - f(p - Vec3{0, h, 0})) / (2 * h),
          (f(p + Vec3{0, 0, h}) - f(p - Vec3{0, 0, h})) / (2 * h)};
}

struct Box {
  Vec3 lo, hi;
};
Box gridBox(const Volume& v) {
  return {v.origin, v.position(v.dims[0] - 1, v.dims[1] - 1, v.dims[2] - 1)};
}

Vec3 randomIn(const Box& b, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  return {b.lo.x + u(rng) * (b.hi.x - b.lo.x), b.lo.y + u(rng) * (b.hi.y - b.lo.y),
          b.lo.z + u(rng) * (b.hi.z - b.lo.z)};
}

// ---- Independent inside tests, written from the shape table in synth.hpp (s = 20) with plain
// geometry rather than distance functions. ---------------------------------------------------

bool inRoundedBox(Vec3 p, Vec3 b, double rho) {
  // Within rho of the inner box.
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double excess = std::abs(p[a]) - (b[a] - rho);
    if (excess > 0) d2 += excess * excess;
  }
  return d2 <= rho * rho;
}

bool insideReference(ShapeKind kind, Vec3 p) {
  const double s = 20;
  const double rxy = std::hypot(p.x, p.y);
  switch (kind) {
    case ShapeKind::Sphere: return norm(p) <= s;
    case ShapeKind::Torus: return std::hypot(rxy - 14, p.z) <= 6;
    case ShapeKind::HollowBall: return norm(p) <= 20 && norm(p) >= 10;
    case ShapeKind::ThroughHoleBlock: return inRoundedBox(p, {20, 20, 10}, 2) && rxy >= 5;
    case ShapeKind::BlindHoleBlock:
      return inRoundedBox(p, {20, 20, 10}, 2) && !(rxy < 5 && p.z > -2);
    case ShapeKind::BallWithBlindHoles: {
      if (norm(p) > 20) return false;
      if (p.z > 8 && std::hypot(p.x, p.y) < 5) return false;
      if (p.x > 10 && std::hypot(p.y, p.z) < 4) return false;
      if (p.y < -12 && std::hypot(p.x, p.z) < 3) return false;
      return true;
    }
    case ShapeKind::YChannelBlock: {
      // Hexagonal prism: rounded by 2 Å at its edges; test only points away from the edges.
      for (int k = 0; k < 3; ++k) {
        const double t = 2 * kPi * k / 3;
        const Vec3 u{std::cos(t), std::sin(t), 0}, v{-std::sin(t), std::cos(t), 0};
        const double along = dot(p, u), across = dot(p, v);
        if (along >= 0 && across * across + p.z * p.z < 25) return false;  // in arm k
      }
      if (std::abs(p.z) > 10) return false;
      for (int k = 0; k < 6; ++k) {
        const double t = kPi * k / 3;
        if (p.x * std::cos(t) + p.y * std::sin(t) > 20) return false;
      }
      return true;
    }
    case ShapeKind::DoubleTorus:
      return std::hypot(std::hypot(p.x - 8, p.y) - 8, p.z) <= 4 ||
             std::hypot(std::hypot(p.x + 8, p.y) - 8, p.z) <= 4;
  }
  return false;
}

}  // namespace

TEST(Synth, NamesRoundTrip) {
  const auto names = shapeNames();
  ASSERT_EQ(names.size(), 8u);
  for (const auto& name : names) {
    const auto kind = parseShapeKind(name);
    ASSERT_TRUE(kind) << name;
    EXPECT_EQ(shapeName(*kind), name);
    EXPECT_FALSE(shapeDescription(*kind).empty());
  }
  EXPECT_EQ(parseShapeKind("Through_Hole_Block"), ShapeKind::ThroughHoleBlock);
  EXPECT_FALSE(parseShapeKind("cube"));
}

TEST(Synth, HexagonDistanceMatchesBruteForce) {
  // Folded into one symmetry sector vs. the distance to each of the six edge segments, signed
  // by the half-plane test.
  const double A = 7.5;
  std::array<std::array<double, 2>, 6> vert;
  for (int k = 0; k < 6; ++k) {
    const double t = kPi / 6 + kPi * k / 3;  // vertices at 30° + 60° k
    vert[k] = {2 * A / std::sqrt(3.0) * std::cos(t), 2 * A / std::sqrt(3.0) * std::sin(t)};
  }
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-15, 15);
  for (int n = 0; n < 20000; ++n) {
    const double x = u(rng), y = u(rng);
    double best = INFINITY;
    bool inside = true;
    for (int k = 0; k < 6; ++k) {
      const auto& a = vert[k];
      const auto& b = vert[(k + 1) % 6];
      const double ex = b[0] - a[0], ey = b[1] - a[1];
      const double t =
          std::clamp(((x - a[0]) * ex + (y - a[1]) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
      best = std::min(best, std::hypot(x - a[0] - t * ex, y - a[1] - t * ey));
      inside &= ex * (y - a[1]) - ey * (x - a[0]) >= 0;  // counter-clockwise: left of every edge
    }
    EXPECT_NEAR(synth_detail::sdHexagon(x, y, A), inside ? -best : best, 1e-9) << x << " " << y;
  }
}

TEST(Synth, FieldSignMatchesIndependentGeometry) {
  // Away from the surface (|f| > 0.05 Å: the double torus's blend moves it by up to 0.25 Å and
  // the Y prism's rounded edges are not modelled by the reference), the sign of the field must
  // agree with a plain geometric inside test.
  std::mt19937 rng(11);
  for (ShapeKind kind : allKinds()) {
    const ShapeOptions o = options(kind);
    const auto f = shapeField(o);
    const Box box = gridBox(makeShape(o).volume);
    int tested = 0, inside = 0;
    for (int n = 0; n < 20000; ++n) {
      const Vec3 p = randomIn(box, rng);
      const double v = f(p);
      const double guard = kind == ShapeKind::DoubleTorus     ? 0.3
                           : kind == ShapeKind::YChannelBlock ? 1.0
                                                              : 0.05;
      if (std::abs(v) < guard) continue;
      if (kind == ShapeKind::YChannelBlock) {
        // Skip the prism's rounded edges (within 2.5 Å of two face planes), where the sharp
        // reference differs.
        int nearFaces = std::abs(std::abs(p.z) - 10) < 2.5;
        for (int k = 0; k < 6; ++k) {
          const double t = kPi * k / 3;
          nearFaces += std::abs(p.x * std::cos(t) + p.y * std::sin(t) - 20) < 2.5;
        }
        if (nearFaces >= 2) continue;
      }
      ++tested;
      inside += v > 0;
      EXPECT_EQ(v > 0, insideReference(kind, p))
          << shapeName(kind) << " at (" << p.x << ", " << p.y << ", " << p.z << ") f=" << v;
    }
    EXPECT_GT(tested, 10000) << shapeName(kind);
    EXPECT_GT(inside, 500) << shapeName(kind);
  }
}

TEST(Synth, FieldValuesAreDistances) {
  // Spot values of the exact distance (s = 20).
  auto f = [](ShapeKind kind) { return shapeField(options(kind)); };
  EXPECT_NEAR(f(ShapeKind::Sphere)({0, 0, 0}), 20, 1e-9);
  EXPECT_NEAR(f(ShapeKind::Sphere)({0, 25, 0}), -5, 1e-9);
  EXPECT_NEAR(f(ShapeKind::Torus)({14, 0, 0}), 6, 1e-9);  // tube centre
  EXPECT_NEAR(f(ShapeKind::Torus)({0, 0, 0}), -8, 1e-9);  // hole centre: 8 Å from the tube
  EXPECT_NEAR(f(ShapeKind::ThroughHoleBlock)({0, 0, 0}), -5, 1e-9);
  EXPECT_NEAR(f(ShapeKind::ThroughHoleBlock)({10, 0, 0}), 5, 1e-9);  // 5 Å from the hole wall
  EXPECT_NEAR(f(ShapeKind::ThroughHoleBlock)({0, 15, 8}), 2, 1e-9);  // 2 Å below the top face
  EXPECT_NEAR(f(ShapeKind::BlindHoleBlock)({0, 0, -5}), 3, 1e-9);    // 3 Å below the floor
  EXPECT_NEAR(f(ShapeKind::HollowBall)({0, 0, 15}), 5, 1e-9);
  EXPECT_NEAR(f(ShapeKind::HollowBall)({0, 0, 4}), -6, 1e-9);
  EXPECT_NEAR(f(ShapeKind::YChannelBlock)({10, 0, 0}), -5, 1e-9);  // on arm 0's axis
  EXPECT_NEAR(f(ShapeKind::YChannelBlock)({-10, 0, 0}), 3.660254037844386, 1e-9);  // between arms
  EXPECT_NEAR(f(ShapeKind::BallWithBlindHoles)({0, 0, 14}), -5, 1e-9);  // 6 Å above the floor
  EXPECT_NEAR(f(ShapeKind::BallWithBlindHoles)({0, 0, 6}), 2, 1e-9);
}

TEST(Synth, GradientIsUnitNearTheSurfaceAndNeverSteeper) {
  std::mt19937 rng(5);
  for (ShapeKind kind : allKinds()) {
    const ShapeOptions o = options(kind);
    const auto f = shapeField(o);
    const Box box = gridBox(makeShape(o).volume);
    int band = 0, unit = 0;
    double steepest = 0;
    for (int n = 0; n < 40000 && band < 3000; ++n) {
      const Vec3 p = randomIn(box, rng);
      if (std::abs(f(p)) > 1.0) continue;
      ++band;
      const double g = norm(gradient(f, p));
      steepest = std::max(steepest, g);
      unit += std::abs(g - 1) < 0.02;
    }
    ASSERT_GT(band, 1000) << shapeName(kind);
    // min/max of exact distances is 1-Lipschitz; |∇f| = 1 except on creases and blends.
    EXPECT_LE(steepest, 1 + 1e-6) << shapeName(kind);
    EXPECT_GT(double(unit) / band, 0.95) << shapeName(kind);
  }
}

TEST(Synth, SampledValuesAreTheFieldOnALatticeOfTheSpacing) {
  const ShapeOptions o = options(ShapeKind::BlindHoleBlock, 0.7, {10, 20, 30}, {0.3, -0.2, 0.1});
  const Shape s = makeShape(o);
  const auto f = shapeField(o);
  for (int a = 0; a < 3; ++a) {
    const double steps = s.volume.origin[a] / 0.7;
    EXPECT_NEAR(steps, std::round(steps), 1e-9);  // the lattice does not move with the shape
  }
  EXPECT_EQ(s.volume.spacing(), (Vec3{0.7, 0.7, 0.7}));
  std::mt19937 rng(3);
  for (int n = 0; n < 500; ++n) {
    const int i = int(rng() % s.volume.dims[0]), j = int(rng() % s.volume.dims[1]),
              k = int(rng() % s.volume.dims[2]);
    EXPECT_NEAR(s.volume.at(i, j, k), f(s.volume.position(i, j, k)), 1e-5);
  }
  // The margin keeps every boundary sample outside (so every surface is closed), by at least
  // the margin minus one spacing.
  const auto& d = s.volume.dims;
  float boundaryMax = -INFINITY;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        if (i == 0 || j == 0 || k == 0 || i == d[0] - 1 || j == d[1] - 1 || k == d[2] - 1)
          boundaryMax = std::max(boundaryMax, s.volume.at(i, j, k));
  EXPECT_LT(boundaryMax, -(o.margin - o.spacing));
}

TEST(Synth, CountedVolumeMatchesAnalyticVolume) {
  // Counting samples in {f >= 0} estimates the volume with an error far below area × spacing
  // (the sub-voxel offset keeps the block faces off the lattice planes). A 1% error in any
  // dimension would give |error| / (area × h) ≈ 0.05–0.2.
  for (ShapeKind kind : allKinds()) {
    for (double h : {1.0, 0.5}) {
      const Shape s = makeShape(options(kind, h, {}, {0.31, 0.17, 0.23}));
      if (s.truth.volume == 0) continue;
      EXPECT_NEAR(countedVolume(s), s.truth.volume, 0.04 * s.truth.area * h)
          << shapeName(kind) << " at spacing " << h;
    }
  }
}

TEST(Synth, AnalyticAreaMatchesTheVolumeOfAThinShell) {
  // Independent check of the area formulas (Steiner's formula, the Y channel's quadrature): for
  // a distance field, vol{|f| < ε} = 2ε·area + O(ε³). Monte Carlo in the grid box (fixed seed,
  // statistical error ≈ 0.3%; measured errors ≤ 0.26%); mitred creases add O(ε²) terms < 0.1%.
  // Dropping the Y channel's hidden wall area (2.4%) fails it.
  std::mt19937 rng(17);
  const double eps = 0.5;
  for (ShapeKind kind : allKinds()) {
    const ShapeOptions o = options(kind);
    const ShapeTruth t = shapeTruth(o);
    if (t.area == 0) continue;
    const auto f = shapeField(o);
    const Box box = gridBox(makeShape(o).volume);
    const int n = 1500000;
    int hits = 0;
    for (int k = 0; k < n; ++k) hits += std::abs(f(randomIn(box, rng))) < eps;
    const Vec3 e = box.hi - box.lo;
    const double area = double(hits) / n * e.x * e.y * e.z / (2 * eps);
    EXPECT_NEAR(area / t.area, 1.0, 0.01) << shapeName(kind);
  }
}

TEST(Synth, FeatureVolumesFollowTheirDefinitions) {
  const double s = 20;
  const ShapeTruth th = shapeTruth(options(ShapeKind::ThroughHoleBlock));
  ASSERT_EQ(th.features.size(), 1u);
  EXPECT_NEAR(th.features[0].volume, kPi * 25 * s, 1e-9);  // πr²L, L = block thickness
  EXPECT_NEAR(th.features[0].mouthArea, kPi * 25, 1e-9);
  const ShapeTruth bh = shapeTruth(options(ShapeKind::BlindHoleBlock));
  EXPECT_NEAR(bh.features[0].volume, kPi * 25 * 12, 1e-9);  // πr²d below the face plane
  // Y channel: three arms of length A = 20 that overlap only near the junction (the exact
  // volume is checked through the solid's voxel count above).
  const ShapeTruth y = shapeTruth(options(ShapeKind::YChannelBlock));
  EXPECT_LT(y.features[0].volume, 3 * kPi * 25 * 20);
  EXPECT_GT(y.features[0].volume, 3 * kPi * 25 * (20 - 2 * 5));
  // Ball holes: ranked by decreasing volume, all deeper than wide.
  const ShapeTruth bb = shapeTruth(options(ShapeKind::BallWithBlindHoles));
  ASSERT_EQ(bb.features.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(bb.features[i].type, "pocket");
    EXPECT_GT(bb.features[i].length, 2 * bb.features[i].radius);
    if (i > 0) EXPECT_LT(bb.features[i].volume, 0.7 * bb.features[i - 1].volume);
    // Drilled-out part of the ball: between πr²d minus the rim's cap and πr²d.
    const double r = bb.features[i].radius, d = bb.features[i].length;
    EXPECT_LT(bb.features[i].volume, kPi * r * r * d);
    EXPECT_GT(bb.features[i].volume, kPi * r * r * (d - (s - std::sqrt(s * s - r * r))));
  }
}

TEST(Synth, TruthIsConsistent) {
  for (ShapeKind kind : allKinds()) {
    const ShapeTruth t = shapeTruth(options(kind));
    // Genus accounting: a k-mouthed tunnel contributes k - 1 handles, a ring hole one.
    int genus = 0, voids = 0;
    for (const auto& f : t.features) {
      if (f.type == "tunnel") genus += f.mouths - 1;
      if (f.type == "void") ++voids;
      EXPECT_GT(f.radius, 0) << shapeName(kind);
    }
    EXPECT_EQ(genus, t.genus) << shapeName(kind);
    EXPECT_EQ(voids, t.voids) << shapeName(kind);
    EXPECT_EQ(t.components, 1 + t.voids) << shapeName(kind);
    for (std::size_t i = 1; i < t.features.size(); ++i)
      if (!t.features[i].ring) EXPECT_GE(t.features[i - 1].volume, t.features[i].volume);
  }
}

TEST(Synth, FeatureCentersLieInTheComplementAndInTheBox) {
  const std::vector<Vec3> rotations{{0, 0, 0}, {30, 45, 60}, {-17, 71, 113}};
  for (ShapeKind kind : allKinds())
    for (const Vec3& rot : rotations)
      for (double noise : {0.0, 0.7}) {
        ShapeOptions o = options(kind, 1.0, rot, {0.4, -0.3, 0.2});
        o.noise = noise;
        o.seed = 9;
        const Shape s = makeShape(o);
        const auto f = shapeField(o);
        const Interpolant pl(s.volume);
        const Box box = gridBox(s.volume);
        for (const auto& feat : s.truth.features) {
          const Vec3 c = feat.center;
          for (int a = 0; a < 3; ++a) {
            EXPECT_GT(c[a], box.lo[a]);
            EXPECT_LT(c[a], box.hi[a]);
          }
          // Well inside the hole: at least 40% of its radius from the solid.
          EXPECT_LT(f(c), -0.4 * feat.radius + noise) << shapeName(kind) << " " << feat.type;
          EXPECT_LT(pl(c), 0) << shapeName(kind);
          if (feat.length > 0) {
            EXPECT_NEAR(norm(feat.axis), 1, 1e-12);
            if (feat.type == "pocket") {
              // Beyond the floor lies solid, back out through the mouth lies empty space.
              EXPECT_GT(f(c + (0.5 * feat.length + 1.5) * feat.axis), 0) << shapeName(kind);
              EXPECT_LT(f(c - (0.5 * feat.length + 2.0) * feat.axis), 0) << shapeName(kind);
            } else {
              // A straight tunnel is empty along its whole axis.
              for (double t = -0.6; t <= 0.6; t += 0.05)
                EXPECT_LT(f(c + t * feat.length * feat.axis), 0) << shapeName(kind);
            }
          }
        }
      }
}

TEST(Synth, RotationAndOffsetMoveTheFieldRigidly) {
  // f_rotated(R p + o) = f(p): the field, not just the truth, turns with the shape.
  const Vec3 rot{25, -40, 75}, off{0.35, 0.1, -0.45};
  // R from the images of the axes through the truth of a pocket's axis would be circular; use
  // the blind-hole block's axis (0, 0, -1) and the ball's holes (+z, +x, -y) instead.
  const ShapeTruth ball = shapeTruth(options(ShapeKind::BallWithBlindHoles, 1.0, rot, off));
  // Features are sorted by volume: +z hole, +x hole, -y hole; axes point into the solid.
  const Vec3 ez = -ball.features[0].axis, ex = -ball.features[1].axis, ey = ball.features[2].axis;
  EXPECT_NEAR(dot(ex, ey), 0, 1e-12);
  EXPECT_NEAR(norm(cross(ex, ey) - ez), 0, 1e-12);  // a proper rotation
  // Rotation about x, then y, then z: R = Rz Ry Rx. Its first column, R e_x:
  const double k = kPi / 180, b = rot.y * k, c = rot.z * k;
  const Vec3 col0{std::cos(c) * std::cos(b), std::sin(c) * std::cos(b), -std::sin(b)};
  EXPECT_NEAR(norm(ex - col0), 0, 1e-12);
  for (ShapeKind kind : allKinds()) {
    const auto f0 = shapeField(options(kind));
    const auto f1 = shapeField(options(kind, 1.0, rot, off));
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-25, 25);
    for (int n = 0; n < 300; ++n) {
      const Vec3 p{u(rng), u(rng), u(rng)};
      const Vec3 q = p.x * ex + p.y * ey + p.z * ez + off;
      EXPECT_NEAR(f1(q), f0(p), 1e-9) << shapeName(kind);
    }
  }
}

TEST(Synth, CountedVolumeIsRotationInvariant) {
  const std::vector<Vec3> rotations{{30, 45, 60}, {-17, 71, 113}};
  for (ShapeKind kind : allKinds()) {
    const Shape s0 = makeShape(options(kind, 1.0, {}, {0.31, 0.17, 0.23}));
    const double v0 = countedVolume(s0);
    // Area from the samples themselves: vol{|f| < h} ≈ 2h·area.
    std::size_t shell = 0;
    for (float f : s0.volume.values) shell += std::abs(f) < 1.0f;
    const double area = double(shell) / 2.0;
    if (s0.truth.area > 0) EXPECT_NEAR(area / s0.truth.area, 1, 0.05) << shapeName(kind);
    for (const Vec3& rot : rotations) {
      const Shape s = makeShape(options(kind, 1.0, rot, {0.31, 0.17, 0.23}));
      EXPECT_NEAR(countedVolume(s), v0, 0.03 * area) << shapeName(kind);
    }
  }
}

TEST(Synth, NoiseIsSeededBoundedAndPlacedOnTheSurface) {
  ShapeOptions o = options(ShapeKind::ThroughHoleBlock, 1.0, {10, 20, 30});
  const Shape clean = makeShape(o);
  o.noise = 1.0;
  o.seed = 42;
  const Shape a = makeShape(o), b = makeShape(o);
  EXPECT_EQ(a.volume.values, b.volume.values);  // same seed, same map
  EXPECT_GT(a.truth.noiseBumps, 50);
  EXPECT_EQ(a.truth.volume, 0);  // no closed form with bumps
  o.seed = 43;
  const Shape c = makeShape(o);
  EXPECT_NE(a.volume.values, c.volume.values);
  o.seed = 42;
  // The bumps change the field by at most their height (plus ~7% from neighbours 3σ away), and
  // somewhere by most of it.
  const auto noisy = shapeField(o);
  o.noise = 0;
  const auto smooth = shapeField(o);
  o.noise = 1.0;
  double largest = 0;
  const Volume& g = clean.volume;
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i)
        largest =
            std::max(largest, std::abs(noisy(g.position(i, j, k)) - smooth(g.position(i, j, k))));
  EXPECT_LE(largest, 1.1 * o.noise);
  EXPECT_GT(largest, 0.6 * o.noise);
  // A capped count is honoured.
  o.noiseBumps = 10;
  EXPECT_EQ(shapeTruth(o).noiseBumps, 10);
}

TEST(Synth, RejectsBadOptions) {
  ShapeOptions o = options(ShapeKind::BallWithBlindHoles, 2.0);  // smallest hole 3 Å
  EXPECT_THROW(makeShape(o), std::invalid_argument);
  o.spacing = 1.0;
  o.noise = 2.0;  // above min(0.8 × 2, 3 / 4)
  EXPECT_THROW(makeShape(o), std::invalid_argument);
  o.noise = maxNoiseAmplitude(o);
  EXPECT_NO_THROW(shapeTruth(o));
  o.noise = 0;
  o.size = -1;
  EXPECT_THROW(makeShape(o), std::invalid_argument);
  o.size = NAN;
  EXPECT_THROW(makeShape(o), std::invalid_argument);
  o.size = 20;
  o.margin = 0.5;
  EXPECT_THROW(makeShape(o), std::invalid_argument);
  o.margin = 4;
  o.offset = {INFINITY, 0, 0};
  EXPECT_THROW(makeShape(o), std::invalid_argument);
  o.offset = {};
  o.size = 2000;  // 4000 Å at 1 Å: too many samples
  EXPECT_THROW(makeShape(o), std::invalid_argument);
}
