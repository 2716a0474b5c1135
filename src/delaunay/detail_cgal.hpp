#pragma once
// CGAL types of the delaunay stage (internal). Epick: exact predicates, inexact constructions.
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include "common/geometry.hpp"
#include "delaunay/delaunay.hpp"

namespace isocurate::detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<int, Kernel>;
/// A cell's index in the last export, −1 for a cell created since. CGAL leaves an int info
/// uninitialized (and reuses freed cells' memory), so the default is set here: it is what lets
/// a refinement round tell surviving cells, whose labels stand, from the new ones.
struct CellIndex {
  int index = -1;
};
using CellBase =
    CGAL::Triangulation_cell_base_with_info_3<CellIndex, Kernel, CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using Tds = CGAL::Triangulation_data_structure_3<VertexBase, CellBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;

/// Inserts points[firstIndex..] (spatially sorted by CGAL's range insertion); info = index.
void insertPoints(Delaunay& dt, const std::vector<Vec3>& points, int firstIndex);
/// The triangulation as arrays; sets every cell's info to its index. With `previous`, also
/// returns for every cell its index in the last export (−1: created since). With `last`, that
/// export: a surviving cell keeps its vertices, and its neighbours where they survived too, so
/// those rows are translated from `last` instead of read from CGAL's cells; `kept` then gets
/// per cell bit i set when neighbour i is a cell of `last` that was its neighbour i there.
Tetrahedralization exportTriangulation(Delaunay& dt, const std::vector<Vec3>& points,
                                       std::vector<int>* previous = nullptr,
                                       const Tetrahedralization* last = nullptr,
                                       std::vector<std::uint8_t>* kept = nullptr);

inline Point toPoint(const Vec3& v) { return Point(v.x, v.y, v.z); }
inline Vec3 toVec(const Point& p) { return Vec3{p.x(), p.y(), p.z()}; }

}  // namespace isocurate::detail
