// Marching tetrahedra on the Freudenthal subdivision of the grid (DESIGN.md §3).
//
// Vertices: one per crossed Freudenthal edge, i.e. per (grid vertex v, direction d) with d a
// non-zero corner mask (bit a = +1 along axis a) whose two ends lie on different sides of the
// isovalue. Global vertex order is (k, j, i, d); triangle order is (cube k, j, i, tetrahedron in
// kFreudenthalTetrahedra order). Both orders are properties of the grid alone, so the output
// is identical whatever the number of threads or the slab partition.
//
// Two passes over z: (1) count crossed edges per vertex layer and triangles per cube layer
// (sign tests only), prefix sums give every layer's first vertex and first triangle; (2) slabs
// of cube layers are processed in parallel, each writing its owned vertices and its triangles
// straight into the final arrays. A slab keeps only rolling per-layer arrays (inside flags,
// cube masks, first vertex id, positions): nothing per voxel for the whole volume. The one
// serial step is zero-filling the outputs (std::vector), done for both arrays at once.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <climits>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

#include "isosurface/isosurface.hpp"

namespace isocurate {
namespace {

// ---------------------------------------------------------------------------------------------
// Case tables, built once from the geometry of the six tetrahedra.

/// A tetrahedron edge as a Freudenthal grid edge: it starts at corner mask `from` of the cube
/// and runs along direction `dir` (from ⊂ to because the corners of a Freudenthal tetrahedron
/// form a chain 0 ⊂ e_a ⊂ e_a+e_b ⊂ 7).
struct TetEdge {
  std::uint8_t from = 0, dir = 0;
};

/// The surface piece of one (tetrahedron, inside pattern) case: its crossed edges in cyclic,
/// outward-oriented order (3: one triangle; 4: a quad, cut when emitted).
struct TetCase {
  int edgeCount = 0;  // 0, 3 (one triangle) or 4 (a quad, cut along its shorter diagonal)
  std::array<TetEdge, 4> edges{};
};

Vec3 cornerPoint(int mask) { return Vec3{double(mask & 1), double((mask >> 1) & 1), double((mask >> 2) & 1)}; }

/// The 19 Freudenthal edges of a cube (pairs of corners m1 ⊂ m2), numbered: a cube case
/// resolves each edge it uses to a vertex id once, though up to six tetrahedra share it.
struct CubeEdges {
  std::array<std::uint8_t, 19> from{}, dir{};
  std::array<std::array<std::uint8_t, 8>, 8> index{};  // [from][dir]
  constexpr CubeEdges() {
    int n = 0;
    for (int m = 0; m < 8; ++m)
      for (int d = 1; d < 8; ++d)
        if ((m & d) == 0) {
          from[n] = std::uint8_t(m);
          dir[n] = std::uint8_t(d);
          index[m][d] = std::uint8_t(n++);
        }
  }
};
constexpr CubeEdges kCubeEdges{};

/// The pieces of surface in one cube for one corner mask: one triangle or quad per crossed
/// tetrahedron, in kFreudenthalTetrahedra order, with corners as cube-edge numbers.
struct CubeCase {
  int pieces = 0;
  std::uint32_t usedEdges = 0;  // bit e: cube edge e carries a vertex
  std::array<std::uint8_t, 6> count{};  // 3 or 4
  std::array<std::array<std::uint8_t, 4>, 6> edge{};
};

struct Tables {
  std::array<std::array<TetCase, 16>, 6> cases{};
  std::array<std::uint8_t, 256> trianglesPerCube{};
  std::array<CubeCase, 256> cube{};

  Tables() {
    for (int t = 0; t < 6; ++t) {
      const auto& corner = kFreudenthalTetrahedra[t];
      for (int pattern = 1; pattern < 15; ++pattern) {
        auto inside = [&](int q) { return (pattern >> q) & 1; };
        auto edge = [&](int q1, int q2) {
          const int a = std::min(corner[q1], corner[q2]), b = std::max(corner[q1], corner[q2]);
          return TetEdge{std::uint8_t(a), std::uint8_t(a ^ b)};
        };
        auto midpoint = [&](int q1, int q2) {
          return 0.5 * (cornerPoint(corner[q1]) + cornerPoint(corner[q2]));
        };
        TetCase c;
        std::array<std::array<int, 2>, 4> ends{};  // tetrahedron corners of each edge
        const int nInside = std::popcount(unsigned(pattern));
        if (nInside == 1 || nInside == 3) {
          // The lone corner (inside or outside) and its three edges.
          int lone = 0;
          while (inside(lone) != (nInside == 1 ? 1 : 0)) ++lone;
          int n = 0;
          for (int q = 0; q < 4; ++q)
            if (q != lone) ends[n++] = {lone, q};
          c.edgeCount = 3;
        } else {
          int in[2], out[2], ni = 0, no = 0;
          for (int q = 0; q < 4; ++q) (inside(q) ? in[ni++] : out[no++]) = q;
          // Cyclic order around the quad: (i,k) (i,l) (j,l) (j,k); consecutive edges share a face.
          ends = {{{in[0], out[0]}, {in[0], out[1]}, {in[1], out[1]}, {in[1], out[0]}}};
          c.edgeCount = 4;
        }
        // Orient: the normal of the first triangle must point from the inside corners towards
        // the outside ones. The sign cannot change as the crossing points move inside their
        // edges (the three points are never collinear), so midpoints decide it for every field.
        Vec3 inC{}, outC{};
        for (int q = 0; q < 4; ++q) (inside(q) ? inC : outC) += cornerPoint(corner[q]);
        const Vec3 outward = outC / double(4 - nInside) - inC / double(nInside);
        const Vec3 p0 = midpoint(ends[0][0], ends[0][1]), p1 = midpoint(ends[1][0], ends[1][1]),
                   p2 = midpoint(ends[2][0], ends[2][1]);
        if (dot(cross(p1 - p0, p2 - p0), outward) < 0) {
          // Reverse the cycle (keeps it a cycle for the quad: swap the 2nd and the last).
          std::swap(ends[1], ends[c.edgeCount - 1]);
        }
        for (int e = 0; e < c.edgeCount; ++e) c.edges[e] = edge(ends[e][0], ends[e][1]);
        cases[t][pattern] = c;
      }
    }
    for (int m = 0; m < 256; ++m) {
      int n = 0;
      for (int t = 0; t < 6; ++t) {
        const int e = cases[t][tetPattern(t, m)].edgeCount;
        n += e == 3 ? 1 : (e == 4 ? 2 : 0);
      }
      trianglesPerCube[m] = std::uint8_t(n);
      CubeCase& cc = cube[m];
      for (int t = 0; t < 6; ++t) {
        const TetCase& c = cases[t][tetPattern(t, m)];
        if (c.edgeCount == 0) continue;
        cc.count[cc.pieces] = std::uint8_t(c.edgeCount);
        for (int e = 0; e < c.edgeCount; ++e) {
          const int ce = kCubeEdges.index[c.edges[e].from][c.edges[e].dir];
          cc.edge[cc.pieces][e] = std::uint8_t(ce);
          cc.usedEdges |= 1u << ce;
        }
        ++cc.pieces;
      }
    }
  }

  /// Inside pattern of tetrahedron t (bit q: its corner q) from the cube's corner mask.
  static int tetPattern(int t, unsigned cubeMask) {
    const auto& corner = kFreudenthalTetrahedra[t];
    int p = 0;
    for (int q = 0; q < 4; ++q) p |= int((cubeMask >> corner[q]) & 1u) << q;
    return p;
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

// ---------------------------------------------------------------------------------------------
// Per-layer arrays.

/// Bit counts of 8-bit masks. A table: the portable build (no -mpopcnt) would otherwise call
/// libgcc's generic popcount in the innermost loops.
constexpr std::array<std::uint8_t, 256> kBitCount = [] {
  std::array<std::uint8_t, 256> t{};
  for (int m = 0; m < 256; ++m) t[m] = std::uint8_t(std::popcount(unsigned(m)));
  return t;
}();

struct Grid {
  const Volume* volume;
  int nx, ny, nz;
  float iso;       // compared in float: samples are float, so f >= iso is decided exactly
  double isoD;     // used for the interpolation parameter
};

/// inside[j * nx + i] = f(i, j, k) >= iso. NaN compares false: outside.
void insideFlags(const Grid& g, int k, std::vector<std::uint8_t>& flags) {
  flags.resize(std::size_t(g.nx) * g.ny);
  // Locals and __restrict: byte stores may alias anything, which would stop vectorization.
  const float* __restrict src = &g.volume->values[g.volume->index(0, 0, k)];
  std::uint8_t* __restrict dst = flags.data();
  const float iso = g.iso;
  const std::size_t n = flags.size();
  for (std::size_t p = 0; p < n; ++p) dst[p] = src[p] >= iso ? 1 : 0;
}

/// Corner mask of the cube with base (i, j) between layers `lo` and `hi` (bit m = corner m
/// inside). Corners outside the grid copy corner 0, so their edges never count as crossed.
inline unsigned cornerMask(const Grid& g, const std::uint8_t* lo, const std::uint8_t* hi, int i,
                           int j) {
  const std::size_t p = std::size_t(j) * g.nx + i;
  const unsigned c0 = lo[p];
  const bool ix = i + 1 < g.nx, jy = j + 1 < g.ny, kz = hi != nullptr;
  unsigned m = c0;
  m |= (ix ? lo[p + 1] : c0) << 1;
  m |= (jy ? lo[p + g.nx] : c0) << 2;
  m |= (ix && jy ? lo[p + g.nx + 1] : c0) << 3;
  m |= (kz ? hi[p] : c0) << 4;
  m |= (kz && ix ? hi[p + 1] : c0) << 5;
  m |= (kz && jy ? hi[p + g.nx] : c0) << 6;
  m |= (kz && ix && jy ? hi[p + g.nx + 1] : c0) << 7;
  return m;
}

/// Directions d (bit d of the result, d = 1..7) whose edge from the cube's corner 0 is crossed.
inline unsigned crossingMask(unsigned cube) { return (cube ^ (0u - (cube & 1u))) & 0xFEu; }

/// cornerMask for every vertex of a layer. Interior rows take the fast way: no bounds tests
/// and independent iterations over __restrict rows, which the compiler vectorizes.
void interiorMasks(const std::uint8_t* __restrict l0, const std::uint8_t* __restrict h0, int nx,
                   std::uint8_t* __restrict row) {
  const std::uint8_t* __restrict l1 = l0 + nx;
  const std::uint8_t* __restrict h1 = h0 + nx;
  for (int i = 0; i + 1 < nx; ++i)
    row[i] = std::uint8_t(l0[i] | l0[i + 1] << 1 | l1[i] << 2 | l1[i + 1] << 3 | h0[i] << 4 |
                          h0[i + 1] << 5 | h1[i] << 6 | h1[i + 1] << 7);
}

void cubeMasks(const Grid& g, const std::uint8_t* lo, const std::uint8_t* hi, std::uint8_t* out) {
  const int nx = g.nx;
  for (int j = 0; j < g.ny; ++j) {
    std::uint8_t* row = out + std::size_t(j) * nx;
    if (hi == nullptr || j + 1 == g.ny || nx < 2) {
      for (int i = 0; i < nx; ++i) row[i] = std::uint8_t(cornerMask(g, lo, hi, i, j));
      continue;
    }
    interiorMasks(lo + std::size_t(j) * nx, hi + std::size_t(j) * nx, nx, row);
    row[nx - 1] = std::uint8_t(cornerMask(g, lo, hi, nx - 1, j));
  }
}

/// The crossed edges starting in one vertex layer: for vertex p = j * nx + i, cube[p] is the
/// cornerMask of the cube based at p and crossingMask(cube[p]) has bit d set when edge (p, d) is
/// crossed; that edge's vertex id is first[p] + popcount(crossing mask below d).
struct EdgeLayer {
  int k = -1;
  int layerFirst = 0;  // global id of the layer's first vertex
  std::vector<std::uint8_t> cube;
  std::vector<int> first;
  std::vector<Vec3> position;  // by id - layerFirst

  int id(std::size_t p, int d) const {
    return first[p] + kBitCount[crossingMask(cube[p]) & ((1u << d) - 1u)];
  }
  const Vec3& pos(int vertexId) const { return position[std::size_t(vertexId - layerFirst)]; }
};

/// Builds the edge layer k from the inside flags of layers k and k+1 (hi = nullptr on the last
/// layer), numbering its vertices from `layerFirst`.
[[noreturn]] void throwNonFinite(int i, int j, int k) {
  throw std::invalid_argument("extractIsosurface: non-finite sample next to the level set at grid (" +
                              std::to_string(i) + ", " + std::to_string(j) + ", " +
                              std::to_string(k) + ")");
}

void buildEdgeLayer(const Grid& g, int k, const std::uint8_t* lo, const std::uint8_t* hi,
                    int layerFirst, int layerCount, EdgeLayer& layer) {
  const std::size_t n = std::size_t(g.nx) * g.ny;
  layer.k = k;
  layer.layerFirst = layerFirst;
  layer.cube.resize(n);
  layer.first.resize(n);
  layer.position.resize(std::size_t(layerCount));
  cubeMasks(g, lo, hi, layer.cube.data());
  const Volume& v = *g.volume;
  // Per direction: the sample offset and the world step of the edge.
  std::ptrdiff_t sampleStep[8];
  Vec3 worldStep[8];
  for (int d = 1; d < 8; ++d) {
    const int di = d & 1, dj = (d >> 1) & 1, dk = (d >> 2) & 1;
    sampleStep[d] = std::ptrdiff_t(di) + std::ptrdiff_t(g.nx) * (dj + std::ptrdiff_t(g.ny) * dk);
    worldStep[d] = v.axes * Vec3{double(di), double(dj), double(dk)};
  }
  const float* samples = v.values.data();
  int next = 0;  // layer-local
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t p = std::size_t(j) * g.nx + i;
      const unsigned cross = crossingMask(layer.cube[p]);
      layer.first[p] = layerFirst + next;
      if (cross == 0) continue;
      const std::size_t a = v.index(i, j, k);
      const double fa = samples[a];
      const Vec3 base = v.position(i, j, k);
      for (unsigned bits = cross; bits != 0; bits &= bits - 1) {
        const int d = std::countr_zero(bits);
        const double fb = samples[std::ptrdiff_t(a) + sampleStep[d]];
        if (!std::isfinite(fa) || !std::isfinite(fb)) throwNonFinite(i, j, k);
        // Linear along the edge: the PL interpolant restricted to a Freudenthal edge, so the
        // vertex is exactly where Interpolant crosses the isovalue. Always measured from the
        // edge's lower end, so every tetrahedron sharing the edge gets the same point.
        const double t = (g.isoD - fa) / (fb - fa);
        layer.position[std::size_t(next++)] = base + t * worldStep[d];
      }
    }
  }
}

/// Number of crossed edges starting in vertex layer k and of triangles in cube layer k.
std::pair<std::int64_t, std::int64_t> countLayer(const Grid& g, const std::uint8_t* lo,
                                                 const std::uint8_t* hi,
                                                 std::vector<std::uint8_t>& masks) {
  const Tables& tab = tables();
  masks.resize(std::size_t(g.nx) * g.ny);
  cubeMasks(g, lo, hi, masks.data());
  std::int64_t edges = 0, triangles = 0;
  for (int j = 0; j < g.ny; ++j) {
    const std::uint8_t* row = masks.data() + std::size_t(j) * g.nx;
    for (int i = 0; i < g.nx; ++i) edges += kBitCount[crossingMask(row[i])];
    if (hi && j + 1 < g.ny)
      for (int i = 0; i + 1 < g.nx; ++i) triangles += tab.trianglesPerCube[row[i]];
  }
  return {edges, triangles};
}

/// Emits the triangles of cube layer k (between edge layers e0 = k and e1 = k+1) into `out`.
void emitCubeLayer(const Grid& g, const EdgeLayer& e0, const EdgeLayer& e1, bool flip,
                   std::array<int, 3>* out) {
  const Tables& tab = tables();
  const EdgeLayer* layers[2] = {&e0, &e1};
  std::size_t written = 0;
  int ids[19];
  for (int j = 0; j + 1 < g.ny; ++j) {
    for (int i = 0; i + 1 < g.nx; ++i) {
      const std::size_t p = std::size_t(j) * g.nx + i;
      const unsigned m = e0.cube[p];  // an interior cube: the mask is the true corner mask
      if (m == 0 || m == 255) continue;
      const CubeCase& cc = tab.cube[m];
      for (std::uint32_t used = cc.usedEdges; used != 0; used &= used - 1) {
        const int e = std::countr_zero(used);
        const int from = kCubeEdges.from[e];
        const std::size_t q = p + std::size_t((from >> 1) & 1) * g.nx + (from & 1);
        ids[e] = layers[(from >> 2) & 1]->id(q, kCubeEdges.dir[e]);
      }
      auto pos = [&](int e) -> const Vec3& {
        return layers[(kCubeEdges.from[e] >> 2) & 1]->pos(ids[e]);
      };
      auto emit = [&](int a, int b, int c) {
        out[written++] = flip ? std::array<int, 3>{ids[a], ids[c], ids[b]}
                              : std::array<int, 3>{ids[a], ids[b], ids[c]};
      };
      for (int piece = 0; piece < cc.pieces; ++piece) {
        const auto& E = cc.edge[piece];
        if (cc.count[piece] == 3) {
          emit(E[0], E[1], E[2]);
        } else {
          // Cut the quad along its shorter diagonal (better-shaped triangles); ties: 0-2.
          const double d02 = squaredNorm(pos(E[0]) - pos(E[2]));
          const double d13 = squaredNorm(pos(E[1]) - pos(E[3]));
          if (d02 <= d13) {
            emit(E[0], E[1], E[2]);
            emit(E[0], E[2], E[3]);
          } else {
            emit(E[1], E[2], E[3]);
            emit(E[1], E[3], E[0]);
          }
        }
      }
    }
  }
}

}  // namespace

Mesh extractIsosurface(const Volume& volume, double iso, const IsosurfaceOptions& opt) {
  if (!std::isfinite(iso)) throw std::invalid_argument("extractIsosurface: isovalue is not finite");
  for (int a = 0; a < 3; ++a)
    if (volume.dims[a] <= 0) throw std::invalid_argument("extractIsosurface: empty volume");
  if (volume.values.size() != volume.size())
    throw std::invalid_argument("extractIsosurface: sample count does not match the dimensions");
  const double det = determinant(volume.axes);
  if (!(std::abs(det) > 0) || !std::isfinite(det))
    throw std::invalid_argument("extractIsosurface: singular grid axes");

  Mesh mesh;
  if (volume.dims[0] < 2 || volume.dims[1] < 2 || volume.dims[2] < 2) return mesh;

  double level = opt.nudgeIsovalue ? effectiveIsovalue(volume, iso) : iso;
  // Samples are floats: compare in float so "f >= iso" is the same decision Interpolant and the
  // contour tree make on the stored values. An isovalue between two floats is rounded up to the
  // next float, which leaves {f >= iso} unchanged.
  float fl = float(level);
  if (double(fl) < level) fl = std::nextafter(fl, INFINITY);
  const Grid g{&volume, volume.dims[0], volume.dims[1], volume.dims[2], fl, level};
  const int nz = g.nz;

  // Pass 1: counts per layer.
  std::vector<std::int64_t> edgeCount(nz), triCount(nz);
  tbb::parallel_for(tbb::blocked_range<int>(0, nz), [&](const tbb::blocked_range<int>& r) {
    std::vector<std::uint8_t> lo, hi, masks;
    for (int k = r.begin(); k < r.end(); ++k) {
      insideFlags(g, k, lo);
      if (k + 1 < nz) insideFlags(g, k + 1, hi);
      const auto [e, t] = countLayer(g, lo.data(), k + 1 < nz ? hi.data() : nullptr, masks);
      edgeCount[k] = e;
      triCount[k] = t;
    }
  });
  std::vector<int> vertexFirst(nz + 1), triangleFirst(nz + 1);
  std::int64_t nv = 0, nt = 0;
  for (int k = 0; k < nz; ++k) {
    vertexFirst[k] = int(nv);
    triangleFirst[k] = int(nt);
    nv += edgeCount[k];
    nt += triCount[k];
    if (nv > INT_MAX || nt > INT_MAX)
      throw std::invalid_argument("extractIsosurface: the surface has more than 2^31 elements");
  }
  vertexFirst[nz] = int(nv);
  triangleFirst[nz] = int(nt);
  report(opt.progress, "isosurface", 0.0);
  if (nv == 0) {
    report(opt.progress, "isosurface", 1.0);
    return mesh;
  }
  // Zero-filling and page-faulting the two outputs (hundreds of MB on a 256³ map) is the one
  // serial step left; doing the two at once halves it on two cores.
  tbb::parallel_invoke([&] { mesh.vertices.resize(std::size_t(nv)); },
                       [&] { mesh.triangles.resize(std::size_t(nt)); });

  // A left-handed axes matrix mirrors the grid: flip every triangle to keep normals outward.
  const bool flip = det < 0;
  std::mutex progressMutex;
  std::atomic<int> layersDone{0};
  int reported = 0;

  // Pass 2: slabs of cube layers [k0, k1). A slab owns vertex layers [k0, k1) and, for the last
  // slab, the final layer nz - 1 as well.
  const int cubeLayers = nz - 1;
  tbb::parallel_for(tbb::blocked_range<int>(0, cubeLayers, 4), [&](const tbb::blocked_range<int>& r) {
    const int k0 = r.begin(), k1 = r.end();
    std::vector<std::uint8_t> flags[3];
    EdgeLayer edges[2];
    auto flagsOf = [&](int k) -> std::vector<std::uint8_t>& { return flags[k % 3]; };
    auto build = [&](int k) {
      const std::uint8_t* hi = k + 1 < nz ? flagsOf(k + 1).data() : nullptr;
      EdgeLayer& L = edges[k & 1];
      buildEdgeLayer(g, k, flagsOf(k).data(), hi, vertexFirst[k], vertexFirst[k + 1] - vertexFirst[k], L);
      const bool owned = k < k1 || k == nz - 1;
      if (owned) std::copy(L.position.begin(), L.position.end(), mesh.vertices.begin() + vertexFirst[k]);
    };
    insideFlags(g, k0, flagsOf(k0));
    insideFlags(g, k0 + 1, flagsOf(k0 + 1));
    build(k0);
    for (int k = k0; k < k1; ++k) {
      if (k + 2 < nz) insideFlags(g, k + 2, flagsOf(k + 2));
      build(k + 1);
      emitCubeLayer(g, edges[k & 1], edges[(k + 1) & 1],
                    flip, mesh.triangles.data() + triangleFirst[k]);
    }
    const int done = layersDone += (k1 - k0);
    if (opt.progress) {
      // Serialised (the callback need not be thread-safe) and monotone.
      std::lock_guard lock(progressMutex);
      if (done > reported) {
        reported = done;
        opt.progress("isosurface", double(done) / double(cubeLayers));
      }
    }
  });
  return mesh;
}

}  // namespace isocurate
