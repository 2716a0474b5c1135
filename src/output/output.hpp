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

/// Reads a PLY (ASCII or binary little-endian) mesh written by writeMesh (for tests/round-trips).
Mesh readPly(const std::filesystem::path& path, MeshAttributes* attributes = nullptr);

}  // namespace isocurate
