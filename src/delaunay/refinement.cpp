// The refinement loop of DESIGN.md §4: insert Voronoi-edge/Σ crossings until Σ_P is a closed
// 2-manifold with the isosurface's components and Euler characteristic.
#include <algorithm>
#include <chrono>
#include <optional>
#include <tuple>
#include <type_traits>

#include "delaunay/delaunay.hpp"
#include "delaunay/detail_cgal.hpp"
#include "delaunay/detail_sampling.hpp"

namespace isocurate {

using detail::Delaunay;

namespace {

/// Runs f and adds its wall time to `seconds`.
template <class F>
auto timed(double& seconds, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  if constexpr (std::is_void_v<decltype(f())>) {
    f();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } else {
    auto r = f();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }
}

/// Components and χ of a non-manifold Σ_P (a manifold one's come from manifoldComponents).
std::pair<int, int> nonManifoldTopology(const Mesh& m) {
  const MeshTopology topo = analyzeMesh(m);
  return {int(topo.components.size()), topo.euler};
}

}  // namespace

RestrictedDelaunay buildRestrictedDelaunay(const Volume& padded, double iso, const Mesh& isosurface,
                                           const SamplingOptions& opt) {
  const MeshTopology target = analyzeMesh(isosurface);
  const double voxel = std::min({padded.spacing().x, padded.spacing().y, padded.spacing().z});
  RestrictedDelaunay rd;
  rd.isovalue = iso;
  SamplingReport& rep = rd.report;
  rep.settings = static_cast<const SamplingSettings&>(opt);
  SamplingTimes& time = rep.times;
  std::vector<int> sampleSource;  // per initial sample: its marching-tetrahedra vertex
  std::vector<Vec3> points = timed(
      time.initialSamples, [&] { return detail::initialSamples(isosurface, padded, iso, opt, voxel, &sampleSource); });

  rep.isosurfaceVertices = int(isosurface.vertices.size());
  rep.initialSamples = int(points.size());
  rep.targetComponents = int(target.components.size());
  rep.targetEuler = target.euler;

  Delaunay dt;
  report(opt.progress, "Delaunay triangulation", 0.0);
  timed(time.triangulation, [&] { detail::insertPoints(dt, points, 0); });
  double sizeBound = opt.sizeBound * voxel;
  // During refinement rd.del is numbered by CGAL's cell slots, so a round rewrites only what
  // the last batch changed (compactSlots at the end gives exportTriangulation's numbering).
  std::vector<detail::InsertedVertex> inserted;
  detail::SlotChanges changes;
  detail::CellCenters centers;
  detail::SurfaceTracker surface;
  std::vector<int> isosurfaceLabels;  // triangleComponents(isosurface), when a round needs them
  rd.del.points = std::move(points);
  for (int round = 0;; ++round) {
    timed(time.exportCells, [&] {
      if (round == 0) detail::buildSlots(dt, rd.del, changes);
      else detail::updateSlots(dt, inserted, rd.del, changes);
    });
    // A cell that survived the insertion has the same vertices, so the same circumcenter and
    // label: only the cells of the conflict zones are evaluated again. The circumcenters serve
    // the labels and the crossing searches.
    timed(time.labels, [&] { detail::relabelSlots(rd.del, changes, centers, padded, iso, rd.inside); });
    // The mesh of Σ_P is built for the topology of a manifold round and for the result.
    bool meshBuilt = false;
    const detail::ManifoldCheck check = timed(time.surface, [&] {
      std::vector<int> renamed;
      for (const detail::InsertedVertex& v : inserted)
        if (!v.isNew) renamed.push_back(v.previous);
      return surface.update(rd, changes, renamed, meshBuilt);
    });
    rep.closedManifold = check.badEdges == 0 && check.badVertices == 0;
    rep.badEdges = check.badEdges;
    rep.badVertices = check.badVertices;
    rep.rounds = round;
    auto buildMesh = [&] {
      if (!meshBuilt) timed(time.surface, [&] { surface.buildMesh(rd); });
      meshBuilt = true;
    };
    // The topology decides a manifold round; a non-manifold one only matters when it is the last.
    // Equal totals are not enough: a lost component and a split one elsewhere balance (emd_1832:
    // a 0.06 Å blob, one grid vertex above the isovalue, whose samples the near-duplicate merge
    // had made one, against a component split in two), so equal totals are checked component by
    // component (locateTopologyMismatch), which also says where to refine.
    std::optional<detail::TopologyMismatch> mismatch;
    // When every vertex link is one directed cycle (checkManifold) Σ_P is a closed oriented
    // 2-manifold: its edge-connected components are its vertex-connected ones and E = 3F/2, so
    // one union-find (manifoldComponents) gives what analyzeMesh would, and serves the check.
    auto recordTopology = [&] {
      buildMesh();
      if (!rep.closedManifold) {
        timed(time.surface, [&] { std::tie(rep.components, rep.euler) = nonManifoldTopology(rd.surface); });
        rep.topologyMatches = rep.components == rep.targetComponents && rep.euler == rep.targetEuler;
        return;
      }
      const detail::ManifoldComponents sigma = timed(time.surface, [&] { return detail::manifoldComponents(rd.surface); });
      rep.components = sigma.count();
      rep.euler = 0;
      for (int e2 : sigma.euler2) rep.euler += e2 / 2;
      timed(time.refinement, [&] {
        if (isosurfaceLabels.empty()) isosurfaceLabels = triangleComponents(isosurface);
        mismatch = detail::locateTopologyMismatch(rd, isosurface, isosurfaceLabels, target.components, sampleSource,
                                                  sigma, voxel);
      });
      rep.unmatchedComponents = mismatch->unmatched;
      rep.lostComponents = mismatch->lost;
      rep.topologyMatches =
          rep.components == rep.targetComponents && rep.euler == rep.targetEuler && mismatch->unmatched == 0;
    };
    if (rep.closedManifold) recordTopology();
    report(opt.progress, "Delaunay refinement", std::min(1.0, double(round) / opt.maxRounds));
    if (rep.ok() || round >= opt.maxRounds) {
      if (!rep.closedManifold) recordTopology();
      break;
    }
    // A manifold of the wrong topology: insert the crossings of every facet of the Σ_P components
    // that do not match their isosurface component, and the marching-tetrahedra vertices of the
    // components Σ_P lost that are not samples yet (only of the lost ones: a split or a handle is
    // refined by its crossings, and testing every vertex of GroEL's unmatched main component
    // against the triangulation cost seconds). Only when none can be pointed at or they
    // yield nothing, tighten the size bound everywhere (DESIGN.md §4). The global halving alone
    // sent the 3PQR X-ray map from 5k to 1.4M inserted points for one spurious component.
    std::vector<Vec3> added;
    if (rep.closedManifold) {
      timed(time.refinement, [&] {
        for (const Vec3& p : mismatch->lostVertices)
          if (!detail::isVertexAt(dt, p)) added.push_back(p);
        const bool targeted = mismatch->unmatched > mismatch->lost;  // some unmatched one has Σ_P samples
        rep.targetedRounds += targeted || !added.empty();
        if (!targeted) return;
        detail::ManifoldCheck focus;
        focus.nearBad = mismatch->samples;
        std::vector<Vec3> crossings = detail::refinementPoints(rd, centers, padded, iso, focus, sizeBound, voxel);
        added.insert(added.end(), crossings.begin(), crossings.end());
      });
      if (added.empty()) sizeBound *= 0.5;
    }
    if (added.empty())
      added = timed(time.refinement, [&] { return detail::refinementPoints(rd, centers, padded, iso, check, sizeBound, voxel); });
    while (added.empty() && rep.closedManifold && sizeBound > 0.05 * voxel) {
      sizeBound *= 0.5;
      added =
          timed(time.refinement, [&] { return detail::refinementPoints(rd, centers, padded, iso, check, sizeBound, voxel); });
    }
    if (added.empty()) {
      if (!rep.closedManifold) recordTopology();
      break;
    }
    const int first = int(rd.del.points.size());
    rd.del.points.insert(rd.del.points.end(), added.begin(), added.end());
    rep.insertedPoints += int(added.size());
    inserted.clear();
    timed(time.triangulation, [&] { detail::insertPoints(dt, rd.del.points, first, &inserted); });
  }
  timed(time.exportCells, [&] { detail::compactSlots(rd, changes); });
  if (rep.closedManifold) rep.uncoveredSamples = detail::uncoveredSamples(rd, 0.5 * voxel);
  rep.vertices = int(dt.number_of_vertices());
  report(opt.progress, "Delaunay refinement", 1.0);
  if (!rep.ok()) {
    rep.failure = !rep.closedManifold
                      ? "restricted Delaunay surface is not a closed 2-manifold (" +
                            std::to_string(rep.badEdges) + " bad edges, " + std::to_string(rep.badVertices) +
                            " bad vertices) after " + std::to_string(rep.rounds) + " refinement rounds"
                      : "restricted Delaunay surface has " + std::to_string(rep.components) +
                            " components and Euler characteristic " + std::to_string(rep.euler) +
                            ", the isosurface " + std::to_string(rep.targetComponents) + " and " +
                            std::to_string(rep.targetEuler) + "; " + std::to_string(rep.unmatchedComponents) +
                            " isosurface components unmatched (" + std::to_string(rep.lostComponents) +
                            " lost) after " + std::to_string(rep.rounds) + " refinement rounds";
  }
  return rd;
}

}  // namespace isocurate
