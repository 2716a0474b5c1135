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
