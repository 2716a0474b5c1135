// Marching tetrahedra and the mesh topology report (issue 2, DESIGN.md §3).
//
// Analytic fields are written here: signed-distance-like fields f (|∇f| = 1, positive inside,
// iso 0) sampled on grids. Error bounds: on a simplex the linear interpolant I f of f satisfies
// |I f - f| <= M/2 · (R_c² - |x - c|²) <= M/2 · R_c² (c, R_c: circumcentre and circumradius, M:
// largest Hessian eigenvalue, by Taylor expansion about x with Σλ_i(v_i - x) = 0). The
// Freudenthal tetrahedra of a cubic grid of spacing h have R_c = √3/2 h, so
//   δ = 3/8 · M · h²
// bounds |f| on the extracted surface, and the extracted solid differs from the true one only
// inside the shell {|f| <= δ}. For oblique grids R_c <= longest edge, δ = M/2 · L_max². M is
// the largest principal curvature of the level sets of f within √3 h of the surface.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <cstdio>
#include <set>

#include "isosurface/isosurface.hpp"
#include "volume/volume.hpp"

namespace isocurate {
namespace {

using Field = std::function<double(Vec3)>;

/// Samples f on a grid that covers [lo, hi] (world) with spacing h, grid origin shifted by
/// `offset`, then pads it (DESIGN.md §3) so the surface is closed.
Volume sampleBox(const Field& f, Vec3 lo, Vec3 hi, double h, Vec3 offset = {}) {
  std::array<int, 3> dims{};
  for (int a = 0; a < 3; ++a) dims[a] = int(std::ceil((hi[a] - lo[a]) / h)) + 1;
  Volume v = makeVolume(dims, {h, h, h}, lo + offset);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) v.at(i, j, k) = float(f(v.position(i, j, k)));
  return padVolume(v);
}

/// Samples f on an arbitrary (oblique) grid: positions origin + axes·(i, j, k).
Volume sampleGrid(const Field& f, std::array<int, 3> dims, Mat3 axes, Vec3 origin) {
  Volume v = makeVolume(dims, {1, 1, 1}, origin);
  v.axes = axes;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) v.at(i, j, k) = float(f(v.position(i, j, k)));
  return padVolume(v);
}

// ------------------------------------------------------------------------------ analytic shapes

struct SphereField {
  Vec3 c;
  double R;
  double operator()(Vec3 p) const { return R - norm(p - c); }
};

struct TorusField {  // axis z
  Vec3 c;
  double R, r;
  double operator()(Vec3 p) const {
    const Vec3 q = p - c;
    const double rho = std::hypot(q.x, q.y) - R;
    return r - std::hypot(rho, q.z);
  }
};

constexpr double kPi = 3.14159265358979323846;

double deltaCubic(double M, double h) { return 3.0 / 8.0 * M * h * h; }

// ------------------------------------------------------------------------------ helpers

/// Every vertex and every triangle centroid is on the level set of the same PL interpolant
/// (the triangle lies in one tetrahedron, where the interpolant is linear), and each normal
/// points from {f >= iso} to {f < iso}. `scale`: the field's magnitude for the tolerance.
void expectOnLevelSetAndOutward(const Volume& v, const Mesh& m, double iso, double scale) {
  const Interpolant I(v);
  const double tol = 1e-9 * std::max(1.0, scale);
  int off = 0, inward = 0;
  for (const Vec3& p : m.vertices)
    if (std::abs(I(p) - iso) > tol) ++off;
  const double h = std::min({v.spacing().x, v.spacing().y, v.spacing().z});
  for (const auto& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const Vec3 g = (a + b + c) / 3.0;
    if (std::abs(I(g) - iso) > tol) ++off;
    const Vec3 n = cross(b - a, c - a);
    if (norm(n) < 1e-8 * h * h) continue;  // sliver: direction not resolvable
    // Step a small fraction of the voxel along ±n: still inside the tetrahedron's
    // neighbourhood where the interpolant is linear across the surface.
    const Vec3 s = normalized(n) * (1e-4 * h);
    if (!(I(g + s) < iso && I(g - s) >= iso)) ++inward;
  }
  EXPECT_EQ(off, 0) << "points off the PL level set";
  EXPECT_LE(inward, 0) << "triangles not oriented outward";
}

/// χ of the solid {I f >= iso} computed from the grid alone, without marching tetrahedra: the
/// superlevel set of a PL function at a value no vertex takes deformation retracts onto the full
/// subcomplex of the Freudenthal triangulation on the inside vertices, whose χ is V - E + F - T.
/// Each Freudenthal simplex is a chain of corner masks 0 ⊊ a ⊊ b ⊊ ... anchored at its lowest
/// vertex (7 edges, 12 triangles, 6 tetrahedra per vertex). The boundary of a compact 3-manifold
/// has χ(∂M) = 2 χ(M), so a closed extracted surface must have χ = 2 χ(solid).
long solidEuler(const Volume& v, double iso) {
  const double level = effectiveIsovalue(v, iso);
  auto in = [&](int i, int j, int k, int m) {
    const int a = i + (m & 1), b = j + ((m >> 1) & 1), c = k + ((m >> 2) & 1);
    return a < v.dims[0] && b < v.dims[1] && c < v.dims[2] && v.at(a, b, c) >= level;
  };
  long V = 0, E = 0, F = 0, T = 0;
  for (int k = 0; k < v.dims[2]; ++k)
    for (int j = 0; j < v.dims[1]; ++j)
      for (int i = 0; i < v.dims[0]; ++i) {
        if (!in(i, j, k, 0)) continue;
        ++V;
        for (int b = 1; b < 8; ++b) {
          if (!in(i, j, k, b)) continue;
          ++E;
          for (int a = 1; a < 8; ++a)  // a ⊊ b, a ≠ 0
            if ((a & b) == a && a != b && in(i, j, k, a)) ++F;
        }
        for (const auto& tet : kFreudenthalTetrahedra)
          if (in(i, j, k, tet[1]) && in(i, j, k, tet[2]) && in(i, j, k, tet[3])) ++T;
      }
  return V - E + F - T;
}

void expectClosedManifold(const MeshTopology& t) {
  EXPECT_EQ(t.boundaryEdges, 0);
  EXPECT_EQ(t.nonManifoldEdges, 0);
  EXPECT_EQ(t.nonManifoldVertices, 0);
  EXPECT_EQ(t.inconsistentEdges, 0);
  EXPECT_EQ(t.degenerateTriangles, 0);
  EXPECT_EQ(t.isolatedVertices, 0);
  EXPECT_TRUE(t.closedManifold());
  // A closed triangulated surface: every edge in two triangles.
  EXPECT_EQ(2 * t.edges, 3 * t.triangles);
  EXPECT_EQ(t.euler, t.vertices - t.edges + t.triangles);
  for (const auto& c : t.components) {
    EXPECT_TRUE(c.closed);
    EXPECT_EQ(c.boundaryLoops, 0);
    EXPECT_EQ(c.euler % 2, 0);
    EXPECT_EQ(c.euler, 2 - 2 * c.genus);
  }
}

// ------------------------------------------------------------------------------ sphere

TEST(Isosurface, SphereVolumeWithinInterpolationShellAndOrientedOutward) {
  for (double h : {1.0, 0.7}) {
    for (Vec3 offset : {Vec3{0, 0, 0}, Vec3{0.31, 0.17, 0.43}}) {
      SCOPED_TRACE("h=" + std::to_string(h) + " offset.x=" + std::to_string(offset.x));
      const double R = 8.0;
      const SphereField f{{0.2, -0.1, 0.05}, R};
      const Volume v = sampleBox(f, {-10, -10, -10}, {10, 10, 10}, h, offset * h);
      const Mesh m = extractIsosurface(v, 0.0);
      const MeshTopology t = analyzeMesh(m);
      expectClosedManifold(t);
      ASSERT_EQ(t.components.size(), 1u);
      EXPECT_EQ(t.components[0].genus, 0);
      EXPECT_EQ(t.euler, 2);
      EXPECT_EQ(t.euler, 2 * solidEuler(v, 0.0));
      // f = R - |x| is concave, so I f <= f and I f >= f - δ: the PL solid lies between the
      // balls of radius R - δ and R. M = 1 / (R - √3 h).
      const double delta = deltaCubic(1.0 / (R - std::sqrt(3.0) * h), h);
      const double V = 4.0 / 3.0 * kPi * R * R * R;
      const double Vin = 4.0 / 3.0 * kPi * std::pow(R - delta, 3);
      EXPECT_LE(t.volume, V);
      EXPECT_GE(t.volume, Vin);
      for (const Vec3& p : m.vertices) {
        ASSERT_LE(f(p), delta + 1e-9);
        ASSERT_GE(f(p), -1e-9);
      }
      // Second order: measured -0.78 % at h = 1 and -0.38 % at h = 0.7 (the bound is 2.2 % and
      // 1.0 %); a first-order error (a wrong interpolation) would not shrink like h².
      EXPECT_LT(std::abs(t.volume / V - 1), 0.012 * h * h);
      // Area: facets of a polyhedron inside the shell, second-order accurate: measured -0.40 %
      // (h = 1) and -0.20 % (h = 0.7); the tolerance is 2 %.
      EXPECT_NEAR(t.area, 4 * kPi * R * R, 0.02 * 4 * kPi * R * R);
      expectOnLevelSetAndOutward(v, m, 0.0, R);
    }
  }
}

// ------------------------------------------------------------------------------ torus

TEST(Isosurface, TorusGenusOneAcrossSpacingsAndOffsets) {
  const double R = 9.0, r = 3.5;
  for (double h : {1.0, 0.6}) {
    for (Vec3 offset : {Vec3{0, 0, 0}, Vec3{0.5, 0.25, 0.75}}) {
      SCOPED_TRACE("h=" + std::to_string(h) + " offset.x=" + std::to_string(offset.x));
      const TorusField f{{0.1, 0.3, -0.2}, R, r};
      const Volume v = sampleBox(f, {-14, -14, -5}, {14, 14, 5}, h, offset * h);
      const Mesh m = extractIsosurface(v, 0.0);
      const MeshTopology t = analyzeMesh(m);
      expectClosedManifold(t);
      ASSERT_EQ(t.components.size(), 1u);
      EXPECT_EQ(t.components[0].genus, 1);
      EXPECT_EQ(t.euler, 0);
      EXPECT_EQ(t.euler, 2 * solidEuler(v, 0.0));
      // f = r - d, d the distance to the core circle. The level tori at tube distance d have
      // principal curvatures 1/d (around the tube) and cos φ/(R + d cos φ) ∈ [-1/(R - d), 1/d]:
      // so I d - d ∈ [-3/8 h²/(R - r - √3h), 3/8 h²/(r - √3h)] near the surface and the PL
      // solid lies between the tubes of radius r - δ+ and r + δ-.
      const double dPlus = deltaCubic(1.0 / (r - std::sqrt(3.0) * h), h);
      const double dMinus = deltaCubic(1.0 / (R - r - std::sqrt(3.0) * h), h);
      for (const Vec3& p : m.vertices) {
        ASSERT_LE(f(p), dPlus + 1e-9);
        ASSERT_GE(f(p), -dMinus - 1e-9);
      }
      auto tube = [&](double rr) { return 2 * kPi * kPi * R * rr * rr; };
      const double V = tube(r);
      EXPECT_GE(t.volume, tube(r - dPlus));
      EXPECT_LE(t.volume, tube(r + dMinus));
      // Second order: the error shrinks with h² (measured -1.37 % at h = 1, -0.49 % at 0.6).
      const double err = t.volume / V - 1;
      EXPECT_LT(std::abs(err), 0.02 * h * h);
      // Area: measured -0.37 % (h = 1) and -0.13 % (h = 0.6); the tolerance is 2 %.
      EXPECT_NEAR(t.area, 4 * kPi * kPi * R * r, 0.02 * 4 * kPi * kPi * R * r);
      expectOnLevelSetAndOutward(v, m, 0.0, R);
    }
  }
}

// ------------------------------------------------------------------------------ double torus

TEST(Isosurface, DoubleTorusGenusTwo) {
  // Two tori side by side, overlapping: the union has two holes.
  const TorusField a{{-6.5, 0, 0}, 6.0, 2.5}, b{{6.5, 0, 0}, 6.0, 2.5};
  const Field f = [&](Vec3 p) { return std::max(a(p), b(p)); };
  for (double h : {1.0, 0.7}) {
    const Volume v = sampleBox(f, {-16, -10, -4}, {16, 10, 4}, h, {0.13, 0.29, 0.07});
    const Mesh m = extractIsosurface(v, 0.0);
    const MeshTopology t = analyzeMesh(m);
    expectClosedManifold(t);
    ASSERT_EQ(t.components.size(), 1u);
    EXPECT_EQ(t.components[0].genus, 2);
    EXPECT_EQ(t.euler, -2);
    EXPECT_EQ(t.euler, 2 * solidEuler(v, 0.0));
    // Volume: the union of the tori has less volume than the two together but more than one.
    const double Vtorus = 2 * kPi * kPi * 6.0 * 2.5 * 2.5;
    EXPECT_GT(t.volume, Vtorus);
    EXPECT_LT(t.volume, 2 * Vtorus);
    expectOnLevelSetAndOutward(v, m, 0.0, 10);
  }
}

// ------------------------------------------------------------------------------ block with hole

TEST(Isosurface, BlockWithThroughHoleGenusOne) {
  // Block |x|,|y| <= a, |z| <= b minus the cylinder x² + y² < rh² (a min of distance-like
  // fields: kinks along the block's edges and the hole's rims).
  const double a = 8.0, b = 5.0, rh = 3.0;
  const Field f = [&](Vec3 p) {
    return std::min({a - std::abs(p.x), a - std::abs(p.y), b - std::abs(p.z), std::hypot(p.x, p.y) - rh});
  };
  for (double h : {1.0, 0.6}) {
    for (Vec3 offset : {Vec3{0.5, 0.5, 0.5}, Vec3{0.21, 0.37, 0.11}}) {
      SCOPED_TRACE("h=" + std::to_string(h) + " offset.x=" + std::to_string(offset.x));
      const Volume v = sampleBox(f, {-10, -10, -7}, {10, 10, 7}, h, offset * h);
      const Mesh m = extractIsosurface(v, 0.0);
      const MeshTopology t = analyzeMesh(m);
      expectClosedManifold(t);
      ASSERT_EQ(t.components.size(), 1u);
      EXPECT_EQ(t.components[0].genus, 1);
      EXPECT_EQ(t.euler, 2 * solidEuler(v, 0.0));
      // f is a min of functions: concave pieces meet in kinks. I f <= f near the convex box
      // edges (the solid is chamfered there, by at most a cube's cross-section h²/2 per unit
      // of edge length); on the hole wall f is smooth with M = 1/(rh - √3 h).
      const double V = 4 * a * a * 2 * b - kPi * rh * rh * 2 * b;
      const double wall = 2 * kPi * rh * 2 * b;
      const double kinkLength = 8 * 2 * a + 4 * 2 * b + 2 * 2 * kPi * rh;
      const double delta = deltaCubic(1.0 / (rh - std::sqrt(3.0) * h), h);
      EXPECT_NEAR(t.volume, V, 2 * wall * delta + kinkLength * h * h / 2);
      // Area: each chamfer replaces two legs (at most h each) by their hypotenuse, losing up
      // to (2 - √2) h per unit of kink length; the smooth parts as for the sphere (2 %).
      const double A = 2 * (4 * a * a - kPi * rh * rh) + 4 * 2 * a * 2 * b + wall;
      EXPECT_NEAR(t.area, A, 0.02 * A + kinkLength * (2 - std::sqrt(2.0)) * h);
      // Measured: volume -0.45 %/-1.4 % (h = 1), -0.28 %/-0.60 % (h = 0.6) for the two offsets;
      // area -2.5 %/-4.1 % (h = 1), -1.7 %/-2.9 % (h = 0.6).
      expectOnLevelSetAndOutward(v, m, 0.0, 10);
    }
  }
}

// ------------------------------------------------------------------------------ hollow ball

TEST(Isosurface, HollowBallTwoComponentsInnerOrientedIntoCavity) {
  const double R = 9.0, r = 5.0;
  const Vec3 c{0.3, 0.1, -0.2};
  const Field f = [&](Vec3 p) { return std::min(R - norm(p - c), norm(p - c) - r); };
  for (double h : {1.0, 0.7}) {
    const Volume v = sampleBox(f, {-11, -11, -11}, {11, 11, 11}, h, {0.4 * h, 0.1 * h, 0.3 * h});
    const Mesh m = extractIsosurface(v, 0.0);
    const MeshTopology t = analyzeMesh(m);
    expectClosedManifold(t);
    ASSERT_EQ(t.components.size(), 2u);
    EXPECT_EQ(t.euler, 4);
    EXPECT_EQ(t.euler, 2 * solidEuler(v, 0.0));
    // Components are numbered by size: the outer sphere first.
    const auto& outer = t.components[0];
    const auto& inner = t.components[1];
    EXPECT_EQ(outer.genus, 0);
    EXPECT_EQ(inner.genus, 0);
    const double dOut = deltaCubic(1.0 / (R - std::sqrt(3.0) * h), h);
    const double dIn = deltaCubic(1.0 / (r - std::sqrt(3.0) * h), h);
    auto ball = [](double x) { return 4.0 / 3.0 * kPi * x * x * x; };
    // Outer: between radii R - δ and R. Inner (|x| - r, convex: I f >= f): the cavity wall lies
    // between r - δ and r; it encloses the cavity with inward normals: negative volume.
    EXPECT_LE(outer.volume, ball(R));
    EXPECT_GE(outer.volume, ball(R - dOut));
    EXPECT_LE(-inner.volume, ball(r));
    EXPECT_GE(-inner.volume, ball(r - dIn));
    EXPECT_NEAR(t.volume, ball(R) - ball(r), ball(R) - ball(R - dOut) + ball(r) - ball(r - dIn));
    // Measured area errors: inner -1.04 % / -0.51 %, outer -0.32 % / -0.16 % (h = 1 / 0.7).
    EXPECT_NEAR(inner.area, 4 * kPi * r * r, 0.02 * 4 * kPi * r * r);
    EXPECT_NEAR(outer.area, 4 * kPi * R * R, 0.02 * 4 * kPi * R * R);

    // Component queries: the cavity picks its wall, the shell the outer surface, a far point
    // the nearest surface.
    const std::vector<int> labels = triangleComponents(m);
    EXPECT_EQ(componentNearPoint(m, labels, c), 1);
    EXPECT_EQ(componentNearPoint(m, labels, c + Vec3{7, 0, 0}), 0);
    EXPECT_EQ(componentNearPoint(m, labels, c + Vec3{30, 0, 0}), 0);
    const Mesh cavity = extractComponent(m, labels, 1);
    const MeshTopology ct = analyzeMesh(cavity);
    EXPECT_EQ(ct.components.size(), 1u);
    EXPECT_EQ(ct.triangles, inner.triangles);
    EXPECT_EQ(ct.vertices, inner.vertices);
    EXPECT_NEAR(ct.volume, inner.volume, 1e-9 * std::abs(inner.volume));
    expectOnLevelSetAndOutward(v, m, 0.0, R);
  }
}

// ------------------------------------------------------------------------------ oblique grids

TEST(Isosurface, ObliqueAndLeftHandedGrids) {
  const double R = 7.0;
  const SphereField f{{0.4, -0.3, 0.2}, R};
  const double gamma = 120.0 * kPi / 180.0, beta = 100.0 * kPi / 180.0;
  // A monoclinic-like oblique cell: columns are the world steps along i, j, k.
  Mat3 oblique{{Vec3{0.9, 0, 0}, Vec3{0.9 * std::cos(gamma), 0.9 * std::sin(gamma), 0},
                Vec3{0.8 * std::cos(beta), 0, 0.8 * std::sin(beta)}}};
  Mat3 mirrored = oblique;
  mirrored.col[2] = -mirrored.col[2];  // det < 0
  for (const Mat3& axes : {oblique, mirrored}) {
    // Grid covering the sphere: solve for the index range by mapping the box corners.
    const Mat3 inv = inverse(axes);
    Box3 gb;
    for (int s = 0; s < 8; ++s) {
      const Vec3 w{(s & 1 ? 10.0 : -10.0), (s & 2 ? 10.0 : -10.0), (s & 4 ? 10.0 : -10.0)};
      gb.add(inv * w);
    }
    const std::array<int, 3> dims{int(gb.hi.x - gb.lo.x) + 2, int(gb.hi.y - gb.lo.y) + 2,
                                  int(gb.hi.z - gb.lo.z) + 2};
    const Vec3 origin = axes * gb.lo;
    const Volume v = sampleGrid(f, dims, axes, origin);
    const Mesh m = extractIsosurface(v, 0.0);
    const MeshTopology t = analyzeMesh(m);
    expectClosedManifold(t);
    ASSERT_EQ(t.components.size(), 1u);
    EXPECT_EQ(t.components[0].genus, 0);
    EXPECT_EQ(t.euler, 2 * solidEuler(v, 0.0));
    double L2 = 0;
    for (int d = 1; d < 8; ++d)
      L2 = std::max(L2, squaredNorm(axes * Vec3{double(d & 1), double((d >> 1) & 1), double(d >> 2)}));
    const double M = 1.0 / (R - std::sqrt(L2));
    const double delta = 0.5 * M * L2;
    const double V = 4.0 / 3.0 * kPi * R * R * R;
    EXPECT_LE(t.volume, V);  // positive: orientation survives a mirrored grid
    EXPECT_GE(t.volume, 4.0 / 3.0 * kPi * std::pow(R - delta, 3));
    expectOnLevelSetAndOutward(v, m, 0.0, R);
  }
}

// ------------------------------------------------------------------------------ exactness

/// An independent, deliberately naive marching tetrahedra: a std::map welds the edge points,
/// orientation comes from the gradient of the tetrahedron's linear function (not from case
/// tables), quads are cut along the shorter diagonal like the library does.
using EdgeKey = std::array<int, 4>;

std::vector<std::array<EdgeKey, 3>> naiveMarchingTetrahedra(const Volume& v, double iso,
                                                           std::map<EdgeKey, Vec3>& points) {
  std::vector<std::array<EdgeKey, 3>> tris;
  auto key = [](std::array<int, 3> a, std::array<int, 3> b) {
    if (std::tie(a[2], a[1], a[0]) > std::tie(b[2], b[1], b[0])) std::swap(a, b);
    const int d = (b[0] - a[0]) | ((b[1] - a[1]) << 1) | ((b[2] - a[2]) << 2);
    return EdgeKey{a[0], a[1], a[2], d};
  };
  for (int k = 0; k + 1 < v.dims[2]; ++k)
    for (int j = 0; j + 1 < v.dims[1]; ++j)
      for (int i = 0; i + 1 < v.dims[0]; ++i)
        for (const auto& tet : kFreudenthalTetrahedra) {
          std::array<std::array<int, 3>, 4> g;
          std::array<double, 4> val;
          std::array<Vec3, 4> w;
          std::vector<int> in, out;
          for (int q = 0; q < 4; ++q) {
            g[q] = {i + (tet[q] & 1), j + ((tet[q] >> 1) & 1), k + ((tet[q] >> 2) & 1)};
            val[q] = v.at(g[q][0], g[q][1], g[q][2]);
            w[q] = v.position(g[q][0], g[q][1], g[q][2]);
            (val[q] >= iso ? in : out).push_back(q);
          }
          if (in.empty() || out.empty()) continue;
          auto point = [&](int p, int q) {
            const EdgeKey kk = key(g[p], g[q]);
            // Interpolate from the lower end, as any consistent welding must.
            const bool pLow = kk[0] == g[p][0] && kk[1] == g[p][1] && kk[2] == g[p][2];
            const int lo = pLow ? p : q, hi = pLow ? q : p;
            const double t = (iso - val[lo]) / (val[hi] - val[lo]);
            Vec3 gl{double(g[lo][0]), double(g[lo][1]), double(g[lo][2])};
            Vec3 gh{double(g[hi][0]), double(g[hi][1]), double(g[hi][2])};
            points[kk] = v.toWorld(gl + t * (gh - gl));
            return kk;
          };
          // Gradient of the linear function on the tetrahedron: outward is -∇f.
          Mat3 E{{w[1] - w[0], w[2] - w[0], w[3] - w[0]}};
          const Mat3 Ei = inverse(E);  // rows of Ei^T... solve g·e_q = val[q] - val[0]
          const Vec3 dv{val[1] - val[0], val[2] - val[0], val[3] - val[0]};
          // grad = Ei^T dv: component c = Σ_q Ei(q, c) dv_q.
          Vec3 grad{};
          for (int c = 0; c < 3; ++c) grad[c] = Ei(0, c) * dv.x + Ei(1, c) * dv.y + Ei(2, c) * dv.z;
          auto add = [&](EdgeKey a, EdgeKey b, EdgeKey c) {
            const Vec3 n = cross(points[b] - points[a], points[c] - points[a]);
            if (dot(n, grad) > 0) std::swap(b, c);
            tris.push_back({a, b, c});
          };
          if (in.size() == 1 || out.size() == 1) {
            const auto& lone = in.size() == 1 ? in : out;
            const auto& rest = in.size() == 1 ? out : in;
            add(point(lone[0], rest[0]), point(lone[0], rest[1]), point(lone[0], rest[2]));
          } else {
            const EdgeKey e0 = point(in[0], out[0]), e1 = point(in[0], out[1]),
                          e2 = point(in[1], out[1]), e3 = point(in[1], out[0]);
            if (squaredNorm(points[e0] - points[e2]) <= squaredNorm(points[e1] - points[e3])) {
              add(e0, e1, e2);
              add(e0, e2, e3);
            } else {
              add(e1, e2, e3);
              add(e1, e3, e0);
            }
          }
        }
  return tris;
}

/// A random field: many sheets, every case of the tables exercised.
Volume randomVolume(std::array<int, 3> dims, unsigned seed, Mat3 axes = {}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Volume v = makeVolume(dims, {1, 1, 1}, {3, -2, 1});
  v.axes = axes;
  for (float& x : v.values) x = u(rng);
  return v;
}

TEST(Isosurface, AgreesWithNaiveImplementationOnRandomField) {
  const Mat3 skew{{Vec3{1, 0, 0}, Vec3{0.3, 0.9, 0}, Vec3{0.1, 0.2, 1.1}}};
  for (const Mat3& axes : {Mat3{}, skew}) {
    const Volume v = randomVolume({9, 8, 7}, 42, axes);
    const double iso = 0.1;
    std::map<EdgeKey, Vec3> points;
    const auto naive = naiveMarchingTetrahedra(v, iso, points);
    const Mesh m = extractIsosurface(v, iso);
    ASSERT_EQ(m.vertices.size(), points.size());
    ASSERT_EQ(m.triangles.size(), naive.size());
    // The library orders vertices by (k, j, i, d), which is the map's order with the key read
    // back to front; compare positions one by one.
    std::vector<std::pair<std::array<int, 4>, Vec3>> sorted;
    for (const auto& [kk, p] : points) sorted.push_back({{kk[2], kk[1], kk[0], kk[3]}, p});
    std::sort(sorted.begin(), sorted.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    std::map<EdgeKey, int> index;
    for (std::size_t n = 0; n < sorted.size(); ++n) {
      ASSERT_NEAR(distance(sorted[n].second, m.vertices[n]), 0.0, 1e-12);
      const auto& s = sorted[n].first;
      index[{s[2], s[1], s[0], s[3]}] = int(n);
    }
    // Same oriented triangles (as cyclic triples; the two halves of a quad may come in either
    // order).
    auto canonical = [](std::array<int, 3> t) {
      while (t[0] != std::min({t[0], t[1], t[2]})) std::rotate(t.begin(), t.begin() + 1, t.end());
      return t;
    };
    std::vector<std::array<int, 3>> expect, got;
    for (const auto& tri : naive) expect.push_back(canonical({index[tri[0]], index[tri[1]], index[tri[2]]}));
    for (const auto& tri : m.triangles) got.push_back(canonical(tri));
    std::sort(expect.begin(), expect.end());
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, expect);
    const MeshTopology t = analyzeMesh(m);
    // Random data touches the grid boundary: open surface, but still a manifold with boundary.
    EXPECT_EQ(t.nonManifoldEdges, 0);
    EXPECT_EQ(t.nonManifoldVertices, 0);
    EXPECT_EQ(t.inconsistentEdges, 0);
    const MeshTopology closed = analyzeMesh(extractIsosurface(padVolume(v), iso));
    expectClosedManifold(closed);
    EXPECT_EQ(closed.euler, 2 * solidEuler(padVolume(v), iso));
    // Vertices on the grid's faces: check against the padded grid, whose interpolant is the
    // same inside the original box and defined (not -inf) on its faces.
    expectOnLevelSetAndOutward(padVolume(v), m, iso, 1.0);
  }
}

TEST(Isosurface, DeterministicAcrossThreadCounts) {
  const Volume v = padVolume(randomVolume({40, 33, 57}, 7));
  const Mesh many = extractIsosurface(v, -0.2);
  Mesh one;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = extractIsosurface(v, -0.2);
  }
  ASSERT_FALSE(many.triangles.empty());
  EXPECT_EQ(many.triangles, one.triangles);
  ASSERT_EQ(many.vertices.size(), one.vertices.size());
  EXPECT_TRUE(std::equal(many.vertices.begin(), many.vertices.end(), one.vertices.begin()));
  // Oversubscribed arenas split the work differently again; output and report stay identical,
  // floating-point sums included (analyzeMesh merges fixed blocks in order).
  const MeshTopology ref = analyzeMesh(one);
  for (int threads : {3, 5}) {
    tbb::task_arena arena(threads);
    Mesh m;
    MeshTopology t;
    arena.execute([&] {
      m = extractIsosurface(v, -0.2);
      t = analyzeMesh(m);
    });
    EXPECT_EQ(m.triangles, one.triangles);
    EXPECT_TRUE(m.vertices == one.vertices);
    EXPECT_EQ(t.area, ref.area);
    EXPECT_EQ(t.volume, ref.volume);
    ASSERT_EQ(t.components.size(), ref.components.size());
    for (std::size_t c = 0; c < t.components.size(); ++c) EXPECT_EQ(t.components[c].volume, ref.components[c].volume);
  }
  const MeshTopology a = analyzeMesh(many), b = analyzeMesh(one);
  expectClosedManifold(a);
  EXPECT_EQ(a.euler, 2 * solidEuler(v, -0.2));
  EXPECT_EQ(a.euler, b.euler);
  EXPECT_EQ(a.components.size(), b.components.size());
}

TEST(Isosurface, IsovalueOnGridValuesIsNudged) {
  // Integer samples and an integer isovalue: without the nudge, vertices land on grid points.
  Volume v = makeVolume({12, 12, 12}, {1, 1, 1});
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> u(0, 4);
  for (float& x : v.values) x = float(u(rng));
  const Volume p = padVolume(v);
  const Mesh m = extractIsosurface(p, 2.0);
  expectClosedManifold(analyzeMesh(m));
  EXPECT_EQ(analyzeMesh(m).euler, 2 * solidEuler(p, 2.0));
  // No vertex at a grid vertex, and the inside set is exactly {f >= 2}.
  for (const Vec3& x : m.vertices) {
    const Vec3 g = x - p.origin;
    const bool onGrid = std::abs(g.x - std::round(g.x)) < 1e-9 &&
                        std::abs(g.y - std::round(g.y)) < 1e-9 && std::abs(g.z - std::round(g.z)) < 1e-9;
    ASSERT_FALSE(onGrid);
  }
  // Every sample >= 2 must be on the inside of the surface: compare the enclosed volume of
  // the nudged level set with the level set taken just below 2 (same inside set).
  const Mesh below = extractIsosurface(p, 1.5);
  EXPECT_EQ(below.triangles.size(), m.triangles.size());
  EXPECT_EQ(analyzeMesh(below).euler, analyzeMesh(m).euler);
}

TEST(Isosurface, EmptyAndInvalidInput) {
  const Volume flat = makeVolume({5, 5, 5}, {1, 1, 1}, {}, 1.0f);
  EXPECT_TRUE(extractIsosurface(flat, 2.0).triangles.empty());
  EXPECT_TRUE(extractIsosurface(flat, 0.0).triangles.empty());  // all inside, no boundary crossed
  EXPECT_THROW(extractIsosurface(flat, NAN), std::invalid_argument);
  Volume nan = padVolume(flat, 0.0f);
  nan.at(3, 3, 3) = NAN;
  EXPECT_THROW(extractIsosurface(nan, 0.5), std::invalid_argument);
  Volume wrong = flat;
  wrong.values.pop_back();
  EXPECT_THROW(extractIsosurface(wrong, 0.5), std::invalid_argument);
  const MeshTopology t = analyzeMesh(Mesh{});
  EXPECT_EQ(t.components.size(), 0u);
  EXPECT_EQ(componentNearPoint(Mesh{}, {}, {0, 0, 0}), -1);
}

// ------------------------------------------------------------------------------ analyzeMesh

/// Octahedron with vertices at ±s on each axis, oriented outward.
Mesh octahedron(double s, Vec3 c = {}) {
  Mesh m;
  m.vertices = {c + Vec3{s, 0, 0}, c + Vec3{-s, 0, 0}, c + Vec3{0, s, 0},
                c + Vec3{0, -s, 0}, c + Vec3{0, 0, s}, c + Vec3{0, 0, -s}};
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                 {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

TEST(MeshTopology, OctahedronExact) {
  const double s = 2.0;
  const MeshTopology t = analyzeMesh(octahedron(s, {100, -50, 30}));
  expectClosedManifold(t);
  EXPECT_EQ(t.vertices, 6);
  EXPECT_EQ(t.edges, 12);
  EXPECT_EQ(t.triangles, 8);
  EXPECT_EQ(t.euler, 2);
  EXPECT_EQ(t.totalGenus(), 0);
  EXPECT_NEAR(t.volume, 4.0 / 3.0 * s * s * s, 1e-12);
  EXPECT_NEAR(t.area, 4.0 * std::sqrt(3.0) * s * s, 1e-12);
}

TEST(MeshTopology, ReportsHoleFlipNonManifoldAndDegenerate) {
  {  // a hole
    Mesh m = octahedron(1);
    m.triangles.pop_back();
    const MeshTopology t = analyzeMesh(m);
    EXPECT_EQ(t.boundaryEdges, 3);
    EXPECT_FALSE(t.closedManifold());
    ASSERT_EQ(t.components.size(), 1u);
    EXPECT_FALSE(t.components[0].closed);
    EXPECT_EQ(t.components[0].boundaryLoops, 1);
    EXPECT_EQ(t.components[0].genus, 0);  // a disc: χ = 1 = 2 - 0 - 1
    EXPECT_EQ(t.nonManifoldVertices, 0);  // boundary fans are half-discs, still manifold
  }
  {  // a flipped triangle
    Mesh m = octahedron(1);
    std::swap(m.triangles[3][1], m.triangles[3][2]);
    const MeshTopology t = analyzeMesh(m);
    EXPECT_EQ(t.inconsistentEdges, 3);
    EXPECT_EQ(t.boundaryEdges, 0);
    EXPECT_FALSE(t.closedManifold());
  }
  {  // two octahedra sharing one vertex: a pinched, non-manifold fan
    Mesh a = octahedron(1), b = octahedron(1, {2, 0, 0});
    // b's vertex 1 (at (1,0,0)) is a's vertex 0: weld it.
    Mesh m = a;
    std::vector<int> map(6);
    for (int v = 0; v < 6; ++v) {
      if (v == 1) {
        map[v] = 0;
      } else {
        map[v] = int(m.vertices.size());
        m.vertices.push_back(b.vertices[v]);
      }
    }
    for (auto t : b.triangles) m.triangles.push_back({map[t[0]], map[t[1]], map[t[2]]});
    const MeshTopology t = analyzeMesh(m);
    EXPECT_EQ(t.nonManifoldVertices, 1);
    EXPECT_EQ(t.nonManifoldEdges, 0);
    EXPECT_EQ(t.boundaryEdges, 0);
    EXPECT_FALSE(t.closedManifold());
    EXPECT_EQ(t.components.size(), 2u);  // components connect through edges, not vertices
  }
  {  // three triangles on one edge
    Mesh m = octahedron(1);
    m.vertices.push_back({0.5, 0.5, 1.5});
    m.triangles.push_back({0, 2, 6});
    const MeshTopology t = analyzeMesh(m);
    EXPECT_EQ(t.nonManifoldEdges, 1);
    EXPECT_EQ(t.boundaryEdges, 2);
    EXPECT_GE(t.nonManifoldVertices, 2);
  }
  {  // a degenerate triangle and an unused vertex
    Mesh m = octahedron(1);
    m.triangles.push_back({1, 1, 2});
    m.vertices.push_back({9, 9, 9});
    const MeshTopology t = analyzeMesh(m);
    EXPECT_EQ(t.degenerateTriangles, 1);
    EXPECT_EQ(t.isolatedVertices, 1);
    EXPECT_EQ(t.vertices, 6);
    EXPECT_FALSE(t.closedManifold());
  }
  {  // an index out of range
    Mesh m = octahedron(1);
    m.triangles.push_back({0, 1, 6});
    EXPECT_THROW(analyzeMesh(m), std::invalid_argument);
  }
}

TEST(MeshTopology, ComponentsOrderedBySizeAndPointQueries) {
  // Two spheres of different sizes, small one first in the volume: labels by size.
  const SphereField small{{-6, 0, 0}, 2.5}, large{{5, 0, 0}, 4.5};
  const Field f = [&](Vec3 p) { return std::max(small(p), large(p)); };
  const Volume v = sampleBox(f, {-10, -6, -6}, {11, 6, 6}, 0.8);
  const Mesh m = extractIsosurface(v, 0.0);
  const std::vector<int> labels = triangleComponents(m);
  const MeshTopology t = analyzeMesh(m);
  ASSERT_EQ(t.components.size(), 2u);
  EXPECT_GT(t.components[0].triangles, t.components[1].triangles);
  EXPECT_GT(t.components[0].volume, t.components[1].volume);
  EXPECT_EQ(componentNearPoint(m, labels, large.c), 0);
  EXPECT_EQ(componentNearPoint(m, labels, small.c), 1);
  EXPECT_EQ(componentNearPoint(m, labels, {-12, 0, 0}), 1);  // nearest surface
  EXPECT_EQ(componentNearPoint(m, labels, {14, 1, 0}), 0);
  const Mesh big = extractComponent(m, labels, 0);
  const MeshTopology bt = analyzeMesh(big);
  ASSERT_EQ(bt.components.size(), 1u);
  EXPECT_NEAR(bt.volume, t.components[0].volume, 1e-9 * t.components[0].volume);
  EXPECT_EQ(bt.isolatedVertices, 0);
}

}  // namespace
}  // namespace isocurate

// ------------------------------------------------------------------------------ real maps

namespace isocurate {
namespace {

/// Every real map in shared/data at mean + 1.5σ and mean + 2σ (no map states its recommended
/// contour; PROVENANCE.md): after padVolume the surface is a closed, consistently oriented
/// 2-manifold and every component's χ is even and equals 2 - 2g.
class RealMap : public ::testing::TestWithParam<const char*> {};

TEST_P(RealMap, ClosedOrientedManifoldAtOneAndAHalfAndTwoSigma) {
  const std::string path = std::string(ISOCURATE_DATA_DIR) + "/" + GetParam();
  const Volume map = readMap(path);
  const ValueStats s = computeStats(map);
  const Volume v = padVolume(map);
  for (double k : {1.5, 2.0}) {
    SCOPED_TRACE(std::string(GetParam()) + " at mean + " + std::to_string(k) + " sigma");
    const double iso = s.mean + k * s.rms;
    const Mesh m = extractIsosurface(v, iso);
    if (iso > s.max) {  // emd_3197 at 2σ: mean + 2σ = 5.58 lies above its maximum 5.577
      EXPECT_TRUE(m.triangles.empty());
      continue;
    }
    ASSERT_FALSE(m.triangles.empty());
    const MeshTopology t = analyzeMesh(m);
    expectClosedManifold(t);
    int chi = 0;
    for (const auto& c : t.components) chi += c.euler;
    EXPECT_EQ(chi, t.euler);
    EXPECT_EQ(t.euler, 2 * solidEuler(v, iso));
    EXPECT_GT(t.volume, 0.0);  // outer surfaces dominate; cavity walls count negative
    EXPECT_GT(t.components[0].volume, 0.0);  // the largest component is an outer surface
    expectOnLevelSetAndOutward(v, m, iso, std::max(std::abs(s.min), std::abs(s.max)));
    std::printf("%s mean+%.1fσ: iso %.4g, %d vertices, %d triangles, %zu components, genus %d, "
                "area %.4g, volume %.4g\n",
                GetParam(), k, iso, t.vertices, t.triangles, t.components.size(), t.totalGenus(),
                t.area, t.volume);
  }
}

INSTANTIATE_TEST_SUITE_P(SharedData, RealMap,
                         ::testing::Values("emd_1832.map", "emd_3197.map",
                                           "betaGal_cryoEM_3.54A_vox.mrc", "3PQR_xray_density.ccp4.gz"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace isocurate

// ------------------------------------------------------------------------------ synth shapes

#include "synth/synth.hpp"

namespace isocurate {
namespace {

/// Every generator shape (DESIGN.md §8): component count and genus exact, a closed oriented
/// manifold, and area/volume near the generator's analytic truth, over two spacings, a rotation
/// with a sub-voxel offset, and with surface bumps (topology only: the truth has no closed-form
/// area then).
class SynthShape : public ::testing::TestWithParam<std::string> {};

TEST_P(SynthShape, TopologyExactGeometryNearTruth) {
  const ShapeKind kind = *parseShapeKind(GetParam());
  struct Case {
    double spacing;
    Vec3 rotation, offset;
    double noise;
  };
  for (const Case& c : {Case{1.0, {0, 0, 0}, {0, 0, 0}, 0}, Case{0.7, {0, 0, 0}, {0, 0, 0}, 0},
                        Case{1.0, {17, -31, 53}, {0.37, 0.11, 0.73}, 0},
                        Case{1.0, {0, 0, 0}, {0.25, 0.5, 0.1}, 1}}) {
    ShapeOptions opt;
    opt.kind = kind;
    opt.spacing = c.spacing;
    opt.rotationDeg = c.rotation;
    opt.offset = c.offset;
    if (c.noise > 0) opt.noise = maxNoiseAmplitude(opt);  // the strongest bumps allowed
    SCOPED_TRACE(GetParam() + " spacing " + std::to_string(c.spacing) + " rotation.x " +
                 std::to_string(c.rotation.x) + " noise " + std::to_string(c.noise));
    const Shape shape = makeShape(opt);
    const Volume v = padVolume(shape.volume);
    const Mesh m = extractIsosurface(v, shape.isovalue);
    const MeshTopology t = analyzeMesh(m);
    expectClosedManifold(t);
    EXPECT_EQ(int(t.components.size()), shape.truth.components);
    EXPECT_EQ(t.totalGenus(), shape.truth.genus);
    EXPECT_EQ(t.euler, 2 * solidEuler(v, shape.isovalue));
    EXPECT_GT(t.volume, 0.0);
    if (shape.truth.volume > 0) {
      // The generator's fields are exact distances combined by min/max (1-Lipschitz): the
      // solid moves by at most the interpolation error, second order in h away from creases,
      // chamfered by O(h²) per unit length along them. On top of that the isovalue nudge
      // (effectiveIsovalue: samples exactly at 0 occur where faces lie on grid planes) moves the
      // whole level set by |Δiso| (|∇f| = 1): |ΔV| <= A |Δiso| more. Measured at h = 1 without
      // the nudge term: |ΔV| <= 0.5 %, |ΔA| <= 0.8 %; tolerances 2 % at h = 1, scaled by h²,
      // plus the nudge term.
      const double nudge = std::abs(effectiveIsovalue(v, shape.isovalue) - shape.isovalue);
      const double tolV = 0.02 * c.spacing * c.spacing + shape.truth.area * nudge / shape.truth.volume;
      const double tolA = 0.02 * c.spacing * c.spacing;
      EXPECT_NEAR(t.volume / shape.truth.volume, 1.0, tolV);
      EXPECT_NEAR(t.area / shape.truth.area, 1.0, tolA);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Generator, SynthShape, ::testing::ValuesIn(shapeNames()),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace isocurate

namespace isocurate {
namespace {

TEST(Isosurface, ProgressIsMonotoneAndEndsAtOne) {
  const Volume v = padVolume(randomVolume({30, 30, 60}, 11));
  std::vector<double> seen;
  IsosurfaceOptions opt;
  opt.progress = [&](std::string_view stage, double f) {
    EXPECT_EQ(stage, "isosurface");
    seen.push_back(f);
  };
  const Mesh m = extractIsosurface(v, 0.0, opt);
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  EXPECT_FALSE(m.triangles.empty());
}

}  // namespace
}  // namespace isocurate
