// Curation (paper §3.4, DESIGN.md §7 invariants): what filling does to the topology, the
// curated surface, and the curated map read back through the whole pipeline.
#include <gtest/gtest.h>

#include <algorithm>

#include "curation/curation.hpp"
#include "pipeline/pipeline.hpp"
#include "synth/synth.hpp"

using namespace isocurate;

namespace {

struct Analyzed {
  Shape shape;
  Volume padded;
  SurfaceAnalysis a;
};

Analyzed analyze(ShapeKind kind, double spacing = 1.0, double noiseFraction = 0) {
  ShapeOptions so;
  so.kind = kind;
  so.spacing = spacing;
  so.rotationDeg = {15, 25, 5};
  so.noise = noiseFraction * maxNoiseAmplitude(so);
  Analyzed r{makeShape(so), {}, {}};
  r.padded = padVolume(r.shape.volume);
  PipelineOptions po;
  po.features.gridSpacing = spacing;
  r.a = analyzeSurface(r.padded, r.shape.isovalue, po);
  return r;
}

std::vector<int> significant(const FeatureSet& fs) {
  std::vector<int> ids;
  for (const Feature& f : fs.features)
    if (!f.noise) ids.push_back(f.id);
  return ids;
}

const Feature& byId(const FeatureSet& fs, int id) {
  return *std::find_if(fs.features.begin(), fs.features.end(), [&](const Feature& f) { return f.id == id; });
}

/// Curated topology of filling these features.
MeshTopology fillAndAnalyze(const Analyzed& r, const std::vector<int>& ids) {
  const Curation cu = fillFeatures(r.a.restricted, r.a.features, ids);
  return analyzeMesh(cu.curated.surface);
}

}  // namespace

TEST(Curation, FillingAKMouthedTunnelLowersTheGenusByKMinusOne) {
  for (ShapeKind kind : {ShapeKind::ThroughHoleBlock, ShapeKind::YChannelBlock}) {
    const Analyzed r = analyze(kind);
    const std::vector<int> sig = significant(r.a.features);
    ASSERT_EQ(sig.size(), 1u);
    const Feature& tunnel = byId(r.a.features, sig[0]);
    ASSERT_EQ(tunnel.type, FeatureType::Tunnel);
    const MeshTopology before = analyzeMesh(r.a.restricted.surface);
    const MeshTopology after = fillAndAnalyze(r, {tunnel.id});
    EXPECT_TRUE(after.closedManifold());
    EXPECT_EQ(after.totalGenus(), before.totalGenus() - (int(tunnel.mouths.size()) - 1)) << shapeName(kind);
    EXPECT_EQ(after.components.size(), before.components.size());
  }
}

TEST(Curation, FillingAPocketLeavesTheGenusAndAVoidRemovesAComponent) {
  const Analyzed pocket = analyze(ShapeKind::BlindHoleBlock);
  const std::vector<int> p = significant(pocket.a.features);
  ASSERT_EQ(p.size(), 1u);
  const MeshTopology afterPocket = fillAndAnalyze(pocket, p);
  EXPECT_TRUE(afterPocket.closedManifold());
  EXPECT_EQ(afterPocket.totalGenus(), 0);
  EXPECT_EQ(afterPocket.components.size(), 1u);
  // The filled pocket's patch is its mouth: about πr².
  const Curation cu = fillFeatures(pocket.a.restricted, pocket.a.features, p);
  double patch = 0;
  for (std::size_t t = 0; t < cu.filledPatch.size(); ++t)
    if (cu.filledPatch[t]) {
      const auto& tri = cu.curated.surface.triangles[t];
      const auto& v = cu.curated.surface.vertices;
      patch += 0.5 * norm(cross(v[tri[1]] - v[tri[0]], v[tri[2]] - v[tri[0]]));
    }
  const double mouth = pocket.shape.truth.features[0].mouthArea;
  EXPECT_NEAR(patch, mouth, 0.35 * mouth);

  const Analyzed hollow = analyze(ShapeKind::HollowBall);
  const std::vector<int> v = significant(hollow.a.features);
  ASSERT_EQ(v.size(), 1u);
  ASSERT_EQ(byId(hollow.a.features, v[0]).type, FeatureType::Void);
  const MeshTopology afterVoid = fillAndAnalyze(hollow, v);
  EXPECT_TRUE(afterVoid.closedManifold());
  EXPECT_EQ(afterVoid.components.size(), 1u);
}

TEST(Curation, CuratedMapReproducesTheCuratedTopology) {
  // A noisy ball with blind holes: fill the noise, keep the three pockets; then fill one pocket
  // too. Contouring the curated map and detecting again must find exactly the kept features.
  const Analyzed r = analyze(ShapeKind::BallWithBlindHoles, 1.0, 0.5);
  const std::vector<int> sig = significant(r.a.features);
  ASSERT_EQ(sig.size(), 3u);
  std::vector<int> fill = noiseFeatureIds(r.a.features);
  const int removedPocket = sig.back();  // the smallest pocket
  fill.push_back(removedPocket);
  const Curation cu = fillFeatures(r.a.restricted, r.a.features, fill);
  EXPECT_TRUE(analyzeMesh(cu.curated.surface).closedManifold());
  // Contoured at the shape's isovalue, as a viewer would (the analysis's effective isovalue is
  // nudged below it when samples sit exactly on it).
  const Volume curatedMap = curateMap(r.padded, r.shape.isovalue, cu);
  PipelineOptions po;
  const SurfaceAnalysis again = analyzeSurface(curatedMap, r.shape.isovalue, po);
  ASSERT_TRUE(again.restricted.report.ok()) << again.restricted.report.failure;
  EXPECT_EQ(again.isosurfaceTopology.totalGenus(), 0);
  const std::vector<int> kept = significant(again.features);
  ASSERT_EQ(kept.size(), 2u);
  // The two kept pockets are where they were; the removed one is gone.
  const Feature& gone = byId(r.a.features, removedPocket);
  for (int id : kept) {
    const Feature& f = byId(again.features, id);
    EXPECT_EQ(f.type, FeatureType::Pocket);
    EXPECT_GT(distance(f.centroid, gone.centroid), gone.depth);
    bool wasKept = false;
    for (int s : sig)
      if (s != removedPocket && distance(byId(r.a.features, s).centroid, f.centroid) < 2.0) wasKept = true;
    EXPECT_TRUE(wasKept);
  }
}
