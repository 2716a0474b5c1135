#pragma once
// Internal pieces of the delaunay stage: initial samples, the manifold check of Σ_P and the
// refinement points (DESIGN.md §4).
#include <array>
#include <limits>
#include <vector>

#include "delaunay/delaunay.hpp"
#include "common/uninitialized.hpp"

namespace isocurate::detail {

struct SlotChanges;  // detail_cgal.hpp

/// Marching-tetrahedra vertices, near-duplicates merged, optionally decimated (uniformly, or
/// feature-sensitively by localFeatureSize). `source`, if given, receives each sample's vertex.
std::vector<Vec3> initialSamples(const Mesh& isosurface, const Volume& padded, double iso,
                                 const SamplingOptions& opt, double voxel, std::vector<int>* source = nullptr);

/// Estimated local feature size at every vertex of the marching-tetrahedra surface (Å), capped
/// at `reach`: the smallest of the radius of curvature (from the normal turning between
/// neighbours), half the distance along the inward normal to where the solid ends, and half the
/// distance along the outward normal to the next sheet. Each bounds the distance to the medial
/// axis from above for the direction it probes.
std::vector<double> localFeatureSize(const Mesh& isosurface, const Volume& padded, double iso, double reach,
                                     double voxel);

/// The components of a closed 2-manifold (Σ_P when it passes the manifold check): per vertex its
/// component, per component its vertices and 2χ = 2V - F (E = 3F/2), from one union-find.
struct ManifoldComponents {
  std::vector<int> of;  // per vertex
  std::vector<int> size, euler2;
  int count() const { return int(size.size()); }
};
ManifoldComponents manifoldComponents(const Mesh& m);

/// Where a closed-manifold Σ_P differs from the isosurface's topology. Every sample lies on the
/// isosurface (marching-tetrahedra vertices, and crossings of the same PL interpolant), so each
/// Σ_P component belongs to the isosurface component holding most of its samples: the component
/// of the marching-tetrahedra vertex a sample was taken from (`sampleSource`, per point of
/// rd.del, -1 or missing for refinement points), or for a Σ_P component of refinement points only,
/// of their nearest marching-tetrahedra vertices. An isosurface component is matched when exactly
/// one Σ_P component belongs to it and their Euler characteristics agree. `sigma`:
/// manifoldComponents(rd.surface).
struct TopologyMismatch {
  std::vector<std::uint8_t> samples;  // per point of rd.del: on a Σ_P component of an unmatched one
  int unmatched = 0;                  // isosurface components not matched
  int lost = 0;                       // of those, with no Σ_P component at all
  std::vector<Vec3> lostVertices;     // the marching-tetrahedra vertices of the lost ones
};
TopologyMismatch locateTopologyMismatch(const RestrictedDelaunay& rd, const Mesh& isosurface,
                                        const std::vector<int>& isosurfaceComponent,
                                        const std::vector<ComponentTopology>& components,
                                        const std::vector<int>& sampleSource, const ManifoldComponents& sigma,
                                        double voxel);

/// Samples that Σ_P does not come near: points of rd.del (all on Σ) that are no vertex of Σ_P and
/// lie farther than `reach` from every vertex of it. Such a sample's Voronoi cell holds part of Σ
/// but none of its Voronoi edges changes label, so Σ_P cuts that part off (emd_1832's 0.06 Å blob
/// before the guard matched components one by one: 1.4 voxels). Reported, not refined.
int uncoveredSamples(const RestrictedDelaunay& rd, double reach);

/// rd.surface and rd.surfaceSample from rd.facets: the surface vertices numbered by first use
/// over the facets' corners. `slot` is per-point scratch, kUnusedPoint everywhere before and
/// after (kept across calls, it is not allocated and paged in again for each mesh).
constexpr int kUnusedPoint = std::numeric_limits<int>::max();
void buildSurfaceMesh(RestrictedDelaunay& rd, std::vector<int>& slot);
void buildSurfaceMesh(RestrictedDelaunay& rd);

struct ManifoldCheck {
  int badEdges = 0;     // edges of Σ_P not in exactly two triangles
  int badVertices = 0;  // samples whose restricted triangles are not one closed disk
  std::vector<std::uint8_t> badPoint;  // per point of the triangulation
  std::vector<std::uint8_t> nearBad;   // per point: bad, or on a triangle of Σ_P with a bad vertex
  /// With `nearBadCellsKnown` (SurfaceTracker's checks): the slots with a nearBad vertex, in
  /// order, so that refinementPoints skips the other settled facets without reading their rows.
  bool nearBadCellsKnown = false;
  std::vector<int> nearBadCells;
};
/// From rd.surface.
ManifoldCheck checkManifold(const RestrictedDelaunay& rd);

/// Σ_P (rd.facets, in slot order) and its manifold check during refinement, from the slot rows:
/// after an update only the facets of the cells it changed and the links of their vertices are
/// evaluated again (a vertex whose star is unchanged has the same restricted triangles).
class SurfaceTracker {
 public:
  /// When an update creates more than this fraction of the cells, the whole surface is checked.
  static constexpr double kDefaultWholeSurfaceAbove = 0.125;
  explicit SurfaceTracker(double wholeSurfaceAbove = kDefaultWholeSurfaceAbove) : wholeSurfaceAbove_(wholeSurfaceAbove) {}
  /// After updateSlots/buildSlots and relabelSlots; `renamed`: indices that stopped being
  /// vertices (a duplicate's vertex took the new index). `meshBuilt`: whether rd.surface was
  /// rebuilt too (it is when most of Σ_P changed, as the whole-surface check is faster then).
  ManifoldCheck update(RestrictedDelaunay& rd, const SlotChanges& changes, const std::vector<int>& renamed,
                       bool& meshBuilt);
  /// check.nearBadCells from check.nearBad (update sets them; public for tests).
  void findNearBadCells(const Tetrahedralization& t, ManifoldCheck& check);
  /// buildSurfaceMesh with the tracker's scratch.
  void buildMesh(RestrictedDelaunay& rd) { buildSurfaceMesh(rd, meshSlot_); }

 private:
  void starTriangles(const Tetrahedralization& t, int p, std::vector<int>& star,
                     std::vector<std::array<int, 3>>& out) const;
  double wholeSurfaceAbove_;
  std::vector<std::uint8_t> mask_;  // per slot: bit i when facet i is restricted
  std::vector<int> cellOf_;         // per point: a live slot with it as a vertex (−1: none)
  std::vector<std::uint8_t> bad_;   // per point: its restricted triangles are not one disk
  std::vector<RestrictedFacet> spare_;  // the last round's facets: memory for the next list
  // Per slot and per point, clear between updates and findNearBadCells (reused: fresh memory
  // costs page faults).
  std::vector<std::uint8_t> dirty_, touched_;
  std::vector<int> meshSlot_;  // buildSurfaceMesh's
};

/// Per cell (slot) of the current round: its circumcenter (unset for infinite cells), whether it is
/// infinite, and bit i of `settled` when restricted facet i yields no point by the size
/// criterion at `settledBound` (both end balls of its Voronoi edge within it, no crossing, or a
/// crossing whose ball is within it). A cell that survives an insertion keeps them (same
/// vertices and coordinates); `settled` only across facets whose neighbour survived too, so the
/// whole Voronoi edge is unchanged and the crossing search would repeat itself.
struct CellCenters {
  UninitializedVector<Vec3> center;  // 24 bytes a slot: paged in by the parallel writes
  std::vector<std::uint8_t> infinite, settled;
  double settledBound = -1;
};
/// Brings cc up to date with the last updateSlots/buildSlots (circumcenters of the created
/// cells, each computed once per cell and kept for the crossing searches), and in the same pass
/// labels those cells from them; a survivor keeps its label (same vertices, same circumcenter),
/// a free slot is outside.
void relabelSlots(const Tetrahedralization& t, const SlotChanges& changes, CellCenters& cc, const Volume& padded,
                  double iso, std::vector<std::uint8_t>& inside);

/// Voronoi-edge/Σ crossings of the restricted facets that violate a criterion: surface
/// Delaunay ball radius above sizeBound (a) or a vertex near where Σ_P is not a disk
/// (check.nearBad, b).
/// Updates cc.settled and cc.settledBound to this call's size bound.
std::vector<Vec3> refinementPoints(const RestrictedDelaunay& rd, CellCenters& cc, const Volume& padded,
                                   double iso, const ManifoldCheck& check, double sizeBound, double voxel);

}  // namespace isocurate::detail
