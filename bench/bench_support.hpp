#pragma once
// Shared by the benchmark programs: inputs resampled onto a cube, and peak memory of a step.
#include <malloc.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>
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
