#pragma once
// Stage "delaunay": samples P on the level set Σ, Del(P) with inside/outside cell labels, and the
// restricted Delaunay surface Σ_P (DESIGN.md §4, paper §3.1). Output is a plain value type: the
// triangulation's combinatorics and labels, so later stages never touch CGAL handles.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "common/progress.hpp"
#include "common/uninitialized.hpp"
#include "isosurface/isosurface.hpp"
#include "volume/volume.hpp"

namespace isocurate {

/// Del(P) as arrays. The triangulation covers the 3-sphere: CGAL's infinite vertex is the
/// vertex kInfinite, and the cells incident to it (one per convex-hull facet) are the
/// "infinite cells". Cells are positively oriented (orientation(v0,v1,v2,v3) > 0 for finite
/// cells); neighbors[c][i] is the cell across the facet opposite vertex i. The rows are
/// vectors whose resize leaves new rows unset: the export writes every row in parallel, so
/// those writes, not a serial fill before them, first touch the pages.
struct Tetrahedralization {
  static constexpr int kInfinite = -1;
  using Rows = UninitializedVector<std::array<int, 4>>;
  std::vector<Vec3> points;
  Rows cells;
  Rows neighbors;

  bool isInfinite(int c) const {
    const auto& v = cells[c];
    return v[0] < 0 || v[1] < 0 || v[2] < 0 || v[3] < 0;
  }
  int cellCount() const { return int(cells.size()); }
  /// Index of `cell` among the neighbours of neighbors[c][i] (the mirror facet).
  int mirrorIndex(int c, int i) const {
    const int n = neighbors[c][i];
    for (int j = 0; j < 4; ++j)
      if (neighbors[n][j] == c) return j;
    return -1;
  }
};

/// Vertices of the facet opposite vertex i of a cell, ordered so that the normal by the
/// right-hand rule points out of the cell (away from vertex i).
constexpr std::array<std::array<int, 3>, 4> kOutwardFacet{{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}};

/// A triangle of Σ_P: the facet `facet` (opposite that vertex) of the inside cell `cell`.
struct RestrictedFacet {
  int cell = -1;
  int facet = -1;
};

/// The sampling's parameters: what a report records to reproduce a run.
struct SamplingSettings {
  /// Decimation of the (welded) marching-tetrahedra vertices before triangulation, in voxels:
  /// a vertex is dropped when a kept vertex lies within its sample radius. 0 keeps every vertex.
  /// Without `featureSensitivity` the radius is `decimation` everywhere (uniform Poisson disk).
  double decimation = 0.0;
  /// Feature-sensitive sampling (paper [23]; see sampling.cpp): with ε > 0 the sample radius at
  /// a vertex is min(decimation voxels, ε × lfs) where lfs estimates the local feature size
  /// (radius of curvature, half the thickness of the solid and half the gap to the next sheet,
  /// each measured along the normal): sparse on flat parts far from other sheets, dense in
  /// narrow channels, thin walls and creases. Refinement and its topology guard restore what
  /// the estimate misses.
  double featureSensitivity = 0.0;
  /// With featureSensitivity: every vertex whose lfs is below this many voxels is kept (narrow
  /// openings stay as dense as the full sampling). 0: none.
  double keepBelow = 0.0;
  /// Refinement criterion (a): a restricted facet whose surface Delaunay ball radius exceeds
  /// `sizeBound` voxels gets its Voronoi-edge/Σ crossing inserted.
  double sizeBound = 2.0;
  /// Refinement passes before giving up (the result then reports failure).
  int maxRounds = 10;
};

/// The feature-sensitive sampling (decimate 3 voxels, ε = 0.2, keep below 2.5 voxels). Measured
/// with bench/compare_sampling.py against three sub-voxel shifts of the full sampling, whose
/// common ("robust") features are what any sampling of that grid can be asked to reproduce: at
/// 0.5 Å it keeps 46% (1EVE) and 38% (1GRM) of the marching-tetrahedra vertices, matches every
/// robust feature of both and 34 of 1EVE's 39 in all (the shifted grids match 26-31). Larger ε
/// keeps fewer (0.5: 40% of 1EVE) but breaks the flow complex of smooth sheets: the torus and
/// double torus at 0.5 Å with 2% of their vertices gain spurious chamber-less loops.
SamplingSettings featureSensitiveSampling();

/// Grids whose smallest voxel edge is at most this (Å) get featureSensitiveSampling() by default.
/// Coarser grids keep every vertex: there the sparse Σ_P chords a feature a few voxels across
/// (with ε = 0.5 a sphere of 8 voxels lost 8% of its volume, a double torus at 1 Å gained
/// spurious tunnels), and at 1 Å proteins keep 82-89% of their vertices anyway (1GRM, 1EVE, GroEL).
inline constexpr double kFeatureSensitiveMaxVoxel = 0.5;

/// The default sampling of a grid with smallest voxel edge `voxel` (Å): feature-sensitive on
/// fine grids (issue 4's target, proteins at 0.5 Å), every marching-tetrahedra vertex otherwise.
SamplingSettings defaultSampling(double voxel);

struct SamplingOptions : SamplingSettings {
  ProgressFn progress;
};

/// Wall time of each part of buildRestrictedDelaunay (seconds, all rounds): for benchmarks and
/// the CLI's timing lines. `triangulation` is CGAL's insertion alone.
struct SamplingTimes {
  double initialSamples = 0;  // welding and decimation of the marching-tetrahedra vertices
  double triangulation = 0;   // Delaunay insertion (initial range + refinement batches)
  double exportCells = 0;     // the triangulation copied into Tetrahedralization
  double labels = 0;          // circumcenters of the cells and their inside/outside labels
  double surface = 0;         // Σ_P, its manifold check and topology
  double refinement = 0;      // Voronoi-edge/Σ crossings to insert
};

/// What refinement did and whether Σ_P is what it must be.
struct SamplingReport {
  SamplingSettings settings;  // the ones used, so that a report says how to reproduce it
  int initialSamples = 0;       // after decimation
  int isosurfaceVertices = 0;   // marching-tetrahedra vertices offered
  int insertedPoints = 0;       // by refinement, all rounds
  int vertices = 0;  // of Del(P): the points less exact duplicates (one vertex for equal points)
  int rounds = 0;
  int targetedRounds = 0;  // rounds that refined only the Σ_P components of the wrong topology
  int uncoveredSamples = 0;  // samples farther than half a voxel from Σ_P (none on Σ_P) at the end
  /// Isosurface components without exactly one Σ_P component of their χ, and of those the ones
  /// with none (locateTopologyMismatch), at the last closed-manifold round.
  int unmatchedComponents = 0, lostComponents = 0;
  bool closedManifold = false;  // Σ_P: every edge in 2 triangles, every vertex a single disk
  bool topologyMatches = false; // Σ_P's components and χ equal the isosurface's, one by one
  int components = 0, euler = 0;            // of Σ_P
  int targetComponents = 0, targetEuler = 0;  // of the isosurface
  int badEdges = 0, badVertices = 0;        // non-manifold edges / vertices left
  std::string failure;  // empty on success, else why the guard failed
  SamplingTimes times;
  bool ok() const { return closedManifold && topologyMatches; }
};

struct RestrictedDelaunay {
  Tetrahedralization del;
  std::vector<std::uint8_t> inside;  // per cell: interpolant at the circumcenter >= iso
  std::vector<RestrictedFacet> facets;  // Σ_P
  Mesh surface;  // Σ_P (outward orientation): triangle t is facets[t]; vertices compacted
  std::vector<int> surfaceSample;  // surface vertex -> index into del.points
  double isovalue = 0;
  SamplingReport report;
};

/// Samples the level set {f = iso} of `padded` starting from the vertices of `isosurface` (its
/// marching-tetrahedra surface), triangulates, labels and refines until Σ_P is a closed
/// 2-manifold with the isosurface's components and Euler characteristic, or maxRounds pass.
/// Never silently wrong: check report.ok().
RestrictedDelaunay buildRestrictedDelaunay(const Volume& padded, double iso, const Mesh& isosurface,
                                           const SamplingOptions& opt = {});

/// The labelled triangulation of exactly these points (no sampling, no refinement): for tests
/// and for re-labelling after curation.
RestrictedDelaunay triangulateAndLabel(const Volume& padded, double iso, std::vector<Vec3> points);

/// Circumcenter of finite cell c (floating point; used for labels and attributes, never for
/// combinatorial decisions, which go through exact predicates).
Vec3 circumcenter(const Tetrahedralization& t, int c);

/// Inside/outside label of every cell: interpolant at the circumcenter >= iso; infinite cells
/// and circumcenters outside the grid are outside (DESIGN.md §4).
std::vector<std::uint8_t> labelCells(const Tetrahedralization& t, const Volume& padded, double iso);
/// Samples where Σ_P is not a closed 2-manifold: endpoints of edges not in exactly two of its
/// triangles, and vertices whose triangles do not form one disk.
std::vector<int> nonManifoldSamples(const RestrictedDelaunay& rd);

/// Σ_P from the cell labels (re-run after labels change, e.g. by curation).
void extractRestrictedSurface(RestrictedDelaunay& rd);

}  // namespace isocurate
