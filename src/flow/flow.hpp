#pragma once
// Stage "flow": the critical points of the distance function h_P, the discrete flow between
// Delaunay cells, the basins (stable manifolds) of the maxima including the maximum at infinity
// m∞, the index-2 saddles' unstable manifolds and stable-manifold patches, and the incidence
// graph of the paper (§2.3, §3.2; DESIGN.md §5–§6).
//
// Every combinatorial decision is a sign test by CGAL's exact predicates (Epick):
//   the circumcenter of cell σ lies beyond its facet f  <=>  the vertex of σ opposite f lies
//   strictly inside the diametral sphere of f (side_of_bounded_sphere with three points).
// Symbolic tie-break: a point ON a diametral sphere counts as not inside. Each such tie is
// evaluated in exactly one place (the pair cell/facet, or triangle/edge), so it is decided once.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "common/union_find.hpp"
#include "delaunay/delaunay.hpp"

namespace isocurate {

/// Where a critical point lies relative to Σ (paper §3.2).
enum class Location : std::uint8_t { Interior, Exterior, Straddling };
const char* locationName(Location l);

/// A maximum of h_P: a finite cell containing its circumcenter (DESIGN.md §5), or m∞.
struct Maximum {
  int cell = -1;          // -1 for m∞
  Vec3 position{};        // circumcenter
  double h = 0;           // circumradius (infinite for m∞)
  Location location = Location::Exterior;  // Interior or Exterior (never straddling)
  bool atInfinity = false;
  /// Not a critical point of h_P but the end of a flow cut at Σ (see cutFlowAtSurface).
  bool cut = false;
};

/// An index-2 saddle: a finite Delaunay triangle that contains its circumcenter and that
/// neither adjacent cell flows across, i.e. its dual Voronoi edge pierces it.
struct IndexTwoSaddle {
  int cell = -1;   // one of the two cells of the triangle
  int facet = -1;  // the triangle is the facet of `cell` opposite this vertex index
  std::array<int, 3> vertices{};
  Vec3 position{};  // circumcenter of the triangle
  double h = 0;     // circumradius of the triangle
  Location location = Location::Exterior;  // by the labels of its two cells
  /// Its unstable manifold: the maxima reached by flowing from its two cells. Index into
  /// FlowComplex::maxima (0 is m∞). Equal when both sides reach the same maximum.
  std::array<int, 2> maxima{-1, -1};
  // Its stable-manifold patch is FlowComplex::patches' patch of the same index.
};

/// An index-1 saddle: a Gabriel Delaunay edge (its diametral ball holds no sample).
struct IndexOneSaddle {
  std::array<int, 2> vertices{};
  double h = 0;  // half the edge length
  Location location = Location::Exterior;
};

struct FlowComplex;

/// The stable-manifold patches of the index-2 saddles, patch s for saddle s, approximated
/// (DESIGN.md §6) by the interface triangles between its two basins that are connected to it
/// through shared edges, split between the saddles on the same interface by breadth-first growth
/// from each saddle. Compressed rows (millions of patches on large inputs: two arrays, not two
/// vectors per patch).
class StableManifoldPatches {
 public:
  int size() const { return int(triangleStart_.size()) - 1; }
  /// The (cell, facet) pairs of patch p.
  std::span<const std::array<int, 2>> triangles(int p) const {
    return {triangles_.data() + triangleStart_[p], triangles_.data() + triangleStart_[p + 1]};
  }
  /// The samples of patch p's triangles, sorted.
  std::span<const int> vertices(int p) const {
    return {vertices_.data() + vertexStart_[p], vertices_.data() + vertexStart_[p + 1]};
  }

 private:
  friend void computePatches(const RestrictedDelaunay&, FlowComplex&);
  std::vector<int> triangleStart_{0}, vertexStart_{0};
  std::vector<std::array<int, 2>> triangles_;
  std::vector<int> vertices_;
};

/// Incidence graph over C2 ∪ C3 (paper §3.2): red edges saddle–interior maximum, green edges
/// saddle–exterior maximum (m∞ included), blue edges saddle–saddle with touching patches.
struct IncidenceGraph {
  struct Edge {
    int saddle, maximum;
  };
  std::vector<Edge> red, green;
  std::vector<std::array<int, 2>> blue;  // saddle pairs, first < second
};

struct FlowStatistics {
  int twoFacetCells = 0;    // cells whose circumcenter lies beyond two facets
  int threeFacetCells = 0;  // beyond three (never expected)
  int cutOutsideToInside = 0;  // outside cells whose flow crossed Σ into an inside cell
  int cutInsideToOutside = 0;  // and the reverse
  int cutMaxima = 0;        // cells left without an uphill same-side neighbour
  int equalRadiusSteps = 0; // flow steps between co-spherical cells (radius not increasing)
  int brokenCycles = 0;     // cycles of the flow broken (must be 0; see computeFlow)
};

struct FlowComplex {
  static constexpr int kInfinityMaximum = 0;  // maxima[0] is m∞
  /// Per cell: the cell it flows into, -1 for a maximum; infinite cells: -1 (they are m∞).
  std::vector<int> flowTo;
  /// Per cell: the maximum whose basin holds it (index into maxima).
  std::vector<int> basin;
  std::vector<Maximum> maxima;
  std::vector<IndexTwoSaddle> saddles;
  StableManifoldPatches patches;
  IncidenceGraph graph;
  std::vector<IndexOneSaddle> indexOneSaddles;
  int minima = 0;  // the samples
  FlowStatistics stats;
};

struct FlowOptions {
  /// Cut the flow at Σ (see cutFlowAtSurface). Off gives the raw flow of h_P.
  bool cutAtSurface = true;
  bool computePatches = true;
  bool computeIndexOneSaddles = true;
};

/// The flow complex of h_P on the labelled triangulation.
///
/// Flow rule: a non-maximum cell flows across a facet it lies beyond. With two such facets (the
/// majority case) it takes the facet holding its driver, the point of the cell nearest its
/// circumcenter; when the driver lies on their common edge, the facet whose plane the
/// circumcenter lies farther beyond; remaining ties: the lower facet index. The driver is found in
/// floating point: any of the candidate facets is a valid flow step (the circumradius grows
/// across either), so the choice needs determinism, not exactness.
///
/// Flow across Σ (DESIGN.md §7): the flow of h_P can carry an outside cell into an inside one
/// (and the reverse) because P only samples Σ; the flow of h_Σ never crosses Σ. With
/// cutAtSurface, such a cell flows instead into the neighbour on its own side of Σ with the
/// largest circumradius above its own (an infinite neighbour counts as infinitely large); when
/// there is none it becomes a `cut` maximum. So outside basins hold only outside cells and
/// volumes, walls and mouths of the features do not leak through Σ.
FlowComplex computeFlow(const RestrictedDelaunay& rd, const FlowOptions& opt = {});

/// Betti numbers of the closure of a set of cells of Del(P) ∪ {infinite cells}, a subcomplex
/// of the triangulated 3-sphere. b0 from the 1-skeleton, b2 by Alexander duality (components of
/// the complement, connected through facets, minus one), b1 = b0 + b2 − χ.
struct CellSetHomology {
  int b0 = 0, b1 = 0, b2 = 0;
  long long euler = 0;
};
/// The cells outside a set, joined through shared facets (their components give b2), kept to be
/// extended to the complement of a subset instead of joined again.
struct ComplementComponents {
  UnionFind uf{0};
  long long merges = 0;  // joins that merged two components
};
/// `components`, when given, receives the partition of the vertices (the infinite vertex as
/// t.points.size()) into the components of the set's 1-skeleton, other vertices alone.
/// `complement`, when given, receives the complement's components; with `joined`, it holds
/// those of the cells `joined` marks, the complement of a superset of inSet, and is extended to
/// inSet's complement (only the cells newly outside the set are visited).
CellSetHomology cellSetHomology(const Tetrahedralization& t, const std::vector<std::uint8_t>& inSet,
                                UnionFind* components = nullptr, ComplementComponents* complement = nullptr,
                                const std::vector<std::uint8_t>* joined = nullptr);

}  // namespace isocurate
