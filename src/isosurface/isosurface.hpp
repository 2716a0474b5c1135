#pragma once
// Stage "isosurface": marching tetrahedra on the Freudenthal subdivision (DESIGN.md §3), the
// indexed triangle Mesh, and its topology report.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "common/geometry.hpp"
#include "common/progress.hpp"
#include "volume/volume.hpp"

namespace isocurate {

/// An indexed triangle mesh. Triangles are counter-clockwise seen from outside: for an
/// isosurface the normal cross(b-a, c-a) points from {f >= iso} towards {f < iso}.
struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

struct IsosurfaceOptions {
  /// Use effectiveIsovalue(volume, iso) (default) so no vertex lands on a grid vertex.
  bool nudgeIsovalue = true;
  ProgressFn progress;
};

/// Marching tetrahedra on the 6-tetrahedra Freudenthal split of every grid cube. Vertices are
/// welded (one per crossed grid edge), triangles consistently oriented outward. Pass a padded
/// volume (padVolume) for closed surfaces. Deterministic; parallel over slabs.
///
/// Inside is f >= iso (decided on the float samples). A vertex lies on the Freudenthal edge
/// from grid vertex v along direction d (bit a: +1 along axis a) where the linear interpolation
/// from v reaches iso, so it is on the level set of Interpolant, and each triangle lies in one
/// tetrahedron, on that level set too. Vertices are ordered by (k, j, i, d) of their edge,
/// triangles by (cube k, j, i, tetrahedron in kFreudenthalTetrahedra order); a quad is cut
/// along its shorter diagonal. Oblique and left-handed axes are handled (positions through
/// Volume::toWorld). Throws std::invalid_argument for a non-finite isovalue, a sample count
/// that does not match dims, singular axes, or a non-finite sample at a crossed edge (NaN is
/// outside; it only matters where it touches the surface).
Mesh extractIsosurface(const Volume& volume, double iso, const IsosurfaceOptions& opt = {});

/// Connected components through shared edges. label[t] for each triangle, components numbered
/// from 0 by decreasing triangle count (ties: smallest first triangle).
std::vector<int> triangleComponents(const Mesh& mesh);

/// The sub-mesh of the triangles with component label `component` (vertices renumbered).
Mesh extractComponent(const Mesh& mesh, const std::vector<int>& labels, int component);

/// The component whose enclosed solid contains `point` most tightly (smallest enclosed volume
/// containing it), or whose surface is nearest the point when none contains it. "Contains" is
/// decided by the generalized winding number of the component (|w| > 1/2), so a point in a
/// cavity picks the cavity's wall. Ties: the smaller label. -1 when the mesh has no triangles.
int componentNearPoint(const Mesh& mesh, const std::vector<int>& labels, Vec3 point);

struct ComponentTopology {
  int vertices = 0, triangles = 0, edges = 0;
  int euler = 0;
  int boundaryLoops = 0;  // connected components of the boundary edges
  int genus = 0;   // (2 - χ - boundaryLoops) / 2: (2 - χ) / 2 for a closed orientable component
  double area = 0;
  double volume = 0;  // signed (divergence theorem): positive when oriented outward
  bool closed = false;  // no boundary edges, no non-manifold edges
};

/// Counts are over the surface: `vertices` are those used by a non-degenerate triangle, and
/// degenerate triangles take no part in edges, fans, χ, area or volume (they are only counted).
struct MeshTopology {
  int vertices = 0, triangles = 0, edges = 0;
  int isolatedVertices = 0;   // mesh vertices used by no (non-degenerate) triangle
  int boundaryEdges = 0;      // edges with one triangle
  int nonManifoldEdges = 0;   // edges with three or more triangles
  int nonManifoldVertices = 0;  // vertices whose triangle fan is not a single disk
  int inconsistentEdges = 0;  // manifold edges used twice in the same direction
  int degenerateTriangles = 0;  // repeated vertex index
  int euler = 0;
  double area = 0, volume = 0;
  std::vector<ComponentTopology> components;  // in triangleComponents order
  int totalGenus() const {
    int g = 0;
    for (const auto& c : components) g += c.genus;
    return g;
  }
  bool closedManifold() const {
    return boundaryEdges == 0 && nonManifoldEdges == 0 && nonManifoldVertices == 0 &&
           inconsistentEdges == 0 && degenerateTriangles == 0;
  }
};

/// The topology report. Throws std::invalid_argument on a vertex index out of range.
MeshTopology analyzeMesh(const Mesh& mesh);

/// Two-sided Hausdorff distance, each side the largest distance from a point of one mesh to
/// the other mesh. Approximated from below by sampling each triangle on the barycentric grid
/// with `subdivisions` steps per edge (vertices, edge points, interior points); the error is at
/// most the longest edge / subdivisions. Throws std::invalid_argument when a mesh is empty.
struct HausdorffDistance {
  double aToB = 0, bToA = 0;
  double value() const { return aToB > bToA ? aToB : bToA; }
};
HausdorffDistance hausdorffDistance(const Mesh& a, const Mesh& b, int subdivisions = 4);

}  // namespace isocurate
