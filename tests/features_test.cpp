// Known answers of DESIGN.md §8 for the features stage: class, mouths, areas, volumes,
// ranking, noise, and the genus accounting, over shapes, spacings, rotations and noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "curation/curation.hpp"
#include "pipeline/pipeline.hpp"
#include "synth/synth.hpp"
#include "shape_params.hpp"

using namespace isocurate;

namespace {

struct ShapeRun {
  Shape shape;
  Volume padded;
  SurfaceAnalysis a;
};

ShapeRun run(ShapeKind kind, double spacing, Vec3 rot = {}, double noise = 0, SamplingSettings sampling = {}) {
  ShapeOptions so;
  so.kind = kind;
  so.spacing = spacing;
  so.rotationDeg = rot;
  so.noise = noise;
  ShapeRun r{makeShape(so), {}, {}};
  r.padded = padVolume(r.shape.volume);
  PipelineOptions po;
  static_cast<SamplingSettings&>(po.sampling) = sampling;
  po.features.gridSpacing = spacing;
  r.a = analyzeSurface(r.padded, r.shape.isovalue, po);
  return r;
}

/// The non-noise feature nearest the expected one (by centroid distance).
const Feature* match(const FeatureSet& fs, const ExpectedFeature& e) {
  const Feature* best = nullptr;
  for (const Feature& f : fs.features) {
    if (f.noise) continue;
    if (!best || distance(f.centroid, e.center) < distance(best->centroid, e.center)) best = &f;
  }
  return best;
}

void expectKnownAnswers(const ShapeRun& r, const std::string& label) {
  SCOPED_TRACE(label);
  const SurfaceAnalysis& a = r.a;
  ASSERT_TRUE(a.restricted.report.ok()) << a.restricted.report.failure;
  const TopologyCheck& ck = a.features.check;
  EXPECT_EQ(ck.genus, r.shape.truth.genus);
  EXPECT_EQ(ck.outsideB1, r.shape.truth.genus);
  EXPECT_EQ(ck.leftover, 0) << ck.leftoverReason;
  EXPECT_EQ(ck.enclosedCavities, r.shape.truth.voids);
  EXPECT_EQ(ck.significantCavities, r.shape.truth.voids);
  EXPECT_EQ(ck.voidFeatures, ck.significantCavities);
  int named = 0;
  for (const ExpectedFeature& e : r.shape.truth.features) {
    if (e.ring) continue;  // a ring hole: chamber-less tunnel or 2-mouth tunnel, checked below
    ++named;
    const Feature* f = match(a.features, e);
    ASSERT_NE(f, nullptr) << e.type;
    EXPECT_EQ(featureTypeName(f->type), e.type);
    EXPECT_EQ(int(f->mouths.size()), e.mouths);
    EXPECT_LT(distance(f->centroid, e.center), std::max(e.radius, 0.5 * e.length));
    if (e.volume > 0) EXPECT_NEAR(f->volume, e.volume, 0.3 * e.volume) << e.type;
    if (e.mouthArea > 0 && e.type == "tunnel")
      for (const Mouth& m : f->mouths) EXPECT_NEAR(m.area, e.mouthArea, 0.25 * e.mouthArea);
  }
  int rings = 0;
  for (const ExpectedFeature& e : r.shape.truth.features) rings += e.ring;
  int ringTunnels = 0;
  for (const Feature& f : a.features.features)
    if (!f.noise && f.type == FeatureType::Tunnel && f.mouths.size() == 2) ++ringTunnels;
  if (rings > 0) EXPECT_EQ(ck.chamberless + ringTunnels, rings);
  // Everything else the cut-off marks as noise.
  int kept = 0;
  for (const Feature& f : a.features.features) kept += !f.noise;
  EXPECT_EQ(kept, named + (rings > 0 ? ringTunnels : 0));
}

}  // namespace

class ShapeFeatures : public ::testing::TestWithParam<ShapeKind> {};

TEST_P(ShapeFeatures, KnownAnswersAtTwoSpacingsThreeRotationsAndWithNoise) {
  const ShapeKind kind = GetParam();
  for (double h : {1.0, 0.7})
    for (Vec3 rot : {Vec3{0, 0, 0}, Vec3{20, 35, 10}, Vec3{47, 12, 63}}) {
      if (h < 1.0 && rot.x != 0) continue;  // the finer grid once, unrotated (time)
      expectKnownAnswers(run(kind, h, rot), shapeName(kind) + " h=" + std::to_string(h) + " rot.x=" +
                                                std::to_string(rot.x));
    }
  ShapeOptions so;
  so.kind = kind;
  expectKnownAnswers(run(kind, 1.0, {10, 20, 30}, 0.5 * maxNoiseAmplitude(so)), shapeName(kind) + " noisy");
}

// The same known answers at 0.5 Å with that grid's default sampling (the feature-sensitive one,
// issue 4), rotated so that no sheet follows the grid.
TEST_P(ShapeFeatures, KnownAnswersAtHalfAngstromWithTheDefaultSampling) {
  const ShapeKind kind = GetParam();
  const SamplingSettings sampling = defaultSampling(0.5);
  ASSERT_GT(sampling.featureSensitivity, 0.0);
  const ShapeRun r = run(kind, 0.5, {20, 35, 10}, 0, sampling);
  const SamplingReport& rep = r.a.restricted.report;
  std::printf("%s: %d samples of %d vertices\n", shapeName(kind).c_str(), rep.vertices, rep.isosurfaceVertices);
  EXPECT_TRUE(r.a.sparseFallback.empty()) << r.a.sparseFallback;
  EXPECT_LE(rep.vertices, rep.isosurfaceVertices / 2);
  expectKnownAnswers(r, shapeName(kind) + " h=0.5 default sampling");
}

// The pipeline's guard on a decimated sampling: uniform decimation by 12 voxels without
// refinement rounds leaves the torus's Σ_P non-manifold (DESIGN.md §4); the pipeline then
// samples every vertex, whose Σ_P needs no refinement, and says so. Without the fallback the
// wrong Σ_P stands (and reports its failure).
TEST(Features, FullSamplingFallbackWhenADecimatedSigmaFailsItsGuard) {
  const Shape shape = makeShape({.kind = ShapeKind::Torus});
  const Volume padded = padVolume(shape.volume);
  PipelineOptions po;
  po.features.gridSpacing = 1.0;
  po.sampling.maxRounds = 0;
  const SurfaceAnalysis full = analyzeSurface(padded, shape.isovalue, po);
  ASSERT_TRUE(full.restricted.report.ok()) << full.restricted.report.failure;
  po.sampling.decimation = 12;
  po.fullSamplingFallback = false;
  const SurfaceAnalysis sparse = analyzeSurface(padded, shape.isovalue, po);
  EXPECT_FALSE(sparse.restricted.report.ok()) << "decimation now passes unrefined: pick another case for this test";
  EXPECT_TRUE(sparse.sparseFallback.empty());
  po.fullSamplingFallback = true;
  const SurfaceAnalysis guarded = analyzeSurface(padded, shape.isovalue, po);
  EXPECT_EQ(guarded.sparseFallback, sparse.restricted.report.failure);
  EXPECT_TRUE(guarded.restricted.report.ok());
  EXPECT_EQ(guarded.restricted.report.settings.decimation, 0.0);
  EXPECT_EQ(guarded.restricted.report.vertices, full.restricted.report.vertices);
  EXPECT_EQ(guarded.features.features.size(), full.features.features.size());
  EXPECT_EQ(guarded.flow.maxima.size(), full.flow.maxima.size());
  int decimatedSteps = 0;
  for (const StepTime& t : guarded.times) decimatedSteps += t.step.find("(decimated attempt)") != std::string::npos;
  EXPECT_GE(decimatedSteps, 2);  // isosurface and delaunay of the first attempt
}

INSTANTIATE_TEST_SUITE_P(Shapes, ShapeFeatures,
                         ::testing::Values(ShapeKind::Sphere, ShapeKind::Torus, ShapeKind::DoubleTorus,
                                           ShapeKind::ThroughHoleBlock, ShapeKind::BlindHoleBlock,
                                           ShapeKind::HollowBall, ShapeKind::YChannelBlock,
                                           ShapeKind::BallWithBlindHoles),
                         isocurate::testing::ShapeParamName());

// A cavity the cut-off fills is an artefact, not a void to account for (GroEL: 346 enclosed
// cavities, 7 significant voids). The check counts the cavities holding a significant feature.
TEST(Features, CavitiesBelowTheCutoffAreNotSignificant) {
  const Shape shape = makeShape({.kind = ShapeKind::HollowBall});
  const Volume padded = padVolume(shape.volume);
  PipelineOptions po;
  po.features.cutoff.minVolume = 1e9;  // everything is noise, the hollow ball's void included
  const TopologyCheck ck = analyzeSurface(padded, shape.isovalue, po).features.check;
  EXPECT_EQ(ck.enclosedCavities, 1);
  EXPECT_EQ(ck.significantCavities, 0);
  EXPECT_EQ(ck.voidFeatures, 0);
  EXPECT_EQ(ck.leftover, 0);
  EXPECT_TRUE(ck.ok());
}

TEST(Features, BallBlindHolesRankInSizeOrder) {
  const ShapeRun r = run(ShapeKind::BallWithBlindHoles, 1.0);
  std::vector<const Feature*> kept;
  for (const Feature& f : r.a.features.features)
    if (!f.noise) kept.push_back(&f);
  ASSERT_EQ(kept.size(), 3u);
  const auto& truth = r.shape.truth.features;  // by decreasing volume
  for (int k = 0; k < 3; ++k) EXPECT_LT(distance(kept[k]->centroid, truth[k].center), truth[k].length);
  EXPECT_GT(kept[0]->volume, kept[1]->volume);
  EXPECT_GT(kept[1]->volume, kept[2]->volume);
  // The opening radius of a cylindrical hole is its radius (DESIGN.md §7: the most reliable one).
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(kept[k]->openingRadius, truth[k].radius, 0.1 * truth[k].radius);
}

TEST(Features, ThroughHoleBottleneckAndProfile) {
  const ShapeRun r = run(ShapeKind::ThroughHoleBlock, 1.0);
  const Feature& f = r.a.features.features.front();
  ASSERT_EQ(f.type, FeatureType::Tunnel);
  const double radius = r.shape.truth.features.front().radius;
  EXPECT_NEAR(f.bottleneckRadius, radius, 0.1 * radius);
  ASSERT_GE(f.profile.size(), 3u);
  // The profile runs mouth to mouth through the block along the hole.
  EXPECT_NEAR(f.length, r.shape.truth.features.front().length, 0.35 * r.shape.truth.features.front().length);
  for (const ProfilePoint& p : f.profile) EXPECT_GE(p.radius, f.bottleneckRadius - 1e-9);
  EXPECT_GT(std::abs(dot(f.axis, r.shape.truth.features.front().axis)), 0.9);
}

TEST(Features, PocketSolidIsTheRegionCappedAtTheMouth) {
  // A blind hole: along its axis the solid (region + mouth lid) runs from the bottom to the
  // opening in one piece and stops there, within a grid spacing; the lid reaches past the
  // region's jagged end but not out into the open; the walls' material is not in it.
  for (double spacing : {1.0, 0.8}) {
    SCOPED_TRACE(spacing);
    const ShapeRun r = run(ShapeKind::BlindHoleBlock, spacing, {15, 25, 5});
    const ExpectedFeature& e = r.shape.truth.features.front();  // center mid-hole, axis inwards
    const Feature* f = match(r.a.features, e);
    ASSERT_NE(f, nullptr);
    const FeatureSolid solid(r.a.restricted, *f);
    const double opening = 0.5 * e.length;  // distance from the centre out to the opening plane
    double lastIn = -INFINITY, lastRegion = -INFINITY;
    bool gap = false;
    for (double t = -opening + spacing; t <= opening + 10; t += 0.125) {
      const Vec3 p = e.center - e.axis * t;
      if (solid.inRegion(p)) lastRegion = t;
      if (solid.contains(p)) {
        gap |= lastIn > -INFINITY && t - lastIn > 0.2;
        lastIn = t;
      } else if (lastIn == -INFINITY) {
        ADD_FAILURE() << "hole interior at " << t << " A from the centre not contained";
      }
    }
    EXPECT_FALSE(gap);
    EXPECT_GT(lastIn, lastRegion);  // the region's zig-zag end misses the axis; the lid covers it
    EXPECT_NEAR(lastIn, opening, spacing);
    const Vec3 side = normalized(cross(e.axis, std::abs(e.axis.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0}));
    for (double t : {-0.25 * opening, 0.0, 0.25 * opening})
      EXPECT_FALSE(solid.contains(e.center - e.axis * t + side * (e.radius + 2 * spacing)));
  }
}

namespace {

/// Checks the principal tunnel's invariants and returns it.
const PrincipalTunnel& expectPrincipal(const Feature& f) {
  const PrincipalTunnel& p = f.principal;
  EXPECT_TRUE(p.found());
  for (int m : p.mouths) {
    EXPECT_GE(m, 0);
    EXPECT_LT(m, int(f.mouths.size()));
  }
  EXPECT_NE(p.mouths[0], p.mouths[1]);
  EXPECT_EQ(p.bottleneckRadius, f.bottleneckRadius);
  EXPECT_GT(p.volume, 0);
  EXPECT_LE(p.volume, f.volume * (1 + 1e-12));
  EXPECT_FALSE(p.maxima.empty());
  EXPECT_LE(p.maxima.size(), f.maxima.size());
  EXPECT_NEAR(norm(p.axis), 1.0, 1e-9);
  return p;
}

double angleDeg(Vec3 a, Vec3 b) { return std::acos(std::clamp(dot(normalized(a), normalized(b)), -1.0, 1.0)) * 180 / std::numbers::pi; }

}  // namespace

// Issue 5: the principal tunnel follows the widest mouth-to-mouth path. In the Y channel it joins
// two of the three arms and points from one mouth to the other (the channel between them).
TEST(Features, PrincipalTunnelOfTheYChannelJoinsTwoArms) {
  const ShapeRun r = run(ShapeKind::YChannelBlock, 1.0, {20, 35, 10});
  const Feature* f = match(r.a.features, r.shape.truth.features.front());
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(f->type, FeatureType::Tunnel);
  ASSERT_EQ(f->mouths.size(), 3u);
  ASSERT_TRUE(f->principal.found());
  const PrincipalTunnel& p = expectPrincipal(*f);
  const Vec3 between = f->mouths[p.mouths[1]].centroid - f->mouths[p.mouths[0]].centroid;
  EXPECT_LT(angleDeg(p.axis, between), 20.0);
  // The third arm's direction (centre to its mouth) is across the principal axis, not along it.
  const int third = 3 - p.mouths[0] - p.mouths[1];
  EXPECT_GT(angleDeg(p.axis, f->mouths[third].centroid - f->centroid), 45.0);
  EXPECT_LT(angleDeg(p.axis, f->mouths[third].centroid - f->centroid), 135.0);
}

TEST(Features, PrincipalTunnelOfTheThroughHoleIsAlongTheHole) {
  const ShapeRun r = run(ShapeKind::ThroughHoleBlock, 1.0, {47, 12, 63});
  const ExpectedFeature& e = r.shape.truth.features.front();
  const Feature* f = match(r.a.features, e);
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(f->type, FeatureType::Tunnel);
  ASSERT_TRUE(f->principal.found());
  const PrincipalTunnel& p = expectPrincipal(*f);
  const double angle = angleDeg(p.axis, e.axis);
  EXPECT_LT(std::min(angle, 180 - angle), 15.0);
  EXPECT_GT(p.volume, 0.5 * f->volume);  // a single straight channel: most of the region
}
