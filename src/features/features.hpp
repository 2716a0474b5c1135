#pragma once
// Stage "features": tunnels, pockets and voids of Σ_P from the flow complex of h_P (paper
// §3.2–§3.4, DESIGN.md §7): clusters, mouths, classification, attributes, ranking, and the
// topology check that ties them to the genus of the surface.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "delaunay/delaunay.hpp"
#include "flow/flow.hpp"

namespace isocurate {

enum class FeatureType { Void, Pocket, Tunnel };
const char* featureTypeName(FeatureType t);

/// A mouth: one connected patch (through shared edges) of the interface between a feature's
/// region and m∞'s basin — the paper's sub-cluster of type B/C saddles (§3.3).
struct Mouth {
  std::vector<std::array<int, 2>> triangles;  // (region cell, facet) of the interface
  std::vector<int> saddles;  // exterior/straddling index-2 saddles on it
  double area = 0;          // area spanned by the rim (|vector area| of the boundary loops)
  double patchArea = 0;     // area of the jagged interface triangles themselves
  double openingRadius = 0; // largest ball passing through: max h of its saddles (DESIGN.md §7)
  bool openingFromSaddle = true;  // false: no saddle on the patch, radius from the area
  Vec3 centroid{};          // area-weighted centroid of the patch
  Vec3 normal{};            // unit normal of the rim, pointing out of the feature
};

/// One sample of a tunnel's radius profile (HOLE-style): distance along the path, radius.
struct ProfilePoint {
  double distance = 0;
  double radius = 0;
  Vec3 position{};
};

/// The channel inside a tunnel feature (issue 5): a region that merges several channels and
/// side pockets (GroEL 1OEL: one feature, 46 mouths) has no meaningful principal axis, but its
/// widest mouth-to-mouth path picks the real channel. The sub-cluster is the path's maxima and
/// every maximum reachable from them through the cluster's exterior saddles between two finite
/// maxima (type A, Rule 2) at least as wide as the path's bottleneck: cut there, 1OEL's feature
/// keeps exactly its 2 channel mouths.
struct PrincipalTunnel {
  std::array<int, 2> mouths{-1, -1};  // indices into Feature::mouths joined by the widest path
  double bottleneckRadius = 0;        // Å: the path's bottleneck (= Feature::bottleneckRadius)
  std::vector<int> maxima;            // the sub-cluster (indices into FlowComplex), sorted
  double volume = 0;                  // Å³: the sub-cluster's cells
  Vec3 axis{};                        // unit: first to last profile point (the path direction)
  bool found() const { return mouths[0] >= 0; }
};

struct Feature {
  int id = 0;  // rank by importance, 1 = most important
  FeatureType type = FeatureType::Pocket;
  std::vector<int> maxima;   // finite exterior maxima of the cluster (indices into FlowComplex)
  std::vector<int> saddles;  // the cluster's exterior (type A/B/C) and straddling saddles
  std::vector<int> cells;    // the region: union of the maxima's basins (outside cells)
  std::vector<int> wall;     // indices into RestrictedDelaunay::facets bounding the region
  std::vector<Mouth> mouths;
  /// Connected components (through shared edges) of the wall. A region with more than one
  /// bridges parts of the surface: filling it would add handles, so curation leaves it alone.
  int wallComponents = 0;
  bool bridging() const { return wallComponents > 1; }

  // Attributes (paper §3.4).
  double volume = 0;           // Å³: sum of the region's tetrahedra
  double wallArea = 0;         // Å²
  double mouthArea = 0;        // Å²: sum over mouths
  double openingRadius = 0;    // Å: largest over mouths
  double bottleneckRadius = 0; // Å: tunnels: largest ball passing from one mouth to another
  double inscribedRadius = 0;  // Å: h at the deepest maximum
  double depth = 0;            // Å: farthest wall point from the (first) mouth's plane
  double length = 0;           // Å: tunnels: mouth-to-mouth path length; else extent on axis
  Vec3 centroid{};
  Vec3 axis{};                 // principal axis (unit) of the region
  std::vector<ProfilePoint> profile;  // tunnels: radius along the widest mouth-to-mouth path
  PrincipalTunnel principal;  // tunnels with a mouth-to-mouth path; else !found()

  double importance = 0;
  bool noise = false;  // the active cut-off would fill it
};

/// A tunnel with no chamber: a loop of the background (m∞'s basin and the noise regions) (a thin ring's hole spanned only by saddles
/// with m∞ on both sides). Counted by b1 of the basin, not by its saddles (DESIGN.md §7).
struct ChamberlessTunnel {
  int throatSaddle = -1;        // the widest exterior saddle with the background on both sides
  double bottleneckRadius = 0;  // its h
};

/// genus = Σ_tunnels (mouths − 1) + b1(background) + leftover (DESIGN.md §7), where the sum
/// runs over the significant (non-noise) tunnels and the background is m∞'s basin together with
/// the noise regions: a leaky sampling of a ring's hole (a thin region with gaps to the wall)
/// is then one loop of the background, as the user sees it, rather than several loops around the
/// region's bridges.
struct TopologyCheck {
  int genus = 0;             // of Σ_P
  int tunnelTerm = 0;        // Σ over significant tunnels of (mouths − 1)
  int chamberless = 0;       // b1 of the background
  int leftover = 0;
  std::string leftoverReason;
  int voidFeatures = 0;      // significant features with no mouth
  int enclosedCavities = 0;  // components of the outside complex not reaching infinity
  /// Enclosed cavities holding a cell of a significant feature. The others are the sampling
  /// artefacts the noise cut-off fills (on a protein, hundreds of tiny cavities below it), so the
  /// void count is checked against these: one significant void per significant cavity.
  int significantCavities = 0;
  int outsideB1 = 0;         // b1 of the outside complex: must equal the genus (Alexander)
  bool ok() const { return leftover == 0 && voidFeatures == significantCavities && outsideB1 == genus; }
};

struct FeatureSet {
  std::vector<Feature> features;  // ranked: features[0] is the most important
  std::vector<ChamberlessTunnel> chamberless;
  TopologyCheck check;
  std::string importanceName;
};

/// What "noise" means: the default cut-off marks a feature as noise when its volume is below
/// minVolume (default: 30 Å³ at 1 Å grid spacing, scaled by (spacing / 1 Å)^1.5 — between
/// the voxel-volume scaling of corrugation artefacts and a fixed size; see DESIGN.md §7) or its
/// widest opening is below minOpeningRadius.
struct NoiseCutoff {
  std::optional<double> minVolume;        // Å³; unset: the default scaled by the grid
  double minMouthArea = 0;                // Å²
  double minOpeningRadius = 0;            // Å
  std::optional<int> keepTop;             // keep only the N most important
  std::vector<int> keep;                  // ids always kept
  std::string expression;                 // importance below `expressionMin` is noise
  double expressionMin = 0;
};

struct FeatureOptions {
  /// Ranking: "volume" (default), "mouth_area", "opening_radius", or an expression over the
  /// attribute names (see importance.cpp).
  std::string importance = "volume";
  NoiseCutoff cutoff;
  double gridSpacing = 1.0;  // Å, scales the default cut-off
};

/// Detects, measures, ranks and marks the features. Pure function of its inputs.
FeatureSet detectFeatures(const RestrictedDelaunay& rd, const FlowComplex& fc, const FeatureOptions& opt = {});

/// Throws std::invalid_argument when `importance` is neither a built-in ranking nor a valid
/// expression over the attribute names, so a caller can refuse it before any work is done.
void checkImportance(const std::string& importance);

/// Names of the attributes an importance expression may use.
std::vector<std::string> attributeNames();
/// Value of a named attribute of a feature (throws std::invalid_argument on unknown names).
double attribute(const Feature& f, const std::string& name);

}  // namespace isocurate

// ---------------------------------------------------------------------------------------------
// Molecular input (features/molecular.cpp): what pocket and channel tools report.

#include "density/density.hpp"

namespace isocurate {

struct LiningResidue {
  std::string chain, resName;
  int resSeq = 0;
  char insertionCode = ' ';
  int atoms = 0;  // lining atoms of this residue
};

struct MolecularAnnotation {
  std::vector<int> atoms;               // indices into Model::atoms, sorted
  std::vector<LiningResidue> residues;  // sorted by chain, number
  /// Significant tunnels: HOLE-style bottleneck against the van der Waals spheres: along the feature's radius
  /// profile, each point recentred in the plane across the path to maximize its clearance
  /// (distance to the nearest sphere), the smallest such clearance. 0 for other features.
  double vdwBottleneckRadius = 0;
  std::vector<double> vdwProfile;  // clearance at each profile point after recentring
};

/// Lining atoms: for every wall sample, the atom whose van der Waals sphere is nearest. One
/// annotation per feature, in FeatureSet order.
std::vector<MolecularAnnotation> annotateFeatures(const RestrictedDelaunay& rd, const FeatureSet& fs,
                                                  const Model& model);

/// The solid a feature occupies, for "is this ligand atom in the pocket?" (features/containment.cpp):
/// its region (the union of its cells) capped by a lid on each mouth. A mouth patch is jagged
/// (its vertices are samples on Σ_P, DESIGN.md §7: 10–25% more area than the disc its rim
/// spans), so the region ends on a zig-zag across the opening and a point a little above or below
/// the spanning disc falls on either side of it by accident. The lid is the convex hull of the
/// patch's vertices: the slab the zig-zag sweeps across the opening, which closes the feature
/// there. Points beyond the lid (the open space past the mouth) stay outside.
class FeatureSolid {
 public:
  FeatureSolid(const RestrictedDelaunay& rd, const Feature& f);
  bool contains(Vec3 p) const { return inRegion(p) || inLid(p); }
  bool inRegion(Vec3 p) const;  // in one of the region's tetrahedra (faces included)
  bool inLid(Vec3 p) const;     // in the convex hull of one mouth patch's vertices

 private:
  struct Plane {
    Vec3 normal;
    double offset;  // inside: dot(normal, p) <= offset
  };
  const RestrictedDelaunay* rd_;
  const Feature* feature_;
  std::vector<std::vector<Plane>> lids_;  // per mouth with a 3-dimensional hull
};

/// FeatureSolid(rd, f).contains(p).
bool featureContains(const RestrictedDelaunay& rd, const Feature& f, Vec3 p);

}  // namespace isocurate
