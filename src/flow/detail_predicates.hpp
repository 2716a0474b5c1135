#pragma once
// Semi-static filters for the two diametral-sphere tests of the flow stage (DESIGN.md §5).
//
// Epick has no static filter for Side_of_bounded_sphere_3, so each call goes through interval
// arithmetic (~600 instructions); these tests are most of computeFlow's time. Here the same
// polynomial as CGAL's side_of_bounded_sphereC3 is evaluated in double, with an error bound
// computed once by CGAL's own Static_filter_error for inputs scaled into [-1, 1] (the scheme of
// CGAL's static filters, e.g. Side_of_oriented_sphere_3); only when the value is within the
// bound does the call fall back to the exact predicate. The answer is therefore always the
// exact one, ties (ON_BOUNDARY) included.
#include <CGAL/Filtered_kernel/internal/Static_filters/Static_filter_error.h>
#include <CGAL/determinant.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <cstring>

#include "common/cgal_kernel.hpp"

namespace isocurate::detail {

/// Four doubles evaluated lane by lane (GCC vector extension): each lane's value is the
/// polynomial's double evaluation, with its error bound. Every test here runs four lanes (a
/// scalar test is a one-lane call), so the test of the scalar ones covers the vector code.
/// (Faster here than two-lane vectors, even where it compiles to pairs of SSE2 operations.)
/// -Wpsabi (for the rest of the including file: GCC reports template instances at its end):
/// these functions are inline and never cross an ABI boundary. The lane tests are always
/// inlined: called from a function compiled for AVX2 (target_clones), an out-of-line copy ran
/// the default (SSE2) code (perf on GroEL 256: insideDiametralBalls 5.7%, insideDiametralSpheres
/// 4.0%, diametralSphereValue 1.5% of the samples as separate symbols).
#pragma GCC diagnostic ignored "-Wpsabi"
using Double4 = double __attribute__((vector_size(32)));

/// The constant 2 of the formulas: exact, degree 0 (no error, no scaling).
template <class FT>
FT exactTwo() {
  return FT(2);
}
template <>
inline Double4 exactTwo<Double4>() {
  return Double4{2, 2, 2, 2};
}
template <>
inline CGAL::internal::Static_filter_error exactTwo<CGAL::internal::Static_filter_error>() {
  return CGAL::internal::Static_filter_error(2.0, 0.0, 0);
}

/// CGAL's side_of_bounded_sphereC3(p, q, t) = sign((t-p)·(q-t)) on coordinates translated to t
/// (pt = p - t, qt = q - t): positive iff t is strictly inside the ball with diameter pq.
template <class FT>
[[gnu::always_inline]] inline FT diametralBallValue(const FT& ptx, const FT& pty, const FT& ptz, const FT& qtx, const FT& qty, const FT& qtz) {
  return (-ptx) * qtx + (-pty) * qty + (-ptz) * qtz;
}

/// CGAL's side_of_bounded_sphereC3(p, q, s, t) (t against the sphere whose equator is the
/// circle pqs), the same operations on coordinates translated to s: positive iff t is
/// strictly inside.
template <class FT>
[[gnu::always_inline]] inline FT diametralSphereValue(const FT& psx, const FT& psy, const FT& psz, const FT& qsx, const FT& qsy, const FT& qsz,
                        const FT& tsx, const FT& tsy, const FT& tsz) {
  const FT ps2 = psx * psx + psy * psy + psz * psz;
  const FT qs2 = qsx * qsx + qsy * qsy + qsz * qsz;
  const FT rsx = psy * qsz - psz * qsy;
  const FT rsy = psz * qsx - psx * qsz;
  const FT rsz = psx * qsy - psy * qsx;
  const FT numX = ps2 * CGAL::determinant(qsy, qsz, rsy, rsz) - qs2 * CGAL::determinant(psy, psz, rsy, rsz);
  const FT numY = ps2 * CGAL::determinant(qsx, qsz, rsx, rsz) - qs2 * CGAL::determinant(psx, psz, rsx, rsz);
  const FT numZ = ps2 * CGAL::determinant(qsx, qsy, rsx, rsy) - qs2 * CGAL::determinant(psx, psy, rsx, rsy);
  const FT den2 = exactTwo<FT>() * CGAL::determinant(psx, psy, psz, qsx, qsy, qsz, rsx, rsy, rsz);
  // cmp_dist_to_pointC3((numX, -numY, numZ), ps·den2, ts·den2) as a difference: inside iff
  // the centre is farther from p than from t.
  const FT ax = numX - psx * den2, ay = -numY - psy * den2, az = numZ - psz * den2;
  const FT bx = numX - tsx * den2, by = -numY - tsy * den2, bz = numZ - tsz * den2;
  return (ax * ax + ay * ay + az * az) - (bx * bx + by * by + bz * bz);
}

/// Error bounds of the two polynomials above for translated inputs of absolute value <= 1
/// (each carrying the rounding of its translation), by CGAL's Static_filter_error.
struct DiametralEpsilon {
  double ball, sphere;
  static const DiametralEpsilon& get() {
    static const DiametralEpsilon e = [] {
      using F = CGAL::internal::Static_filter_error;
      const F t(1.0, F::ulp() / 2);
      const double ball = diametralBallValue(t, t, t, t, t, t).error();
      const double sphere = diametralSphereValue(t, t, t, t, t, t, t, t, t).error();
      // Margin for the rounding of eps × scale^degree (scale is a power of two).
      return DiametralEpsilon{ball * (1 + 1e-6), sphere * (1 + 1e-6)};
    }();
    return e;
  }
};

/// Smallest power of two strictly above m (a positive normal double): its exponent plus one,
/// by the bits (ldexp/ilogb calls cost as much as the filtered test itself).
inline double powerOfTwoAbove(double m) {
  const auto bits = std::bit_cast<std::uint64_t>(m);
  return std::bit_cast<double>((bits & 0x7ff0000000000000ull) + 0x0010000000000000ull);
}

/// Scale check shared by the filters: translated coordinates in [2^-40, 2^40) keep every
/// intermediate far from underflow and overflow, so the static bound holds.
inline bool filterScaleOk(double m) { return m >= 0x1p-40 && m < 0x1p40; }

/// Bit k of the first `lanes` values v[k] (of a polynomial of degree `Degree`, error bound eps
/// for inputs scaled into [-1, 1], m[k] the lane's largest absolute translated coordinate) set
/// iff the value is positive: by the filter where it is certain, by exact(k) elsewhere. The one
/// decision of the diametral tests here (the scalar ones are one-lane calls).
template <int Degree, class Exact>
[[gnu::always_inline]] inline unsigned filteredPositiveLanes(const Double4& v, const double (&m)[4], double eps, int lanes, const Exact& exact) {
  unsigned bits = 0;
  for (int k = 0; k < lanes; ++k) {
    if (filterScaleOk(m[k])) {
      const double sc = powerOfTwoAbove(m[k]);
      double scaleDegree = sc;  // sc^Degree, exactly (a power of two)
      for (int d = 1; d < Degree; ++d) scaleDegree *= sc;
      const double bound = eps * scaleDegree;
      if (v[k] > bound) {
        bits |= 1u << k;
        continue;
      }
      if (v[k] < -bound) continue;
    }
    if (exact(k)) bits |= 1u << k;
  }
  return bits;
}

/// The rows of a lanes table as vectors (filled as plain doubles: element writes into vectors
/// made GCC warn of uninitialized lanes once these were always inlined).
template <std::size_t N>
[[gnu::always_inline]] inline std::array<Double4, N> lanesOf(const double (&a)[N][4]) {
  std::array<Double4, N> d;
  std::memcpy(d.data(), a, sizeof(a));
  return d;
}

/// insideDiametralBall(p[k], q[k], t[k]) for the first `lanes` k as bits, the filtered values
/// in one vector evaluation.
[[gnu::always_inline]] inline unsigned insideDiametralBalls(const Vec3* const p[4], const Vec3* const q[4], const Vec3* const t[4],
                                     int lanes = 4) {
  double a[6][4] = {}, m[4] = {};  // pt, qt (x, y, z) per lane
  for (int k = 0; k < lanes; ++k) {
    const double in[6] = {p[k]->x - t[k]->x, p[k]->y - t[k]->y, p[k]->z - t[k]->z,
                          q[k]->x - t[k]->x, q[k]->y - t[k]->y, q[k]->z - t[k]->z};
    for (int j = 0; j < 6; ++j) a[j][k] = in[j], m[k] = std::max(m[k], std::abs(in[j]));
  }
  const auto d = lanesOf(a);
  const Double4 v = diametralBallValue(d[0], d[1], d[2], d[3], d[4], d[5]);
  return filteredPositiveLanes<2>(v, m, DiametralEpsilon::get().ball, lanes, [&](int k) {
    return Kernel().side_of_bounded_sphere_3_object()(toPoint(*p[k]), toPoint(*q[k]), toPoint(*t[k])) ==
           CGAL::ON_BOUNDED_SIDE;
  });
}

/// t strictly inside the ball with diameter pq (side_of_bounded_sphere(p, q, t) ==
/// ON_BOUNDED_SIDE), exactly.
inline bool insideDiametralBall(const Vec3& p, const Vec3& q, const Vec3& t) {
  const Vec3* const pp[4] = {&p}, *const qq[4] = {&q}, *const tt[4] = {&t};
  return insideDiametralBalls(pp, qq, tt, 1) & 1;
}

/// insideDiametralSphere(p[k], q[k], s[k], t[k]) for the first `lanes` k as bits, the filtered
/// values in one vector evaluation.
[[gnu::always_inline]] inline unsigned insideDiametralSpheres(const Vec3* const p[4], const Vec3* const q[4], const Vec3* const s[4],
                                       const Vec3* const t[4], int lanes = 4) {
  double a[9][4] = {}, m[4] = {};  // ps, qs, ts (x, y, z) per lane
  for (int k = 0; k < lanes; ++k) {
    const double in[9] = {p[k]->x - s[k]->x, p[k]->y - s[k]->y, p[k]->z - s[k]->z,
                          q[k]->x - s[k]->x, q[k]->y - s[k]->y, q[k]->z - s[k]->z,
                          t[k]->x - s[k]->x, t[k]->y - s[k]->y, t[k]->z - s[k]->z};
    for (int j = 0; j < 9; ++j) a[j][k] = in[j], m[k] = std::max(m[k], std::abs(in[j]));
  }
  const auto d = lanesOf(a);
  const Double4 v = diametralSphereValue(d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7], d[8]);
  return filteredPositiveLanes<10>(v, m, DiametralEpsilon::get().sphere, lanes, [&](int k) {
    return Kernel().side_of_bounded_sphere_3_object()(toPoint(*p[k]), toPoint(*q[k]), toPoint(*s[k]),
                                                      toPoint(*t[k])) == CGAL::ON_BOUNDED_SIDE;
  });
}

/// t strictly inside the sphere whose equator is the circumcircle of p, q, s
/// (side_of_bounded_sphere(p, q, s, t) == ON_BOUNDED_SIDE), exactly.
inline bool insideDiametralSphere(const Vec3& p, const Vec3& q, const Vec3& s, const Vec3& t) {
  const Vec3* const pp[4] = {&p}, *const qq[4] = {&q}, *const ss[4] = {&s}, *const tt[4] = {&t};
  return insideDiametralSpheres(pp, qq, ss, tt, 1) & 1;
}

}  // namespace isocurate::detail
