#pragma once
// Small fixed-size vector algebra shared by every stage. Plain value types on purpose: stages
// exchange data, not kernel objects; CGAL/Eigen types stay inside the .cpp files that need them.
#include <array>
#include <cmath>

namespace isocurate {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  constexpr double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr bool operator==(const Vec3&) const = default;
};

constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
constexpr Vec3 operator*(Vec3 a, double s) { return s * a; }
constexpr Vec3 operator/(Vec3 a, double s) { return {a.x / s, a.y / s, a.z / s}; }
constexpr Vec3& operator+=(Vec3& a, Vec3 b) { return a = a + b; }
constexpr Vec3& operator-=(Vec3& a, Vec3 b) { return a = a - b; }
constexpr double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }
constexpr double squaredNorm(Vec3 a) { return dot(a, a); }
inline double distance(Vec3 a, Vec3 b) { return norm(a - b); }
inline Vec3 normalized(Vec3 a) {
  const double n = norm(a);
  return n > 0 ? a / n : a;
}

/// 3x3 matrix stored by columns: m.col[c] is column c.
struct Mat3 {
  std::array<Vec3, 3> col{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  static constexpr Mat3 diagonal(Vec3 d) {
    return Mat3{{Vec3{d.x, 0, 0}, Vec3{0, d.y, 0}, Vec3{0, 0, d.z}}};
  }
  constexpr double operator()(int r, int c) const { return col[c][r]; }
  constexpr bool operator==(const Mat3&) const = default;
};

constexpr Vec3 operator*(const Mat3& m, Vec3 v) {
  return m.col[0] * v.x + m.col[1] * v.y + m.col[2] * v.z;
}
constexpr double determinant(const Mat3& m) { return dot(m.col[0], cross(m.col[1], m.col[2])); }
/// Inverse by the adjugate; the caller guarantees a non-singular matrix.
constexpr Mat3 inverse(const Mat3& m) {
  const Vec3 r0 = cross(m.col[1], m.col[2]), r1 = cross(m.col[2], m.col[0]),
             r2 = cross(m.col[0], m.col[1]);
  const double inv = 1.0 / dot(m.col[0], r0);
  // Rows of the inverse are r0, r1, r2 (scaled); store as columns.
  return Mat3{{Vec3{r0.x, r1.x, r2.x} * inv, Vec3{r0.y, r1.y, r2.y} * inv,
               Vec3{r0.z, r1.z, r2.z} * inv}};
}

/// Axis-aligned bounding box.
struct Box3 {
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  void add(Vec3 p) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::fmin(lo[a], p[a]);
      hi[a] = std::fmax(hi[a], p[a]);
    }
  }
  bool empty() const { return lo.x > hi.x; }
};

}  // namespace isocurate
