#pragma once
// Independent checks of synthesized densities, shared by tests/density_test.cpp and
// bench/density_bench.cpp. Nothing here is used by the library: these are the second,
// independent computations the tests compare against.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>
#include <vector>

#include <gemmi/dencalc.hpp>
#include <gemmi/it92.hpp>

#include "density/density.hpp"
#include "volume/volume.hpp"

namespace isocurate::testsupport {

/// Topology of the superlevel set {f >= iso} of the Freudenthal PL interpolant, from the grid
/// alone: for a PL function, {f >= iso} deformation-retracts onto the full subcomplex spanned by
/// the vertices with f >= iso, so its components are the components of those vertices under the
/// 14-neighbourhood, and its Euler characteristic is V - E + F - T of that subcomplex. The same
/// holds for {f < iso}. The volume is padded with one layer below every isovalue.
struct SuperlevelTopology {
  int components = 0;         // of {f >= iso}
  int outsideComponents = 0;  // of {f < iso}; 1 = no enclosed cavities
  long long euler = 0;        // χ({f >= iso})
  /// Components of the level set (the isosurface): the components of S and of its complement
  /// form a tree whose edges are the boundary surfaces (each closed surface separates R³).
  int surfaceComponents() const { return components + outsideComponents - 1; }
  /// Total genus of the isosurface: χ(∂S) = 2χ(S) = Σ (2 - 2 g_i).
  long long genus() const { return surfaceComponents() - euler; }
};

inline int countComponents(const Volume& p, const std::vector<std::uint8_t>& in) {
  const int nx = p.dims[0], ny = p.dims[1], nz = p.dims[2];
  std::vector<std::uint8_t> seen(in.size(), 0);
  std::vector<std::size_t> stack;
  int count = 0;
  for (std::size_t start = 0; start < in.size(); ++start) {
    if (!in[start] || seen[start]) continue;
    ++count;
    seen[start] = 1;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      const int i = int(c % nx), j = int((c / nx) % ny), k = int(c / (std::size_t(nx) * ny));
      for (const auto& d : kFreudenthalNeighbours) {
        const int a = i + d[0], b = j + d[1], e = k + d[2];
        if (a < 0 || b < 0 || e < 0 || a >= nx || b >= ny || e >= nz) continue;
        const std::size_t n = p.index(a, b, e);
        if (in[n] && !seen[n]) {
          seen[n] = 1;
          stack.push_back(n);
        }
      }
    }
  }
  return count;
}

inline SuperlevelTopology superlevelTopology(const Volume& v, double iso) {
  const Volume p = padVolume(v, std::numeric_limits<float>::lowest());
  const int nx = p.dims[0], ny = p.dims[1], nz = p.dims[2];
  std::vector<std::uint8_t> in(p.size()), out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    in[i] = p.values[i] >= iso;
    out[i] = !in[i];
  }
  SuperlevelTopology t;
  t.components = countComponents(p, in);
  t.outsideComponents = countComponents(p, out);
  // Simplices of the Freudenthal triangulation based at a vertex v are the chains
  // 0 < m1 < m2 < ... of corner bit masks ordered by inclusion (kFreudenthalTetrahedra).
  std::vector<int> edges, tris;
  for (int m = 1; m < 8; ++m) edges.push_back(m);
  std::vector<std::array<int, 2>> triangles;
  for (int a = 1; a < 8; ++a)
    for (int b = 1; b < 8; ++b)
      if (a != b && (a & b) == a) triangles.push_back({a, b});
  const auto corner = [&](int i, int j, int k, int m) {
    return p.index(i + (m & 1), j + ((m >> 1) & 1), k + ((m >> 2) & 1));
  };
  long long V = 0, E = 0, F = 0, T = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (!in[p.index(i, j, k)]) continue;
        ++V;
        if (i + 1 >= nx || j + 1 >= ny || k + 1 >= nz) continue;  // the pad layer is outside
        for (int m : edges) E += in[corner(i, j, k, m)];
        for (const auto& t2 : triangles) F += in[corner(i, j, k, t2[0])] && in[corner(i, j, k, t2[1])];
        for (const auto& tet : kFreudenthalTetrahedra)
          T += in[corner(i, j, k, tet[1])] && in[corner(i, j, k, tet[2])] &&
               in[corner(i, j, k, tet[3])];
      }
  t.euler = V - E + F - T;
  return t;
}

/// Uniform cell lists over atom centres, for point queries within a radius.
class AtomCells {
 public:
  AtomCells(const std::vector<Atom>& atoms, double cell) : atoms_(&atoms), cell_(cell) {
    for (const Atom& a : atoms) box_.add(a.position);
    for (int d = 0; d < 3; ++d) n_[d] = std::max(1, int((box_.hi[d] - box_.lo[d]) / cell) + 1);
    start_.assign(std::size_t(n_[0]) * n_[1] * n_[2] + 1, 0);
    std::vector<std::size_t> key(atoms.size());
    for (std::size_t i = 0; i < atoms.size(); ++i) {
      key[i] = cellOf(atoms[i].position);
      ++start_[key[i] + 1];
    }
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    order_.resize(atoms.size());
    for (std::size_t i = 0; i < atoms.size(); ++i) order_[fill[key[i]]++] = int(i);
  }
  /// Calls f(atom index) for every atom whose centre may lie within `cell` of x.
  template <class F>
  void forNear(Vec3 x, F&& f) const {
    int c[3];
    for (int d = 0; d < 3; ++d) c[d] = int(std::floor((x[d] - box_.lo[d]) / cell_));
    for (int k = c[2] - 1; k <= c[2] + 1; ++k)
      for (int j = c[1] - 1; j <= c[1] + 1; ++j)
        for (int i = c[0] - 1; i <= c[0] + 1; ++i) {
          if (i < 0 || j < 0 || k < 0 || i >= n_[0] || j >= n_[1] || k >= n_[2]) continue;
          const std::size_t id = std::size_t(i) + std::size_t(n_[0]) * (j + std::size_t(n_[1]) * k);
          for (std::size_t q = start_[id]; q < start_[id + 1]; ++q) f(order_[q]);
        }
  }

 private:
  std::size_t cellOf(Vec3 x) const {
    int c[3];
    for (int d = 0; d < 3; ++d)
      c[d] = std::clamp(int(std::floor((x[d] - box_.lo[d]) / cell_)), 0, n_[d] - 1);
    return std::size_t(c[0]) + std::size_t(n_[0]) * (c[1] + std::size_t(n_[1]) * c[2]);
  }
  const std::vector<Atom>* atoms_;
  double cell_;
  Box3 box_;
  int n_[3];
  std::vector<std::size_t> start_;
  std::vector<int> order_;
};

/// Membership in the union of the atoms' van der Waals balls.
inline bool inSphereUnion(const std::vector<Atom>& atoms, const AtomCells& cells, Vec3 x) {
  bool inside = false;
  cells.forNear(x, [&](int i) {
    if (!inside && squaredNorm(x - atoms[i].position) <= atoms[i].radius * atoms[i].radius)
      inside = true;
  });
  return inside;
}

/// The blobby field Σ exp(-B(|x-c|²/r² - 1)) evaluated directly from its definition over the
/// atoms within the cells' reach (the cell size must exceed the distance beyond which terms are
/// negligible: see blobbyReach).
inline double blobbyField(const std::vector<Atom>& atoms, const AtomCells& cells, Vec3 x,
                          double B) {
  double f = 0;
  cells.forNear(x, [&](int i) {
    const double r = atoms[i].radius;
    f += std::exp(-B * (squaredNorm(x - atoms[i].position) / (r * r) - 1));
  });
  return f;
}

/// Distance beyond which a blobby term is below 1e-6: exp(-B((d/r)² - 1)) = e^{-13.8}.
inline double blobbyReach(double rmax, double B) { return rmax * std::sqrt(1 + 13.8 / B); }

/// Monte-Carlo comparison of {blobby >= 1} with the union of balls, inside the atoms' box grown
/// by `margin`: volumes of both and of their symmetric difference (Å³), and how far the excess
/// reaches: the distance from each sample in {blobby >= 1} outside the union to the union
/// (min over atoms of |x - c| - r), its mean and maximum (a one-sided Hausdorff distance; the
/// other side is 0 because the blobby set contains the union). Fixed seed.
struct UnionComparison {
  double unionVolume = 0, blobVolume = 0, symmetricDifference = 0;
  double unionOutsideBlob = 0;  // Å³ of the union not in {blobby >= 1}
  double standardError = 0;     // of unionVolume, Å³
  double meanExcessDistance = 0, maxExcessDistance = 0;  // Å
};
inline UnionComparison compareBlobbyWithUnion(const std::vector<Atom>& atoms, double B,
                                              int samples, double margin = 3.0) {
  double rmax = 0;
  Box3 box;
  for (const Atom& a : atoms) {
    rmax = std::max(rmax, a.radius);
    box.add(a.position);
  }
  const AtomCells cells(atoms, blobbyReach(rmax, B));
  const AtomCells near(atoms, 2 * rmax + 1.0);
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3 lo = box.lo - Vec3{margin, margin, margin}, hi = box.hi + Vec3{margin, margin, margin};
  const Vec3 ext = hi - lo;
  const double boxVolume = ext.x * ext.y * ext.z;
  long long nu = 0, nb = 0, nd = 0, nuOut = 0;
  double sumDist = 0, maxDist = 0;
  for (int s = 0; s < samples; ++s) {
    const Vec3 x{lo.x + ext.x * u(rng), lo.y + ext.y * u(rng), lo.z + ext.z * u(rng)};
    const bool inU = inSphereUnion(atoms, near, x);
    const bool inB = blobbyField(atoms, cells, x, B) >= 1.0;
    nu += inU;
    nb += inB;
    nd += inU != inB;
    nuOut += inU && !inB;
    if (inB && !inU) {
      // The excess lies within 1 Å of some ball for any B >= 1 (checked: the maximum found
      // stays well below the search reach of the cell list).
      double d = INFINITY;
      near.forNear(x, [&](int i) { d = std::min(d, distance(x, atoms[i].position) - atoms[i].radius); });
      sumDist += d;
      maxDist = std::max(maxDist, d);
    }
  }
  UnionComparison c;
  c.unionVolume = boxVolume * double(nu) / samples;
  c.blobVolume = boxVolume * double(nb) / samples;
  c.symmetricDifference = boxVolume * double(nd) / samples;
  c.unionOutsideBlob = boxVolume * double(nuOut) / samples;
  const double p = double(nu) / samples;
  c.standardError = boxVolume * std::sqrt(p * (1 - p) / samples);
  const long long excess = nb - (nu - nuOut);
  c.meanExcessDistance = excess > 0 ? sumDist / double(excess) : 0;
  c.maxExcessDistance = maxDist;
  return c;
}

/// Grid version: the samples of `v` (a VanDerWaals density) with f >= iso against the grid
/// points inside the union of balls. Volumes are counts × voxel volume.
inline UnionComparison compareGridWithUnion(const std::vector<Atom>& atoms, const Volume& v,
                                            double iso) {
  double rmax = 0;
  for (const Atom& a : atoms) rmax = std::max(rmax, a.radius);
  const AtomCells cells(atoms, rmax);
  long long nu = 0, nb = 0, nd = 0, nuOut = 0;
  for (int k = 0; k < v.dims[2]; ++k)
    for (int j = 0; j < v.dims[1]; ++j)
      for (int i = 0; i < v.dims[0]; ++i) {
        const bool inU = inSphereUnion(atoms, cells, v.position(i, j, k));
        const bool inB = v.at(i, j, k) >= iso;
        nu += inU;
        nb += inB;
        nd += inU != inB;
        nuOut += inU && !inB;
      }
  UnionComparison c;
  c.unionOutsideBlob = double(nuOut) * v.voxelVolume();
  c.unionVolume = double(nu) * v.voxelVolume();
  c.blobVolume = double(nb) * v.voxelVolume();
  c.symmetricDifference = double(nd) * v.voxelVolume();
  return c;
}

/// The same density computed by gemmi's DensityCalculator (the per-atom cut-off splatting that
/// gemmi uses for X-ray model maps), as an independent implementation. Both modes are single
/// Gaussians per atom, which gemmi's "c contribution" (a form factor constant c smeared by an
/// isotropic B) computes: c (4π/b)^{3/2} exp(-4π² d²/b).
///   Blurred:     b = 8π²σ², c = Z          ->  Z exp(-d²/2σ²) / ((2π)^{3/2} σ³)
///   VanDerWaals: b = 4π² r²/B, c = e^B (b/4π)^{3/2}  ->  e^B exp(-B d²/r²)
/// gemmi's cut-off is an absolute density level: cutoffLevel × default isovalue, as ours. Its
/// grid is periodic (a P1 cell as large as our grid); with padding beyond the cut-off radius
/// nothing wraps.
inline Volume gemmiDensity(const Model& m, const DensityOptions& o) {
  Volume v = densityGrid(m, o);
  const double s = o.spacing, pi = std::numbers::pi;
  gemmi::DensityCalculator<gemmi::IT92<double>, float> dc;
  dc.grid.set_unit_cell(v.dims[0] * s, v.dims[1] * s, v.dims[2] * s, 90, 90, 90);
  dc.grid.set_size_without_checking(v.dims[0], v.dims[1], v.dims[2]);
  dc.grid.fill(0.0f);
  dc.cutoff = float(o.cutoffLevel * defaultIsovalue(o));
  for (const Atom& a : m.atoms) {
    gemmi::Atom ga;
    const Vec3 p = a.position - v.origin;
    ga.pos = gemmi::Position(p.x, p.y, p.z);
    ga.occ = 1;
    double b, c;
    if (o.mode == DensityMode::Blurred) {
      const double sigma = 0.225 * o.resolution;
      b = 8 * pi * pi * sigma * sigma;
      c = a.electrons;
    } else {
      b = 4 * pi * pi * a.radius * a.radius / o.blobbiness;
      c = std::exp(o.blobbiness) * std::pow(b / (4 * pi), 1.5);
    }
    ga.b_iso = float(b);
    dc.add_c_contribution_to_grid(ga, float(c));
  }
  v.values.assign(dc.grid.data.begin(), dc.grid.data.end());
  return v;
}

}  // namespace isocurate::testsupport
