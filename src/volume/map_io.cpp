// MRC/MRC2014 and CCP4 maps: reading (readMap, readMapHeader) and writing (writeMrc).
//
// Why not gemmi::Ccp4 for the data: gemmi 0.5.7 (Debian 12) sizes its grid from the header and
// allocates before reading a byte of data, reports truncation without the file name ("Failed to
// read all the data from the map file."), has no mode 12 (float16), and byte-swaps the
// *converted* float samples with the width of the destination type, which corrupts big-endian
// int8/int16/uint16 maps. The header layout and the data decoding are a few lines each, so they
// are done here with every check made before allocation. gemmi still provides what it does well:
// the crystallographic orthogonalisation matrix (gemmi::UnitCell), which places oblique cells.
//
// Geometry (which world position a sample has) follows UCSF ChimeraX's MRC reader, the reference
// most users check maps against:
//  * axis order: MAPC/MAPR/MAPS name the crystal axis (1 = x, 2 = y, 3 = z) along which columns,
//    rows and sections run; samples are reordered so that x varies fastest in Volume::values.
//  * voxel steps: cell length / sampling (MX, MY, MZ) along each crystal axis; the cell angles
//    turn them into oblique world steps with the PDB orthogonalisation convention (a along x,
//    b in the xy plane), which is also ChimeraX's skew_axes.
//  * origin: an MRC2014 file ('MAP ' stamp) with a non-zero ORIGIN (words 50-52, Å) puts its first
//    sample there and the N[CRS]START words are ignored (ChimeraX and PyMOL >= 2 do this; applying
//    both would shift the map twice). Otherwise the first sample is at the fractional position
//    start/M of the cell, e.g. emd_1832: -32 x 5.7 Å = -182.4 Å. ChimeraX's "ccp4" path (files
//    named .ccp4/.map) ignores ORIGIN altogether; EMDB/CCP4 files keep ORIGIN = 0, so the two
//    conventions only differ on files that set both, where ORIGIN is the newer, explicit one.
//  * files without the 'MAP ' stamp (pre-2000 MRC) are accepted when the header is otherwise
//    consistent with the file size; their origin comes from N[CRS]START and mode-0 bytes are
//    unsigned, as in ChimeraX. MRC2014 mode 0 is signed unless an IMOD stamp says otherwise.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <numbers>

#include <Eigen/Core>
#include <fmt/format.h>
#include <gemmi/unitcell.hpp>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "volume/detail_byte_source.hpp"
#include "volume/volume.hpp"

namespace isocurate {
namespace {

constexpr std::size_t kHeaderBytes = 1024;
constexpr std::int32_t kImodStamp = 1146047817;  // "IMOD" in word 39 (IMOD's own header extension)

/// The 256 header words, read in the file's byte order and converted on access.
struct HeaderWords {
  std::array<unsigned char, kHeaderBytes> bytes{};
  bool swapped = false;

  std::int32_t i32(int word) const {  // 1-based word numbers as in the MRC2014 table
    std::uint32_t u;
    std::memcpy(&u, &bytes[std::size_t(word - 1) * 4], 4);
    if (swapped) u = (u >> 24) | ((u >> 8) & 0xff00u) | ((u << 8) & 0xff0000u) | (u << 24);
    return std::int32_t(u);
  }
  float f32(int word) const { return std::bit_cast<float>(i32(word)); }
  std::string str(int word, std::size_t len) const {
    return std::string(reinterpret_cast<const char*>(&bytes[std::size_t(word - 1) * 4]), len);
  }
  bool hasStamp() const { return str(53, 4) == "MAP "; }
};

/// Byte order test: in the right order MODE is a small number and MAPC/MAPR/MAPS are 0..3; the
/// byte-swapped form of any non-zero value below 2^16 is at least 2^16, so the test cannot
/// accept both orders unless the fields are all zero.
bool plausibleOrder(const HeaderWords& h) {
  const std::int32_t mode = h.i32(4);
  if (mode < 0 || mode >= (1 << 16)) return false;
  for (int w = 17; w <= 19; ++w)
    if (h.i32(w) < 0 || h.i32(w) > 3) return false;
  return true;
}

struct ParsedHeader {
  HeaderWords words;
  MapHeader facts;
  bool stamp = false;
};

std::string modeName(int mode) {
  switch (mode) {
    case 0: return "int8";
    case 1: return "int16";
    case 2: return "float32";
    case 3: return "complex int16";
    case 4: return "complex float32";
    case 6: return "uint16";
    case 12: return "float16";
    case 101: return "4-bit";
    default: return "unknown";
  }
}

std::size_t bytesPerSample(int mode) {
  switch (mode) {
    case 0: return 1;
    case 1: case 6: case 12: return 2;
    case 2: return 4;
    default: return 0;
  }
}

std::string trimLabel(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return s;
}

ParsedHeader parseHeader(detail::ByteSource& src) {
  ParsedHeader p;
  const std::size_t got = src.read(p.words.bytes.data(), kHeaderBytes);
  if (got < kHeaderBytes)
    throw InputError(src.name(), fmt::format("not an MRC/CCP4 map: {} bytes, shorter than the "
                                             "1024-byte MRC/CCP4 header",
                                             got));
  HeaderWords& h = p.words;
  p.stamp = h.hasStamp();
  h.swapped = false;
  if (!plausibleOrder(h)) {
    h.swapped = true;
    if (!plausibleOrder(h)) {
      h.swapped = false;
      if (!p.stamp)
        throw InputError(src.name(), "not an MRC/CCP4 map (no 'MAP ' stamp at byte 208 and no "
                                     "valid MODE/MAPC/MAPR/MAPS fields)");
      throw InputError(src.name(), fmt::format("corrupt MRC/CCP4 header: MODE {} and "
                                               "MAPC/MAPR/MAPS {},{},{} are invalid in either "
                                               "byte order",
                                               h.i32(4), h.i32(17), h.i32(18), h.i32(19)));
    }
  }
  MapHeader& f = p.facts;
  f.dims = {h.i32(1), h.i32(2), h.i32(3)};
  f.mode = h.i32(4);
  f.start = {h.i32(5), h.i32(6), h.i32(7)};
  f.sampling = {h.i32(8), h.i32(9), h.i32(10)};
  for (int a = 0; a < 6; ++a) f.cell[a] = h.f32(11 + a);
  f.axisOrder = {h.i32(17), h.i32(18), h.i32(19)};
  f.dmin = h.f32(20);
  f.dmax = h.f32(21);
  f.dmean = h.f32(22);
  f.spaceGroup = h.i32(23);
  f.extendedHeaderBytes = std::uint32_t(std::max(0, h.i32(24)));
  f.bigEndian = h.swapped == detail::hostIsLittleEndian();
  f.hasMapStamp = p.stamp;
  if (p.stamp) {
    f.originField = {h.f32(50), h.f32(51), h.f32(52)};
    f.rms = h.f32(55);
  }
  const int nlabl = h.i32(56);
  for (int l = 0; l < 10; ++l) {
    std::string label = trimLabel(h.str(57 + 20 * l, 80));
    // NLABL is often wrong (0 with labels present): keep every non-empty label up to NLABL or
    // the last non-empty one.
    if (!label.empty() || l < nlabl) f.labels.push_back(std::move(label));
  }
  while (!f.labels.empty() && f.labels.back().empty()) f.labels.pop_back();
  return p;
}

/// Where the samples go: dimensions in x, y, z, the reordering and the world placement.
struct MapGeometry {
  std::array<int, 3> dims{};       // along x, y, z
  std::array<int, 3> crsToXyz{};   // crystal axis (0 = x) of columns, rows, sections
  Mat3 axes;
  Vec3 origin;
};

MapGeometry mapGeometry(const ParsedHeader& p,
                        const std::function<InputError(const std::string&)>& bad) {
  const MapHeader& f = p.facts;
  MapGeometry g;
  // Axis order. All zero (seen in some old files) means the default 1, 2, 3.
  std::array<int, 3> order = f.axisOrder;
  if (order == std::array<int, 3>{0, 0, 0}) order = {1, 2, 3};
  std::array<bool, 3> seen{};
  for (int a = 0; a < 3; ++a) {
    if (order[a] < 1 || order[a] > 3 || seen[order[a] - 1])
      throw bad(fmt::format("invalid axis order MAPC/MAPR/MAPS = {},{},{} (must be a permutation "
                            "of 1,2,3)",
                            f.axisOrder[0], f.axisOrder[1], f.axisOrder[2]));
    seen[order[a] - 1] = true;
    g.crsToXyz[a] = order[a] - 1;
  }
  std::array<int, 3> startXyz{};
  for (int a = 0; a < 3; ++a) {
    g.dims[g.crsToXyz[a]] = f.dims[a];
    startXyz[g.crsToXyz[a]] = f.start[a];
  }

  // Cell and sampling.
  std::array<double, 6> cell = f.cell;
  for (double c : cell)
    if (!std::isfinite(c)) throw bad("unit cell has a non-finite length or angle");
  bool noCell = cell[0] == 0 && cell[1] == 0 && cell[2] == 0;
  if (!noCell && (cell[0] <= 0 || cell[1] <= 0 || cell[2] <= 0))
    throw bad(fmt::format("invalid unit cell lengths {} {} {} (must be positive)", cell[0],
                          cell[1], cell[2]));
  Vec3 step{1, 1, 1};  // no cell (some tomography files): 1 Å voxels, as ChimeraX does
  if (!noCell) {
    for (int a = 0; a < 3; ++a)
      if (f.sampling[a] <= 0)
        throw bad(fmt::format("invalid sampling MX/MY/MZ = {},{},{} (must be positive)",
                              f.sampling[0], f.sampling[1], f.sampling[2]));
    for (int a = 0; a < 3; ++a) step[a] = cell[a] / f.sampling[a];
  }
  if (cell[3] == 0 && cell[4] == 0 && cell[5] == 0) cell[3] = cell[4] = cell[5] = 90;
  const double al = cell[3], be = cell[4], ga = cell[5];
  // The angles of a real cell: each in (0, 180), sum below 360, largest below the sum of the
  // other two (otherwise the cell volume is imaginary).
  if (std::min({al, be, ga}) <= 0 || std::max({al, be, ga}) >= 180 || al + be + ga >= 360 ||
      2 * std::max({al, be, ga}) >= al + be + ga)
    throw bad(fmt::format("invalid unit cell angles {} {} {}", al, be, ga));

  // gemmi's UnitCell: the PDB/ITfC-B orthogonalisation (a along x, b in the xy plane), exact for
  // right angles. Applied to unit-length cell edges scaled by the voxel steps.
  const gemmi::UnitCell uc(1.0, 1.0, 1.0, al, be, ga);
  Mat3 frac2orth;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) frac2orth.col[c][r] = uc.orth.mat[r][c] + 0.0;  // no -0.0
  for (int c = 0; c < 3; ++c) g.axes.col[c] = frac2orth.col[c] * step[c];

  const Vec3 originField = f.originField;
  if (p.stamp && !(std::isfinite(originField.x) && std::isfinite(originField.y) &&
                   std::isfinite(originField.z)))
    throw bad("ORIGIN (words 50-52) is not finite");
  if (p.stamp && !(originField == Vec3{0, 0, 0})) {
    g.origin = originField;
  } else {
    g.origin = g.axes * Vec3{double(startXyz[0]), double(startXyz[1]), double(startXyz[2])};
  }
  return g;
}

/// Converts one file-ordered run of samples to float.
template <typename T>
inline float sampleAt(const char* p) {
  T t;
  std::memcpy(&t, p, sizeof(T));
  return float(t);
}

void decodeRun(const char* src, std::size_t count, int mode, bool unsignedBytes, float* out,
               std::size_t stride) {
  switch (mode) {
    case 0:
      if (unsignedBytes)
        for (std::size_t c = 0; c < count; ++c) out[c * stride] = sampleAt<std::uint8_t>(src + c);
      else
        for (std::size_t c = 0; c < count; ++c) out[c * stride] = sampleAt<std::int8_t>(src + c);
      break;
    case 1:
      for (std::size_t c = 0; c < count; ++c) out[c * stride] = sampleAt<std::int16_t>(src + 2 * c);
      break;
    case 2:
      for (std::size_t c = 0; c < count; ++c) out[c * stride] = sampleAt<float>(src + 4 * c);
      break;
    case 6:
      for (std::size_t c = 0; c < count; ++c)
        out[c * stride] = sampleAt<std::uint16_t>(src + 2 * c);
      break;
    case 12:
      // IEEE binary16; Eigen's half does the conversion (subnormals, Inf, NaN included).
      for (std::size_t c = 0; c < count; ++c) {
        std::uint16_t bits;
        std::memcpy(&bits, src + 2 * c, 2);
        out[c * stride] = float(Eigen::half(Eigen::half_impl::raw_uint16_to_half(bits)));
      }
      break;
    default: break;
  }
}

}  // namespace

MapHeader readMapHeader(const std::filesystem::path& path) {
  detail::ByteSource src(path);
  return parseHeader(src).facts;
}

Volume readMap(const std::filesystem::path& path, const ReadOptions& opt) {
  detail::ByteSource src(path);
  const std::string& file = src.name();
  const ParsedHeader p = parseHeader(src);
  const MapHeader& f = p.facts;
  // Without the stamp the header is only a guess; say so in every complaint.
  auto bad = [&](const std::string& problem) {
    return p.stamp ? InputError(file, problem)
                   : InputError(file, "not an MRC/CCP4 map (no 'MAP ' stamp; read as an old-style "
                                      "MRC header: " + problem + ")");
  };

  if (f.dims[0] <= 0 || f.dims[1] <= 0 || f.dims[2] <= 0)
    throw bad(fmt::format("invalid header grid {} x {} x {} (NC, NR, NS must be positive)",
                          f.dims[0], f.dims[1], f.dims[2]));
  const std::size_t width = bytesPerSample(f.mode);
  if (width == 0)
    throw bad(fmt::format("unsupported data mode {} ({}); supported: 0 int8, 1 int16, "
                          "2 float32, 6 uint16, 12 float16",
                          f.mode, modeName(f.mode)));
  const std::int32_t nsymbt = p.words.i32(24);
  if (nsymbt < 0) throw bad(fmt::format("negative extended header size NSYMBT = {}", nsymbt));
  const MapGeometry g = mapGeometry(p, bad);
  if (auto problem = detail::volumeSizeProblem({f.dims[0], f.dims[1], f.dims[2]}, opt,
                                                "header grid"))
    throw bad(*problem);

  const std::uint64_t samples = std::uint64_t(f.dims[0]) * std::uint64_t(f.dims[1]) *
                                std::uint64_t(f.dims[2]);
  const std::uint64_t dataBytes = samples * width;
  std::uint64_t extBytes = std::uint64_t(nsymbt);
  const auto describe = [&] {
    return fmt::format("header grid {} x {} x {} of {} ({} bytes of data after {} bytes of "
                       "header)",
                       f.dims[0], f.dims[1], f.dims[2], modeName(f.mode), dataBytes,
                       kHeaderBytes + extBytes);
  };
  if (!src.compressed()) {
    const std::uint64_t size = src.fileSize();
    if (extBytes > 0 && size == kHeaderBytes + dataBytes) {
      // NSYMBT announces symmetry records that are not there (EMDB entries emd_1042, emd_1048,
      // ... do this); the file size proves it. ChimeraX reads these files the same way.
      extBytes = 0;
    } else if (size < kHeaderBytes + extBytes + dataBytes) {
      throw bad(fmt::format("truncated: the {} needs {} bytes, the file has {}", describe(),
                            kHeaderBytes + extBytes + dataBytes, size));
    } else if (size > kHeaderBytes + extBytes + dataBytes) {
      throw bad(fmt::format("header dimensions disagree with the file size: the {} needs {} "
                            "bytes, the file has {} ({} extra)",
                            describe(), kHeaderBytes + extBytes + dataBytes, size,
                            size - (kHeaderBytes + extBytes + dataBytes)));
    }
  }
  if (src.skip(extBytes) < extBytes)
    throw bad(fmt::format("truncated inside the extended header (NSYMBT = {})", extBytes));

  // Mode-0 signedness: MRC2014 says signed; IMOD marks its files (flag bit 0 set = signed);
  // pre-2000 files without the stamp used unsigned bytes.
  bool unsignedBytes = !p.stamp;
  if (p.stamp && p.words.i32(39) == kImodStamp) unsignedBytes = (p.words.i32(40) & 1) == 0;

  Volume v;
  v.dims = g.dims;
  v.axes = g.axes;
  v.origin = g.origin;
  v.values.resize(std::size_t(samples));

  const std::size_t nc = std::size_t(f.dims[0]), nr = std::size_t(f.dims[1]),
                    ns = std::size_t(f.dims[2]);
  const std::array<std::size_t, 3> xyzStride{1, std::size_t(g.dims[0]),
                                             std::size_t(g.dims[0]) * std::size_t(g.dims[1])};
  const std::size_t strideC = xyzStride[g.crsToXyz[0]], strideR = xyzStride[g.crsToXyz[1]],
                    strideS = xyzStride[g.crsToXyz[2]];
  const bool swapped = p.words.swapped && width > 1;
  const auto truncated = [&](std::uint64_t got) {
    return bad(fmt::format("truncated: the {} but the data ends after {} bytes", describe(), got));
  };
  if (f.mode == 2 && !swapped && strideC == 1 && strideR == nc) {
    // File order is memory order: read straight into the volume.
    const std::size_t got = src.read(v.values.data(), std::size_t(dataBytes));
    if (got < dataBytes) throw truncated(got);
  } else {
    const std::size_t sectionBytes = nc * nr * width;
    std::vector<char> section(sectionBytes);
    for (std::size_t s = 0; s < ns; ++s) {
      const std::size_t got = src.read(section.data(), sectionBytes);
      if (got < sectionBytes) throw truncated(s * sectionBytes + got);
      if (swapped) detail::byteSwapInPlace(section.data(), nc * nr, width);
      for (std::size_t r = 0; r < nr; ++r)
        decodeRun(section.data() + r * nc * width, nc, f.mode, unsignedBytes,
                  v.values.data() + s * strideS + r * strideR, strideC);
    }
  }
  if (src.compressed() && !src.atEnd()) {
    const std::uint64_t extra = src.countRemaining();
    throw bad(fmt::format("header dimensions disagree with the file size: the {} ends {} bytes "
                          "before the decompressed data does",
                          describe(), extra));
  }
  // Integer modes cannot hold NaN or Inf.
  if (f.mode == 2 || f.mode == 12) detail::handleNonFinite(file, v, opt);
  return v;
}

// ---------------------------------------------------------------------------------------------
// Writing

namespace {

/// Cell of a Volume's axes: MRC stores only the crystallographic form in which the x step lies
/// along world x and the y step in the world xy plane (upper-triangular axes, positive diagonal).
struct CellForWriting {
  std::array<double, 6> cell{};  // a b c alpha beta gamma
};

CellForWriting cellOf(const Volume& v, const std::string& file) {
  const Mat3& m = v.axes;
  const Vec3 sp = v.spacing();
  const double scale = std::max({sp.x, sp.y, sp.z});
  const double tol = 1e-9 * scale;
  if (!(scale > 0) || !std::isfinite(scale))
    throw InputError(file, "cannot write MRC: the grid axes are degenerate or not finite");
  if (std::abs(m(1, 0)) > tol || std::abs(m(2, 0)) > tol || std::abs(m(2, 1)) > tol ||
      m(0, 0) <= 0 || m(1, 1) <= 0 || m(2, 2) <= 0)
    throw InputError(file, "cannot write MRC: the grid axes are rotated or flipped (MRC cells "
                           "have the x step along world x and the y step in the xy plane)");
  CellForWriting c;
  for (int a = 0; a < 3; ++a) c.cell[a] = v.dims[a] * sp[a];
  auto angle = [](Vec3 p, Vec3 q) {
    const double cosine = dot(p, q) / (norm(p) * norm(q));
    if (cosine == 0) return 90.0;  // keep right angles exact
    return std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  };
  c.cell[3] = angle(m.col[1], m.col[2]);
  c.cell[4] = angle(m.col[0], m.col[2]);
  c.cell[5] = angle(m.col[0], m.col[1]);
  return c;
}

class HeaderBuilder {
 public:
  void i32(int word, std::int32_t value) { std::memcpy(&bytes_[std::size_t(word - 1) * 4], &value, 4); }
  void f32(int word, float value) { std::memcpy(&bytes_[std::size_t(word - 1) * 4], &value, 4); }
  void str(int word, const std::string& s) {
    std::memcpy(&bytes_[std::size_t(word - 1) * 4], s.data(), s.size());
  }
  void raw(int word, std::array<unsigned char, 4> b) {
    std::memcpy(&bytes_[std::size_t(word - 1) * 4], b.data(), 4);
  }
  const std::array<char, kHeaderBytes>& bytes() const { return bytes_; }

 private:
  std::array<char, kHeaderBytes> bytes_{};
};

}  // namespace

void writeMrc(const Volume& v, const std::filesystem::path& path) {
  const std::string file = path.string();
  if (v.dims[0] <= 0 || v.dims[1] <= 0 || v.dims[2] <= 0 || v.values.size() != v.size())
    throw InputError(file, "cannot write MRC: the volume is empty or its samples do not match "
                           "its dimensions");
  const CellForWriting c = cellOf(v, file);

  // Origin. If the first sample lies on the lattice of grid points through the world origin,
  // write it as N[XYZ]START (ORIGIN = 0): the EMDB convention, which every reader (ChimeraX's MRC
  // and CCP4 paths, PyMOL, Coot, gemmi, mrcfile users) places identically. Otherwise N[XYZ]START
  // = 0 and ORIGIN holds the position, which ChimeraX's MRC reader and PyMOL use; crystallographic
  // programs ignore ORIGIN, so such maps are best named .mrc. Never both: PyMOL < 2 added them.
  const Vec3 g = inverse(v.axes) * v.origin;
  std::array<std::int32_t, 3> start{0, 0, 0};
  bool onLattice = true;
  for (int a = 0; a < 3; ++a) {
    const double r = std::round(g[a]);
    if (std::abs(g[a] - r) > 1e-4 || std::abs(r) > 1e9) onLattice = false;
    else start[a] = std::int32_t(r);
  }
  if (!onLattice) start = {0, 0, 0};

  const ValueStats stats = computeStats(v);
  HeaderBuilder h;
  h.i32(1, v.dims[0]);
  h.i32(2, v.dims[1]);
  h.i32(3, v.dims[2]);
  h.i32(4, 2);  // float32
  h.i32(5, start[0]);
  h.i32(6, start[1]);
  h.i32(7, start[2]);
  h.i32(8, v.dims[0]);  // MX = NX: the cell is the box, so voxel size = cell / M = spacing
  h.i32(9, v.dims[1]);
  h.i32(10, v.dims[2]);
  for (int a = 0; a < 6; ++a) h.f32(11 + a, float(c.cell[a]));
  h.i32(17, 1);  // MAPC, MAPR, MAPS: x fastest, as Volume::values
  h.i32(18, 2);
  h.i32(19, 3);
  h.f32(20, float(stats.min));
  h.f32(21, float(stats.max));
  h.f32(22, float(stats.mean));
  h.i32(23, 1);   // ISPG 1: a single 3D volume (MRC2014; 0 would mean an image stack)
  h.i32(24, 0);   // NSYMBT: no extended header
  h.str(27, "MRCO");  // EXTTYP (none present, but named per MRC2014)
  h.i32(28, 20140);   // NVERSION
  if (!onLattice) {
    h.f32(50, float(v.origin.x));
    h.f32(51, float(v.origin.y));
    h.f32(52, float(v.origin.z));
  }
  h.str(53, "MAP ");
  const bool little = detail::hostIsLittleEndian();
  h.raw(54, little ? std::array<unsigned char, 4>{0x44, 0x44, 0x00, 0x00}
                   : std::array<unsigned char, 4>{0x11, 0x11, 0x00, 0x00});
  h.f32(55, float(stats.rms));
  h.i32(56, 1);  // NLABL
  std::string label = "isocurate " + std::string("0.1.0") + ": float32 map";
  label.resize(80, ' ');
  h.str(57, label);
  for (int l = 1; l < 10; ++l) h.str(57 + 20 * l, std::string(80, ' '));

  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(h.bytes().data(), std::streamsize(h.bytes().size()));
    out.write(reinterpret_cast<const char*>(v.values.data()),
              std::streamsize(v.values.size() * sizeof(float)));
  });
}

}  // namespace isocurate
