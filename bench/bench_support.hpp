#pragma once
// Shared by the benchmark programs: inputs resampled onto a cube, and peak memory of a step.
#include <malloc.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>
#include <fstream>
#include <string>

#include "volume/volume.hpp"

namespace isocurate::bench {

/// `src` resampled onto an n³ grid spanning its box, with the PL interpolant.
inline Volume resampleCube(const Volume& src, int n) {
  Volume out = makeVolume({n, n, n}, {1, 1, 1});
  const Interpolant f(src);
  const Vec3 scale{double(src.dims[0] - 1) / (n - 1), double(src.dims[1] - 1) / (n - 1),
                   double(src.dims[2] - 1) / (n - 1)};
  out.origin = src.origin;
  out.axes = Mat3{{src.axes.col[0] * scale.x, src.axes.col[1] * scale.y, src.axes.col[2] * scale.z}};
  tbb::parallel_for(0, n, [&](int k) {
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        out.at(i, j, k) = float(f.atGrid({std::min(i * scale.x, double(src.dims[0] - 1)),
                                          std::min(j * scale.y, double(src.dims[1] - 1)),
                                          std::min(k * scale.z, double(src.dims[2] - 1))}));
  });
  return out;
}

/// Adds Gaussian noise of standard deviation `amplitude` to every sample of v, smoothed by a
/// Gaussian of `correlation` voxels (0: white noise). A map's noise is band-limited like its
/// signal, so smoothed noise gives the critical-point density of a real noisy map (a few
/// percent of the samples) where white noise makes ~40% of them critical.
inline void addNoise(Volume& v, double amplitude, double correlation, unsigned seed) {
  std::vector<float> w(v.size());
  std::mt19937 rng(seed);
  std::normal_distribution<float> unit(0.0f, 1.0f);
  for (float& x : w) x = unit(rng);
  if (correlation > 0) {
    const int r = int(std::ceil(3 * correlation));
    std::vector<double> k(2 * r + 1);
    double sum = 0, squares = 0;
    for (int i = -r; i <= r; ++i) sum += k[i + r] = std::exp(-0.5 * i * i / (correlation * correlation));
    for (double& x : k) x /= sum, squares += x * x;
    for (int axis = 0; axis < 3; ++axis) {  // separable; clamped at the borders
      const int d = v.dims[axis];
      const std::size_t stride = axis == 0 ? 1 : axis == 1 ? std::size_t(v.dims[0]) : std::size_t(v.dims[0]) * v.dims[1];
      std::vector<float> out(w.size());
      tbb::parallel_for(std::size_t(0), w.size(), [&](std::size_t i) {
        const int c = int(i / stride % std::size_t(d));
        double acc = 0;
        for (int j = -r; j <= r; ++j)
          acc += k[j + r] * w[std::ptrdiff_t(i) + std::ptrdiff_t(std::clamp(c + j, 0, d - 1) - c) * std::ptrdiff_t(stride)];
        out[i] = float(acc / std::sqrt(squares));  // unit variance again (away from the borders)
      });
      w.swap(out);
    }
  }
  for (std::size_t i = 0; i < w.size(); ++i) v.values[i] += float(amplitude) * w[i];
}

/// A field of /proc/self/status in bytes ("VmRSS:", "VmHWM:"), 0 if absent.
inline std::size_t statusBytes(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field, 0) == 0) return std::stoull(line.substr(std::string(field).size())) * 1024;
  return 0;
}

/// Peak resident memory of what runs between construction and bytes(): freed memory is
/// returned first and the high-water mark reset (clear_refs 5), so the peak is this step's.
class PeakMemory {
 public:
  PeakMemory() {
    malloc_trim(0);
    std::ofstream("/proc/self/clear_refs") << "5";
    before_ = statusBytes("VmRSS:");
  }
  double bytes() const { return double(statusBytes("VmHWM:")) - double(before_); }

 private:
  std::size_t before_ = 0;
};

}  // namespace isocurate::bench
