#pragma once
// Stage "volume": the Volume value type, the one interpolant used everywhere (DESIGN.md §3),
// and reading/writing volumes (MRC/CCP4, raw, VTK image data).
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.hpp"

namespace isocurate {

/// A scalar field sampled on a regular grid. Sample (i, j, k) sits at world position
/// origin + axes * (i, j, k); `axes` columns are the world steps along i, j, k (orthogonal for
/// cryo-EM maps, oblique for crystallographic cells). i varies fastest in `values`.
struct Volume {
  std::array<int, 3> dims{0, 0, 0};
  Vec3 origin{0, 0, 0};
  Mat3 axes{};  // identity: 1 Å cubic voxels
  std::vector<float> values;

  std::size_t size() const { return std::size_t(dims[0]) * dims[1] * dims[2]; }
  std::size_t index(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(dims[0]) * (std::size_t(j) + std::size_t(dims[1]) * k);
  }
  float at(int i, int j, int k) const { return values[index(i, j, k)]; }
  float& at(int i, int j, int k) { return values[index(i, j, k)]; }
  /// World position of fractional grid coordinates g.
  Vec3 toWorld(Vec3 g) const { return origin + axes * g; }
  Vec3 position(int i, int j, int k) const { return toWorld(Vec3{double(i), double(j), double(k)}); }
  /// Length of one step along each grid axis (Å).
  Vec3 spacing() const { return {norm(axes.col[0]), norm(axes.col[1]), norm(axes.col[2])}; }
  double voxelVolume() const { return std::abs(determinant(axes)); }
};

/// Makes a volume with the given shape, orthogonal axes with the given spacing, filled with `fill`.
Volume makeVolume(std::array<int, 3> dims, Vec3 spacing, Vec3 origin = {}, float fill = 0.0f);

struct ValueStats {
  double min = 0, max = 0, mean = 0, rms = 0;  // rms: standard deviation about the mean
  std::size_t nonFinite = 0;
};
ValueStats computeStats(const Volume& v);

/// The volume with one extra layer of samples on every side holding `padValue` (the layer that
/// closes every isosurface, DESIGN.md §3). Without a value: below the data minimum by the range.
Volume padVolume(const Volume& v, std::optional<float> padValue = std::nullopt);

/// Whether the level set {f >= iso} reaches the closing layer's neighbours: some sample on the
/// outermost data layer of `padded` (one in from its faces) is >= iso, so the pad layer closes
/// the surface with a crease along the box.
bool levelSetTouchesBox(const Volume& padded, double iso);

/// `padded` (a padVolume result) with `layers` more samples on every side that round the
/// closing cap: outside the data the value falls as b - c d² with d the grid distance to the
/// data box, b the value on its nearest face (clamped) and c = (max - iso) / layers², so a
/// surface leaving the box closes within `layers` samples, meeting its cap tangentially instead
/// of at a right angle (restricted Delaunay refinement assumes a smooth surface); the outermost
/// layer keeps the pad value. Inside the data box the values are unchanged.
Volume roundedPadding(const Volume& padded, double iso, int layers);

/// Level sets are taken of {f >= iso}: a sample equal to the isovalue counts as inside, the same
/// symbolic rule the contour tree uses. To keep marching-tetrahedra vertices off grid vertices,
/// an isovalue that equals some sample value is moved down to the midpoint between it and the
/// largest sample value below it; no sample lies in between, so {f >= iso} is unchanged.
double effectiveIsovalue(const Volume& v, double iso);

/// The median |Δf| over the grid edges (Freudenthal) the level set {f >= iso} crosses: the
/// typical step of the map across its surface. 0 when the level set crosses no edge.
double medianCrossingJump(const Volume& v, double iso);

/// Moves every sample within δ of the isovalue to iso ± δ, keeping its side ({f >= iso} or not),
/// with δ = fraction × the median |Δf| over the grid edges the level set crosses. Marching
/// tetrahedra's combinatorics depend only on the sides of the samples, so the level set keeps its
/// topology exactly (as do the contour tree's counts at iso); what changes is geometry within a
/// small fraction of a voxel around near-critical samples, where the PL level set otherwise has
/// slivers and necks far thinner than any sampling can resolve (DESIGN.md §4: molecular
/// surfaces are the hard case). Returns the number of samples moved.
std::size_t regularizeNearIsovalue(Volume& v, double iso, double fraction = 0.1);

/// The piecewise-linear interpolant on the Freudenthal subdivision of the grid: each cube split
/// into 6 tetrahedra around its main diagonal (0,0,0)-(1,1,1). Inside a cube with local
/// coordinates u, the tetrahedron is picked by the order of u's components and the value is
/// linear along the path base -> +e_a -> +e_b -> +e_c (u_a >= u_b >= u_c).
class Interpolant {
 public:
  explicit Interpolant(const Volume& v);
  /// Value at a world point; -infinity outside the grid's box (outside every level set).
  double operator()(Vec3 world) const;
  /// Value at fractional grid coordinates.
  double atGrid(Vec3 g) const;
  Vec3 toGrid(Vec3 world) const { return inverseAxes_ * (world - volume_->origin); }
  /// Prefetches the samples operator()(world) will read (the 2 x 2 grid rows of its cube; nothing
  /// outside the grid): callers that evaluate at scattered points overlap these misses with work.
  void prefetch(Vec3 world) const {
    const Vec3 g = toGrid(world);
    const Volume& v = *volume_;
    if (!(g.x >= 0 && g.y >= 0 && g.z >= 0 && g.x < v.dims[0] - 1 && g.y < v.dims[1] - 1 && g.z < v.dims[2] - 1))
      return;
    const float* p = v.values.data() + v.index(int(g.x), int(g.y), int(g.z));
    const std::size_t row = std::size_t(v.dims[0]), slice = row * std::size_t(v.dims[1]);
    for (const float* q : {p, p + row, p + slice, p + slice + row}) {
      __builtin_prefetch(q);
      __builtin_prefetch(q + 1);
    }
  }

 private:
  const Volume* volume_;
  Mat3 inverseAxes_;
};

/// The 14 Freudenthal neighbours of a grid vertex (edges of the subdivision): ±e_x, ±e_y, ±e_z,
/// ±(e_x+e_y), ±(e_x+e_z), ±(e_y+e_z), ±(e_x+e_y+e_z).
constexpr std::array<std::array<int, 3>, 14> kFreudenthalNeighbours{{
    {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1},
    {1, 1, 0}, {-1, -1, 0}, {1, 0, 1}, {-1, 0, -1}, {0, 1, 1}, {0, -1, -1},
    {1, 1, 1}, {-1, -1, -1},
}};

/// The 6 tetrahedra of a cube: for each permutation (a, b, c) of the axes, the vertices
/// 0, e_a, e_a+e_b, e_a+e_b+e_c. Corner offsets are given as bit masks (bit a = +1 along a).
constexpr std::array<std::array<int, 4>, 6> kFreudenthalTetrahedra{{
    {0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7},
}};

// ---------------------------------------------------------------------------------------------
// Reading and writing (volume/map_io.cpp)

struct ReadOptions {
  /// Refuse volumes whose samples would need more memory than this (as float32), before
  /// allocating. Default 8 GiB.
  std::uint64_t maxBytes = std::uint64_t(8) << 30;
  /// Reject NaN/Inf samples (default); if false they are replaced by the finite minimum.
  bool rejectNonFinite = true;
};

/// Reads an MRC/MRC2014 or CCP4 map (.mrc .map .ccp4, optionally .gz): modes 0, 1, 2, 6, 12;
/// axis order from MAPC/MAPR/MAPS (samples are reordered so x varies fastest); origin from a
/// non-zero ORIGIN (MRC2014 files), else N[XYZ]START × voxel step (ChimeraX's rule); oblique
/// cells from the unit-cell angles (PDB orthogonalisation, a along x). Gzip is recognised by
/// content. Refuses, with InputError("FILE: problem"), before allocating: truncated files,
/// dimensions that disagree with the file size, dimensions beyond opt.maxBytes, non-positive
/// dimensions, unknown modes, bad axis orders or cells, non-map files; after reading: NaN/Inf
/// samples (unless opt.rejectNonFinite is false).
Volume readMap(const std::filesystem::path& path, const ReadOptions& opt = {});

enum class RawType { Float32, UInt8, UInt16, Int16 };
struct RawLayout {
  std::array<int, 3> dims{0, 0, 0};
  RawType type = RawType::Float32;
  bool bigEndian = false;
  Vec3 spacing{1, 1, 1};
  Vec3 origin{0, 0, 0};
  std::uint64_t headerBytes = 0;  // bytes to skip
};
/// Reads headerless samples, x fastest. The file size must match the layout exactly.
Volume readRaw(const std::filesystem::path& path, const RawLayout& layout,
               const ReadOptions& opt = {});

/// Reads VTK ImageData XML (.vti) with an ASCII or raw-binary/base64 (uncompressed or zlib)
/// point-data array of one scalar component.
Volume readVti(const std::filesystem::path& path, const ReadOptions& opt = {});

/// Dispatches on the extension: .mrc .map .ccp4 (.gz), .vti. Raw needs readRaw.
Volume readVolume(const std::filesystem::path& path, const ReadOptions& opt = {});

/// True when the path names a volume format readVolume understands.
bool isVolumeFile(const std::filesystem::path& path);

/// Writes an MRC2014 mode-2 (float32) map: cell = dims × step (MX = NX ...), axis order 1,2,3,
/// little-endian stamp on little-endian hosts. The origin goes into N[XYZ]START (ORIGIN = 0) when
/// it lies on the grid lattice through the world origin, which every reader places identically;
/// otherwise into ORIGIN (N[XYZ]START = 0), which ChimeraX's MRC reader, PyMOL and readMap use
/// but CCP4-style readers ignore (prefer the .mrc suffix for such maps). Oblique axes are written
/// as a cell with angles; rotated axes cannot be stored and are refused. Atomic (temp + rename).
/// Throws InputError on failure.
void writeMrc(const Volume& v, const std::filesystem::path& path);

/// Header facts for `isocurate info` (what the file says, before conversion).
struct MapHeader {
  std::array<int, 3> dims{0, 0, 0};       // NC, NR, NS as stored
  std::array<int, 3> axisOrder{1, 2, 3};  // MAPC, MAPR, MAPS
  std::array<int, 3> start{0, 0, 0};      // NCSTART, NRSTART, NSSTART
  std::array<int, 3> sampling{0, 0, 0};   // MX, MY, MZ
  std::array<double, 6> cell{0, 0, 0, 90, 90, 90};
  int mode = 2;
  int spaceGroup = 0;
  Vec3 originField{0, 0, 0};
  std::uint32_t extendedHeaderBytes = 0;
  bool bigEndian = false;    // byte order of the header words (found from MODE and MAPC/R/S)
  bool hasMapStamp = true;   // 'MAP ' at byte 208 (MRC2000/MRC2014/CCP4); false: old-style MRC
  std::vector<std::string> labels;
  double dmin = 0, dmax = 0, dmean = 0, rms = 0;  // as stored in the header
};
MapHeader readMapHeader(const std::filesystem::path& path);

}  // namespace isocurate
