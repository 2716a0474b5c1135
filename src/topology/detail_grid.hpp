#pragma once
// Internal to the topology stage: the padded grid seen through the unpadded volume (no copy),
// simulation-of-simplicity order keys, and the link of a vertex in the Freudenthal triangulation.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "volume/volume.hpp"

namespace isocurate::detail {

inline constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

/// The grid padded by one layer (DESIGN.md §3), indexed like a Volume of dims + 2, without
/// materializing it: samples outside the volume read as `padValue`, below every sample. Index
/// order of the padded grid restricted to the data is the volume's index order, so
/// (value, padded index) and (value, Volume::index) order the data vertices identically.
struct PaddedGrid {
  const Volume* volume = nullptr;
  int nx = 0, ny = 0, nz = 0;  // padded dims
  std::size_t n = 0;           // padded samples
  float padValue = 0;
  std::array<std::int64_t, 14> offset{};  // index offsets of kFreudenthalNeighbours

  PaddedGrid() = default;
  PaddedGrid(const Volume& v, float pad) : volume(&v), padValue(pad) {
    nx = v.dims[0] + 2;
    ny = v.dims[1] + 2;
    nz = v.dims[2] + 2;
    n = std::size_t(nx) * ny * nz;
    for (int s = 0; s < 14; ++s) {
      const auto& d = kFreudenthalNeighbours[s];
      offset[s] = d[0] + std::int64_t(nx) * (d[1] + std::int64_t(ny) * d[2]);
    }
  }
  std::size_t index(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(nx) * (std::size_t(j) + std::size_t(ny) * k);
  }
  std::array<int, 3> coords(std::size_t p) const {
    const std::size_t slab = std::size_t(nx) * ny;
    const int k = int(p / slab);
    const std::size_t r = p - std::size_t(k) * slab;
    return {int(r % nx), int(r / nx), k};
  }
  bool isPad(int i, int j, int k) const {
    return i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1;
  }
  bool isPad(std::size_t p) const {
    const auto c = coords(p);
    return isPad(c[0], c[1], c[2]);
  }
  /// Padded index of the volume's sample (i, j, k).
  std::size_t fromVolume(int i, int j, int k) const { return index(i + 1, j + 1, k + 1); }
  /// Value at padded coordinates (any in [0, n*)), by reference: where it is stored (for prefetches).
  const float& valueRef(int i, int j, int k) const {
    if (isPad(i, j, k)) return padValue;
    return volume->values[volume->index(i - 1, j - 1, k - 1)];
  }
  float value(int i, int j, int k) const { return valueRef(i, j, k); }
  /// World position of padded coordinates.
  Vec3 position(int i, int j, int k) const { return volume->position(i - 1, j - 1, k - 1); }
};

/// The padding value padVolume uses: below the data minimum by the data range (at least 1).
inline float defaultPadValue(double minValue, double maxValue) {
  return float(minValue - std::max(1.0, maxValue - minValue));
}

/// Maps a float to an unsigned key with the same order (-0 and +0 equal: they compare equal).
inline std::uint32_t orderedKey(float f) {
  if (f == 0.0f) f = 0.0f;
  const std::uint32_t u = std::bit_cast<std::uint32_t>(f);
  return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}

/// The simulation-of-simplicity order of a padded vertex: (value, padded index) in one word.
inline std::uint64_t simulationKey(float value, std::size_t paddedIndex) {
  return std::uint64_t(orderedKey(value)) << 32 | paddedIndex;
}

// ---------------------------------------------------------------------------------------------
// The link of a vertex: the 14 neighbours, the 36 edges and 24 triangles opposite the vertex in
// its 24 Freudenthal tetrahedra. It triangulates a 2-sphere.

struct LinkTables {
  std::array<std::array<int, 3>, 24> triangles{};
  std::array<std::array<int, 2>, 36> edges{};
};

constexpr int neighbourIndex(int dx, int dy, int dz) {
  for (int s = 0; s < 14; ++s)
    if (kFreudenthalNeighbours[s][0] == dx && kFreudenthalNeighbours[s][1] == dy &&
        kFreudenthalNeighbours[s][2] == dz)
      return s;
  return -1;
}

constexpr LinkTables makeLinkTables() {
  LinkTables t{};
  int nt = 0, ne = 0;
  // For each of the 8 cubes having the vertex as corner c, the tetrahedra through that corner.
  for (int c = 0; c < 8; ++c)
    for (const auto& tet : kFreudenthalTetrahedra) {
      int at = -1;
      for (int q = 0; q < 4; ++q)
        if (tet[q] == c) at = q;
      if (at < 0) continue;
      std::array<int, 3> tri{};
      int m = 0;
      for (int q = 0; q < 4; ++q) {
        if (q == at) continue;
        const int d = tet[q];
        tri[m++] = neighbourIndex(((d >> 0) & 1) - ((c >> 0) & 1), ((d >> 1) & 1) - ((c >> 1) & 1),
                                  ((d >> 2) & 1) - ((c >> 2) & 1));
      }
      t.triangles[nt++] = tri;
      for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b) {
          const int lo = tri[a] < tri[b] ? tri[a] : tri[b];
          const int hi = tri[a] < tri[b] ? tri[b] : tri[a];
          bool seen = false;
          for (int e = 0; e < ne; ++e)
            if (t.edges[e][0] == lo && t.edges[e][1] == hi) seen = true;
          if (!seen) t.edges[ne++] = {lo, hi};
        }
    }
  return t;
}

inline constexpr LinkTables kLink = makeLinkTables();

/// Euler characteristic of the full subcomplex of the link on the neighbours in `mask` (bit s =
/// neighbour s), for every mask. The Euler characteristic of the level set changes by
/// 2 (1 - χ(upper link)) as the isovalue passes a vertex downwards (see contour_tree.cpp).
const std::array<std::int8_t, 1 << 14>& linkEulerTable();

}  // namespace isocurate::detail
