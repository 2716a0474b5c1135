#pragma once
// Exact signed-distance primitives (negative inside, |∇| = 1) and their CSG combinations, in a
// shape's local frame. The synth stage negates the result (positive inside, DESIGN.md §8).
// min/max of 1-Lipschitz functions is 1-Lipschitz, so every combined field still bounds the
// distance to its zero set from below; the smooth union keeps that property (its gradient is a
// convex combination of the two gradients).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "common/geometry.hpp"

namespace isocurate::synth_detail {

inline double hypot2(double a, double b) {
  return std::sqrt(a * a + b * b);
}

/// Combines a 2D signed distance `d2` (cross-section) and `dz = |z| - half height`: the exact
/// distance of an extruded (or capped) solid.
inline double extrude(double d2, double dz) {
  return std::min(std::max(d2, dz), 0.0) + hypot2(std::max(d2, 0.0), std::max(dz, 0.0));
}

inline double sdSphere(Vec3 q, Vec3 c, double r) {
  return distance(q, c) - r;
}

/// Axis-aligned box centred at the origin with half extents b.
inline double sdBox(Vec3 q, Vec3 b) {
  const Vec3 d{std::abs(q.x) - b.x, std::abs(q.y) - b.y, std::abs(q.z) - b.z};
  const Vec3 outside{std::max(d.x, 0.0), std::max(d.y, 0.0), std::max(d.z, 0.0)};
  return norm(outside) + std::min(std::max({d.x, d.y, d.z}), 0.0);
}

/// A box of half extents b whose edges and corners are rounded with radius rho (the Minkowski
/// sum of a smaller box and a ball: exact distance).
inline double sdRoundBox(Vec3 q, Vec3 b, double rho) {
  return sdBox(q, b - Vec3{rho, rho, rho}) - rho;
}

/// Ring in the plane z = c.z around c: ring (centre-circle) radius R, tube radius r.
inline double sdTorus(Vec3 q, Vec3 c, double R, double r) {
  const Vec3 p = q - c;
  return hypot2(hypot2(p.x, p.y) - R, p.z) - r;
}

/// Solid cylinder of radius r around the segment from a along unit direction u, length len
/// (flat caps).
inline double sdCappedCylinder(Vec3 q, Vec3 a, Vec3 u, double len, double r) {
  const Vec3 v = q - a;
  const double t = dot(v, u);
  const double radial = norm(v - t * u);
  return extrude(radial - r, std::abs(t - 0.5 * len) - 0.5 * len);
}

/// Regular hexagon in the xy plane, centred at the origin, apothem A, edge normals at
/// 0°, 60°, ..., 300° (flat faces at x = ±A). Exact. The hexagon's mirror lines are at multiples
/// of 30°: folding p into the sector [0°, 30°] (between the normal of the face x = A and its
/// vertex) leaves that face as the nearest edge, at distance x - A inside.
inline double sdHexagon(double x, double y, double A) {
  constexpr double c60 = 0.5, s60 = std::numbers::sqrt3 / 2;  // mirror at 60°: angle 120°
  constexpr double c30 = std::numbers::sqrt3 / 2, s30 = 0.5;  // mirror at 30°: angle 60°
  x = std::abs(x);
  y = std::abs(y);
  // Reflect across the line at angle θ when p lies beyond it: p' = (x cos 2θ + y sin 2θ,
  // x sin 2θ - y cos 2θ).
  if (y * c60 > x * s60) {             // beyond 60°
    const double cx = -0.5, sx = s60;  // cos 120°, sin 120°
    const double nx = x * cx + y * sx, ny = x * sx - y * cx;
    x = nx;
    y = ny;
  }
  if (y * c30 > x * s30) {            // beyond 30°
    const double cx = 0.5, sx = s60;  // cos 60°, sin 60°
    const double nx = x * cx + y * sx, ny = x * sx - y * cx;
    x = nx;
    y = ny;
  }
  const double halfEdge = A / std::numbers::sqrt3;
  const double dx = x - A, dy = y - std::min(y, halfEdge);
  return dx <= 0 ? dx : hypot2(dx, dy);
}

/// Hexagonal prism: hexagon of apothem A (see sdHexagon) extruded over |z| <= h.
inline double sdHexPrism(Vec3 q, double A, double h) {
  return extrude(sdHexagon(q.x, q.y, A), std::abs(q.z) - h);
}

/// Union of a and b with a polynomial blend of width k (the blend lowers min(a, b) by at most
/// k/4, only where |a - b| < k).
inline double smoothUnion(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - 0.25 * k * h * h;
}

/// Rotation about x, then y, then z (degrees): R = Rz · Ry · Rx.
inline Mat3 rotationXYZ(Vec3 deg) {
  const double k = std::numbers::pi / 180.0;
  const double cx = std::cos(deg.x * k), sx = std::sin(deg.x * k);
  const double cy = std::cos(deg.y * k), sy = std::sin(deg.y * k);
  const double cz = std::cos(deg.z * k), sz = std::sin(deg.z * k);
  const Mat3 rx{{Vec3{1, 0, 0}, Vec3{0, cx, sx}, Vec3{0, -sx, cx}}};
  const Mat3 ry{{Vec3{cy, 0, -sy}, Vec3{0, 1, 0}, Vec3{sy, 0, cy}}};
  const Mat3 rz{{Vec3{cz, sz, 0}, Vec3{-sz, cz, 0}, Vec3{0, 0, 1}}};
  auto mul = [](const Mat3& a, const Mat3& b) {
    return Mat3{{a * b.col[0], a * b.col[1], a * b.col[2]}};
  };
  return mul(rz, mul(ry, rx));
}

inline Mat3 transpose(const Mat3& m) {
  return Mat3{{Vec3{m(0, 0), m(0, 1), m(0, 2)}, Vec3{m(1, 0), m(1, 1), m(1, 2)},
               Vec3{m(2, 0), m(2, 1), m(2, 2)}}};
}

}  // namespace isocurate::synth_detail
