// Real structures run as a user would (DESIGN.md §9, issue 5): model -> density from protein
// atoms only -> default isovalue -> features. The restricted surface must pass its guard.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "curation/curation.hpp"
#include "density/density.hpp"
#include "features/features.hpp"
#include "pipeline/pipeline.hpp"

using namespace isocurate;

namespace {

std::string data(const char* file) { return std::string(ISOCURATE_DATA_DIR) + "/" + file; }

struct MoleculeRun {
  Model model;
  SurfaceAnalysis a;
  std::vector<MolecularAnnotation> molecular;
};

/// The analysis defaults of `isocurate features` for models: vdW density, blobbiness 1, 1 Å.
MoleculeRun analyzeModel(const char* file, double spacing = 1.0) {
  MoleculeRun r{readModel(data(file)), {}, {}};
  DensityOptions d;
  d.blobbiness = 1.0;
  d.spacing = spacing;
  const Volume padded = padVolume(synthesizeDensity(r.model, d));
  PipelineOptions po;
  po.features.gridSpacing = spacing;
  po.regularize = PipelineOptions::kAutoRegularize;
  r.a = analyzeSurface(padded, defaultIsovalue(d), po);
  r.molecular = annotateFeatures(r.a.restricted, r.a.features, r.model);
  return r;
}

/// Principal axis of a set of points.
Vec3 principalAxis(const std::vector<Vec3>& pts) {
  Vec3 c{};
  for (const Vec3& p : pts) c += p / double(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : pts) {
    const Eigen::Vector3d e(p.x - c.x, p.y - c.y, p.z - c.z);
    cov += e * e.transpose();
  }
  const Eigen::Vector3d ax = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(2);
  return normalized(Vec3{ax.x(), ax.y(), ax.z()});
}

double angleDeg(Vec3 a, Vec3 b) { return std::acos(std::min(1.0, std::abs(dot(a, b)))) * 180.0 / M_PI; }

void expectSoundSurface(const SurfaceAnalysis& a) {
  ASSERT_TRUE(a.restricted.report.ok()) << a.restricted.report.failure;
  // Over-merging guard (DESIGN.md §7): no feature's mouths cover a quarter of the surface.
  const double area = analyzeMesh(a.restricted.surface).area;
  for (const Feature& f : a.features.features) EXPECT_LT(f.mouthArea, 0.25 * area) << "feature " << f.id;
}

}  // namespace

TEST(Molecules, GramicidinChannelIsATunnelAlongTheHelixAxis) {
  const MoleculeRun r = analyzeModel("1GRM_gramicidinA_model1.pdb");
  expectSoundSurface(r.a);
  const Feature& top = r.a.features.features.front();
  ASSERT_FALSE(top.noise);
  EXPECT_EQ(top.type, FeatureType::Tunnel);
  EXPECT_EQ(top.mouths.size(), 2u);  // one mouth at each end
  std::vector<Vec3> backbone;
  for (const Atom& at : r.model.atoms)
    if (at.name == "CA") backbone.push_back(at.position);
  EXPECT_LT(angleDeg(top.axis, principalAxis(backbone)), 20.0);
  // The mouths sit at the two ends, on opposite sides of the dimer's middle.
  const Vec3 ax = principalAxis(backbone);
  EXPECT_LT(dot(top.mouths[0].centroid - top.centroid, ax) * dot(top.mouths[1].centroid - top.centroid, ax), 0.0);
  // HOLE reports 1.15-1.5 Å for this file; the HOLE-style radius against the van der Waals
  // spheres along our mouth-to-mouth path must land there.
  EXPECT_GT(top.bottleneckRadius, 0.0);
  EXPECT_GE(r.molecular.front().vdwBottleneckRadius, 1.15);
  EXPECT_LE(r.molecular.front().vdwBottleneckRadius, 1.5);
  // The only handle of this surface is the channel.
  EXPECT_EQ(r.a.features.check.genus, 1);
  EXPECT_EQ(r.a.features.check.leftover, 0);
}

TEST(Molecules, AcetylcholinesteraseGorgeHoldsDonepezil) {
  const MoleculeRun r = analyzeModel("1EVE_TcAChE_donepezil_withH.pdb");
  expectSoundSurface(r.a);
  ModelSelection withLigands;
  withLigands.keepLigands = true;
  std::vector<Vec3> donepezil;
  for (const Atom& at : readModel(data("1EVE_TcAChE_donepezil_withH.pdb"), withLigands).atoms)
    if (at.resName == "E20") donepezil.push_back(at.position);
  ASSERT_EQ(donepezil.size(), 28u);
  // The feature holding most of the ligand: among the three most important, holding >= 80%.
  // "Holding" is the feature's solid: its region capped by the lid on each mouth (FeatureSolid).
  int best = -1, bestCount = 0, bestInRegion = 0;
  for (int k = 0; k < int(r.a.features.features.size()); ++k) {
    const FeatureSolid solid(r.a.restricted, r.a.features.features[k]);
    int count = 0, inRegion = 0;
    for (const Vec3& p : donepezil) count += solid.contains(p), inRegion += solid.inRegion(p);
    if (count > bestCount) bestCount = count, bestInRegion = inRegion, best = k;
  }
  ASSERT_GE(best, 0);
  const Feature& gorge = r.a.features.features[best];
  EXPECT_LT(best, 3) << "gorge ranked " << gorge.id;
  // 80% of 28 is 22.4. The region alone holds 22: the other 6 atoms (the indanone end, at the
  // peripheral site) lie outside Σ_P within ±2.3 Å of the main mouth's plane, where the jagged
  // mouth patch left them on m∞'s side; its lid takes back those between the patch's samples.
  EXPECT_GE(bestCount, 23) << bestCount << " of 28 donepezil atoms (" << bestInRegion << " in the region)";
  EXPECT_GE(bestInRegion, 21);
  EXPECT_FALSE(gorge.noise);
  EXPECT_NE(gorge.type, FeatureType::Void);
  // Wide enough for acetylcholine to enter (a ball of ~2 Å radius passes).
  EXPECT_GT(gorge.openingRadius, 2.0);
  // Trp84 lines the gorge (the anionic subsite at its bottom).
  bool trp84 = false;
  for (const LiningResidue& res : r.molecular[best].residues) trp84 |= res.resName == "TRP" && res.resSeq == 84;
  EXPECT_TRUE(trp84);
}

TEST(Molecules, CuratingAcetylcholinesteraseKeepsAClosedManifoldAndTheGorge) {
  const MoleculeRun r = analyzeModel("1EVE_TcAChE_donepezil_withH.pdb");
  const std::vector<int> ids = noiseFeatureIds(r.a.features);
  ASSERT_FALSE(ids.empty());
  const Curation cu = fillFeatures(r.a.restricted, r.a.features, ids);
  const MeshTopology before = analyzeMesh(r.a.restricted.surface), after = analyzeMesh(cu.curated.surface);
  EXPECT_TRUE(after.closedManifold());
  EXPECT_LT(after.components.size(), before.components.size());  // the tiny inner cavities are gone
  EXPECT_LE(after.totalGenus(), before.totalGenus());
  // No significant feature was touched.
  for (const Feature& f : r.a.features.features)
    if (!f.noise)
      for (int c : f.cells) ASSERT_FALSE(cu.filled[c]);
}

// GroEL (1OEL: one heptameric ring, 7 chains): the central channel is a tunnel along the 7-fold
// axis. The ring's side windows are genuine passages that Rule 2 joins to the channel's cluster,
// so the feature has many mouths; its principal tunnel (widest mouth-to-mouth passage, its
// sub-cluster above the bottleneck) is the channel. ~25 s: the largest structure we test.
TEST(Molecules, GroelCentralChannelIsATunnelAlongTheSevenFoldAxis) {
  const MoleculeRun r = analyzeModel("1OEL_GroEL_heptamer.pdb");
  expectSoundSurface(r.a);
  // The 7-fold axis: normal of the plane of the chain centroids (their smallest principal axis).
  std::map<std::string, std::pair<Vec3, int>> chains;
  for (const Atom& at : r.model.atoms) {
    auto& [sum, n] = chains[at.chain];
    sum += at.position;
    ++n;
  }
  ASSERT_EQ(chains.size(), 7u);
  Vec3 c{};
  std::vector<Vec3> centroids;
  for (const auto& [id, sn] : chains) centroids.push_back(sn.first / double(sn.second));
  for (const Vec3& p : centroids) c += p / 7.0;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : centroids) {
    const Eigen::Vector3d e(p.x - c.x, p.y - c.y, p.z - c.z);
    cov += e * e.transpose();
  }
  const Eigen::Vector3d n = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0);
  const Vec3 fold = normalized(Vec3{n.x(), n.y(), n.z()});

  const Feature& top = r.a.features.features.front();
  ASSERT_FALSE(top.noise);
  ASSERT_EQ(top.type, FeatureType::Tunnel);
  ASSERT_TRUE(top.principal.found());
  EXPECT_LT(angleDeg(top.principal.axis, fold), 20.0);
  // The channel passes through the ring's middle: both principal mouths lie near the axis.
  for (int m : top.principal.mouths) {
    const Vec3 d = top.mouths[m].centroid - c;
    EXPECT_LT(norm(d - fold * dot(d, fold)), 15.0) << "mouth " << m;
  }
  EXPECT_GT(top.principal.bottleneckRadius, 10.0);  // the channel is ~45 Å wide
  EXPECT_LT(top.principal.volume, top.volume);
}
