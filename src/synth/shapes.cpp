// The eight shapes of DESIGN.md §8 in their own frames, with their analytic truths.
//
// Conventions used for the feature volumes (later stages compare against them within 30%):
// - a tunnel's volume is the hole between the planes of its mouths (πr²L for a straight hole
//   through a slab of thickness L; the union of the three arms for the Y channel);
// - a pocket's volume is the part of the hole below the surface it was drilled into: πr²d below
//   a flat face; for a ball, the drilled-out part of the ball (the cylinder between its floor and
//   the sphere), which exceeds the part below the rim's plane by a thin spherical cap (< 3%);
// - a void's volume is the cavity's.
// The mouth area is that of the flat disc spanning the rim, πr² (the rim is a plane circle).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "synth/detail_sdf.hpp"
#include "synth/detail_shapes.hpp"

namespace isocurate::synth_detail {
namespace {

constexpr double kPi = std::numbers::pi;

ExpectedFeature feature(std::string type, int mouths, double volume, double mouthArea,
                        double radius, Vec3 center, Vec3 axis = {}, double length = 0) {
  ExpectedFeature f;
  f.type = std::move(type);
  f.mouths = mouths;
  f.volume = volume;
  f.mouthArea = mouthArea;
  f.radius = radius;
  f.center = center;
  f.axis = axis;
  f.length = length;
  return f;
}

ExpectedFeature ringHole(double radius, Vec3 center) {
  ExpectedFeature f = feature("tunnel", 2, 0, 0, radius, center, {}, 0);
  f.ring = true;
  return f;
}

// ---- shapes ----------------------------------------------------------------------------------

LocalShape sphere(double s) {
  LocalShape shape;
  shape.sd = [s](Vec3 q) { return norm(q) - s; };
  shape.halfExtent = {s, s, s};
  shape.boundingRadius = s;
  shape.truth.area = 4 * kPi * s * s;
  shape.truth.volume = 4.0 / 3.0 * kPi * s * s * s;
  shape.truth.minFeatureSize = s;
  return shape;
}

LocalShape torus(double s) {
  const double R = 0.7 * s, r = 0.3 * s;
  LocalShape shape;
  shape.sd = [R, r](Vec3 q) { return sdTorus(q, {}, R, r); };
  shape.halfExtent = {R + r, R + r, r};
  shape.boundingRadius = R + r;
  shape.truth.genus = 1;
  shape.truth.area = 4 * kPi * kPi * R * r;
  shape.truth.volume = 2 * kPi * kPi * R * r * r;
  shape.truth.features = {ringHole(R - r, {0, 0, 0})};
  shape.truth.minFeatureSize = std::min(r, R - r);
  return shape;
}

LocalShape doubleTorus(double s) {
  // Two rings whose centre circles are tangent at the origin: each hole (radius R - r) is
  // exactly the hole of its own ring, and the tubes overlap in one contractible lens around the
  // origin, so the union has genus 2. The concave crease where the tubes part is blended.
  const double R = 0.4 * s, r = 0.2 * s, k = 0.05 * s;
  LocalShape shape;
  shape.sd = [R, r, k](Vec3 q) {
    return smoothUnion(sdTorus(q, {-R, 0, 0}, R, r), sdTorus(q, {R, 0, 0}, R, r), k);
  };
  shape.halfExtent = {2 * R + r, R + r, r};
  shape.boundingRadius = 2 * R + r;
  shape.truth.genus = 2;
  shape.truth.features = {ringHole(R - r, {-R, 0, 0}), ringHole(R - r, {R, 0, 0})};
  shape.truth.minFeatureSize = std::min(r, R - r);
  return shape;
}

/// The 2s × 2s × s block with edges rounded by rho = 0.1 s (Steiner's formula for its measures).
struct Block {
  Vec3 b;
  double rho;
  SteinerMeasures m;
};
Block block(double s) {
  Block blk{{s, s, 0.5 * s}, 0.1 * s, {}};
  const double X = 2 * (blk.b.x - blk.rho), Y = 2 * (blk.b.y - blk.rho),
               Z = 2 * (blk.b.z - blk.rho);
  blk.m = roundedConvex(X * Y * Z, 2 * (X * Y + X * Z + Y * Z), kPi * (X + Y + Z), blk.rho);
  return blk;
}

LocalShape throughHoleBlock(double s) {
  const Block blk = block(s);
  const double r = 0.25 * s, L = 2 * blk.b.z;
  LocalShape shape;
  shape.sd = [blk, r, L](Vec3 q) {
    const double hole = sdCappedCylinder(q, {0, 0, -L}, {0, 0, 1}, 2 * L, r);
    return std::max(sdRoundBox(q, blk.b, blk.rho), -hole);
  };
  shape.halfExtent = blk.b;
  shape.boundingRadius = norm(blk.b);
  shape.truth.genus = 1;
  // The hole crosses the two flat faces (flat for |x|, |y| <= b - rho > r).
  shape.truth.area = blk.m.area - 2 * kPi * r * r + 2 * kPi * r * L;
  shape.truth.volume = blk.m.volume - kPi * r * r * L;
  shape.truth.features = {
      feature("tunnel", 2, kPi * r * r * L, kPi * r * r, r, {0, 0, 0}, {0, 0, 1}, L)};
  shape.truth.minFeatureSize = r;
  return shape;
}

LocalShape blindHoleBlock(double s) {
  const Block blk = block(s);
  const double r = 0.25 * s, d = 0.6 * s, top = blk.b.z;
  LocalShape shape;
  shape.sd = [blk, r, d, top](Vec3 q) {
    // The drill runs from the floor (top - d) up through the top face and beyond.
    const double hole = sdCappedCylinder(q, {0, 0, top - d}, {0, 0, 1}, d + top, r);
    return std::max(sdRoundBox(q, blk.b, blk.rho), -hole);
  };
  shape.halfExtent = blk.b;
  shape.boundingRadius = norm(blk.b);
  // Top disc removed, wall and floor added.
  shape.truth.area = blk.m.area + 2 * kPi * r * d;
  shape.truth.volume = blk.m.volume - kPi * r * r * d;
  shape.truth.features = {
      feature("pocket", 1, kPi * r * r * d, kPi * r * r, r, {0, 0, top - 0.5 * d}, {0, 0, -1}, d)};
  shape.truth.minFeatureSize = std::min(r, 2 * blk.b.z - d);  // hole radius, floor thickness
  return shape;
}

LocalShape hollowBall(double s) {
  const double R = s, r = 0.5 * s;
  LocalShape shape;
  shape.sd = [R, r](Vec3 q) {
    const double d = norm(q);
    return std::max(d - R, r - d);
  };
  shape.halfExtent = {R, R, R};
  shape.boundingRadius = R;
  shape.truth.components = 2;
  shape.truth.voids = 1;
  shape.truth.area = 4 * kPi * (R * R + r * r);
  shape.truth.volume = 4.0 / 3.0 * kPi * (R * R * R - r * r * r);
  shape.truth.features = {feature("void", 0, 4.0 / 3.0 * kPi * r * r * r, 0, r, {0, 0, 0})};
  shape.truth.minFeatureSize = std::min(r, R - r);
  return shape;
}

LocalShape yChannelBlock(double s) {
  const double A = s, h = 0.5 * s, rho = 0.1 * s, r = 0.25 * s;
  // Hexagonal prism with rounded edges: the Minkowski sum of a prism of apothem A - rho and
  // half height h - rho with a ball of radius rho.
  const double a = A - rho, H = 2 * (h - rho);
  const double hexArea = 2 * std::numbers::sqrt3 * a * a, perimeter = 4 * std::numbers::sqrt3 * a;
  // Mean-curvature integral: ½ Σ edge length × exterior dihedral angle (π/3 on the 6 vertical
  // edges, π/2 on the 12 edges of the top and bottom hexagons).
  const SteinerMeasures prism =
      roundedConvex(hexArea * H, 2 * hexArea + perimeter * H, kPi * H + 0.5 * kPi * perimeter, rho);
  // The channel is self-similar in s: integrate once at s = 1 and scale (volume s³, area s²).
  static const YChannelMeasures unit = yChannelMeasures(0.25, 1.0);
  const YChannelMeasures channel{unit.volume * s * s * s, unit.wallArea * s * s};
  std::array<Vec3, 3> arm;
  for (int i = 0; i < 3; ++i) {
    const double t = 2 * kPi * i / 3;
    arm[i] = {std::cos(t), std::sin(t), 0};
  }
  LocalShape shape;
  shape.sd = [A, h, rho, r, arm](Vec3 q) {
    // The junction ball lies inside the union of the arms; it only keeps the channel's distance
    // negative on the arms' common end caps.
    double channel = sdSphere(q, {}, r);
    for (const Vec3& u : arm) channel = std::min(channel, sdCappedCylinder(q, {}, u, 1.5 * A, r));
    return std::max(sdHexPrism(q, A - rho, h - rho) - rho, -channel);
  };
  shape.halfExtent = {A, 2 * A / std::numbers::sqrt3, h};
  shape.boundingRadius = norm(shape.halfExtent);
  shape.truth.genus = 2;
  shape.truth.area = prism.area - 3 * kPi * r * r + channel.wallArea;
  shape.truth.volume = prism.volume - channel.volume;
  shape.truth.features = {feature("tunnel", 3, channel.volume, kPi * r * r, r, {0, 0, 0})};
  shape.truth.minFeatureSize = std::min(r, h - r);  // channel radius, roof thickness
  return shape;
}

LocalShape ballWithBlindHoles(double s) {
  const double R = s;
  struct Hole {
    Vec3 axis;
    double r, d;
  };
  const std::array<Hole, 3> holes{{{{0, 0, 1}, 0.25 * s, 0.6 * s},
                                   {{1, 0, 0}, 0.2 * s, 0.5 * s},
                                   {{0, -1, 0}, 0.15 * s, 0.4 * s}}};
  LocalShape shape;
  shape.sd = [R, holes](Vec3 q) {
    double f = norm(q) - R;
    for (const Hole& h : holes)
      f = std::max(f, -sdCappedCylinder(q, (R - h.d) * h.axis, h.axis, h.d + 0.5 * R, h.r));
    return f;
  };
  shape.halfExtent = {R, R, R};
  shape.boundingRadius = R;
  double area = 4 * kPi * R * R, volume = 4.0 / 3.0 * kPi * R * R * R;
  for (const Hole& h : holes) {
    const double floor = R - h.d, rim = std::sqrt(R * R - h.r * h.r);
    // Drilled-out volume: ∫ over the disc of (sphere height - floor).
    const double removed =
        2.0 / 3.0 * kPi * (R * R * R - std::pow(R * R - h.r * h.r, 1.5)) - kPi * h.r * h.r * floor;
    const double cap = 2 * kPi * R * (R - rim);  // spherical cap the hole cuts away
    area += -cap + 2 * kPi * h.r * (rim - floor) + kPi * h.r * h.r;
    volume -= removed;
    shape.truth.features.push_back(feature("pocket", 1, removed, kPi * h.r * h.r, h.r,
                                           0.5 * (floor + rim) * h.axis, -h.axis, h.d));
  }
  shape.truth.area = area;
  shape.truth.volume = volume;
  // Smallest hole radius; the holes are further apart than that (nearest rims ≥ 0.3 s apart).
  shape.truth.minFeatureSize = holes[2].r;
  return shape;
}

// Measure of {t in [lo, hi] : c1 t + c0 >= 0}, narrowing [lo, hi] in place.
void clipHalfLine(double c1, double c0, double& lo, double& hi) {
  if (c1 == 0) {
    if (c0 < 0) hi = lo - 1;  // empty
    return;
  }
  const double root = -c0 / c1;
  if (c1 > 0)
    lo = std::max(lo, root);
  else
    hi = std::min(hi, root);
}

}  // namespace

SteinerMeasures roundedConvex(double V, double S, double M, double rho) {
  return {V + S * rho + M * rho * rho + 4.0 / 3.0 * kPi * rho * rho * rho,
          S + 2 * M * rho + 4 * kPi * rho * rho};
}

YChannelMeasures yChannelMeasures(double r, double A) {
  std::array<Vec3, 3> u, v;
  for (int i = 0; i < 3; ++i) {
    const double t = 2 * kPi * i / 3;
    u[i] = {std::cos(t), std::sin(t), 0};
    v[i] = {-std::sin(t), std::cos(t), 0};
  }
  // Volume. Arm i covers the point (x, y, z) iff 0 <= t_i <= A and e_i² + z² <= r² (t_i, e_i
  // the coordinates along u_i, v_i): over (x, y) it covers |z| <= w_i = sqrt(r² - e_i²). The
  // union covers |z| <= max w_i, so the arms' overlap is ∫∫ 2 (Σ w_i - max w_i). Two arms can
  // both cover (x, y) only within 2r of the centre (t_j >= 0 forces t_i <= √3 e_i <= √3 r).
  const int n = 2000;
  const double half = 2.1 * r, step = 2 * half / n;
  double overlap = 0;
  for (int a = 0; a < n; ++a) {
    const double x = -half + (a + 0.5) * step;
    for (int b = 0; b < n; ++b) {
      const double y = -half + (b + 0.5) * step;
      double sum = 0, mx = 0;
      for (int i = 0; i < 3; ++i) {
        const double t = x * u[i].x + y * u[i].y, e = x * v[i].x + y * v[i].y;
        if (t < 0 || t > A || std::abs(e) > r) continue;
        const double w = std::sqrt(r * r - e * e);
        sum += w;
        mx = std::max(mx, w);
      }
      overlap += 2 * (sum - mx);
    }
  }
  overlap *= step * step;
  // Wall area. The wall point of arm 0 at (t, φ) is t u_0 + r cos φ v_0 + r sin φ e_z; it is
  // hidden where another arm j covers it: 0 <= t_j <= A and |e_j| <= r |cos φ|, each linear in
  // t. The hidden measure in t of each φ is the union of (at most) two intervals. The arms'
  // common end caps lie inside the union (each cap point is covered by a neighbouring arm), so
  // walls are the whole boundary. By symmetry the three arms lose the same area.
  const int m = 20000;
  double hidden = 0;
  for (int k = 0; k < m; ++k) {
    const double phi = 2 * kPi * (k + 0.5) / m;
    const double rc = r * std::cos(phi);
    double lo[2], hi[2];
    for (int j = 1; j <= 2; ++j) {
      double a = 0, b = A;
      const double tu = dot(u[0], u[j]), tv = dot(v[0], u[j]);  // t_j = tu t + tv rc
      const double eu = dot(u[0], v[j]), ev = dot(v[0], v[j]);  // e_j = eu t + ev rc
      clipHalfLine(tu, tv * rc, a, b);                          // t_j >= 0
      clipHalfLine(-tu, A - tv * rc, a, b);                     // t_j <= A
      clipHalfLine(-eu, std::abs(rc) - ev * rc, a, b);          // e_j <= |rc|
      clipHalfLine(eu, std::abs(rc) + ev * rc, a, b);           // e_j >= -|rc|
      lo[j - 1] = a;
      hi[j - 1] = b;
    }
    double len = 0;
    for (int j = 0; j < 2; ++j) len += std::max(0.0, hi[j] - lo[j]);
    const double common = std::min(hi[0], hi[1]) - std::max(lo[0], lo[1]);
    if (hi[0] > lo[0] && hi[1] > lo[1] && common > 0) len -= common;
    hidden += len;
  }
  hidden *= r * 2 * kPi / m;
  return {3 * kPi * r * r * A - overlap, 3 * (2 * kPi * r * A - hidden)};
}

LocalShape buildLocalShape(ShapeKind kind, double s) {
  switch (kind) {
    case ShapeKind::Sphere: return sphere(s);
    case ShapeKind::Torus: return torus(s);
    case ShapeKind::DoubleTorus: return doubleTorus(s);
    case ShapeKind::ThroughHoleBlock: return throughHoleBlock(s);
    case ShapeKind::BlindHoleBlock: return blindHoleBlock(s);
    case ShapeKind::HollowBall: return hollowBall(s);
    case ShapeKind::YChannelBlock: return yChannelBlock(s);
    case ShapeKind::BallWithBlindHoles: return ballWithBlindHoles(s);
  }
  throw std::invalid_argument("unknown shape kind");
}

}  // namespace isocurate::synth_detail
