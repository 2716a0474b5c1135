// The synthetic shapes through marching tetrahedra: every shape's surface has the truth's
// components and genus at two spacings and three rotations, with and without the strongest
// allowed noise, and (without noise) the truth's area and volume.
#include <gtest/gtest.h>

#include "isosurface/isosurface.hpp"
#include "synth/synth.hpp"
#include "shape_params.hpp"

using namespace isocurate;

namespace {

class SynthSurface : public ::testing::TestWithParam<std::string> {};

std::string describe(const ShapeOptions& o) {
  return shapeName(o.kind) + " spacing " + std::to_string(o.spacing) + " rotation " +
         std::to_string(o.rotationDeg.x) + "," + std::to_string(o.rotationDeg.y) + "," +
         std::to_string(o.rotationDeg.z) + " noise " + std::to_string(o.noise);
}

}  // namespace

TEST_P(SynthSurface, HasTheTruthsTopologyAreaAndVolume) {
  const ShapeKind kind = *parseShapeKind(GetParam());
  const std::vector<Vec3> rotations{{0, 0, 0}, {30, 45, 60}, {-17, 71, 113}};
  for (double h : {1.0, 0.5})
    for (const Vec3& rot : rotations)
      for (bool noisy : {false, true}) {
        ShapeOptions o;
        o.kind = kind;
        o.spacing = h;
        o.rotationDeg = rot;
        o.offset = {0.31, 0.17, 0.23};
        if (noisy) {
          o.noise = maxNoiseAmplitude(o);  // the strongest allowed bumps
          o.seed = 3;
        }
        const Shape s = makeShape(o);
        const Mesh mesh = extractIsosurface(padVolume(s.volume), s.isovalue);
        const MeshTopology t = analyzeMesh(mesh);
        const std::string what = describe(o);
        ASSERT_TRUE(t.closedManifold()) << what;
        ASSERT_EQ(int(t.components.size()), s.truth.components) << what;
        EXPECT_EQ(t.totalGenus(), s.truth.genus) << what;
        for (const auto& c : t.components) EXPECT_GE(c.genus, 0) << what;
        if (noisy) {
          EXPECT_GT(s.truth.noiseBumps, 20) << what;
          continue;
        }
        // Marching tetrahedra cut the creases and rims: measured errors at most 0.93% (area) and
        // 0.56% (volume) at 1 Å, about half that at 0.5 Å.
        if (s.truth.area > 0) EXPECT_NEAR(t.area / s.truth.area, 1, 0.015 * h) << what;
        if (s.truth.volume > 0) EXPECT_NEAR(t.volume / s.truth.volume, 1, 0.008 * h) << what;
      }
}

INSTANTIATE_TEST_SUITE_P(AllShapes, SynthSurface, ::testing::ValuesIn(shapeNames()),
                         isocurate::testing::ShapeParamName());
