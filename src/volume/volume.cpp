#include "volume/volume.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace isocurate {

Volume makeVolume(std::array<int, 3> dims, Vec3 spacing, Vec3 origin, float fill) {
  if (dims[0] <= 0 || dims[1] <= 0 || dims[2] <= 0)
    throw std::invalid_argument("makeVolume: dimensions must be positive");
  Volume v;
  v.dims = dims;
  v.origin = origin;
  v.axes = Mat3::diagonal(spacing);
  v.values.assign(v.size(), fill);
  return v;
}

ValueStats computeStats(const Volume& v) {
  ValueStats s;
  s.min = INFINITY;
  s.max = -INFINITY;
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  for (float f : v.values) {
    if (!std::isfinite(f)) {
      ++s.nonFinite;
      continue;
    }
    s.min = std::min(s.min, double(f));
    s.max = std::max(s.max, double(f));
    sum += f;
    ++n;
  }
  if (n == 0) return ValueStats{0, 0, 0, 0, s.nonFinite};
  s.mean = sum / double(n);
  for (float f : v.values)
    if (std::isfinite(f)) sum2 += (f - s.mean) * (f - s.mean);
  s.rms = std::sqrt(sum2 / double(n));
  return s;
}

Volume padVolume(const Volume& v, std::optional<float> padValue) {
  float pad;
  if (padValue) {
    pad = *padValue;
  } else {
    const ValueStats s = computeStats(v);
    pad = float(s.min - std::max(1.0, s.max - s.min));
  }
  Volume p;
  p.dims = {v.dims[0] + 2, v.dims[1] + 2, v.dims[2] + 2};
  p.axes = v.axes;
  p.origin = v.origin - v.axes * Vec3{1, 1, 1};
  p.values.assign(p.size(), pad);
  for (int k = 0; k < v.dims[2]; ++k)
    for (int j = 0; j < v.dims[1]; ++j)
      std::copy_n(&v.values[v.index(0, j, k)], v.dims[0], &p.values[p.index(1, j + 1, k + 1)]);
  return p;
}

bool levelSetTouchesBox(const Volume& padded, double iso) {
  // Called after a failure only: a plain scan of the data box keeps it obvious.
  const auto& n = padded.dims;
  for (int k = 1; k < n[2] - 1; ++k)
    for (int j = 1; j < n[1] - 1; ++j)
      for (int i = 1; i < n[0] - 1; ++i) {
        const bool face = i == 1 || j == 1 || k == 1 || i == n[0] - 2 || j == n[1] - 2 || k == n[2] - 2;
        if (face && padded.at(i, j, k) >= iso) return true;
      }
  return false;
}

Volume roundedPadding(const Volume& padded, double iso, int layers) {
  const float pad = padded.values.empty() ? 0.0f : padded.values[0];
  const std::array<int, 3> data{padded.dims[0] - 2, padded.dims[1] - 2, padded.dims[2] - 2};
  const ValueStats s = computeStats(padded);
  const double c = std::max(0.0, s.max - iso) / (double(layers) * layers);
  const int e = layers + 1;  // samples outside the data box on each side
  Volume r;
  r.dims = {data[0] + 2 * e, data[1] + 2 * e, data[2] + 2 * e};
  r.axes = padded.axes;
  r.origin = padded.origin - padded.axes * Vec3{double(layers), double(layers), double(layers)};
  r.values.assign(r.size(), pad);
  for (int k = 1; k < r.dims[2] - 1; ++k)
    for (int j = 1; j < r.dims[1] - 1; ++j)
      for (int i = 1; i < r.dims[0] - 1; ++i) {
        // Data index (into padded: +1) clamped to the data box, and the squared grid distance.
        const int q[3] = {i - e, j - e, k - e};
        double d2 = 0;
        int cq[3];
        for (int a = 0; a < 3; ++a) {
          cq[a] = std::clamp(q[a], 0, data[a] - 1);
          d2 += double(q[a] - cq[a]) * (q[a] - cq[a]);
        }
        const double b = padded.at(cq[0] + 1, cq[1] + 1, cq[2] + 1);
        r.at(i, j, k) = d2 == 0 ? float(b) : float(std::max(double(pad), b - c * d2));
      }
  return r;
}

double effectiveIsovalue(const Volume& v, double iso) {
  const float fiso = float(iso);
  if (double(fiso) != iso) return iso;  // not representable: no float sample can equal it
  bool hit = false;
  double below = -INFINITY;
  for (float f : v.values) {
    if (f == fiso) hit = true;
    else if (f < fiso && f > below) below = f;
  }
  if (!hit) return iso;
  if (!std::isfinite(below)) return iso - 1.0;  // every sample >= iso: any lower value works
  return 0.5 * (below + iso);
}

double medianCrossingJump(const Volume& v, double iso) {
  // From the 7 positive Freudenthal edges of every sample.
  static constexpr int kPositive[7][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
                                          {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  std::vector<float> jumps;
  for (int k = 0; k < v.dims[2]; ++k)
    for (int j = 0; j < v.dims[1]; ++j)
      for (int i = 0; i < v.dims[0]; ++i) {
        const float a = v.at(i, j, k);
        for (const auto& d : kPositive) {
          const int x = i + d[0], y = j + d[1], z = k + d[2];
          if (x >= v.dims[0] || y >= v.dims[1] || z >= v.dims[2]) continue;
          const float b = v.at(x, y, z);
          if ((a >= iso) != (b >= iso)) jumps.push_back(std::abs(a - b));
        }
      }
  if (jumps.empty()) return 0;
  std::nth_element(jumps.begin(), jumps.begin() + jumps.size() / 2, jumps.end());
  return jumps[jumps.size() / 2];
}

std::size_t regularizeNearIsovalue(Volume& v, double iso, double fraction) {
  const double jump = medianCrossingJump(v, iso);
  if (jump <= 0) return 0;
  const double delta = fraction * jump;
  const float up = float(iso + delta), down = float(iso - delta);
  std::size_t moved = 0;
  for (float& f : v.values) {
    if (f >= iso && f < up) f = up, ++moved;
    else if (f < iso && f > down) f = down, ++moved;
  }
  return moved;
}

Interpolant::Interpolant(const Volume& v) : volume_(&v), inverseAxes_(inverse(v.axes)) {
  if (v.dims[0] < 2 || v.dims[1] < 2 || v.dims[2] < 2)
    throw std::invalid_argument("Interpolant: the grid needs at least 2 samples per axis");
}

double Interpolant::operator()(Vec3 world) const { return atGrid(toGrid(world)); }

double Interpolant::atGrid(Vec3 g) const {
  const Volume& v = *volume_;
  int base[3];
  double u[3];
  for (int a = 0; a < 3; ++a) {
    if (!(g[a] >= 0.0 && g[a] <= double(v.dims[a] - 1))) return -INFINITY;
    base[a] = std::min(int(g[a]), v.dims[a] - 2);
    u[a] = g[a] - base[a];
  }
  // Order the axes by decreasing local coordinate: that picks the Freudenthal tetrahedron.
  int order[3] = {0, 1, 2};
  if (u[order[0]] < u[order[1]]) std::swap(order[0], order[1]);
  if (u[order[1]] < u[order[2]]) std::swap(order[1], order[2]);
  if (u[order[0]] < u[order[1]]) std::swap(order[0], order[1]);
  int c[3] = {base[0], base[1], base[2]};
  double prev = v.at(c[0], c[1], c[2]);
  double value = prev;
  for (int s = 0; s < 3; ++s) {
    ++c[order[s]];
    const double next = v.at(c[0], c[1], c[2]);
    value += (next - prev) * u[order[s]];
    prev = next;
  }
  return value;
}

}  // namespace isocurate
