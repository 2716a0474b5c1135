// The restricted Delaunay surface Σ_P: closed 2-manifold with the isosurface's topology
// (DESIGN.md §4), within a voxel of the marching-tetrahedra surface, on analytic shapes and 1GRM.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <functional>
#include <filesystem>
#include <random>

#include "delaunay/delaunay.hpp"
#include "delaunay/detail_cgal.hpp"
#include "delaunay/detail_sampling.hpp"
#include "density/density.hpp"
#include "flow/flow.hpp"
#include "isosurface/isosurface.hpp"
#include "pipeline/pipeline.hpp"
#include "synth/synth.hpp"
#include "volume/volume.hpp"
#include "shape_params.hpp"

using namespace isocurate;

namespace {

using Field = std::function<double(Vec3)>;

Volume sampleField(const Field& f, double half, double h, Vec3 offset = {}) {
  const int n = int(std::ceil(2 * half / h)) + 1;
  Volume v = makeVolume({n, n, n}, {h, h, h}, Vec3{-half, -half, -half} + offset);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) v.at(i, j, k) = float(f(v.position(i, j, k)));
  return padVolume(v);
}

double box(Vec3 p, Vec3 b) {  // positive inside an axis-aligned box of half-sizes b
  return std::min({b.x - std::abs(p.x), b.y - std::abs(p.y), b.z - std::abs(p.z)});
}

struct Case {
  const char* name;
  Field f;
  double half;
  int genus, components;
};

std::vector<Case> cases() {
  return {
      {"sphere", [](Vec3 p) { return 8.0 - norm(p); }, 10, 0, 1},
      {"torus", [](Vec3 p) { return 2.5 - std::hypot(std::hypot(p.x, p.y) - 6.0, p.z); }, 10, 1, 1},
      {"hollow ball", [](Vec3 p) { return std::min(9.0 - norm(p), norm(p) - 4.5); }, 11, 0, 2},
      {"through-hole block",
       [](Vec3 p) { return std::min(box(p, {8, 8, 5}), std::hypot(p.x, p.y) - 3.0); }, 10, 1, 1},
      {"blind-hole block",
       [](Vec3 p) { return std::min(box(p, {8, 8, 5}), std::max(std::hypot(p.x, p.y) - 3.0, -(p.z - 0.0))); },
       10, 0, 1},
  };
}

}  // namespace

TEST(RestrictedDelaunay, ClosedManifoldWithTheIsosurfaceTopology) {
  for (const Case& c : cases())
    for (double h : {1.0, 0.6})
      for (Vec3 off : {Vec3{0, 0, 0}, Vec3{0.31, 0.17, 0.43}}) {
        const Volume v = sampleField(c.f, c.half, h, off);
        const Mesh mt = extractIsosurface(v, 0.0);
        const MeshTopology mtTopo = analyzeMesh(mt);
        ASSERT_EQ(int(mtTopo.components.size()), c.components) << c.name;
        ASSERT_EQ(mtTopo.totalGenus(), c.genus) << c.name;
        const RestrictedDelaunay rd = buildRestrictedDelaunay(v, 0.0, mt);
        SCOPED_TRACE(std::string(c.name) + " h=" + std::to_string(h));
        EXPECT_TRUE(rd.report.ok()) << rd.report.failure;
        const MeshTopology topo = analyzeMesh(rd.surface);
        EXPECT_TRUE(topo.closedManifold());
        EXPECT_EQ(topo.totalGenus(), c.genus);
        EXPECT_EQ(int(topo.components.size()), c.components);
        EXPECT_GT(topo.volume, 0.0);  // outward orientation
        // Alexander duality on the labelled triangulation.
        std::vector<std::uint8_t> outside(rd.inside.size());
        for (std::size_t k = 0; k < outside.size(); ++k) outside[k] = !rd.inside[k];
        EXPECT_EQ(cellSetHomology(rd.del, outside).b1, c.genus);
        // Σ_P is close to the isosurface: every sample is an isosurface vertex or a crossing of
        // Σ, and the enclosed volumes agree to a few percent.
        EXPECT_NEAR(topo.volume, mtTopo.volume, 0.05 * mtTopo.volume);
      }
}

// The Hausdorff distance itself: a square against the same square lifted by d is d apart both
// ways; against a larger square the far corner sets one side only.
// The refinement loop keeps Del(P) numbered by CGAL's cell slots and rewrites after each batch
// only the rows of the cells it created and of their surviving neighbours. That must give the
// rows of a full walk exactly, and in slot order without the free slots the full export.
TEST(RestrictedDelaunay, IncrementalExportMatchesFullExport) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  std::vector<Vec3> points(3000);
  for (Vec3& p : points) p = {u(rng), u(rng), u(rng)};
  // Refinement can propose a point already present: CGAL then gives the existing vertex the
  // new index, which changes the rows of surviving cells.
  for (int k = 2000; k < 3000; k += 50) points[k] = points[k - 1500];
  Tetrahedralization slots;
  slots.points.assign(points.begin(), points.begin() + 2000);
  detail::Delaunay dt;
  detail::insertPoints(dt, slots.points, 0);
  detail::SlotChanges changes;
  detail::buildSlots(dt, slots, changes);
  for (int batch = 0; batch < 5; ++batch) {
    const int first = int(slots.points.size());
    slots.points.insert(slots.points.end(), points.begin() + first, points.begin() + first + 200);
    std::vector<detail::InsertedVertex> inserted;
    detail::insertPoints(dt, slots.points, first, &inserted);
    EXPECT_EQ(int(inserted.size()), 200);
    EXPECT_EQ(std::count_if(inserted.begin(), inserted.end(), [](const auto& v) { return !v.isNew; }), 4);
    detail::updateSlots(dt, inserted, slots, changes);
    EXPECT_GT(changes.freed.size(), 0u);
    EXPECT_LT(changes.created.size(), std::size_t(dt.number_of_cells()));
    // Full export first: it renumbers the cells' infos, which buildSlots then sets back.
    const Tetrahedralization full = detail::exportTriangulation(dt, slots.points);
    Tetrahedralization fresh;
    detail::SlotChanges all;
    detail::buildSlots(dt, fresh, all);
    EXPECT_EQ(slots.cells, fresh.cells) << "batch " << batch;
    EXPECT_EQ(slots.neighbors, fresh.neighbors) << "batch " << batch;
    EXPECT_EQ(changes.alive, all.alive) << "batch " << batch;
    RestrictedDelaunay dense;
    dense.del = slots;
    dense.inside.assign(slots.cells.size(), 0);
    detail::compactSlots(dense, changes);
    EXPECT_EQ(dense.del.cells, full.cells) << "batch " << batch;
    EXPECT_EQ(dense.del.neighbors, full.neighbors) << "batch " << batch;
  }
}

TEST(HausdorffDistance, KnownAnswers) {
  const Mesh square{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}};
  Mesh lifted = square;
  for (Vec3& p : lifted.vertices) p.z += 0.25;
  const HausdorffDistance d = hausdorffDistance(square, lifted);
  EXPECT_NEAR(d.aToB, 0.25, 1e-12);
  EXPECT_NEAR(d.bToA, 0.25, 1e-12);
  Mesh larger = square;
  for (Vec3& p : larger.vertices) p = p * 2.0;
  const HausdorffDistance e = hausdorffDistance(square, larger);
  EXPECT_NEAR(e.aToB, 0.0, 1e-12);
  EXPECT_NEAR(e.bToA, std::sqrt(2.0), 1e-12);  // the corner (2,2) to (1,1)
  EXPECT_THROW(hausdorffDistance(square, Mesh{}), std::invalid_argument);
}

// Every generator shape (size 14 Å: holes of 2.1-3.5 Å) at two spacings and three poses with a
// sub-voxel offset: Σ_P passes its guard and lies within one voxel of the marching-tetrahedra
// surface, both ways (issue 4).
class RestrictedDelaunayOnShape : public ::testing::TestWithParam<std::string> {};

TEST_P(RestrictedDelaunayOnShape, WithinOneVoxelOfTheIsosurface) {
  const std::string name = GetParam();
  struct Pose {
    double h;
    Vec3 rot;
  };
  const std::vector<Pose> poses{{1.0, {0, 0, 0}}, {1.0, {30, 45, 60}}, {0.7, {-17, 71, 113}}};
  for (const Pose& pose : poses) {
    ShapeOptions o;
    o.kind = *parseShapeKind(name);
    o.size = 14;
    o.spacing = pose.h;
    o.rotationDeg = pose.rot;
    o.offset = {0.31, 0.17, 0.23};
    const Shape s = makeShape(o);
    const Volume v = padVolume(s.volume);
    const double iso = effectiveIsovalue(v, s.isovalue);
    const Mesh mt = extractIsosurface(v, iso);
    const RestrictedDelaunay rd = buildRestrictedDelaunay(v, iso, mt);
    SCOPED_TRACE(name + " h=" + std::to_string(pose.h) + " rotation " + std::to_string(pose.rot.x));
    ASSERT_TRUE(rd.report.ok()) << rd.report.failure;
    const HausdorffDistance d = hausdorffDistance(rd.surface, mt, 3);
    std::printf("%-22s h=%.1f rot=%-3g  samples %6d (MT %6d, +%d in %d rounds)  Hausdorff %.3f / %.3f voxel\n",
                name.c_str(), pose.h, pose.rot.x, int(rd.del.points.size()), int(mt.vertices.size()),
                rd.report.insertedPoints, rd.report.rounds, d.aToB / pose.h, d.bToA / pose.h);
    EXPECT_LT(d.aToB, pose.h);
    EXPECT_LT(d.bToA, pose.h);
  }
}

INSTANTIATE_TEST_SUITE_P(AllShapes, RestrictedDelaunayOnShape, ::testing::ValuesIn(shapeNames()),
                         isocurate::testing::ShapeParamName());

namespace {

/// Gramicidin's density as `isocurate features` makes it by default (van der Waals density,
/// blobbiness 1, regularized near the isovalue) at `spacing`, with the pipeline options to match.
struct GramicidinCase {
  DensityOptions density;
  Volume padded;
  PipelineOptions pipeline;
  double iso() const { return defaultIsovalue(density); }
};

GramicidinCase gramicidin(double spacing) {
  GramicidinCase g;
  g.density.blobbiness = 1.0;
  g.density.spacing = spacing;
  g.padded = padVolume(synthesizeDensity(readModel(std::string(ISOCURATE_SAMPLE_DIR) + "/1GRM.pdb"), g.density));
  g.pipeline.features.gridSpacing = spacing;
  g.pipeline.regularize = PipelineOptions::kAutoRegularize;
  return g;
}

/// Runs refinement rounds by hand (fixed bounds), comparing each with from-scratch evaluation;
/// `healed`: whether a round repaired a vertex where Σ_P was not a disk. `wholeSurfaceAbove`:
/// the tracker's threshold; 1.0 makes every round after the first use the star walks, the
/// default is production's (the whole surface in the first round, then the hand-off to the walks
/// once a round changes few cells). `starWalkRounds`: the rounds that used the walks.
void incrementalRoundsMatchFromScratch(const Volume& v, double iso, double h, double decimation, int minRounds,
                                       bool& healed, double wholeSurfaceAbove, int& starWalkRounds) {
  const Mesh mt = extractIsosurface(v, iso);
  SamplingOptions opt;
  opt.decimation = decimation;
  RestrictedDelaunay rd;
  rd.del.points = detail::initialSamples(mt, v, iso, opt, h);
  detail::Delaunay dt;
  detail::insertPoints(dt, rd.del.points, 0);
  detail::SlotChanges changes;
  detail::CellCenters centers;
  std::vector<detail::InsertedVertex> inserted;
  detail::SurfaceTracker surface(wholeSurfaceAbove);
  std::vector<std::uint8_t> lastBad;
  healed = false;
  int rounds = 0;
  starWalkRounds = 0;
  for (; rounds < 8; ++rounds) {
    if (rounds == 0) detail::buildSlots(dt, rd.del, changes);
    else detail::updateSlots(dt, inserted, rd.del, changes);
    detail::relabelSlots(rd.del, changes, centers, v, iso, rd.inside);  // and the circumcenters
    // Σ_P and its check kept up to date from the changed cells, against the whole surface.
    std::vector<int> renamed;
    for (const auto& iv : inserted)
      if (!iv.isNew) renamed.push_back(iv.previous);
    bool meshBuilt = false;
    const detail::ManifoldCheck tracked = surface.update(rd, changes, renamed, meshBuilt);
    if (wholeSurfaceAbove >= 1.0 && rounds > 0) EXPECT_FALSE(meshBuilt);  // the star walks are what is tested
    // Production's threshold builds the whole surface in the first round (every cell is created);
    // that later rounds hand over to the star walks is asserted by the caller (its walk count).
    if (wholeSurfaceAbove < 1.0 && rounds == 0) EXPECT_TRUE(meshBuilt);
    starWalkRounds += !meshBuilt;
    const std::vector<RestrictedFacet> trackedFacets = rd.facets;
    extractRestrictedSurface(rd);
    const detail::ManifoldCheck check = detail::checkManifold(rd);
    ASSERT_EQ(trackedFacets.size(), rd.facets.size());
    for (std::size_t k = 0; k < rd.facets.size(); ++k) {
      EXPECT_EQ(trackedFacets[k].cell, rd.facets[k].cell);
      EXPECT_EQ(trackedFacets[k].facet, rd.facets[k].facet);
    }
    EXPECT_EQ(tracked.badVertices, check.badVertices);
    EXPECT_EQ(tracked.badEdges, check.badEdges);
    EXPECT_EQ(tracked.badPoint, check.badPoint);
    EXPECT_EQ(tracked.nearBad, check.nearBad);
    for (std::size_t q = 0; q < lastBad.size(); ++q) healed |= lastBad[q] && !check.badPoint[q];
    lastBad = check.badPoint;
    SCOPED_TRACE("round " + std::to_string(rounds));
    // A search stays settled only while both cells of its Voronoi edge survive.
    std::vector<std::uint8_t> created(rd.del.cells.size(), 0);
    for (int c : changes.created) created[c] = 1;
    for (const RestrictedFacet& f : rd.facets)
      if (centers.settled[f.cell] >> f.facet & 1)
        EXPECT_FALSE(created[f.cell] || created[rd.del.neighbors[f.cell][f.facet]]);
    RestrictedDelaunay dense = rd;
    detail::compactSlots(dense, changes);
    const RestrictedDelaunay scratch = [&] {  // every cell evaluated, in exportTriangulation's order
      RestrictedDelaunay s;
      s.del = detail::exportTriangulation(dt, rd.del.points);
      s.inside = labelCells(s.del, v, iso);
      extractRestrictedSurface(s);
      return s;
    }();
    EXPECT_EQ(dense.del.cells, scratch.del.cells);
    EXPECT_EQ(dense.inside, scratch.inside);
    ASSERT_EQ(dense.facets.size(), scratch.facets.size());
    for (std::size_t k = 0; k < dense.facets.size(); ++k) {
      EXPECT_EQ(dense.facets[k].cell, scratch.facets[k].cell);
      EXPECT_EQ(dense.facets[k].facet, scratch.facets[k].facet);
    }
    EXPECT_EQ(dense.surface.triangles, scratch.surface.triangles);
    // The crossing searches with every cell's circumcenter fresh and nothing settled.
    RestrictedDelaunay slotsScratch = rd;
    detail::SlotChanges all;
    detail::buildSlots(dt, slotsScratch.del, all);  // also sets the infos back to slots
    detail::CellCenters fresh;
    slotsScratch.inside.clear();  // the copy's labels would pass without any relabelling
    detail::relabelSlots(slotsScratch.del, all, fresh, v, iso, slotsScratch.inside);
    EXPECT_EQ(slotsScratch.inside, rd.inside);  // every cell labelled again: what the rounds kept
    // The bound halves every other round: carried settled searches and fresh ones both occur.
    const double bound = 1.5 * h * std::pow(0.5, rounds / 2);
    // The tracked check lists the cells near trouble, so settled facets elsewhere are skipped
    // unread; the scratch check does not, so every facet is read.
    ASSERT_TRUE(tracked.nearBadCellsKnown);
    ASSERT_FALSE(check.nearBadCellsKnown);
    // Trouble next to facets settled in earlier rounds (every 7th sample near a bad one): their
    // searches run again, whether found through the listed cells or by reading every facet.
    if (rounds > 0) {
      detail::ManifoldCheck widened = tracked;
      for (std::size_t q = 0; q < widened.nearBad.size(); q += 7) widened.nearBad[q] = 1;
      surface.findNearBadCells(rd.del, widened);
      detail::ManifoldCheck unlisted = widened;
      unlisted.nearBadCellsKnown = false;
      detail::CellCenters listedCenters = centers, unlistedCenters = centers;
      const auto listedPoints = detail::refinementPoints(rd, listedCenters, v, iso, widened, bound, h);
      EXPECT_EQ(listedPoints, detail::refinementPoints(rd, unlistedCenters, v, iso, unlisted, bound, h));
      EXPECT_EQ(listedCenters.settled, unlistedCenters.settled);
      EXPECT_GT(listedPoints.size(), std::size_t(0));
    }
    const std::vector<Vec3> added = detail::refinementPoints(rd, centers, v, iso, tracked, bound, h);
    EXPECT_EQ(added, detail::refinementPoints(slotsScratch, fresh, v, iso, check, bound, h));
    if (added.empty()) break;
    const int first = int(rd.del.points.size());
    rd.del.points.insert(rd.del.points.end(), added.begin(), added.end());
    if (rounds == 1) rd.del.points.push_back(rd.del.points[first / 2]);
    inserted.clear();
    detail::insertPoints(dt, rd.del.points, first, &inserted);
  }
  EXPECT_GE(rounds, minRounds);
}

}  // namespace

// Each refinement round re-evaluates only the cells the last batch changed: labels, Σ_P and
// its manifold check, circumcenters and the settled crossing searches carried over must give
// what evaluating every cell gives, round after round (one batch also repeats an existing
// sample). A decimated torus needs several rounds; gramicidin's Σ_P is not a manifold at first.
TEST(RestrictedDelaunay, IncrementalRoundsMatchFromScratch) {
  const double h = 0.6;
  const Volume torus = sampleField([](Vec3 p) { return 2.5 - std::hypot(std::hypot(p.x, p.y) - 6.0, p.z); }, 10, h);
  const GramicidinCase g = gramicidin(1.0);
  for (const double wholeSurfaceAbove : {1.0, detail::SurfaceTracker::kDefaultWholeSurfaceAbove}) {
    SCOPED_TRACE("whole surface above " + std::to_string(wholeSurfaceAbove));
    bool torusHealed = false, healed = false;  // the torus's Σ_P may be a manifold from the start
    int torusWalks = 0, walks = 0;  // torusWalks not asserted: see below
    incrementalRoundsMatchFromScratch(torus, 0.0, h, 3, 4, torusHealed, wholeSurfaceAbove, torusWalks);
    incrementalRoundsMatchFromScratch(g.padded, effectiveIsovalue(g.padded, g.iso()), 1.0, 0, 2, healed,
                                      wholeSurfaceAbove, walks);
    EXPECT_TRUE(healed);  // gramicidin's is not
    // Gramicidin's later rounds change a few percent of the cells: production's threshold hands
    // them to the star walks (the torus's halved bounds remake most of its few cells every round).
    EXPECT_GT(walks, 0);
  }
}

// The report counts the vertices of Del(P), not its points: at 1 Å refinement proposes a few
// points on acetylcholinesterase that are already samples; they stay in `points` (the flow
// stage sees one vertex for them) but add no vertex.
TEST(RestrictedDelaunay, ReportCountsVerticesNotPoints) {
  DensityOptions d;
  d.blobbiness = 1.0;
  const Volume padded =
      padVolume(synthesizeDensity(readModel(std::string(ISOCURATE_DATA_DIR) + "/1EVE_TcAChE_donepezil_withH.pdb"), d));
  PipelineOptions p;
  p.regularize = PipelineOptions::kAutoRegularize;
  const SurfaceAnalysis a = analyzeSurface(padded, defaultIsovalue(d), p);
  const Tetrahedralization& t = a.restricted.del;
  std::vector<std::uint8_t> used(t.points.size(), 0);
  for (const auto& c : t.cells)
    for (int v : c)
      if (v >= 0) used[v] = 1;
  const int vertices = int(std::count(used.begin(), used.end(), 1));
  EXPECT_EQ(a.restricted.report.vertices, vertices);
  EXPECT_LT(vertices, int(t.points.size()));
}

// Gramicidin through the pipeline defaults of `isocurate features` (1 Å): Σ_P within one voxel
// of its isosurface.
TEST(RestrictedDelaunay, WithinOneVoxelOfTheIsosurfaceOnGramicidin) {
  const GramicidinCase g = gramicidin(DensityOptions{}.spacing);
  const DensityOptions& d = g.density;
  const SurfaceAnalysis a = analyzeSurface(g.padded, g.iso(), g.pipeline);
  ASSERT_TRUE(a.restricted.report.ok()) << a.restricted.report.failure;
  const HausdorffDistance h = hausdorffDistance(a.restricted.surface, a.isosurface, 3);
  std::printf("1GRM: samples %d (MT %d), Hausdorff %.3f / %.3f voxel\n", int(a.restricted.del.points.size()),
              int(a.isosurface.vertices.size()), h.aToB / d.spacing, h.bToA / d.spacing);
  EXPECT_LT(h.aToB, d.spacing);
  EXPECT_LT(h.bToA, d.spacing);
}

// The real maps at their default isovalue (mean + 1.5 rms, as `isocurate features` picks):
// Σ_P a closed 2-manifold with the isosurface's components and genus, within a voxel of it, and
// refinement that adds a few percent of the samples. The X-ray map has 171 components at 0.96 Å;
// one spurious Σ_P component there used to halve the size bound everywhere until 271k points
// were inserted in 10 rounds and the guard still failed (now: 5k points in 6 rounds).
class RestrictedDelaunayOnRealMap : public ::testing::TestWithParam<const char*> {};

TEST_P(RestrictedDelaunayOnRealMap, ClosedManifoldWithTheIsosurfaceTopologyWithinAVoxel) {
  const Volume map = readMap(std::filesystem::path(ISOCURATE_DATA_DIR) / GetParam());
  const ValueStats st = computeStats(map);
  const Volume padded = padVolume(map);
  const SurfaceAnalysis a = analyzeSurface(padded, st.mean + 1.5 * st.rms);
  const SamplingReport& r = a.restricted.report;
  ASSERT_TRUE(r.ok()) << r.failure;
  const MeshTopology topo = analyzeMesh(a.restricted.surface);
  EXPECT_TRUE(topo.closedManifold());
  EXPECT_EQ(topo.components.size(), a.isosurfaceTopology.components.size());
  EXPECT_EQ(topo.totalGenus(), a.isosurfaceTopology.totalGenus());
  const double voxel = std::min({map.spacing().x, map.spacing().y, map.spacing().z});
  const HausdorffDistance h = hausdorffDistance(a.restricted.surface, a.isosurface, 3);
  std::printf("%s: %zu components, genus %d, samples %d (MT %d, +%d in %d rounds, %d targeted, %d uncovered), "
              "Hausdorff %.3f / %.3f voxel\n",
              GetParam(), topo.components.size(), topo.totalGenus(), r.vertices, r.isosurfaceVertices,
              r.insertedPoints, r.rounds, r.targetedRounds, r.uncoveredSamples, h.aToB / voxel, h.bToA / voxel);
  // Within a voxel both ways. emd_1832 (5.7 Å voxels) was 1.4 voxels the other way while the
  // guard compared totals only: a 0.06 Å blob (one grid vertex above the isovalue) was lost and a
  // component split elsewhere balanced the count; the per-component guard sends it to the
  // regularized attempt, where both are right (0.17 / 0.23 voxel).
  EXPECT_LT(h.aToB, voxel);
  EXPECT_LT(h.bToA, voxel);
  // The report counts samples over half a voxel from every Σ_P vertex: a handful at most
  // (emd_1832 0, betaGal 0, 3PQR 6 of 156k).
  EXPECT_LE(r.uncoveredSamples, 10);
  EXPECT_EQ(r.unmatchedComponents, 0);
  EXPECT_LE(r.insertedPoints, r.isosurfaceVertices / 10);
}

INSTANTIATE_TEST_SUITE_P(Maps, RestrictedDelaunayOnRealMap,
                         ::testing::Values("emd_1832.map", "betaGal_cryoEM_3.54A_vox.mrc", "3PQR_xray_density.ccp4.gz"),
                         [](const auto& info) { return std::string(info.param).substr(0, 4); });

// The guard compares Σ_P with the isosurface component by component: equal totals can hide a
// lost component balanced by a split one (emd_1832 passed that way before). Isosurface: two
// octahedra far apart; Σ_P: the first one and a copy beside it, none near the second. Totals
// agree (2 components, χ 4), yet both isosurface components are unmatched, one of them lost.
namespace {
Mesh octahedron(Vec3 c, double r) {
  Mesh m;
  for (const Vec3 d : {Vec3{r, 0, 0}, Vec3{-r, 0, 0}, Vec3{0, r, 0}, Vec3{0, -r, 0}, Vec3{0, 0, r}, Vec3{0, 0, -r}})
    m.vertices.push_back(c + d);
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}
Mesh join(Mesh a, const Mesh& b) {
  const int offset = int(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& t : b.triangles) a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return a;
}
}  // namespace

TEST(RestrictedDelaunay, TopologyIsMatchedComponentByComponent) {
  const Mesh iso = join(octahedron({0, 0, 0}, 2), octahedron({40, 0, 0}, 2));
  RestrictedDelaunay rd;
  rd.surface = join(octahedron({0, 0, 0}, 2), octahedron({3, 0, 0}, 0.5));
  rd.del.points = rd.surface.vertices;
  for (int v = 0; v < int(rd.surface.vertices.size()); ++v) rd.surfaceSample.push_back(v);
  const MeshTopology target = analyzeMesh(iso), sigma = analyzeMesh(rd.surface);
  ASSERT_EQ(sigma.components.size(), target.components.size());
  ASSERT_EQ(sigma.euler, target.euler);
  // Votes by nearest marching-tetrahedra vertex (no sources), and with the first octahedron's
  // samples taken from its vertices (the copy's are refinement points: nearest vertex).
  for (const std::vector<int>& source : {std::vector<int>{}, std::vector<int>{0, 1, 2, 3, 4, 5, -1, -1, -1, -1, -1, -1}}) {
    const detail::TopologyMismatch m =
        detail::locateTopologyMismatch(rd, iso, triangleComponents(iso), target.components, source,
                                        detail::manifoldComponents(rd.surface), 1.0);
    EXPECT_EQ(m.unmatched, 2);
    EXPECT_EQ(m.lost, 1);
    EXPECT_EQ(m.lostVertices.size(), 6u);  // the second octahedron's
    EXPECT_EQ(std::count(m.samples.begin(), m.samples.end(), 1), 12);  // both Σ_P components
  }
  // A right surface with a small spurious piece beside it: only the piece is refined (pieces of
  // similar size, as above, are a split: both are).
  const Volume ballField = sampleField([](Vec3 p) { return 4.0 - norm(p); }, 6, 1.0, {0.13, 0.29, 0.07});
  const Mesh ball = extractIsosurface(ballField, effectiveIsovalue(ballField, 0.0));
  ASSERT_GT(ball.vertices.size(), 100u);
  RestrictedDelaunay rdBall;
  rdBall.surface = join(ball, octahedron({4.5, 0, 0}, 0.3));
  rdBall.del.points = rdBall.surface.vertices;
  for (int v = 0; v < int(rdBall.surface.vertices.size()); ++v) rdBall.surfaceSample.push_back(v);
  const detail::TopologyMismatch mb =
      detail::locateTopologyMismatch(rdBall, ball, triangleComponents(ball), analyzeMesh(ball).components, {},
                                      detail::manifoldComponents(rdBall.surface), 1.0);
  EXPECT_EQ(mb.unmatched, 1);
  EXPECT_EQ(std::count(mb.samples.begin(), mb.samples.end(), 1), 6);
  for (std::size_t v = 0; v < ball.vertices.size(); ++v) EXPECT_EQ(mb.samples[v], 0);
  // The same Σ_P for the first octahedron alone: matched.
  const Mesh one = octahedron({0, 0, 0}, 2);
  const MeshTopology oneTopo = analyzeMesh(one);
  RestrictedDelaunay rdOne;
  rdOne.surface = one;
  rdOne.del.points = one.vertices;
  rdOne.surfaceSample = {0, 1, 2, 3, 4, 5};
  EXPECT_EQ(detail::locateTopologyMismatch(rdOne, one, triangleComponents(one), oneTopo.components, {},
                                           detail::manifoldComponents(one), 1.0)
                .unmatched, 0);
}

// One Σ_P component of the wrong χ: refinement is focused on its vertices within a voxel of
// the samples that are not on Σ_P (where the surfaces part), the whole component only when
// there are none. Isosurface: an octahedron (χ 2); Σ_P: a torus (χ 0) around it.
TEST(RestrictedDelaunay, WrongGenusIsRefinedWhereSamplesAreOffTheSurface) {
  const Mesh iso = octahedron({0, 0, 0}, 3);
  Mesh torus;
  const int n = 24, m = 8;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, w = 2 * M_PI * j / m, rr = 3 + std::cos(w);
      torus.vertices.push_back({rr * std::cos(u), rr * std::sin(u), std::sin(w)});
    }
  auto at = [&](int i, int j) { return (i % n) * m + (j % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      torus.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      torus.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  ASSERT_EQ(analyzeMesh(torus).euler, 0);
  RestrictedDelaunay rd;
  rd.surface = torus;
  rd.del.points = torus.vertices;
  for (int v = 0; v < int(torus.vertices.size()); ++v) rd.surfaceSample.push_back(v);
  const auto labels = triangleComponents(iso);
  const auto components = analyzeMesh(iso).components;
  auto flagged = [](const detail::TopologyMismatch& mm) { return std::count(mm.samples.begin(), mm.samples.end(), 1); };
  const detail::TopologyMismatch whole = detail::locateTopologyMismatch(rd, iso, labels, components, {}, detail::manifoldComponents(torus), 1.0);
  EXPECT_EQ(whole.unmatched, 1);
  EXPECT_EQ(flagged(whole), n * m);
  // A sample taken from the octahedron's vertex 0 that Σ_P misses, next to the torus vertex (4, 0, 0).
  rd.del.points.push_back({4.2, 0.1, 0});
  std::vector<int> source(torus.vertices.size(), -1);
  source.push_back(0);
  const detail::TopologyMismatch focused = detail::locateTopologyMismatch(rd, iso, labels, components, source, detail::manifoldComponents(torus), 1.0);
  EXPECT_EQ(focused.unmatched, 1);
  int within = 0;
  for (const Vec3& v : torus.vertices) within += squaredNorm(v - Vec3{4.2, 0.1, 0}) <= 1.0;
  ASSERT_GT(within, 0);
  EXPECT_EQ(flagged(focused), within);
  EXPECT_EQ(focused.samples[at(0, 0)], 1);  // (4, 0, 0)
  EXPECT_EQ(focused.samples[at(12, 0)], 0);  // (-4, 0, 0)
}

// A component smaller than the near-duplicate merge of the initial samples (0.1 voxel): one
// grid vertex barely above the isovalue beside a ball, its 14 crossings within 0.01 voxel, one
// sample after the merge, so Σ_P lost it. Refinement inserts the marching-tetrahedra vertices of
// the components Σ_P lost, and Σ_P then has both, each with its χ.
TEST(RestrictedDelaunay, RecoversAComponentBelowTheSampleMerge) {
  Volume v = sampleField([](Vec3 p) { return 6.0 - norm(p); }, 10, 1.0, {0.13, 0.29, 0.07});
  const int i = v.dims[0] - 4, j = v.dims[1] / 2, k = v.dims[2] / 2;  // far from the ball
  ASSERT_LT(v.at(i, j, k), -1.0f);
  v.at(i, j, k) = 0.01f;  // neighbours at about -2..-3: crossings within 0.005 voxel
  const double iso = effectiveIsovalue(v, 0.0);
  const Mesh mt = extractIsosurface(v, iso);
  const MeshTopology target = analyzeMesh(mt);
  ASSERT_EQ(target.components.size(), 2u);
  const RestrictedDelaunay rd = buildRestrictedDelaunay(v, iso, mt);
  EXPECT_LT(rd.report.initialSamples, int(mt.vertices.size()) - 10);  // the blob's crossings merged
  ASSERT_TRUE(rd.report.ok()) << rd.report.failure;
  EXPECT_EQ(rd.report.components, 2);
  EXPECT_EQ(rd.report.unmatchedComponents, 0);
  EXPECT_GE(rd.report.targetedRounds, 1);
  EXPECT_EQ(rd.report.uncoveredSamples, 0);
}

// A level set cut by the map's box: the 3PQR X-ray map at 3σ reaches the box faces, where the
// pad layer closes it with a right-angled crease and Σ_P stays non-manifold (every bad vertex on
// a box face). The pipeline then rounds the cap (roundedPadding) and keeps that result: Σ_P
// passes, and the isosurface's components and χ are those of the box-cut one.
TEST(RestrictedDelaunay, RoundedPaddingClosesABoxCutXrayMap) {
  const Volume map = readMap(std::filesystem::path(ISOCURATE_DATA_DIR) / "3PQR_xray_density.ccp4.gz");
  const ValueStats st = computeStats(map);
  const Volume padded = padVolume(map);
  const double iso = st.mean + 3 * st.rms;
  ASSERT_TRUE(levelSetTouchesBox(padded, iso));
  const Shape ball = makeShape({.kind = ShapeKind::Sphere});  // inside its grid: no box cut
  EXPECT_FALSE(levelSetTouchesBox(padVolume(ball.volume), ball.isovalue));
  PipelineOptions po;
  po.roundBoxCrease = false;
  po.lastResortRegularize = 0;  // which passes here too (without the rounded cap)
  const SurfaceAnalysis cut = analyzeSurface(padded, iso, po);
  EXPECT_FALSE(cut.restricted.report.ok()) << "the box-cut surface now passes: pick another case for this test";
  EXPECT_EQ(cut.roundedPadding, 0);
  po.roundBoxCrease = true;
  const SurfaceAnalysis rounded = analyzeSurface(padded, iso, po);
  ASSERT_TRUE(rounded.restricted.report.ok()) << rounded.restricted.report.failure;
  EXPECT_GT(rounded.roundedPadding, 0);
  EXPECT_EQ(rounded.isosurfaceTopology.components.size(), cut.isosurfaceTopology.components.size());
  EXPECT_EQ(rounded.isosurfaceTopology.euler, cut.isosurfaceTopology.euler);
  const MeshTopology topo = analyzeMesh(rounded.restricted.surface);
  EXPECT_EQ(topo.components.size(), cut.isosurfaceTopology.components.size());
  EXPECT_EQ(topo.totalGenus(), cut.isosurfaceTopology.totalGenus());
  // Inside the data box the rounded volume holds the map's own values.
  const Volume r = roundedPadding(padded, iso, 3);
  EXPECT_EQ(r.dims[0], map.dims[0] + 8);
  EXPECT_EQ(r.at(4, 4, 4), map.at(0, 0, 0));
  EXPECT_EQ(r.at(4 + 17, 4 + 9, 4 + 5), map.at(17, 9, 5));
  EXPECT_EQ(r.at(0, 0, 0), padded.at(0, 0, 0));  // the outermost layer keeps the pad value
}

// The last resort: the 3PQR X-ray map at 0.5σ (755 components) stays non-manifold after the
// unregularized, the regularized (0.2) and the rounded-cap attempts, at necks between samples
// moved to iso ± 0.2 of a crossing jump; regularizing by 0.5 opens them and Σ_P passes. The
// isosurface's components and χ are those of the map's own level set (regularization keeps
// every sample's side).
TEST(RestrictedDelaunay, StrongerRegularizationIsTheLastResort) {
  const Volume map = readMap(std::filesystem::path(ISOCURATE_DATA_DIR) / "3PQR_xray_density.ccp4.gz");
  const ValueStats st = computeStats(map);
  const Volume padded = padVolume(map);
  const double iso = st.mean + 0.5 * st.rms;
  const SurfaceAnalysis a = analyzeSurface(padded, iso);
  ASSERT_TRUE(a.restricted.report.ok()) << a.restricted.report.failure;
  EXPECT_EQ(a.regularized, PipelineOptions{}.lastResortRegularize);
  const MeshTopology own = analyzeMesh(extractIsosurface(padded, effectiveIsovalue(padded, iso)));
  EXPECT_EQ(a.isosurfaceTopology.components.size(), own.components.size());
  EXPECT_EQ(a.isosurfaceTopology.euler, own.euler);
  const MeshTopology sigma = analyzeMesh(a.restricted.surface);
  EXPECT_EQ(sigma.components.size(), own.components.size());
  EXPECT_EQ(sigma.euler, own.euler);
  bool weakerTimed = false;
  for (const StepTime& t : a.times) weakerTimed |= t.step == "delaunay (weaker regularization attempt)";
  EXPECT_TRUE(weakerTimed);
}

namespace {

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::size_t(q * double(v.size() - 1))];
}

}  // namespace

// The local feature size estimate: on a ball of radius 8 it is the radius (curvature; the
// thickness 16 is farther); in a hollow ball with a 4.5 Å shell it is half the shell.
TEST(FeatureSensitiveSampling, LocalFeatureSizeOfKnownShapes) {
  const double h = 0.5;
  const Volume ball = sampleField([](Vec3 p) { return 8.0 - norm(p); }, 10, h, {0.13, 0.29, 0.07});
  const double isoBall = effectiveIsovalue(ball, 0.0);
  const Mesh mb = extractIsosurface(ball, isoBall);
  const std::vector<double> lb = detail::localFeatureSize(mb, ball, isoBall, 20.0, h);
  std::printf("ball r=8: lfs q05 %.2f median %.2f q95 %.2f\n", quantile(lb, 0.05), quantile(lb, 0.5), quantile(lb, 0.95));
  EXPECT_NEAR(quantile(lb, 0.5), 8.0, 1.0);
  EXPECT_GT(quantile(lb, 0.05), 4.0);
  EXPECT_LE(quantile(lb, 1.0), 8.0 + h);  // half the 16 Å thickness, within the march step

  const Volume shell = sampleField([](Vec3 p) { return std::min(9.0 - norm(p), norm(p) - 4.5); }, 11, h, {0.13, 0.29, 0.07});
  const double isoShell = effectiveIsovalue(shell, 0.0);
  const Mesh ms = extractIsosurface(shell, isoShell);
  const std::vector<double> ls = detail::localFeatureSize(ms, shell, isoShell, 20.0, h);
  std::printf("shell 4.5: lfs q05 %.2f median %.2f max %.2f\n", quantile(ls, 0.05), quantile(ls, 0.5), quantile(ls, 1.0));
  EXPECT_LE(quantile(ls, 1.0), 2.25 + h);
  EXPECT_GT(quantile(ls, 0.5), 2.25 - h);
}

// The default sampling on every shape at 0.5 Å (featureSensitiveSampling(), the default of such
// grids): at most half the marching-tetrahedra vertices, Σ_P passes its guard (refinement may
// insert) and lies within a voxel of the isosurface.
class FeatureSensitiveOnShape : public ::testing::TestWithParam<std::string> {};

TEST_P(FeatureSensitiveOnShape, HalfTheSamplesSameTopology) {
  ShapeOptions o;
  o.kind = *parseShapeKind(GetParam());
  o.size = 10;
  o.spacing = 0.5;
  o.rotationDeg = {30, 45, 60};
  o.offset = {0.31, 0.17, 0.23};
  const Shape s = makeShape(o);
  const Volume v = padVolume(s.volume);
  const double iso = effectiveIsovalue(v, s.isovalue);
  const Mesh mt = extractIsosurface(v, iso);
  SamplingOptions so;
  static_cast<SamplingSettings&>(so) = defaultSampling(o.spacing);
  ASSERT_GT(so.featureSensitivity, 0.0);
  const RestrictedDelaunay rd = buildRestrictedDelaunay(v, iso, mt, so);
  ASSERT_TRUE(rd.report.ok()) << rd.report.failure;
  const int samples = int(rd.del.points.size());
  const HausdorffDistance d = hausdorffDistance(rd.surface, mt, 3);
  std::printf("%-22s samples %6d initial %6d of MT %6d (%.0f%%), +%d in %d rounds, Hausdorff %.3f / %.3f voxel\n",
              GetParam().c_str(), samples, rd.report.initialSamples, int(mt.vertices.size()),
              100.0 * samples / mt.vertices.size(), rd.report.insertedPoints, rd.report.rounds, d.aToB / o.spacing,
              d.bToA / o.spacing);
  EXPECT_LE(samples, int(mt.vertices.size()) / 2);
  EXPECT_LT(d.value(), o.spacing);
}

INSTANTIATE_TEST_SUITE_P(AllShapes, FeatureSensitiveOnShape, ::testing::ValuesIn(shapeNames()),
                         isocurate::testing::ShapeParamName());

// Gramicidin at 0.5 Å (issue 4's target case), with the default sampling of that grid (the
// feature-sensitive one): at most half the marching-tetrahedra vertices, the guard passes, and
// every significant feature of the full sampling has its sparse twin (same class and mouth
// count, centroid within 1 Å, volume within 10%) and none is left over. Uniform --decimate 3
// fails it (channel 17% smaller), so does --feature-sensitivity 0.05 (85% of the vertices kept).
TEST(FeatureSensitiveSampling, GramicidinAtHalfAngstromSameFeatures) {
  GramicidinCase g = gramicidin(0.5);
  ASSERT_EQ(g.pipeline.sampling.decimation, 0.0);  // the library's SamplingSettings{}: full
  const SurfaceAnalysis full = analyzeSurface(g.padded, g.iso(), g.pipeline);
  static_cast<SamplingSettings&>(g.pipeline.sampling) = defaultSampling(0.5);
  ASSERT_GT(g.pipeline.sampling.featureSensitivity, 0.0);
  const SurfaceAnalysis sparse = analyzeSurface(g.padded, g.iso(), g.pipeline);
  ASSERT_TRUE(full.restricted.report.ok()) << full.restricted.report.failure;
  ASSERT_TRUE(sparse.restricted.report.ok()) << sparse.restricted.report.failure;
  const double kept = double(sparse.restricted.del.points.size()) / full.isosurface.vertices.size();
  std::printf("1GRM 0.5 A: kept %.1f%% of %zu marching-tetrahedra vertices\n", 100 * kept,
              full.isosurface.vertices.size());
  EXPECT_LE(kept, 0.5);
  EXPECT_EQ(sparse.features.check.genus, full.features.check.genus);
  auto significant = [](const FeatureSet& fs) {
    std::vector<const Feature*> out;
    for (const Feature& f : fs.features)
      if (!f.noise) out.push_back(&f);
    return out;
  };
  const auto a = significant(full.features);
  auto b = significant(sparse.features);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a.size(), b.size());
  for (const Feature* f : a) {
    auto twin = std::find_if(b.begin(), b.end(), [&](const Feature* g) {
      return g->type == f->type && g->mouths.size() == f->mouths.size() && distance(g->centroid, f->centroid) < 1.0 &&
             std::abs(g->volume - f->volume) <= 0.1 * f->volume;
    });
    EXPECT_NE(twin, b.end()) << "full feature " << f->id << " (" << f->volume << " A^3, " << f->mouths.size()
                             << " mouths) has no sparse twin";
    if (twin != b.end()) b.erase(twin);
  }
  EXPECT_TRUE(b.empty()) << b.size() << " sparse features without a twin in the full sampling";
}
