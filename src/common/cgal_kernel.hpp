#pragma once
// The CGAL kernel every geometric decision goes through (Epick: exact predicates, inexact
// constructions; DESIGN.md §5), and the conversions between its points and Vec3. Shared by the
// delaunay stage, which builds Del(P) with it, and the flow stage, whose filtered predicates
// fall back to it: neither reaches into the other's internals for it.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "common/geometry.hpp"

namespace isocurate::detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

inline Point toPoint(const Vec3& v) { return Point(v.x, v.y, v.z); }
inline Vec3 toVec(const Point& p) { return Vec3{p.x(), p.y(), p.z()}; }

}  // namespace isocurate::detail
