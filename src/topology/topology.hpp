#pragma once
// Stage "topology": the contour tree of a volume (paper §2.1), its simplification and branch
// decomposition, the Betti numbers of the contour each arc carries (Pascucci & Cole-McLaughlin),
// the topology spectrum (components, genus, voids, area, volume per isovalue: the contour
// spectrum of Bajaj, Pascucci & Schikore) and topology-guided isovalue selection.
//
// Conventions (DESIGN.md §3), shared with the isosurface stage:
//  - the function is the PL interpolant on the Freudenthal subdivision of the grid, padded with
//    one layer below every sample (padVolume) so the outside is one region and every contour is
//    a closed surface;
//  - level sets are superlevel sets {f >= iso}: a sample equal to the isovalue is inside;
//  - ties are broken by simulation of simplicity: vertices are ordered by (value, index).
//    The contour at isovalue `iso` is therefore carried by the arcs with
//    value(lower) < iso <= value(upper), and their number equals the number of components of
//    the marching-tetrahedra surface at effectiveIsovalue(volume, iso), exactly.
// "Up" means towards larger values. Lowering the isovalue grows the solid {f >= iso}.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "common/pages.hpp"
#include "common/progress.hpp"
#include "common/uninitialized.hpp"
#include "volume/volume.hpp"

namespace isocurate {

// ---------------------------------------------------------------------------------------------
// Contour tree

enum class NodeKind : std::uint8_t {
  Maximum,  // a contour is born (up-degree 0)
  Minimum,  // a contour dies: a cavity of the solid closes (down-degree 0)
  Join,     // contours merge as the isovalue decreases (up-degree >= 2, down-degree 1)
  Split,    // a contour splits as the isovalue decreases (up-degree 1, down-degree >= 2)
  Saddle,   // up-degree >= 2 and down-degree >= 2 (several events at one vertex)
  Genus,    // up 1, down 1: the contour keeps its identity but its genus changes
  Outside,  // the root: the padding outside the grid, below every sample
};
const char* nodeKindName(NodeKind kind);

/// 16 bytes: noisy maps have a node for every second sample, so the node list is a large share of
/// the tree's memory. Grid coordinates and positions are derived (ContourTree::grid/position).
struct ContourTreeNode {
  double value = 0;          // f at the vertex; for Outside the padding value (below the data)
  std::int32_t vertex = -1;  // Volume::index of the vertex (volumes have < 2^31 samples); -1: Outside
  NodeKind kind = NodeKind::Maximum;
  std::uint8_t upDegree = 0, downDegree = 0;  // at most the 14 neighbours' components
};
static_assert(sizeof(ContourTreeNode) == 16);

struct ContourTreeArc {
  int upper = -1, lower = -1;  // node ids; (value, vertex) of upper > that of lower
  std::int64_t vertices = 0;   // grid samples strictly inside the arc (its regular vertices)
  int euler = 2;               // Euler characteristic of the contour the arc carries
  /// True when the contour bounds the part of the tree above it (the outer boundary of a solid
  /// piece), false when it bounds a cavity below it (the side away from Outside).
  bool enclosesUpper = true;
  int genus() const { return (2 - euler) / 2; }
};

struct ContourTree {
  std::array<int, 3> dims{0, 0, 0};  // of the (unpadded) volume
  Vec3 origin{0, 0, 0};              // of the volume: node positions are origin + axes * grid
  Mat3 axes{};
  double minValue = 0, maxValue = 0;  // data range
  /// Nodes by decreasing (value, vertex): node 0 is the global maximum, the last is Outside.
  PagedVector<ContourTreeNode> nodes;
  /// Arcs sorted by (upper, lower). The tree has nodes.size() - 1 arcs.
  PagedVector<ContourTreeArc> arcs;
  int outside = -1;  // id of the Outside node
  /// Per sample (Volume::index): the arc whose interior holds it, or kNodeLabel | node id.
  /// Empty when not requested. This is the augmented tree's segmentation.
  UninitializedVector<std::uint32_t> vertexLabel;  // every entry written by the labelling: no serial zero-fill
  static constexpr std::uint32_t kNodeLabel = 0x80000000u;
  /// Arcs incident to each node: adjacency[adjacencyStart[n] .. adjacencyStart[n + 1]).
  PagedVector<int> adjacencyStart, adjacency;

  std::span<const int> arcsAt(int node) const {
    return {adjacency.data() + adjacencyStart[node],
            std::size_t(adjacencyStart[node + 1] - adjacencyStart[node])};
  }
  /// Grid coordinates of a node's vertex ({-1, -1, -1} for Outside, a corner of the padding).
  std::array<int, 3> grid(int node) const {
    const std::int32_t v = nodes[node].vertex;
    if (v < 0) return {-1, -1, -1};
    const std::int64_t slab = std::int64_t(dims[0]) * dims[1];
    return {int(v % dims[0]), int(v % slab / dims[0]), int(v / slab)};
  }
  /// World position of a node's vertex.
  Vec3 position(int node) const {
    const auto g = grid(node);
    return origin + axes * Vec3{double(g[0]), double(g[1]), double(g[2])};
  }
  double upperValue(int arc) const { return nodes[arcs[arc].upper].value; }
  double lowerValue(int arc) const { return nodes[arcs[arc].lower].value; }
  /// The arc crosses the level set of `iso`: value(lower) < iso <= value(upper).
  bool crosses(int arc, double iso) const {
    return arcs[arc].lower == outside ? upperValue(arc) >= iso
                                      : lowerValue(arc) < iso && iso <= upperValue(arc);
  }
  /// Arcs crossing the level set of `iso` (one per surface component), ascending.
  std::vector<int> arcsCrossing(double iso) const;
};

/// Topology of the level set of `iso` read off the tree: contours = arcs crossing; solids =
/// components of the part of the tree above iso (nodes above minus arcs entirely above); cavities
/// = components below minus the one holding Outside; genus = Σ genus of the crossing arcs (exact
/// when the tree has Genus nodes).
struct LevelSetTopology {
  int components = 0, solids = 0, voids = 0, genus = 0;
};
LevelSetTopology levelSetTopology(const ContourTree& tree, double iso);

/// Which vertex set the join and split trees are merged on (the results are identical).
enum class ContourTreeMerge {
  Auto,             ///< CriticalSamples when C' holds at most 20% of the samples (estimated)
  AllSamples,       ///< every sample (Carr–Snoeyink–Axen on the augmented trees)
  CriticalSamples,  ///< C': the padding and the samples that are not PL-regular; the others are
                    ///< labelled afterwards by a search in the minimal tree (grids below 2^30
                    ///< padded samples; larger ones merge every sample)
};

struct ContourTreeOptions {
  /// Fill ContourTree::vertexLabel (4 bytes per sample). Needed by the spectrum, the selection's
  /// arc seeds and `surface --arc`.
  bool labelVertices = true;
  /// Make every regular vertex at which the contour's genus changes a Genus node, so that each
  /// arc carries a contour of one genus (Pascucci & Cole-McLaughlin's augmentation).
  bool genusNodes = true;
  ContourTreeMerge merge = ContourTreeMerge::Auto;
  ProgressFn progress;
};

/// The contour tree of the PL interpolant of `volume` (padded internally; the volume itself is
/// not copied): join and split trees by sorting and union-find sweeps over the Freudenthal
/// 14-neighbourhood, run concurrently, merged by Carr–Snoeyink–Axen, reduced to the critical
/// nodes (plus Genus nodes), the padding collapsed into the Outside root. The merge runs on C'
/// (the samples that are not PL-regular) when C' is sparse, the other samples then placed on
/// their arcs by a search in the tree; else over every sample (ContourTreeMerge). Deterministic;
/// both merges give the same tree and labels.
/// Peak memory 25-39 bytes per sample (contour_tree_bench). Throws std::invalid_argument for an
/// empty volume, a non-finite sample, or more than 2^31 - 2 padded samples.
ContourTree computeContourTree(const Volume& volume, const ContourTreeOptions& opt = {});

// ---------------------------------------------------------------------------------------------
// Simplification and branch decomposition (Carr, Snoeyink & van de Panne: leaf pruning)

struct SimplificationOptions {
  /// Prune leaf branches whose persistence |value(leaf) - value(saddle)| is below this.
  double minPersistence = 0;
  /// Then prune leaf branches that sweep fewer than this many Å³ (grid samples × voxel volume,
  /// counting branches pruned into them).
  double minVolume = 0;
};

/// A chain of arcs of the original tree between two nodes of the simplified tree.
struct SimplifiedArc {
  int upper = -1, lower = -1;  // original node ids
  std::vector<int> chain;      // original arcs from upper to lower
  std::int64_t vertices = 0;   // samples swept: the chain's interior and pruned branches on it
};

struct SimplifiedTree {
  std::vector<int> nodes;  // original node ids kept, ascending
  std::vector<SimplifiedArc> arcs;
  /// For each original arc: the simplified arc whose chain holds it, or -1 when it was pruned.
  std::vector<int> arcOf;
  int prunedBranches = 0;
  /// Simplified arcs crossing `iso` (those of the contours considered significant).
  std::vector<int> arcsCrossing(const ContourTree& tree, double iso) const;
};

SimplifiedTree simplifyContourTree(const ContourTree& tree, double voxelVolume,
                                   const SimplificationOptions& opt);

struct Branch {
  int extremum = -1;  // the leaf node (maximum or minimum) the branch starts from
  int saddle = -1;    // the node where it attaches to its parent branch (Outside for the root)
  double persistence = 0;  // |value(extremum) - value(saddle)|; data range for the root branch
  int parent = -1;         // parent branch, -1 for the root branch
  std::int64_t vertices = 0;  // samples swept by the branch (including its sub-branches)
  std::vector<int> arcs;      // original arcs of the branch, from the extremum to the saddle
};

/// Persistence-ordered branch decomposition (Pascucci et al.): prune leaves in increasing
/// persistence until one branch, from the global maximum to Outside, remains. Branches are
/// returned by decreasing persistence; branch 0 is the root branch.
std::vector<Branch> branchDecomposition(const ContourTree& tree);

// ---------------------------------------------------------------------------------------------
// Topology spectrum

struct SpectrumRow {
  double isovalue = 0;
  int components = 0;  // surface components (contours) = arcs crossing
  int solids = 0;      // components of the solid {f >= iso} (b0)
  int genus = 0;       // total genus of the surface = b1 of the solid
  int voids = 0;       // cavities of the solid (b2): bounded components of {f < iso}
  double area = 0;     // surface area (Å²)
  double volume = 0;   // volume of the solid {f >= iso} (Å³)
  // The contour enclosing the largest volume (-1 / zeros when not computed or no surface).
  int largestArc = -1;
  int largestGenus = 0;
  double largestArea = 0;
  double largestVolume = 0;  // volume enclosed by that contour (Å³)
};

struct SpectrumOptions {
  /// Also compute the largest-component columns (needs per-arc accumulators for every arc and
  /// isovalue it crosses; see maxArcSlots).
  bool largestComponent = true;
  /// Refuse (std::invalid_argument) when the per-arc accumulators would exceed this many
  /// (arc, isovalue) pairs (56 bytes each).
  std::size_t maxArcSlots = std::size_t(1) << 23;
  ProgressFn progress;
};

/// The spectrum at each of `isovalues` (any order; rows returned in the same order). Counts come
/// from the tree; area and volume from one sweep over the tetrahedra, whose contributions are
/// polynomials in the isovalue (quadratic for area, cubic for volume) attributed to the vertex
/// at which they switch, so no surface is extracted. `tree` must be computeContourTree(volume)
/// with vertex labels. Throws std::invalid_argument for an isovalue outside [min, max] of the data.
std::vector<SpectrumRow> topologySpectrum(const Volume& volume, const ContourTree& tree,
                                          std::span<const double> isovalues,
                                          const SpectrumOptions& opt = {});

/// `samples` isovalues evenly spaced in (min, max] of the data, descending.
std::vector<double> spectrumSamples(const ContourTree& tree, int samples);
/// The distinct values of the nodes of `tree` (or of the simplified tree's nodes) inside the
/// data range, descending. At a critical value the row describes {f >= value}.
std::vector<double> criticalIsovalues(const ContourTree& tree,
                                      const SimplifiedTree* simplified = nullptr);

// ---------------------------------------------------------------------------------------------
// Isovalue selection

struct SelectionConstraints {
  std::optional<int> minComponents, maxComponents;  // significant surface components
  std::optional<int> minGenus, maxGenus;            // total genus of the significant components
  std::optional<int> minVoids, maxVoids;            // significant cavities
  /// Points (world coordinates) that must lie inside the solid {f >= iso}.
  std::vector<Vec3> containsPoints;
  std::optional<double> isoMin, isoMax;  // restrict the isovalue
};

enum class SelectionObjective { WidestInterval, ClosestToValue };

/// A maximal run of isovalues (lower, upper] that satisfies the constraints and along which the
/// constrained quantities do not change (the unconstrained ones may: see the ranges).
struct AdmissibleInterval {
  double lower = 0, upper = 0;
  // At the representative isovalue (the recommended one for the chosen interval, the midpoint
  // for the others):
  int components = 0, genus = 0, voids = 0;  // significant components, their genus, cavities
  int allComponents = 0, allGenus = 0;       // counting every contour
  std::vector<int> arcs;  // original arcs of the significant contours
  // Over the whole interval: {min, max}.
  std::array<int, 2> componentsRange{}, genusRange{}, voidsRange{};
};

struct Selection {
  std::vector<AdmissibleInterval> intervals;  // descending isovalue
  int chosen = -1;             // index into intervals, -1 when none is admissible
  double isovalue = 0;         // the recommended isovalue (inside the chosen interval)
};

/// Partitions the data range at the node values of `tree` into intervals of constant topology,
/// counts components, genus and cavities (ignoring the branches pruned in `simplified`), keeps
/// the maximal runs that satisfy `constraints` with constant constrained quantities, and picks
/// one: the widest (recommending its midpoint) or the one closest to `target` (recommending the
/// closest isovalue inside it). Throws std::invalid_argument for a constant volume, a point
/// outside the map or a non-finite target.
Selection selectIsovalue(const Volume& volume, const ContourTree& tree,
                         const SimplifiedTree& simplified, const SelectionConstraints& constraints,
                         SelectionObjective objective, double target = 0);

/// The isovalue used as "the map's recommended level" when the map states none: mean + 3σ of
/// the samples (clamped into the data range).
double defaultRecommendedLevel(const Volume& volume);

// ---------------------------------------------------------------------------------------------
// Seeds (van Kreveld et al.): a grid edge crossed by the contour of one arc

struct ArcSeed {
  /// Grid coordinates of the edge's ends, f(above) >= iso > f(below). A coordinate of -1 or
  /// dims[a] names the padding layer.
  std::array<int, 3> above{}, below{};
  Vec3 point{};  // where the marching-tetrahedra vertex lies (at effectiveIsovalue)
};

/// An edge of the Freudenthal grid crossed by the contour that `arc` carries at `iso`, found by
/// a monotone walk from a vertex of the arc (the image of a monotone path stays on the arc until
/// it crosses the level). Needs vertex labels. Throws std::invalid_argument when the arc does
/// not cross iso, or when the arc has no interior vertex and both its nodes branch towards it.
ArcSeed arcSeed(const Volume& volume, const ContourTree& tree, int arc, double iso);
/// Seeds of several arcs at once (one pass over the samples).
std::vector<ArcSeed> arcSeeds(const Volume& volume, const ContourTree& tree,
                              std::span<const int> arcs, double iso);

}  // namespace isocurate
