// Volume I/O: the real maps in shared/data against their header facts (PROVENANCE.md), files
// written here byte by byte for every mode and every kind of bad input, and write/read round
// trips. Expected values never come from the reader under test: they come from PROVENANCE.md,
// from the raw bytes, or from the crystallographic formulas written out below.
#include <gtest/gtest.h>
#include <zlib.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "volume/volume.hpp"
#include "cli_support.hpp"

using namespace isocurate;
namespace fs = std::filesystem;
using isocurate::testing::RunResult;
using isocurate::testing::runCli;
using isocurate::testing::TempDir;

namespace {

const fs::path kData = ISOCURATE_DATA_DIR;

// A fresh directory per test for the files it writes.

void writeBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeGzip(const fs::path& p, const std::string& bytes) {
  gzFile f = gzopen(p.string().c_str(), "wb");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(gzwrite(f, bytes.data(), unsigned(bytes.size())), int(bytes.size()));
  gzclose(f);
}

std::string gunzip(const fs::path& p) {
  gzFile f = gzopen(p.string().c_str(), "rb");
  std::string out;
  char buf[65536];
  int n;
  while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, std::size_t(n));
  gzclose(f);
  return out;
}

std::uint32_t swap32(std::uint32_t u) {
  return (u >> 24) | ((u >> 8) & 0xff00u) | ((u << 8) & 0xff0000u) | (u << 24);
}

// An MRC header built field by field (1-based MRC2014 word numbers), little or big endian.
struct MrcFile {
  std::array<std::int32_t, 3> dims{2, 3, 4};
  std::int32_t mode = 2;
  std::array<std::int32_t, 3> start{0, 0, 0};
  std::array<std::int32_t, 3> sampling{2, 3, 4};
  std::array<float, 6> cell{2, 3, 4, 90, 90, 90};
  std::array<std::int32_t, 3> axisOrder{1, 2, 3};
  std::array<float, 3> origin{0, 0, 0};
  std::int32_t nsymbt = 0;
  bool stamp = true;
  bool bigEndian = false;
  std::int32_t imodStamp = 0, imodFlags = 0;
  std::string data;  // sample bytes, already in the file's byte order

  std::string bytes() const {
    std::array<std::uint32_t, 256> w{};
    auto i = [&](int word, std::int32_t v) { w[std::size_t(word - 1)] = std::uint32_t(v); };
    auto f = [&](int word, float v) { w[std::size_t(word - 1)] = std::bit_cast<std::uint32_t>(v); };
    for (int a = 0; a < 3; ++a) {
      i(1 + a, dims[a]);
      i(5 + a, start[a]);
      i(8 + a, sampling[a]);
      i(17 + a, axisOrder[a]);
      f(50 + a, origin[a]);
    }
    i(4, mode);
    for (int a = 0; a < 6; ++a) f(11 + a, cell[a]);
    i(23, 1);
    i(24, nsymbt);
    i(39, imodStamp);
    i(40, imodFlags);
    if (bigEndian)
      for (auto& u : w) u = swap32(u);
    std::string h(1024, '\0');
    std::memcpy(h.data(), w.data(), 1024);
    if (stamp) {
      std::memcpy(&h[208], "MAP ", 4);
      const unsigned char le[4] = {0x44, 0x44, 0, 0}, be[4] = {0x11, 0x11, 0, 0};
      std::memcpy(&h[212], bigEndian ? be : le, 4);
    } else {
      std::memset(&h[208], 0, 8);  // old-style MRC: no stamp, no machine stamp
    }
    return h + std::string(std::size_t(nsymbt), ' ') + data;
  }
};

template <typename T>
std::string sampleBytes(const std::vector<T>& values, bool bigEndian = false) {
  std::string s(values.size() * sizeof(T), '\0');
  std::memcpy(s.data(), values.data(), s.size());
  if (bigEndian)
    for (std::size_t i = 0; i < values.size(); ++i)
      std::reverse(s.begin() + std::ptrdiff_t(i * sizeof(T)),
                   s.begin() + std::ptrdiff_t((i + 1) * sizeof(T)));
  return s;
}

std::vector<float> iota(std::size_t n, float scale = 1.0f) {
  std::vector<float> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = scale * float(i) - 3.0f;
  return v;
}

// Expects readMap(path) to throw an InputError whose message starts with the file name and
// contains `problem`.
void expectReadError(const fs::path& path, const std::string& problem, const ReadOptions& opt = {}) {
  try {
    readVolume(path, opt);
    ADD_FAILURE() << "no error reading " << path;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path.string() + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(problem), std::string::npos) << "message: " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one line: " << msg;
    EXPECT_EQ(e.file(), path.string());
  }
}

double maxAbsDiff(const Mat3& a, const Mat3& b) {
  double d = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) d = std::max(d, std::abs(a(r, c) - b(r, c)));
  return d;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Real maps, checked against PROVENANCE.md (header read there with Python's struct module).

TEST(RealMaps, Emd1832CryoEm) {
  const fs::path p = kData / "emd_1832.map";
  const Volume v = readMap(p);
  EXPECT_EQ(v.dims, (std::array<int, 3>{64, 64, 64}));
  EXPECT_EQ(v.axes, Mat3::diagonal({364.8f / 64, 364.8f / 64, 364.8f / 64}));
  EXPECT_NEAR(v.spacing().x, 5.70, 1e-5);
  // NSTART -32 on each axis, ORIGIN 0: the first voxel is at -182.4 Å.
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(v.origin[a], -182.4, 1e-4);
  const ValueStats s = computeStats(v);
  EXPECT_NEAR(s.min, -0.1594, 5e-5);
  EXPECT_NEAR(s.max, 2.052, 5e-4);
  EXPECT_NEAR(s.mean, -0.002454, 5e-7);
  EXPECT_NEAR(s.rms, 0.155, 5e-4);
  // The first sample in the file is voxel (0,0,0), the next one (1,0,0).
  const std::string raw = readBytes(p);
  float f0, f1, flast;
  std::memcpy(&f0, &raw[1024], 4);
  std::memcpy(&f1, &raw[1028], 4);
  std::memcpy(&flast, &raw[raw.size() - 4], 4);
  EXPECT_EQ(v.at(0, 0, 0), f0);
  EXPECT_EQ(v.at(1, 0, 0), f1);
  EXPECT_EQ(v.at(63, 63, 63), flast);
}

TEST(RealMaps, Emd3197TinyMapWithNonZeroStart) {
  const Volume v = readMap(kData / "emd_3197.map");
  EXPECT_EQ(v.dims, (std::array<int, 3>{20, 20, 20}));
  EXPECT_NEAR(v.spacing().y, 11.4, 1e-5);
  // NSTART -2, 0, 0.
  EXPECT_NEAR(v.origin.x, -2 * 11.4, 1e-4);
  EXPECT_NEAR(v.origin.y, 0.0, 1e-12);
  EXPECT_NEAR(v.origin.z, 0.0, 1e-12);
  const ValueStats s = computeStats(v);
  EXPECT_NEAR(s.min, -4.134, 5e-4);
  EXPECT_NEAR(s.max, 5.577, 5e-4);
  EXPECT_NEAR(s.mean, 0.7836, 5e-5);
  EXPECT_NEAR(s.rms, 2.40, 5e-3);
}

TEST(RealMaps, BetaGalactosidase) {
  const Volume v = readMap(kData / "betaGal_cryoEM_3.54A_vox.mrc");
  EXPECT_EQ(v.dims, (std::array<int, 3>{100, 100, 100}));
  EXPECT_NEAR(v.spacing().z, 3.54, 1e-5);
  EXPECT_EQ(v.origin, (Vec3{0, 0, 0}));
  const ValueStats s = computeStats(v);
  EXPECT_NEAR(s.min, -0.05297, 5e-6);
  EXPECT_NEAR(s.max, 0.197, 5e-4);
  EXPECT_NEAR(s.mean, -6.78e-5, 5e-8);
  EXPECT_NEAR(s.rms, 0.01651, 5e-6);
  const MapHeader h = readMapHeader(kData / "betaGal_cryoEM_3.54A_vox.mrc");
  EXPECT_EQ(h.spaceGroup, 0);
  EXPECT_TRUE(h.labels.empty());  // ten NUL labels
}

TEST(RealMaps, Xray3pqrHexagonalCellWithAxisOrder213) {
  const fs::path p = kData / "3PQR_xray_density.ccp4.gz";
  const MapHeader h = readMapHeader(p);
  EXPECT_EQ(h.dims, (std::array<int, 3>{69, 100, 59}));
  EXPECT_EQ(h.axisOrder, (std::array<int, 3>{2, 1, 3}));
  EXPECT_EQ(h.start, (std::array<int, 3>{-43, -98, 13}));
  EXPECT_EQ(h.sampling, (std::array<int, 3>{252, 252, 120}));
  EXPECT_EQ(h.spaceGroup, 155);
  EXPECT_NEAR(h.cell[5], 120.0, 1e-9);
  EXPECT_NEAR(h.rms, 0.1422, 5e-5);

  const Volume v = readMap(p);
  // Columns (NC = 69) run along y, rows (NR = 100) along x.
  EXPECT_EQ(v.dims, (std::array<int, 3>{100, 69, 59}));

  // Independent placement from the cell: a = b = 241.55, c = 109.8625 (the header's float32
  // values; PROVENANCE.md rounds c to 109.86), γ = 120°,
  // PDB orthogonalisation: a along x, b in the xy plane. Grid point (X, Y, Z) of the cell
  // sampling is at fractional (X/252, Y/252, Z/120).
  const double a = double(241.55f), b = a, c = double(109.8625f);
  const double cg = std::cos(120.0 * M_PI / 180.0), sg = std::sin(120.0 * M_PI / 180.0);
  auto world = [&](double X, double Y, double Z) {
    const double u = X / 252, w = Y / 252, t = Z / 120;
    return Vec3{a * u + b * cg * w, b * sg * w, c * t};
  };
  // Volume index (i, j, k) is grid point (i + xstart, j + ystart, k + zstart) with the starts
  // taken through the axis order: x start = NRSTART = -98, y start = NCSTART = -43, z = 13.
  for (auto [i, j, k] : {std::array<int, 3>{0, 0, 0}, {99, 68, 58}, {17, 40, 3}}) {
    const Vec3 expect = world(i - 98, j - 43, k + 13);
    const Vec3 got = v.position(i, j, k);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(got[d], expect[d], 1e-9) << i << " " << j << " " << k;
  }
  EXPECT_NEAR(v.spacing().x, 241.55 / 252, 1e-5);
  EXPECT_NEAR(v.spacing().z, 109.86 / 120, 1e-4);

  // Reordering against the raw bytes: file sample (c, r, s) is voxel (x = r, y = c, z = s).
  const std::string raw = gunzip(p);
  ASSERT_EQ(raw.size(), 1629424u);
  for (auto [col, row, sec] : {std::array<int, 3>{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {68, 99, 58},
                               {33, 7, 21}}) {
    float f;
    std::memcpy(&f, &raw[1024 + 4 * (std::size_t(col) + 69 * (std::size_t(row) + 100 * sec))], 4);
    EXPECT_EQ(v.at(row, col, sec), f) << col << " " << row << " " << sec;
  }
  const ValueStats s = computeStats(v);
  EXPECT_NEAR(s.min, -0.5163, 5e-5);
  EXPECT_NEAR(s.max, 0.9091, 5e-5);
}

TEST(RealMaps, ReadVolumeDispatchesAndHeaderStatsMatchData) {
  for (const char* name : {"emd_1832.map", "emd_3197.map", "betaGal_cryoEM_3.54A_vox.mrc"}) {
    const fs::path p = kData / name;
    EXPECT_TRUE(isVolumeFile(p));
    const Volume v = readVolume(p);
    const MapHeader h = readMapHeader(p);
    const ValueStats s = computeStats(v);
    // DMIN/DMAX/DMEAN are float32 copies of the data statistics.
    EXPECT_NEAR(s.min, h.dmin, 1e-6 * std::abs(h.dmin) + 1e-7) << name;
    EXPECT_NEAR(s.max, h.dmax, 1e-6 * std::abs(h.dmax) + 1e-7) << name;
    EXPECT_NEAR(s.mean, h.dmean, 1e-4 * std::abs(h.dmean) + 1e-6) << name;
  }
  EXPECT_TRUE(isVolumeFile("x/3PQR.ccp4.gz"));
  EXPECT_TRUE(isVolumeFile("A.MRC"));
  EXPECT_FALSE(isVolumeFile("1GRM.pdb"));
  EXPECT_FALSE(isVolumeFile("model.cif.gz"));
}

// ---------------------------------------------------------------------------------------------
// Modes and byte orders, from files written here.

TEST(MapModes, Int8SignedAndImodUnsigned) {
  TempDir dir;
  MrcFile m;
  m.mode = 0;
  std::vector<std::int8_t> vals(24);
  for (int i = 0; i < 24; ++i) vals[std::size_t(i)] = std::int8_t(i * 11 - 128);
  m.data = sampleBytes(vals);
  writeBytes(dir / "s8.mrc", m.bytes());
  Volume v = readMap(dir / "s8.mrc");
  for (int i = 0; i < 24; ++i) EXPECT_EQ(v.values[std::size_t(i)], float(i * 11 - 128));
  // IMOD stamp with flag bit 0 clear: the same bytes are unsigned.
  m.imodStamp = 1146047817;
  m.imodFlags = 0;
  writeBytes(dir / "u8.mrc", m.bytes());
  v = readMap(dir / "u8.mrc");
  for (int i = 0; i < 24; ++i) EXPECT_EQ(v.values[std::size_t(i)], float(std::uint8_t(i * 11 - 128)));
  // IMOD flag bit 0 set: signed again.
  m.imodFlags = 1;
  writeBytes(dir / "s8imod.mrc", m.bytes());
  EXPECT_EQ(readMap(dir / "s8imod.mrc").values[0], -128.0f);
  // Pre-2000 MRC (no stamp): unsigned, as ChimeraX reads them.
  m.imodStamp = 0;
  m.stamp = false;
  writeBytes(dir / "old8.mrc", m.bytes());
  EXPECT_EQ(readMap(dir / "old8.mrc").values[0], 128.0f);
}

TEST(MapModes, Int16AndUInt16BothByteOrders) {
  TempDir dir;
  for (bool big : {false, true}) {
    MrcFile m;
    m.bigEndian = big;
    m.mode = 1;
    std::vector<std::int16_t> s16(24);
    for (int i = 0; i < 24; ++i) s16[std::size_t(i)] = std::int16_t(i * 1000 - 12000);
    m.data = sampleBytes(s16, big);
    writeBytes(dir / "i16.mrc", m.bytes());
    Volume v = readMap(dir / "i16.mrc");
    for (int i = 0; i < 24; ++i) EXPECT_EQ(v.values[std::size_t(i)], float(i * 1000 - 12000)) << big;

    m.mode = 6;
    std::vector<std::uint16_t> u16(24);
    for (int i = 0; i < 24; ++i) u16[std::size_t(i)] = std::uint16_t(i * 2700 + 5);
    m.data = sampleBytes(u16, big);
    writeBytes(dir / "u16.mrc", m.bytes());
    v = readMap(dir / "u16.mrc");
    for (int i = 0; i < 24; ++i) EXPECT_EQ(v.values[std::size_t(i)], float(i * 2700 + 5)) << big;
    EXPECT_EQ(v.axes, Mat3::diagonal({1, 1, 1}));
  }
}

TEST(MapModes, Float16BitPatterns) {
  TempDir dir;
  MrcFile m;
  m.mode = 12;
  m.dims = {8, 1, 1};
  m.sampling = {8, 1, 1};
  m.cell = {8, 1, 1, 90, 90, 90};
  // IEEE binary16 patterns with their exact values.
  const std::vector<std::uint16_t> bits{0x3c00, 0xc000, 0x3555, 0x0001, 0x7bff, 0x0000, 0x8000,
                                        0x3800};
  const std::vector<float> expect{1.0f, -2.0f, 0.333251953125f, 5.9604644775390625e-8f, 65504.0f,
                                  0.0f, -0.0f, 0.5f};
  m.data = sampleBytes(bits);
  writeBytes(dir / "h.mrc", m.bytes());
  const Volume v = readMap(dir / "h.mrc");
  for (std::size_t i = 0; i < bits.size(); ++i) EXPECT_EQ(v.values[i], expect[i]) << i;
  // Half-precision infinity is rejected like any non-finite sample.
  std::vector<std::uint16_t> inf = bits;
  inf[5] = 0x7c00;
  m.data = sampleBytes(inf);
  writeBytes(dir / "hinf.mrc", m.bytes());
  expectReadError(dir / "hinf.mrc", "1 of 8 samples are NaN or infinite, the first at grid index (5, 0, 0)");
}

TEST(MapModes, Float32BigEndianAndAxisOrder312) {
  TempDir dir;
  MrcFile m;
  m.bigEndian = true;
  // Columns along z, rows along x, sections along y.
  m.axisOrder = {3, 1, 2};
  m.dims = {4, 2, 3};          // NC (z) = 4, NR (x) = 2, NS (y) = 3
  m.start = {5, -1, 2};        // z, x, y starts
  m.sampling = {2, 3, 4};      // MX MY MZ (x, y, z)
  m.cell = {2, 6, 12, 90, 90, 90};  // steps 1, 2, 3
  const std::vector<float> vals = iota(24, 0.5f);
  m.data = sampleBytes(vals, true);
  writeBytes(dir / "f.map", m.bytes());
  const Volume v = readMap(dir / "f.map");
  EXPECT_EQ(v.dims, (std::array<int, 3>{2, 3, 4}));
  EXPECT_EQ(v.axes, Mat3::diagonal({1, 2, 3}));
  EXPECT_EQ(v.origin, (Vec3{-1 * 1.0, 2 * 2.0, 5 * 3.0}));
  for (int s = 0; s < 3; ++s)
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 4; ++c)
        EXPECT_EQ(v.at(r, s, c), vals[std::size_t(c + 4 * (r + 2 * s))]);
  const MapHeader h = readMapHeader(dir / "f.map");
  EXPECT_TRUE(h.bigEndian);
  EXPECT_TRUE(h.hasMapStamp);
  EXPECT_EQ(h.dims, (std::array<int, 3>{4, 2, 3}));
  EXPECT_EQ(h.axisOrder, (std::array<int, 3>{3, 1, 2}));
}

TEST(MapModes, OriginFieldWinsOverStartAndGzipIsRecognisedByContent) {
  TempDir dir;
  MrcFile m;
  m.start = {3, 3, 3};
  m.origin = {10.5f, -2.25f, 7.0f};
  m.data = sampleBytes(iota(24));
  // Gzipped content under a plain name, and a plain file under a .gz name: both read.
  writeGzip(dir / "o.mrc", m.bytes());
  writeBytes(dir / "plain.mrc.gz", m.bytes());
  for (const char* name : {"o.mrc", "plain.mrc.gz"}) {
    const Volume v = readMap(dir / name);
    EXPECT_EQ(v.origin, (Vec3{10.5, -2.25, 7.0})) << name;
    EXPECT_EQ(v.values, iota(24));
  }
  // Without the stamp (pre-2000 MRC) ORIGIN is not a field: N[CRS]START places the map, and
  // mode-0 bytes are unsigned.
  m.stamp = false;
  writeBytes(dir / "old.mrc", m.bytes());
  EXPECT_EQ(readMap(dir / "old.mrc").origin, (Vec3{3, 3, 3}));
  EXPECT_FALSE(readMapHeader(dir / "old.mrc").hasMapStamp);
  EXPECT_FALSE(readMapHeader(dir / "old.mrc").bigEndian);
}

TEST(MapModes, SpuriousExtendedHeaderSizeIsIgnoredWhenTheFileSizeProvesIt) {
  TempDir dir;
  MrcFile m;
  m.nsymbt = 80;
  m.data = sampleBytes(iota(24));
  const std::string good = m.bytes();
  writeBytes(dir / "ext.mrc", good);
  EXPECT_EQ(readMap(dir / "ext.mrc").values, iota(24));
  // NSYMBT = 80 but no records: the size is exactly header + data (EMDB emd_1042 and others).
  writeBytes(dir / "noext.mrc", good.substr(0, 1024) + good.substr(1024 + 80));
  EXPECT_EQ(readMap(dir / "noext.mrc").values, iota(24));
}

// ---------------------------------------------------------------------------------------------
// Bad input: one clear line naming the file and the problem, for every error class.

TEST(MapErrors, TruncatedPlainAndGzipped) {
  TempDir dir;
  MrcFile m;
  m.data = sampleBytes(iota(24));
  const std::string full = m.bytes();
  writeBytes(dir / "cut.mrc", full.substr(0, full.size() - 10));
  expectReadError(dir / "cut.mrc", "truncated");
  expectReadError(dir / "cut.mrc", "header grid 2 x 3 x 4 of float32");
  writeGzip(dir / "cut.mrc.gz", full.substr(0, full.size() - 10));
  expectReadError(dir / "cut.mrc.gz", "truncated");
  // A gzip stream cut in the middle.
  writeGzip(dir / "whole.mrc.gz", full);
  const std::string gz = readBytes(dir / "whole.mrc.gz");
  writeBytes(dir / "cutgz.mrc.gz", gz.substr(0, gz.size() / 2));
  expectReadError(dir / "cutgz.mrc.gz", "truncated");
  // Header only, too short for a header.
  writeBytes(dir / "short.mrc", full.substr(0, 300));
  expectReadError(dir / "short.mrc", "shorter than the 1024-byte MRC/CCP4 header");
}

TEST(MapErrors, HeaderDimensionsDisagreeWithFileSize) {
  TempDir dir;
  MrcFile m;
  m.data = sampleBytes(iota(30));  // 6 samples more than 2 x 3 x 4
  writeBytes(dir / "long.mrc", m.bytes());
  expectReadError(dir / "long.mrc", "header dimensions disagree with the file size");
  expectReadError(dir / "long.mrc", "(24 extra)");
  writeGzip(dir / "long.mrc.gz", m.bytes());
  expectReadError(dir / "long.mrc.gz", "header dimensions disagree with the file size");
}

TEST(MapErrors, AbsurdDimensionsAreRefusedBeforeAllocating) {
  TempDir dir;
  MrcFile m;
  m.dims = {100000, 100000, 100000};
  m.sampling = m.dims;
  m.data = sampleBytes(iota(24));
  writeBytes(dir / "huge.mrc", m.bytes());
  // 4e15 bytes: if the reader allocated first this would be bad_alloc, not InputError.
  expectReadError(dir / "huge.mrc", "more than the memory limit of 8 GiB");
  writeGzip(dir / "huge.mrc.gz", m.bytes());
  expectReadError(dir / "huge.mrc.gz", "memory limit");
  // The limit is the caller's: 24 samples = 96 bytes.
  MrcFile ok;
  ok.data = sampleBytes(iota(24));
  writeBytes(dir / "small.mrc", ok.bytes());
  ReadOptions tight;
  tight.maxBytes = 95;
  expectReadError(dir / "small.mrc", "more than the memory limit of 95 bytes", tight);
  tight.maxBytes = 96;
  EXPECT_NO_THROW(readMap(dir / "small.mrc", tight));
}

TEST(MapErrors, NegativeOrZeroDimensions) {
  TempDir dir;
  for (auto dims : {std::array<std::int32_t, 3>{0, 3, 4}, {2, -3, 4}}) {
    MrcFile m;
    m.dims = dims;
    m.data = sampleBytes(iota(24));
    writeBytes(dir / "neg.mrc", m.bytes());
    expectReadError(dir / "neg.mrc", "NC, NR, NS must be positive");
  }
}

TEST(MapErrors, UnknownAndUnsupportedModes) {
  TempDir dir;
  MrcFile m;
  m.data = sampleBytes(iota(48));
  m.mode = 4;
  writeBytes(dir / "m4.mrc", m.bytes());
  expectReadError(dir / "m4.mrc", "unsupported data mode 4 (complex float32)");
  m.mode = 7;
  writeBytes(dir / "m7.mrc", m.bytes());
  expectReadError(dir / "m7.mrc", "unsupported data mode 7 (unknown)");
}

TEST(MapErrors, NonFiniteSamplesRejectedOrReplaced) {
  TempDir dir;
  MrcFile m;
  std::vector<float> vals = iota(24);
  vals[7] = NAN;   // (1, 0, 1) in a 2 x 3 x 4 grid
  vals[20] = -INFINITY;
  m.data = sampleBytes(vals);
  writeBytes(dir / "nan.mrc", m.bytes());
  expectReadError(dir / "nan.mrc", "2 of 24 samples are NaN or infinite, the first at grid index (1, 0, 1)");
  ReadOptions keep;
  keep.rejectNonFinite = false;
  const Volume v = readMap(dir / "nan.mrc", keep);
  EXPECT_EQ(v.values[7], -3.0f);  // the finite minimum
  EXPECT_EQ(v.values[20], -3.0f);
  EXPECT_EQ(v.values[8], vals[8]);
}

TEST(MapErrors, NotAMapAndOtherCorruptHeaders) {
  TempDir dir;
  writeBytes(dir / "model.map", std::string(2000, 'A'));
  expectReadError(dir / "model.map", "not an MRC/CCP4 map");
  // Text that happens to be long enough.
  std::string pdb;
  while (pdb.size() < 5000) pdb += "ATOM      1  N   ALA A   1      11.104   6.134  -6.504  1.00  0.00           N\n";
  writeBytes(dir / "pdb.mrc", pdb);
  expectReadError(dir / "pdb.mrc", "not an MRC/CCP4 map");
  // Old-style guess that fails: all zeros has no stamp and a 0 x 0 x 0 grid.
  writeBytes(dir / "zeros.mrc", std::string(4096, '\0'));
  expectReadError(dir / "zeros.mrc", "not an MRC/CCP4 map (no 'MAP ' stamp");
  expectReadError(dir / "missing.mrc", "cannot open file");
  expectReadError(dir / "nosuch" / "sub.mrc", "cannot open file");
  fs::create_directories(dir / "adir.map");
  expectReadError(dir / "adir.map", "is a directory");

  MrcFile m;
  m.data = sampleBytes(iota(24));
  m.axisOrder = {1, 1, 3};
  writeBytes(dir / "axes.mrc", m.bytes());
  expectReadError(dir / "axes.mrc", "invalid axis order MAPC/MAPR/MAPS = 1,1,3");
  m.axisOrder = {1, 2, 3};
  m.cell = {2, 3, 4, 90, 90, 200};
  writeBytes(dir / "angles.mrc", m.bytes());
  expectReadError(dir / "angles.mrc", "invalid unit cell angles");
  m.cell = {2, 3, NAN, 90, 90, 90};
  writeBytes(dir / "nancell.mrc", m.bytes());
  expectReadError(dir / "nancell.mrc", "non-finite");
  m.cell = {2, 3, 4, 90, 90, 90};
  m.sampling = {0, 3, 4};
  writeBytes(dir / "sampling.mrc", m.bytes());
  expectReadError(dir / "sampling.mrc", "invalid sampling MX/MY/MZ = 0,3,4");
  m.sampling = {2, 3, 4};
  std::string negative = m.bytes();
  const std::int32_t minus8 = -8;
  std::memcpy(&negative[4 * 23], &minus8, 4);  // NSYMBT, word 24
  writeBytes(dir / "nsym.mrc", negative);
  expectReadError(dir / "nsym.mrc", "negative extended header size");
  // Corrupt compressed bytes in the middle of a gzip stream (caught by inflate or the CRC).
  m.data = sampleBytes(iota(24));
  m.nsymbt = 0;
  writeGzip(dir / "good.mrc.gz", m.bytes());
  std::string gz = readBytes(dir / "good.mrc.gz");
  for (std::size_t i = 20; i < gz.size() - 12; ++i) gz[i] = char(gz[i] ^ 0x5a);
  writeBytes(dir / "bad.mrc.gz", gz);
  expectReadError(dir / "bad.mrc.gz", "corrupt gzip data");
  expectReadError(dir / "volume.xyz", "unknown volume format");
}

// ---------------------------------------------------------------------------------------------
// Writing MRC.

namespace {

Volume randomVolume(std::array<int, 3> dims, Mat3 axes, Vec3 origin, unsigned seed) {
  Volume v;
  v.dims = dims;
  v.axes = axes;
  v.origin = origin;
  v.values.resize(v.size());
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.1f, 2.0f);
  for (float& f : v.values) f = n(rng);
  return v;
}

std::int32_t wordI(const std::string& b, int word) {
  std::int32_t i;
  std::memcpy(&i, &b[std::size_t(word - 1) * 4], 4);
  return i;
}
float wordF(const std::string& b, int word) {
  float f;
  std::memcpy(&f, &b[std::size_t(word - 1) * 4], 4);
  return f;
}

void expectSameGeometry(const Volume& a, const Volume& b) {
  EXPECT_EQ(a.dims, b.dims);
  EXPECT_LT(maxAbsDiff(a.axes, b.axes), 1e-6 * norm(a.axes.col[0]));
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(a.origin[d], b.origin[d], 1e-5);
  EXPECT_EQ(a.values, b.values);  // float32 samples, bit for bit
}

}  // namespace

TEST(WriteMrc, RoundTripOrthogonalOnLatticeOrigin) {
  TempDir dir;
  const Mat3 axes = Mat3::diagonal({0.7, 1.25, 0.9});
  const Volume v = randomVolume({13, 8, 11}, axes, axes * Vec3{-6, 3, 40}, 1);
  writeMrc(v, dir / "out.mrc");
  expectSameGeometry(v, readMap(dir / "out.mrc"));

  // The header, byte by byte (as ChimeraX/PyMOL would read it).
  const std::string b = readBytes(dir / "out.mrc");
  ASSERT_EQ(b.size(), 1024u + 4u * v.size());
  EXPECT_EQ(wordI(b, 1), 13);
  EXPECT_EQ(wordI(b, 2), 8);
  EXPECT_EQ(wordI(b, 3), 11);
  EXPECT_EQ(wordI(b, 4), 2);  // mode float32
  EXPECT_EQ(wordI(b, 5), -6);  // N[XYZ]START hold the lattice origin ...
  EXPECT_EQ(wordI(b, 6), 3);
  EXPECT_EQ(wordI(b, 7), 40);
  EXPECT_EQ(wordI(b, 8), 13);  // MX MY MZ = NX NY NZ
  EXPECT_EQ(wordI(b, 9), 8);
  EXPECT_EQ(wordI(b, 10), 11);
  EXPECT_EQ(wordF(b, 11), float(13 * 0.7));
  EXPECT_EQ(wordF(b, 12), float(8 * 1.25));
  EXPECT_EQ(wordF(b, 13), float(11 * 0.9));
  for (int w = 14; w <= 16; ++w) EXPECT_EQ(wordF(b, w), 90.0f);
  EXPECT_EQ(wordI(b, 17), 1);
  EXPECT_EQ(wordI(b, 18), 2);
  EXPECT_EQ(wordI(b, 19), 3);
  EXPECT_EQ(wordI(b, 23), 1);   // ISPG
  EXPECT_EQ(wordI(b, 24), 0);   // NSYMBT
  EXPECT_EQ(wordI(b, 28), 20140);
  for (int w = 50; w <= 52; ++w) EXPECT_EQ(wordF(b, w), 0.0f);  // ... and ORIGIN stays 0
  EXPECT_EQ(b.substr(208, 4), "MAP ");
  EXPECT_EQ(b.substr(212, 4), std::string("\x44\x44\x00\x00", 4));
  const ValueStats s = computeStats(v);
  EXPECT_EQ(wordF(b, 20), float(s.min));
  EXPECT_EQ(wordF(b, 21), float(s.max));
  EXPECT_EQ(wordF(b, 22), float(s.mean));
  EXPECT_EQ(wordF(b, 55), float(s.rms));
  EXPECT_EQ(wordI(b, 56), 1);
  EXPECT_EQ(b.substr(224, 9), "isocurate");
  float first;
  std::memcpy(&first, &b[1024], 4);
  EXPECT_EQ(first, v.values[0]);
}

TEST(WriteMrc, RoundTripOffLatticeOriginUsesOriginField) {
  TempDir dir;
  const Volume v = randomVolume({5, 6, 7}, Mat3::diagonal({1.5, 1.5, 1.5}), {-10.3, 4.1, 0.25}, 2);
  writeMrc(v, dir / "off.mrc");
  expectSameGeometry(v, readMap(dir / "off.mrc"));
  const std::string b = readBytes(dir / "off.mrc");
  for (int w = 5; w <= 7; ++w) EXPECT_EQ(wordI(b, w), 0);
  EXPECT_EQ(wordF(b, 50), -10.3f);
  EXPECT_EQ(wordF(b, 51), 4.1f);
  EXPECT_EQ(wordF(b, 52), 0.25f);
}

TEST(WriteMrc, RoundTripHexagonal3pqr) {
  TempDir dir;
  const Volume v = readMap(kData / "3PQR_xray_density.ccp4.gz");
  writeMrc(v, dir / "3pqr.mrc");
  const Volume w = readMap(dir / "3pqr.mrc");
  expectSameGeometry(v, w);
  const std::string b = readBytes(dir / "3pqr.mrc");
  EXPECT_NEAR(wordF(b, 16), 120.0f, 1e-4);  // gamma
  EXPECT_EQ(wordF(b, 14), 90.0f);
  EXPECT_EQ(wordF(b, 15), 90.0f);
  EXPECT_EQ(wordI(b, 5), -98);  // lattice origin as N[XYZ]START in x, y, z order
  EXPECT_EQ(wordI(b, 6), -43);
  EXPECT_EQ(wordI(b, 7), 13);
}

TEST(WriteMrc, RefusesUnrepresentableAxesAndLeavesNoFile) {
  TempDir dir;
  const double c = std::cos(0.3), s = std::sin(0.3);
  const Mat3 rotated{{Vec3{c, s, 0}, Vec3{-s, c, 0}, Vec3{0, 0, 1}}};
  const Volume v = randomVolume({4, 4, 4}, rotated, {}, 3);
  try {
    writeMrc(v, dir / "rot.mrc");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rotated"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir.path()));  // neither the file nor a temporary
  Volume bad = randomVolume({4, 4, 4}, Mat3{}, {}, 4);
  bad.values.pop_back();
  EXPECT_THROW(writeMrc(bad, dir / "bad.mrc"), InputError);
  EXPECT_THROW(writeMrc(randomVolume({4, 4, 4}, Mat3{}, {}, 5), dir / "no" / "such" / "dir.mrc"),
               InputError);
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

// An independent reader: gemmi's Python module (Debian python3-gemmi, installed by
// scripts/setup) reads our file and reports what it sees.
TEST(WriteMrc, GemmiPythonReadsOurFileIdentically) {
  if (std::system("/usr/bin/python3 -c 'import gemmi' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-gemmi is not installed (scripts/setup installs it)";
  TempDir dir;
  const Mat3 axes = Mat3::diagonal({0.8, 1.1, 1.3});
  const Volume v = randomVolume({9, 7, 5}, axes, axes * Vec3{-4, 2, 10}, 6);
  writeMrc(v, dir / "g.mrc");
  const fs::path script = dir / "read.py";
  writeBytes(script,
             "import gemmi, sys\n"
             "m = gemmi.read_ccp4_map(sys.argv[1])\n"
             "g = m.grid\n"
             "uc = g.unit_cell\n"
             "print(g.nu, g.nv, g.nw, m.header_i32(5), m.header_i32(6), m.header_i32(7))\n"
             "print('%.6f %.6f %.6f %.3f %.3f %.3f' % (uc.a, uc.b, uc.c, uc.alpha, uc.beta, uc.gamma))\n"
             "print(repr(g.get_value(0, 0, 0)), repr(g.get_value(8, 6, 4)), repr(g.get_value(3, 2, 1)))\n");
  const fs::path out = dir / "out.txt";
  const std::string cmd = "/usr/bin/python3 " + script.string() + " " + (dir / "g.mrc").string() +
                          " > " + out.string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << readBytes(out);
  std::istringstream in(readBytes(out));
  int nu, nv, nw, sx, sy, sz;
  double a, b, c, al, be, ga, v0, v1, v2;
  in >> nu >> nv >> nw >> sx >> sy >> sz >> a >> b >> c >> al >> be >> ga >> v0 >> v1 >> v2;
  ASSERT_FALSE(in.fail()) << readBytes(out);
  EXPECT_EQ((std::array<int, 3>{nu, nv, nw}), v.dims);
  EXPECT_EQ((std::array<int, 3>{sx, sy, sz}), (std::array<int, 3>{-4, 2, 10}));
  EXPECT_NEAR(a, 9 * 0.8, 1e-5);
  EXPECT_NEAR(b, 7 * 1.1, 1e-5);
  EXPECT_NEAR(c, 5 * 1.3, 1e-5);
  EXPECT_EQ(al, 90.0);
  EXPECT_EQ(be, 90.0);
  EXPECT_EQ(ga, 90.0);
  EXPECT_EQ(float(v0), v.at(0, 0, 0));
  EXPECT_EQ(float(v1), v.at(8, 6, 4));
  EXPECT_EQ(float(v2), v.at(3, 2, 1));
}

TEST(WriteMrc, GemmiPythonReadsOurHexagonalCell) {
  if (std::system("/usr/bin/python3 -c 'import gemmi' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-gemmi is not installed (scripts/setup installs it)";
  TempDir dir;
  const Volume v = readMap(kData / "3PQR_xray_density.ccp4.gz");
  writeMrc(v, dir / "h.mrc");
  // gemmi places grid point (u, v, w) of the written file at orth(fractional): compare with our
  // world position of the same sample.
  writeBytes(dir / "read.py",
             "import gemmi, sys\n"
             "m = gemmi.read_ccp4_map(sys.argv[1])\n"
             "g = m.grid\n"
             "s = [m.header_i32(5 + i) for i in range(3)]\n"
             "for (i, j, k) in [(0, 0, 0), (99, 68, 58), (17, 40, 3)]:\n"
             "    f = gemmi.Fractional((i + s[0]) / g.nu, (j + s[1]) / g.nv, (k + s[2]) / g.nw)\n"
             "    p = g.unit_cell.orthogonalize(f)\n"
             "    print('%.9f %.9f %.9f %r' % (p.x, p.y, p.z, g.get_value(i, j, k)))\n");
  const fs::path out = dir / "out.txt";
  const std::string cmd = "/usr/bin/python3 " + (dir / "read.py").string() + " " +
                          (dir / "h.mrc").string() + " > " + out.string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << readBytes(out);
  std::istringstream in(readBytes(out));
  for (auto [i, j, k] : {std::array<int, 3>{0, 0, 0}, {99, 68, 58}, {17, 40, 3}}) {
    double x, y, z, value;
    in >> x >> y >> z >> value;
    ASSERT_FALSE(in.fail()) << readBytes(out);
    const Vec3 p = v.position(i, j, k);
    EXPECT_NEAR(x, p.x, 1e-4);
    EXPECT_NEAR(y, p.y, 1e-4);
    EXPECT_NEAR(z, p.z, 1e-4);
    EXPECT_EQ(float(value), v.at(i, j, k));
  }
}

// ---------------------------------------------------------------------------------------------
// Raw samples.

TEST(ReadRaw, TypesByteOrdersHeaderSkipAndGeometry) {
  TempDir dir;
  RawLayout l;
  l.dims = {3, 2, 2};
  l.spacing = {0.5, 0.75, 2.0};
  l.origin = {1, -2, 3};
  const std::vector<float> f = iota(12, 1.5f);
  writeBytes(dir / "f.raw", sampleBytes(f));
  Volume v = readRaw(dir / "f.raw", l);
  EXPECT_EQ(v.values, f);
  EXPECT_EQ(v.dims, l.dims);
  EXPECT_EQ(v.axes, Mat3::diagonal(l.spacing));
  EXPECT_EQ(v.origin, l.origin);
  EXPECT_EQ(v.position(2, 1, 1), (Vec3{2.0, -1.25, 5.0}));

  std::vector<std::uint16_t> u(12);
  for (int i = 0; i < 12; ++i) u[std::size_t(i)] = std::uint16_t(5000 * i + 7);
  l.type = RawType::UInt16;
  l.bigEndian = true;
  l.headerBytes = 5;
  writeBytes(dir / "u.raw", "HEADR" + sampleBytes(u, true));
  v = readRaw(dir / "u.raw", l);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(v.values[std::size_t(i)], float(5000 * i + 7));
  writeGzip(dir / "u.raw.gz", "HEADR" + sampleBytes(u, true));
  EXPECT_EQ(readRaw(dir / "u.raw.gz", l).values, v.values);

  std::vector<std::int16_t> s(12);
  for (int i = 0; i < 12; ++i) s[std::size_t(i)] = std::int16_t(-2900 * i);
  l = RawLayout{};
  l.dims = {3, 2, 2};
  l.type = RawType::Int16;
  writeBytes(dir / "s.raw", sampleBytes(s));
  v = readRaw(dir / "s.raw", l);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(v.values[std::size_t(i)], float(-2900 * i));

  std::vector<std::uint8_t> b(12);
  for (int i = 0; i < 12; ++i) b[std::size_t(i)] = std::uint8_t(20 * i + 15);
  l.type = RawType::UInt8;
  writeBytes(dir / "b.raw", sampleBytes(b));
  v = readRaw(dir / "b.raw", l);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(v.values[std::size_t(i)], float(20 * i + 15));
}

TEST(ReadRaw, SizeMismatchNonFiniteAndBadLayout) {
  TempDir dir;
  RawLayout l;
  l.dims = {3, 2, 2};
  writeBytes(dir / "short.raw", sampleBytes(iota(11)));
  auto expectRawError = [&](const fs::path& p, const RawLayout& layout, const std::string& problem) {
    try {
      readRaw(p, layout);
      ADD_FAILURE() << "no error for " << p;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(p.string() + ": ", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    }
  };
  expectRawError(dir / "short.raw", l, "file size 44 does not match the raw layout");
  writeGzip(dir / "short.raw.gz", sampleBytes(iota(11)));
  expectRawError(dir / "short.raw.gz", l, "truncated");
  writeGzip(dir / "long.raw.gz", sampleBytes(iota(13)));
  expectRawError(dir / "long.raw.gz", l, "does not match the raw layout");
  std::vector<float> f = iota(12);
  f[4] = INFINITY;
  writeBytes(dir / "inf.raw", sampleBytes(f));
  expectRawError(dir / "inf.raw", l, "1 of 12 samples are NaN or infinite, the first at grid index (1, 1, 0)");
  RawLayout zero = l;
  zero.dims = {3, 0, 2};
  expectRawError(dir / "inf.raw", zero, "every dimension must be positive");
  RawLayout huge = l;
  huge.dims = {1 << 30, 1 << 30, 4};
  expectRawError(dir / "inf.raw", huge, "memory limit");
  RawLayout badSpacing = l;
  badSpacing.spacing = {1, 0, 1};
  expectRawError(dir / "inf.raw", badSpacing, "positive finite spacing");
}

// ---------------------------------------------------------------------------------------------
// VTK ImageData (.vti). The base64 and zlib literals were produced with Python's base64, zlib
// and struct modules, independently of the decoder under test.

namespace {

std::string vtiFile(const std::string& fileAttrs, const std::string& imageAttrs,
                    const std::string& extent, const std::string& pointData,
                    const std::string& tail = "") {
  return "<?xml version=\"1.0\"?>\n<!-- written by a test -->\n<VTKFile type=\"ImageData\" "
         "version=\"1.0\" " + fileAttrs + ">\n  <ImageData WholeExtent=\"" + extent + "\" " +
         imageAttrs + ">\n    <Piece Extent=\"" + extent + "\">\n      " + pointData +
         "\n      <CellData/>\n    </Piece>\n  </ImageData>\n" + tail + "</VTKFile>\n";
}

}  // namespace

TEST(ReadVti, AsciiWithExtentOffsetOriginSpacingAndDirection) {
  TempDir dir;
  std::string values;
  for (int i = 0; i < 12; ++i) values += std::to_string(0.25 * i - 1) + (i % 5 == 4 ? "\n" : " ");
  writeBytes(dir / "a.vti",
             vtiFile("byte_order=\"LittleEndian\"",
                     "Origin=\"10 20 30\" Spacing=\"0.5 1 2\" Direction=\"0 -1 0 1 0 0 0 0 1\"",
                     "1 3 0 1 -1 0",
                     "<PointData Scalars=\"rho\"><DataArray type=\"Float64\" Name=\"rho\" "
                     "format=\"ascii\">" + values + "</DataArray></PointData>"));
  const Volume v = readVolume(dir / "a.vti");
  EXPECT_EQ(v.dims, (std::array<int, 3>{3, 2, 2}));
  for (int i = 0; i < 12; ++i) EXPECT_EQ(v.values[std::size_t(i)], float(0.25 * i - 1));
  // World = Origin + Direction * (Spacing ∘ index), index (1, 0, -1) at volume (0, 0, 0).
  EXPECT_EQ(v.axes.col[0], (Vec3{0, 0.5, 0}));
  EXPECT_EQ(v.axes.col[1], (Vec3{-1, 0, 0}));
  EXPECT_EQ(v.axes.col[2], (Vec3{0, 0, 2}));
  EXPECT_EQ(v.origin, (Vec3{10, 20.5, 28}));
}

TEST(ReadVti, InlineBase64UncompressedAndZlib) {
  TempDir dir;
  writeBytes(dir / "b.vti",
             vtiFile("byte_order=\"LittleEndian\" header_type=\"UInt32\"", "Spacing=\"2 2 2\"",
                     "0 1 0 1 0 1",
                     "<PointData><DataArray type=\"Float32\" Name=\"f\" format=\"binary\">\n"
                     "IAAAAA==AACAvwAAAL8AAAAAAAAAPwAAgD8AAMA/AAAAQAAAIEA=\n</DataArray></PointData>"));
  Volume v = readVti(dir / "b.vti");
  for (int i = 0; i < 8; ++i) EXPECT_EQ(v.values[std::size_t(i)], 0.5f * float(i) - 1.0f);
  EXPECT_EQ(v.axes, Mat3::diagonal({2, 2, 2}));

  // Int16 in three zlib blocks of 16 bytes (the last one partial), UInt64 headers.
  writeBytes(dir / "z.vti",
             vtiFile("byte_order=\"LittleEndian\" header_type=\"UInt64\" "
                     "compressor=\"vtkZLibDataCompressor\"",
                     "", "0 2 0 2 0 1",
                     "<PointData Scalars=\"s\"><DataArray type=\"Int16\" Name=\"s\" format=\"binary\">"
                     "AwAAAAAAAAAQAAAAAAAAAAQAAAAAAAAAGQAAAAAAAAAZAAAAAAAAAAwAAAAAAAAA"
                     "eJyb8//g/2f/uRkMGEIZNv2//h8AUl0JWHic+/NfkcGNYfH/E//f/hdiMGcAAEukCAF4nIth2PkfAAPlAhU="
                     "</DataArray></PointData>"));
  v = readVti(dir / "z.vti");
  const std::vector<int> expect{-100, -63, -26, 11, 48, 85, -78, -41, -4,
                                33,   70,  -93, -56, -19, 18, 55, 92, -71};
  ASSERT_EQ(v.values.size(), expect.size());
  for (std::size_t i = 0; i < expect.size(); ++i) EXPECT_EQ(v.values[i], float(expect[i]));
}

TEST(ReadVti, AppendedRawBigEndianPicksTheScalarsArray) {
  TempDir dir;
  // Two arrays: a 3-component vector first, then the scalars the PointData names.
  std::vector<float> vec(8 * 3, 9.0f);
  std::vector<std::uint16_t> rho(8);
  for (int i = 0; i < 8; ++i) rho[std::size_t(i)] = std::uint16_t(1000 * i + 1);
  auto be32 = [](std::uint32_t u) { return sampleBytes(std::vector<std::uint32_t>{u}, true); };
  const std::string a0 = be32(96) + sampleBytes(vec, true);
  const std::string a1 = be32(16) + sampleBytes(rho, true);
  writeBytes(dir / "r.vti",
             vtiFile("byte_order=\"BigEndian\"", "Origin=\"-1 -1 -1\"", "0 1 0 1 0 1",
                     "<PointData Scalars=\"rho\">"
                     "<DataArray type=\"Float32\" Name=\"grad\" NumberOfComponents=\"3\" "
                     "format=\"appended\" offset=\"0\"/>"
                     "<DataArray type=\"UInt16\" Name=\"rho\" format=\"appended\" offset=\"" +
                         std::to_string(a0.size()) + "\"/></PointData>",
                     "  <AppendedData encoding=\"raw\">\n   _" + a0 + a1 + "\n  </AppendedData>\n"));
  const Volume v = readVti(dir / "r.vti");
  for (int i = 0; i < 8; ++i) EXPECT_EQ(v.values[std::size_t(i)], float(1000 * i + 1));
  EXPECT_EQ(v.origin, (Vec3{-1, -1, -1}));
}

TEST(ReadVti, AppendedBase64Zlib) {
  TempDir dir;
  // Same Int16 blocks as above, appended as base64 (offsets count base64 characters).
  const std::string hdr = "AwAAAAAAAAAQAAAAAAAAAAQAAAAAAAAAGQAAAAAAAAAZAAAAAAAAAAwAAAAAAAAA";
  const std::string body = "eJyb8//g/2f/uRkMGEIZNv2//h8AUl0JWHic+/NfkcGNYfH/E//f/hdiMGcAAEukCAF4nIth2PkfAAPlAhU=";
  writeBytes(dir / "ab.vti",
             vtiFile("byte_order=\"LittleEndian\" header_type=\"UInt64\" "
                     "compressor=\"vtkZLibDataCompressor\"",
                     "", "0 2 0 2 0 1",
                     "<PointData><DataArray type=\"Int16\" Name=\"s\" format=\"appended\" "
                     "offset=\"0\"/></PointData>",
                     "<AppendedData encoding=\"base64\">_" + hdr + body + "</AppendedData>\n"));
  const Volume v = readVti(dir / "ab.vti");
  EXPECT_EQ(v.values[0], -100.0f);
  EXPECT_EQ(v.values[17], -71.0f);
}

TEST(ReadVti, BadFiles) {
  TempDir dir;
  const std::string pd = "<PointData><DataArray type=\"Float32\" Name=\"f\" format=\"ascii\">1 2 3 "
                         "4 5 6 7 8</DataArray></PointData>";
  writeBytes(dir / "ok.vti", vtiFile("", "", "0 1 0 1 0 1", pd));
  EXPECT_NO_THROW(readVti(dir / "ok.vti"));
  writeBytes(dir / "count.vti", vtiFile("", "", "0 2 0 1 0 1", pd));
  expectReadError(dir / "count.vti", "holds 8 values, the extent needs 12");
  writeBytes(dir / "ext.vti", vtiFile("", "", "0 1 0 1 0", pd));
  expectReadError(dir / "ext.vti", "WholeExtent needs 6 integers");
  writeBytes(dir / "neg.vti", vtiFile("", "", "0 1 3 1 0 1", pd));
  expectReadError(dir / "neg.vti", "every dimension must be positive");
  writeBytes(dir / "huge.vti", vtiFile("", "", "0 99999 0 99999 0 99999", pd));
  expectReadError(dir / "huge.vti", "memory limit");
  writeBytes(dir / "poly.vti", "<VTKFile type=\"PolyData\"></VTKFile>");
  expectReadError(dir / "poly.vti", "expected ImageData");
  writeBytes(dir / "text.vti", "hello");
  expectReadError(dir / "text.vti", "not a VTK XML file");
  std::string nan = pd;
  nan.replace(nan.find("4 5"), 1, "nan");
  writeBytes(dir / "nan.vti", vtiFile("", "", "0 1 0 1 0 1", nan));
  expectReadError(dir / "nan.vti", "1 of 8 samples are NaN or infinite, the first at grid index (1, 1, 0)");
  writeBytes(dir / "vec.vti",
             vtiFile("", "", "0 1 0 1 0 1",
                     "<PointData><DataArray type=\"Float32\" NumberOfComponents=\"3\" "
                     "format=\"ascii\">1</DataArray></PointData>"));
  expectReadError(dir / "vec.vti", "has 3 components");
  writeBytes(dir / "trunc.vti",
             vtiFile("", "", "0 1 0 1 0 1",
                     "<PointData><DataArray type=\"Float32\" format=\"binary\">IAAAAA==AACAvwAAAL8="
                     "</DataArray></PointData>"));
  expectReadError(dir / "trunc.vti", "truncated DataArray");
  writeBytes(dir / "b64.vti",
             vtiFile("", "", "0 1 0 1 0 1",
                     "<PointData><DataArray type=\"Float32\" format=\"binary\">IAA*AA=="
                     "</DataArray></PointData>"));
  expectReadError(dir / "b64.vti", "invalid base64");
  writeBytes(dir / "lz4.vti", vtiFile("compressor=\"vtkLZ4DataCompressor\"", "", "0 1 0 1 0 1",
                                      "<PointData><DataArray type=\"Float32\" format=\"binary\">"
                                      "AAAA</DataArray></PointData>"));
  expectReadError(dir / "lz4.vti", "unsupported compressor");
  writeBytes(dir / "nodata.vti", vtiFile("", "", "0 1 0 1 0 1", "<PointData/>"));
  expectReadError(dir / "nodata.vti", "no point-data DataArray");
}

// ---------------------------------------------------------------------------------------------
// The CLI: isocurate info.

namespace {

}  // namespace

TEST(InfoCommand, JsonOnStdoutForA3pqrMap) {
  TempDir dir;
  const fs::path p = kData / "3PQR_xray_density.ccp4.gz";
  const RunResult r = runCli("info " + p.string() + " --json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // throws if anything but JSON is on stdout
  EXPECT_EQ(j["dims"], (std::vector<int>{100, 69, 59}));
  EXPECT_EQ(j["header"]["dims_crs"], (std::vector<int>{69, 100, 59}));
  EXPECT_EQ(j["header"]["axis_order"], (std::vector<int>{2, 1, 3}));
  EXPECT_EQ(j["header"]["space_group"], 155);
  EXPECT_NEAR(j["axis_angles"][2].get<double>(), 120.0, 1e-6);
  EXPECT_NEAR(j["rms"].get<double>(), 0.1422, 5e-5);
  EXPECT_NEAR(j["header"]["stored_stats"]["rms"].get<double>(), 0.1422, 5e-5);
  EXPECT_NE(j["header"]["labels"][0].get<std::string>().find("MAPMAN"), std::string::npos);
}

TEST(InfoCommand, HumanSummaryForEmd1832) {
  TempDir dir;
  const RunResult r = runCli("info " + (kData / "emd_1832.map").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("grid      64 x 64 x 64"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("origin    -182.4 -182.4 -182.4 A"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("::::EMDATABANK.org::::EMD-1832::::"), std::string::npos) << r.out;
}

TEST(InfoCommand, BadFileGivesOneErrorLineAndNonZeroExit) {
  TempDir dir;
  MrcFile m;
  m.data = sampleBytes(iota(20));  // 2 x 3 x 4 needs 24
  writeBytes(dir / "cut.mrc", m.bytes());
  for (const std::string flags : {"", " --json"}) {
    const RunResult r = runCli("info " + (dir / "cut.mrc").string() + flags, dir);
    EXPECT_NE(r.status, 0);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find((dir / "cut.mrc").string() + ": truncated"), std::string::npos) << r.err;
  }
}
