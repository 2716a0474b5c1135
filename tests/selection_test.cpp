// Topology-guided isovalue selection: the admissible intervals on analytic fields are the ones
// their structure dictates, and the recommended isovalue, extracted by the isosurface stage, has
// the requested topology.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "isosurface/isosurface.hpp"
#include "synth/synth.hpp"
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

// Two big bumps, a small one off to the side.
double twoBumps(Vec3 p) {
  return gauss(p, {7.2, 8.1, 7.9}, 2.5) + 0.9 * gauss(p, {21.6, 7.7, 8.3}, 2.5) +
         0.05 * gauss(p, {14.4, 3.1, 7.6}, 1.2);
}

MeshTopology surfaceAt(const Volume& v, double iso) {
  return analyzeMesh(extractIsosurface(padVolume(v), iso));
}

}  // namespace

TEST(Selection, TwoSignificantComponentsIgnoringTheSmallBump) {
  const Volume v = sampled({30, 16, 16}, twoBumps);
  const ContourTree t = computeContourTree(v);
  // Nodes: the two big maxima, the small one, the joins.
  int join = -1;  // the join of the two big bumps: the lowest join
  for (int q = 0; q < t.outside; ++q)
    if (t.nodes[q].kind == NodeKind::Join) join = q;
  ASSERT_GE(join, 0);
  SimplificationOptions so;
  so.minPersistence = 0.1;
  const SimplifiedTree s = simplifyContourTree(t, 1.0, so);
  SelectionConstraints c;
  c.minComponents = c.maxComponents = 2;
  const Selection sel = selectIsovalue(v, t, s, c, SelectionObjective::WidestInterval);
  ASSERT_EQ(sel.intervals.size(), 1u);
  const AdmissibleInterval& r = sel.intervals[0];
  EXPECT_EQ(r.upper, t.nodes[1].value);     // the second maximum
  EXPECT_EQ(r.lower, t.nodes[join].value);  // where the two big bumps join
  EXPECT_EQ(r.arcs.size(), 2u);
  EXPECT_DOUBLE_EQ(sel.isovalue, 0.5 * (r.lower + r.upper));
  // The surface there: two big components, plus the small bump where it still shows.
  const MeshTopology m = surfaceAt(v, sel.isovalue);
  EXPECT_EQ(int(m.components.size()), r.allComponents);
  EXPECT_GE(m.components.size(), 2u);
  // Counting every contour instead, the small bump's range splits the interval.
  const SimplifiedTree none = simplifyContourTree(t, 1.0, {});
  const Selection strict = selectIsovalue(v, t, none, c, SelectionObjective::WidestInterval);
  ASSERT_FALSE(strict.intervals.empty());
  for (const auto& q : strict.intervals) {
    EXPECT_EQ(q.allComponents, 2);
    EXPECT_LE(q.upper - q.lower, r.upper - r.lower);
  }
  EXPECT_EQ(surfaceAt(v, strict.isovalue).components.size(), 2u);
}

TEST(Selection, GenusOfATorus) {
  ShapeOptions opt;
  opt.kind = ShapeKind::Torus;
  opt.size = 10.0;
  opt.rotationDeg = {20, 10, 0};
  const Shape torus = makeShape(opt);
  const ContourTree t = computeContourTree(torus.volume);
  SelectionConstraints c;
  c.minComponents = c.maxComponents = 1;
  c.minGenus = c.maxGenus = 1;
  const Selection sel =
      selectIsovalue(torus.volume, t, simplifyContourTree(t, 1.0, {}), c,
                     SelectionObjective::ClosestToValue, 0.0);
  ASSERT_GE(sel.chosen, 0);
  // The shape's own isovalue 0 is inside the admissible set: it is returned as is.
  EXPECT_EQ(sel.isovalue, 0.0);
  const AdmissibleInterval& r = sel.intervals[sel.chosen];
  // The tube of radius 3 Å stays a torus from just below its ridge down to where the hole
  // (radius 4 Å) closes: isovalues of about (-4, 3).
  EXPECT_GT(r.upper, 2.0);
  EXPECT_LT(r.lower, -3.0);
  const MeshTopology m = surfaceAt(torus.volume, 0.5 * (r.lower + r.upper));
  EXPECT_EQ(m.components.size(), 1u);
  EXPECT_EQ(m.totalGenus(), 1);
  // Nothing has genus 2.
  c.minGenus = c.maxGenus = 2;
  EXPECT_EQ(selectIsovalue(torus.volume, t, simplifyContourTree(t, 1.0, {}), c,
                           SelectionObjective::WidestInterval).chosen, -1);
}

TEST(Selection, ContainsPointAndTargets) {
  const Volume v = sampled({30, 16, 16}, twoBumps);
  const ContourTree t = computeContourTree(v);
  const SimplifiedTree s = simplifyContourTree(t, 1.0, {.minPersistence = 0.1});
  // Both big maxima inside: the isovalue cannot exceed the lower of their values.
  SelectionConstraints c;
  c.containsPoints = {t.position(0), t.position(1), Vec3{14.4, 8.0, 8.0}};
  const Interpolant f(v);
  const double bound = std::min({f(c.containsPoints[0]), f(c.containsPoints[1]), f(c.containsPoints[2])});
  const Selection sel = selectIsovalue(v, t, s, c, SelectionObjective::ClosestToValue, 1.0);
  ASSERT_GE(sel.chosen, 0);
  EXPECT_DOUBLE_EQ(sel.intervals.front().upper, bound);  // the point constraint is a breakpoint
  EXPECT_DOUBLE_EQ(sel.isovalue, bound);                 // closest to 1.0 from below the bound
  for (const auto& r : sel.intervals) EXPECT_LE(r.upper, bound);
  // The point between the bumps is inside only once they have joined: one component.
  EXPECT_EQ(sel.intervals.front().components, 1);
  // A range restriction.
  c.containsPoints.clear();
  c.isoMin = 0.2;
  c.isoMax = 0.6;
  const Selection ranged = selectIsovalue(v, t, s, c, SelectionObjective::ClosestToValue, 0.0);
  ASSERT_GE(ranged.chosen, 0);
  for (const auto& r : ranged.intervals) {
    EXPECT_GE(r.lower, 0.2);
    EXPECT_LE(r.upper, 0.6);
  }
  EXPECT_NEAR(ranged.isovalue, 0.2, 1e-3);
}

TEST(Selection, BadInput) {
  const Volume flat = makeVolume({4, 4, 4}, {1, 1, 1}, {}, 3.0f);
  const ContourTree tf = computeContourTree(flat);
  EXPECT_THROW(selectIsovalue(flat, tf, simplifyContourTree(tf, 1.0, {}), {},
                              SelectionObjective::WidestInterval),
               std::invalid_argument);
  const Volume v = sampled({10, 10, 10}, [](Vec3 p) { return gauss(p, {4, 5, 5}, 2); });
  const ContourTree t = computeContourTree(v);
  SelectionConstraints c;
  c.containsPoints = {{100, 0, 0}};
  EXPECT_THROW(selectIsovalue(v, t, simplifyContourTree(t, 1.0, {}), c,
                              SelectionObjective::WidestInterval),
               std::invalid_argument);
  EXPECT_THROW(selectIsovalue(v, t, simplifyContourTree(t, 1.0, {}), {},
                              SelectionObjective::ClosestToValue, NAN),
               std::invalid_argument);
  EXPECT_THROW(selectIsovalue(flat, t, simplifyContourTree(t, 1.0, {}), {},
                              SelectionObjective::WidestInterval),
               std::invalid_argument);
}

TEST(Selection, BetaGalactosidaseOneSignificantComponent) {
  const Volume v = readMap(std::filesystem::path(ISOCURATE_DATA_DIR) / "betaGal_cryoEM_3.54A_vox.mrc");
  const ContourTree t = computeContourTree(v);
  const ValueStats st = computeStats(v);
  SimplificationOptions so;
  so.minPersistence = 2 * st.rms;
  so.minVolume = 1000 * v.voxelVolume();
  const SimplifiedTree s = simplifyContourTree(t, v.voxelVolume(), so);
  EXPECT_LT(s.arcs.size(), t.arcs.size() / 10);  // a readable tree
  SelectionConstraints c;
  c.minComponents = c.maxComponents = 1;
  c.maxGenus = 10;
  const Selection sel = selectIsovalue(v, t, s, c, SelectionObjective::ClosestToValue,
                                       defaultRecommendedLevel(v));
  ASSERT_GE(sel.chosen, 0);
  const AdmissibleInterval& r = sel.intervals[sel.chosen];
  ASSERT_EQ(r.arcs.size(), 1u);
  EXPECT_TRUE(t.crosses(r.arcs[0], sel.isovalue));
  // The significant component is the largest surface component at that isovalue.
  const MeshTopology m = surfaceAt(v, sel.isovalue);
  EXPECT_EQ(int(m.components.size()), r.allComponents);
  EXPECT_EQ(m.components[0].genus, t.arcs[r.arcs[0]].genus());
}
