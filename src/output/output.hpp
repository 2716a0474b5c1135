#pragma once
// Stage "output": files people open. Mesh formats now; JSON reports, pictures, HTML and viewer
// scripts as the later stages land. Every writer is atomic (temporary file, then rename).
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "isosurface/isosurface.hpp"

namespace isocurate {

using Rgb = std::array<std::uint8_t, 3>;

struct MeshAttributes {
  std::vector<Rgb> vertexColors;  // empty or one per vertex
  std::vector<int> faceLabels;    // empty or one per triangle (PLY "label" face property)
  std::vector<Rgb> faceColors;    // empty or one per triangle
};

enum class MeshFormat { PlyBinary, PlyAscii, Obj, Off, Stl };

/// From the extension: .ply (binary unless ascii is asked), .obj, .off, .stl.
std::optional<MeshFormat> meshFormatFromPath(const std::filesystem::path& path, bool asciiPly = false);

/// Writes the mesh; attributes are written where the format carries them (PLY: all; OFF: face
/// colors; OBJ/STL: geometry only). Throws InputError on failure; never leaves a partial file.
void writeMesh(const Mesh& mesh, const std::filesystem::path& path, MeshFormat format,
               const MeshAttributes& attributes = {});

/// Writes 8-bit RGB pixels (rows top to bottom, 3 bytes a pixel) as a PNG with libpng.
/// Deterministic bytes (no time stamp). Atomic; throws InputError on failure.
void writePng(const std::filesystem::path& path, int width, int height, const std::vector<std::uint8_t>& rgb);

/// Reads an 8-bit RGB or RGBA PNG back (alpha dropped), for tests and round-trips. Throws
/// InputError naming the file for anything else.
std::vector<std::uint8_t> readPng(const std::filesystem::path& path, int& width, int& height);

/// Reads a PLY (ASCII or binary little-endian) mesh written by writeMesh (for tests/round-trips).
Mesh readPly(const std::filesystem::path& path, MeshAttributes* attributes = nullptr);

}  // namespace isocurate

// ---------------------------------------------------------------------------------------------
// Reports and colored meshes of the analysis (output/report.cpp, output/feature_mesh.cpp).

#include <nlohmann/json.hpp>

#include "curation/curation.hpp"
#include "pipeline/pipeline.hpp"

namespace isocurate {

/// The paper's colors (§4, DESIGN.md §10). Voids are not colored by the paper; we use teal.
namespace colors {
inline constexpr Rgb kTunnelWall{255, 215, 0}, kTunnelMouth{220, 30, 30}, kPocketWall{40, 170, 70},
    kPocketMouth{150, 60, 190}, kVoidWall{0, 160, 170}, kFilled{40, 90, 230}, kRest{185, 185, 185};
}  // namespace colors

/// Schema of the JSON feature report ("isocurate-features"); bumped on incompatible changes.
inline constexpr int kFeatureReportVersion = 1;

/// The feature report: surface, sampling, critical points, topology check, chamber-less tunnels
/// and every feature with its attributes (docs/report-schema.md). `molecular` may be empty or
/// hold one annotation per feature; `model` (may be null) names lining atoms.
nlohmann::json featureReport(const SurfaceAnalysis& a, const std::vector<MolecularAnnotation>& molecular,
                             const Model* model);

/// The sampling settings a run used (the `$.sampling` fields decimate ... max_rounds).
nlohmann::json samplingSettingsJson(const SamplingSettings& settings);

/// Critical points of h_P by class and the restricted surface, as JSON.
nlohmann::json criticalReport(const SurfaceAnalysis& a, bool listPoints);

/// Critical points as PDB pseudo-atoms (one HETATM each): h as B-factor, the class in the residue
/// name (MXI/MXE interior/exterior maximum, S2I/S2E/S2S index-2 saddles), so PyMOL and ChimeraX
/// show them. Atomic write.
void writeCriticalPointsPdb(const SurfaceAnalysis& a, const std::filesystem::path& path);

/// Σ_P with the features colored (paper §4): walls of significant tunnels yellow, pockets green,
/// voids teal; their mouth patches (the interface triangles) added in red / purple; the rest grey.
/// Face labels: the feature id (0 for the rest; mouths: −id).
struct ColoredMesh {
  Mesh mesh;
  MeshAttributes attributes;
};
ColoredMesh featureMesh(const RestrictedDelaunay& rd, const FeatureSet& fs);

/// The curated Σ_P with the filled patches blue (labels: 1 filled, 0 original).
ColoredMesh curatedMesh(const Curation& cu);

}  // namespace isocurate

// ---------------------------------------------------------------------------------------------
// Files for the viewers people use (issue 6): marker files (output/markers.cpp), PyMOL and
// ChimeraX scene scripts (output/viewer_scripts.cpp), VTK PolyData for ParaView (output/vtp.cpp).

namespace isocurate {

/// Σ_P triangle by triangle with what each one is (paper §3.3): every facet of the surface, then
/// the mouth patches (interface triangles) of the significant features. `feature` indexes
/// FeatureSet::features (-1: no feature); `mouth` indexes its mouths (-1: a wall or the rest).
/// Walls of noise features are labelled too (their feature is marked noise), their mouths omitted.
struct LabelledSurface {
  Mesh mesh;
  std::vector<int> feature, mouth;
};
LabelledSurface labelledSurface(const RestrictedDelaunay& rd, const FeatureSet& fs);
/// The paper's color of triangle t (as featureMesh: noise features are the rest, grey).
Rgb labelledColor(const LabelledSurface& ls, const FeatureSet& fs, std::size_t t);

/// The viewer name of a feature: "<type>_<id>" (tunnel_1, pocket_3, void_5).
std::string featureName(const Feature& f);
/// One line with a feature's attributes, for scripts and notes (Å, Å², Å³).
std::string featureSummary(const Feature& f);

/// A point to show: a mouth or a critical point.
struct Marker {
  Vec3 position{};
  double radius = 0;       // Å, the marker's sphere in ChimeraX
  Rgb color{};
  std::string residue;     // PDB residue name (3 letters)
  double bfactor = 0;      // PDB B-factor column
  std::string note;        // ChimeraX note / label text
};
struct MarkerSet {
  std::string name;
  std::vector<Marker> markers;
};

/// One marker per mouth of every significant feature, at the mouth's centroid: its radius and
/// B-factor the opening radius, colored as the mouths of featureMesh; residue MTN (tunnel mouth)
/// or MPK (pocket mouth); the note names the feature and mouth ("tunnel_1 mouth 2 ...").
MarkerSet mouthMarkers(const FeatureSet& fs);
/// The finite critical points of h_P (maxima, index-2 saddles): B-factor h, residues as
/// writeCriticalPointsPdb, sphere radius `radius` (h itself would bury the surface).
MarkerSet criticalPointMarkers(const FlowComplex& fc, double radius = 0.3);

/// PDB pseudo-atoms, one HETATM per marker, one chain per set (A, B, ...). Atomic write.
void writeMarkersPdb(const std::vector<MarkerSet>& sets, const std::filesystem::path& path);
/// ChimeraX / Chimera marker file (.cmm): <marker_sets> with one <marker_set> per set. Atomic.
void writeMarkersCmm(const std::vector<MarkerSet>& sets, const std::filesystem::path& path);

/// A scene for a viewer: the input (map or model, by path), the surface split in named pieces of
/// one color each, and the mouth markers.
struct ScenePiece {
  std::string name;   // viewer object name: surface, tunnel_1_wall, tunnel_1_mouths, filled
  std::string group;  // the feature's name (tunnel_1) or empty
  Mesh mesh;
  Rgb color{};
  bool shown = true;
  double transparency = 0;  // 0 opaque .. 1 invisible
};
struct SceneGroup {
  std::string name;     // tunnel_1
  std::string summary;  // featureSummary
  std::vector<int> markers;  // indices into ViewerScene::mouths.markers
};
struct ViewerScene {
  std::filesystem::path input;  // made absolute by the writers
  bool inputIsModel = false;
  double isovalue = 0;          // for a map: the level of its isosurface
  std::vector<ScenePiece> pieces;
  std::vector<SceneGroup> groups;
  MarkerSet mouths;
  std::string title;
};

/// The features scene: the rest of Σ_P grey and half transparent, so tunnels inside show
/// ("surface", noise walls included), each significant
/// feature's wall and mouths as <name>_wall / <name>_mouths in the paper's colors, its mouths as
/// labelled markers.
ViewerScene featureScene(const SurfaceAnalysis& a, const std::filesystem::path& input, bool inputIsModel);
/// The curation scene: the original Σ_P (hidden), the curated surface grey and its filled
/// patches blue, and the mouths of the features kept.
ViewerScene curationScene(const SurfaceAnalysis& a, const Curation& cu, const std::filesystem::path& input,
                          bool inputIsModel);

/// The files a scene script reads beside it: "<stem>.<piece>.ply" for each piece (ASCII PLY with
/// vertex colors) and, for ChimeraX, "<stem>.mouths.cmm".
std::filesystem::path scenePiecePath(const std::filesystem::path& script, const std::string& piece);

/// A PyMOL script (.pml): loads the input, each piece as a CGO object in its color (PyMOL's own
/// PLY reader scales coordinates by 100 and open-source PyMOL reads no OBJ/STL, so the script
/// reads the PLY pieces itself in a python block), groups a feature's pieces, and its mouths as
/// labelled pseudo-atoms. Writes the pieces, then the script; each file atomically.
void writePymolScript(const ViewerScene& scene, const std::filesystem::path& pml);
/// A ChimeraX command script (.cxc): opens the input, each PLY piece (named, colored) and the
/// mouth markers (.cmm) with labels. Writes the pieces and markers, then the script.
void writeChimeraxScript(const ViewerScene& scene, const std::filesystem::path& cxc);

/// A cell array of VTK PolyData; values are written as the type says.
struct CellArray {
  enum class Type { UInt8, Int32, Float64 };
  std::string name;
  Type type = Type::Float64;
  int components = 1;
  std::vector<double> values;  // components per cell
};
struct PolyData {
  Mesh mesh;
  std::vector<CellArray> cellData;
  std::string comment;  // written as an XML comment (what the codes mean)
};

/// Σ_P with the mouth patches (labelledSurface) and per-cell: feature_id (0: none), feature_type
/// (0 none, 1 void, 2 pocket, 3 tunnel), is_mouth, mouth_index (1-based, 0: wall), noise, color
/// (RGB as featureMesh), mouth_opening_radius and every attributeNames() attribute of the feature.
PolyData featurePolyData(const RestrictedDelaunay& rd, const FeatureSet& fs);
/// The curated Σ_P with per-cell filled (1 on the blue patches) and color.
PolyData curationPolyData(const Curation& cu);

/// VTK XML PolyData (.vtp, ASCII) for ParaView. Throws on mismatched array sizes. Atomic write.
void writeVtp(const PolyData& pd, const std::filesystem::path& path);

}  // namespace isocurate

// ---------------------------------------------------------------------------------------------
// The interactive HTML report (output/html_report.cpp): one self-contained page, working offline,
// with the 3D view of Σ_P and its features, the ranked feature table, the topology spectrum, the
// contour tree and the run's parameters. Its script and style are web/dist/ (built with npm from
// web/src), embedded at build time. Data schema "isocurate-report" (kHtmlReportVersion).

#include "topology/topology.hpp"

namespace isocurate {

inline constexpr int kHtmlReportVersion = 1;

/// Σ_P and the mouth patches for the page's view, as base64 little-endian typed arrays:
/// positions (float32 xyz), indices (uint32, three per triangle, outward), labels (int32 per
/// triangle: the index into fs.features of the feature whose wall it is, plus one; 0 for the
/// rest); mouths: {indices, labels} of every feature's mouth triangles (oriented out of the
/// feature), on the same positions. Noise features are labelled too: the page colors them on demand.
nlohmann::json displayMeshJson(const RestrictedDelaunay& rd, const FeatureSet& fs);

/// The smallest persistence threshold that leaves at most `maxArcs` arcs in the simplified tree
/// (searched among the branch persistences of the tree; 0 when the tree is small already).
double readablePersistence(const ContourTree& tree, double voxelVolume, std::size_t maxArcs);

/// The simplified tree for drawing: nodes (kind, value, position) and arcs (their chain of
/// original arcs, swept volume, genus range, whether they cross `iso`, and "chosen" for the arc
/// whose chain holds the original arc `chosenArc`, -1 for none).
nlohmann::json contourTreeJson(const ContourTree& tree, const SimplifiedTree& simplified, double voxelVolume,
                               double iso, int chosenArc, double minPersistence, bool automaticPersistence);

/// The spectrum rows and the row at the analysed isovalue (with its largest contour, if computed).
nlohmann::json spectrumJson(const ContourTree& tree, const std::vector<SpectrumRow>& rows, const SpectrumRow& chosen);

struct HtmlReport {
  std::string title;
  nlohmann::json features;     // featureReport(...); its step times are left out (deterministic page)
  nlohmann::json mesh;         // displayMeshJson
  nlohmann::json spectrum;     // spectrumJson
  nlohmann::json contourTree;  // contourTreeJson
  nlohmann::json parameters;   // the run's parameters, shown as given
};

/// The data block the page reads (schema "isocurate-report").
nlohmann::json htmlReportData(const HtmlReport& r);
/// The whole page: the data, the script and the style inlined, and a content security policy
/// that forbids every fetch.
std::string htmlReport(const HtmlReport& r);
/// Atomic write of htmlReport.
void writeHtmlReport(const std::filesystem::path& path, const HtmlReport& r);

}  // namespace isocurate
