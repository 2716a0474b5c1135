#pragma once
// Internal pieces of the delaunay stage: initial samples, the manifold check of Σ_P and the
// refinement points (DESIGN.md §4).
#include <vector>

#include "delaunay/delaunay.hpp"

namespace isocurate::detail {

/// Marching-tetrahedra vertices, near-duplicates merged, optionally decimated.
std::vector<Vec3> initialSamples(const Mesh& isosurface, double decimation, double voxel);

struct ManifoldCheck {
  int badEdges = 0;     // edges of Σ_P not in exactly two triangles
  int badVertices = 0;  // samples whose restricted triangles are not one closed disk
  std::vector<std::uint8_t> badPoint;  // per point of the triangulation
};
ManifoldCheck checkManifold(const RestrictedDelaunay& rd);

/// Voronoi-edge/Σ crossings of the restricted facets that violate a criterion: surface
/// Delaunay ball radius above sizeBound (a) or a vertex where Σ_P is not a disk (b).
std::vector<Vec3> refinementPoints(const RestrictedDelaunay& rd, const Volume& padded, double iso,
                                   const ManifoldCheck& check, double sizeBound, double voxel);

}  // namespace isocurate::detail
