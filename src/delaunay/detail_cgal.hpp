#pragma once
// CGAL types of the delaunay stage (internal), on the kernel of common/cgal_kernel.hpp.
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include "common/cgal_kernel.hpp"
#include "delaunay/delaunay.hpp"

namespace isocurate::detail {

using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<int, Kernel>;
/// A cell's slot (see SlotChanges), −1 for a cell created since. CGAL leaves an int info
/// uninitialized (and reuses freed cells' memory), so the default is set here: it is what lets
/// a refinement round tell surviving cells, whose rows and labels stand, from the new ones.
struct CellIndex {
  int index = -1;
};
using CellBase =
    CGAL::Triangulation_cell_base_with_info_3<CellIndex, Kernel, CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using Tds = CGAL::Triangulation_data_structure_3<VertexBase, CellBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;

/// Inserts points[firstIndex..] as CGAL's range insertion does (spatially sorted, each point
/// located from the last vertex; info = index). With `inserted`, appends each point's vertex and
/// whether it is new (false: the point duplicated a vertex, which took the new index).
struct InsertedVertex {
  Delaunay::Vertex_handle vertex;
  bool isNew;
  int previous;  // a duplicate's vertex: its index before (−1 when new)
};
void insertPoints(Delaunay& dt, const std::vector<Vec3>& points, int firstIndex,
                  std::vector<InsertedVertex>* inserted = nullptr);
/// Whether p is already a vertex of dt (exactly).
bool isVertexAt(const Delaunay& dt, const Vec3& p);
/// The triangulation as arrays, cells in CGAL's order; sets every cell's info to its index.
Tetrahedralization exportTriangulation(Delaunay& dt, const std::vector<Vec3>& points);

/// Del(P) numbered by the slots of CGAL's cell container during refinement: slot order is the
/// container's iteration order, so rows in slot order with the free slots left out are
/// exportTriangulation's, and a cell keeps its slot while it lives. An insertion batch then
/// only rewrites the rows of the cells it created (the stars of the inserted vertices) and of
/// the survivors across their facets; every cell's info is its slot.
struct SlotChanges {
  UninitializedVector<std::uint8_t> alive;  // per slot: holds a cell
  UninitializedVector<int> created;         // slots whose rows were written (cells new to the rows)
  std::vector<int> freed;                   // slots whose cells were destroyed (some reused: created)
  std::vector<std::pair<int, int>> rewired; // (slot, i): a surviving cell whose neighbour i is new
  /// Not a change record: updateSlots' per-slot scratch, clear between calls, kept here because
  /// fresh memory every round would cost its page faults again.
  std::vector<std::uint8_t> seen;
};
/// All rows; `created` lists every cell. t.points is set by the caller.
void buildSlots(Delaunay& dt, Tetrahedralization& t, SlotChanges& changes);
/// The rows after insertPoints(…, &inserted): free slots are rows of kInfinite vertices and −1
/// neighbours.
void updateSlots(Delaunay& dt, const std::vector<InsertedVertex>& inserted, Tetrahedralization& t,
                 SlotChanges& changes);
/// rd.del, rd.inside and rd.facets from slots to exportTriangulation's numbering (facets keep
/// their order, so Σ_P is unchanged).
void compactSlots(RestrictedDelaunay& rd, const SlotChanges& changes);

/// resize(n, fill) with the headroom of a growth past the capacity capped at 1/8 (resize alone
/// may double it): refinement adds a few percent of cells and points per round, so one
/// reallocation still covers several rounds while every per-slot array holds at most 1/8 spare.
template <class Vector>
void growTo(Vector& v, std::size_t n, const typename Vector::value_type& fill) {
  if (n > v.capacity()) v.reserve(n + n / 8);
  v.resize(n, fill);
}

}  // namespace isocurate::detail
