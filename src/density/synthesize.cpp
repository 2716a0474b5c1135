// Density maps synthesized from atomic models: per-atom kernels splatted within a cut-off
// radius onto an orthogonal grid (issue 2, "Density from atomic models").
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "density/density.hpp"

namespace isocurate {
namespace {

void checkOptions(const DensityOptions& opt) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(opt.spacing)) throw std::invalid_argument("density: spacing must be > 0");
  if (!std::isfinite(opt.padding) || opt.padding < 0)
    throw std::invalid_argument("density: padding must be >= 0");
  if (!positive(opt.blobbiness)) throw std::invalid_argument("density: blobbiness must be > 0");
  if (!positive(opt.resolution)) throw std::invalid_argument("density: resolution must be > 0");
  if (!positive(opt.cutoffLevel) || opt.cutoffLevel >= 1)
    throw std::invalid_argument("density: cutoffLevel must be in (0, 1)");
}

/// Blurred mode: σ from the resolution, the molmap convention (σ = 0.225 d).
double blurSigma(const DensityOptions& opt) { return 0.225 * opt.resolution; }

}  // namespace

double defaultIsovalue(const DensityOptions& opt) {
  switch (opt.mode) {
    case DensityMode::VanDerWaals:
      return 1.0;
    case DensityMode::Blurred:
      return 0.5 * kProteinHeavyElectronDensity;
  }
  return 1.0;
}

AtomKernel atomKernel(const Atom& atom, const DensityOptions& opt) {
  AtomKernel k;
  if (opt.mode == DensityMode::VanDerWaals) {
    if (!(atom.radius > 0) || !std::isfinite(atom.radius))
      throw std::invalid_argument("density: atom radius must be > 0");
    // exp(-B (d²/r² - 1)) = e^B exp(-(B/r²) d²)
    k.weight = std::exp(opt.blobbiness);
    k.alpha = opt.blobbiness / (atom.radius * atom.radius);
  } else {
    const double sigma = blurSigma(opt);
    k.weight = atom.electrons / (std::pow(2 * std::numbers::pi, 1.5) * sigma * sigma * sigma);
    k.alpha = 1.0 / (2 * sigma * sigma);
  }
  const double level = opt.cutoffLevel * defaultIsovalue(opt);
  k.cutoffRadius = k.weight > level ? std::sqrt(std::log(k.weight / level) / k.alpha) : 0.0;
  return k;
}

Volume densityGrid(const Model& model, const DensityOptions& opt) {
  checkOptions(opt);
  if (model.atoms.empty()) throw std::invalid_argument("density: the model has no atoms");
  Box3 box;
  for (const Atom& a : model.atoms) box.add(a.position);
  const double s = opt.spacing;
  Volume v;
  double samples = 1;
  for (int a = 0; a < 3; ++a) {
    // Origin on a multiple of the spacing, so maps of one model at one spacing share lattices.
    const double lo = std::floor((box.lo[a] - opt.padding) / s) * s;
    // Enough samples that the last one is at or beyond hi + padding (1e-9: rounding noise).
    const double n = std::ceil((box.hi[a] + opt.padding - lo) / s - 1e-9) + 1;
    if (!std::isfinite(n) || n > 1e9)
      throw std::invalid_argument("density: absurd grid extent (coordinates out of range?)");
    v.origin[a] = lo;
    v.dims[a] = int(n);
    samples *= n;
  }
  const double bytes = samples * sizeof(float);
  if (bytes > double(opt.maxBytes))
    throw std::invalid_argument(fmt::format(
        "density: a grid of {}x{}x{} samples needs {:.1f} GiB, over the limit of {:.1f} GiB (the "
        "atoms span {:.1f} x {:.1f} x {:.1f} A); use a coarser spacing",
        v.dims[0], v.dims[1], v.dims[2], bytes / double(1 << 30), double(opt.maxBytes) / (1 << 30),
        box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z));
  v.axes = Mat3::diagonal({s, s, s});
  return v;
}

Volume synthesizeDensity(const Model& model, const DensityOptions& opt) {
  Volume v = densityGrid(model, opt);
  const int nx = v.dims[0], ny = v.dims[1], nz = v.dims[2];
  const double s = opt.spacing;

  // Per-atom kernel and the grid box its cut-off ball touches.
  struct Splat {
    AtomKernel k;
    Vec3 g;  // centre in grid coordinates
    int lo[3], hi[3];
  };
  std::vector<Splat> splats;
  splats.reserve(model.atoms.size());
  for (const Atom& atom : model.atoms) {
    Splat sp;
    sp.k = atomKernel(atom, opt);
    sp.g = (atom.position - v.origin) / s;
    const double rv = sp.k.cutoffRadius / s;
    bool empty = sp.k.cutoffRadius <= 0;
    const int n[3] = {nx, ny, nz};
    for (int a = 0; a < 3; ++a) {
      sp.lo[a] = std::max(0, int(std::ceil(sp.g[a] - rv)));
      sp.hi[a] = std::min(n[a] - 1, int(std::floor(sp.g[a] + rv)));
      empty = empty || sp.lo[a] > sp.hi[a];
    }
    if (!empty) splats.push_back(sp);
  }

  // z-slabs of a fixed thickness (independent of the thread count). Each slab lists the atoms
  // whose ball reaches it, in model order, and adds them plane by plane: every sample gets its
  // contributions in model order whatever the partition, hence bit-identical results.
  constexpr int kSlab = 8;
  const int nSlabs = (nz + kSlab - 1) / kSlab;
  std::vector<std::vector<int>> buckets(nSlabs);
  for (int i = 0; i < int(splats.size()); ++i)
    for (int b = splats[i].lo[2] / kSlab; b <= splats[i].hi[2] / kSlab; ++b)
      buckets[b].push_back(i);

  v.values.assign(v.size(), 0.0f);
  // Separable Gaussian: exp(-α(dx²+dy²+dz²)) = ex·ey·ez, so an atom needs one exp per grid
  // line along each axis, not one per sample.
  struct Axis {
    std::vector<double> e, d2;  // exp(-α d²) and d² for the samples lo..hi along one axis
    void fill(int lo, int hi, double centre, double s, double alpha) {
      e.resize(std::size_t(hi - lo + 1));
      d2.resize(e.size());
      for (int i = lo; i <= hi; ++i) {
        const double d = (i - centre) * s;
        d2[i - lo] = d * d;
        e[i - lo] = std::exp(-alpha * d * d);
      }
    }
  };
  const auto splatSlab = [&](int b, Axis& ax, Axis& ay) {
    const int k0 = b * kSlab, k1 = std::min(nz, k0 + kSlab);
    for (const int ai : buckets[b]) {
      const Splat& sp = splats[ai];
      const double r2 = sp.k.cutoffRadius * sp.k.cutoffRadius;
      const double alpha = sp.k.alpha;
      ax.fill(sp.lo[0], sp.hi[0], sp.g.x, s, alpha);
      ay.fill(sp.lo[1], sp.hi[1], sp.g.y, s, alpha);
      const int nxr = sp.hi[0] - sp.lo[0] + 1;
      const int centre = std::clamp(int(std::lround(sp.g.x)), sp.lo[0], sp.hi[0]) - sp.lo[0];
      for (int k = std::max(k0, sp.lo[2]); k <= std::min(k1 - 1, sp.hi[2]); ++k) {
        const double dz = (k - sp.g.z) * s;
        const double ez = sp.k.weight * std::exp(-alpha * dz * dz);
        for (int j = sp.lo[1]; j <= sp.hi[1]; ++j) {
          const double rem = r2 - dz * dz - ay.d2[j - sp.lo[1]];
          if (rem < 0) continue;
          // The cut-off is a ball (d² <= R²): the samples of this row inside it are a run
          // around the one nearest the centre, found by the test a brute-force sum would make.
          if (ax.d2[centre] > rem) continue;  // the row only grazes the ball between samples
          int i0 = centre, i1 = centre;
          while (i0 > 0 && ax.d2[i0 - 1] <= rem) --i0;
          while (i1 + 1 < nxr && ax.d2[i1 + 1] <= rem) ++i1;
          const double eyz = ez * ay.e[j - sp.lo[1]];
          float* row = &v.values[v.index(sp.lo[0], j, k)];
          for (int i = i0; i <= i1; ++i) row[i] += float(eyz * ax.e[i]);
        }
      }
    }
  };

  // Chunks of slabs in sequence so progress is reported from the calling thread only.
  const int chunks = std::clamp(nSlabs / 16, 1, 20);
  for (int c = 0; c < chunks; ++c) {
    const int b0 = int(std::int64_t(nSlabs) * c / chunks);
    const int b1 = int(std::int64_t(nSlabs) * (c + 1) / chunks);
    tbb::parallel_for(tbb::blocked_range<int>(b0, b1, 1), [&](const tbb::blocked_range<int>& r) {
      Axis ax, ay;
      for (int b = r.begin(); b != r.end(); ++b) splatSlab(b, ax, ay);
    });
    report(opt.progress, "density", double(c + 1) / chunks);
  }
  return v;
}

}  // namespace isocurate
