#pragma once
// Internal to the topology stage (and its benchmark): the building blocks of the contour tree.
#include <cstdint>
#include <memory>
#include <vector>

#include "topology/detail_grid.hpp"

namespace isocurate::detail {

template <class T>
using Buffer = std::unique_ptr<T[]>;  // uninitialized per-vertex arrays (no zeroing pass)

/// The simulation-of-simplicity order of the padded grid's vertices: padding first (by index),
/// then the data by (value, index). order[r] = vertex of rank r; rank[order[r]] = r.
struct VertexOrder {
  Buffer<std::uint32_t> order, rank;
  std::size_t numPad = 0;
};
VertexOrder sortVertices(const PaddedGrid& grid);

/// Join tree by a sweep from the top: for each vertex, the union-find roots of its upper
/// neighbours are the lowest vertices of the superlevel components it joins (a component's
/// root is always its most recent vertex). parent[v] = the vertex below v in the augmented join
/// tree (kNone for the global minimum); upDegree[v] = number of components joined at v.
/// linkEuler (optional) receives χ of each vertex's upper link (its 14-bit upper-neighbour mask
/// is known here at no extra cost). `uf` is scratch.
void joinSweep(const PaddedGrid& grid, const VertexOrder& order, std::uint32_t* uf,
               std::uint32_t* parent, std::uint8_t* upDegree, std::int8_t* linkEuler);

/// Split tree by the mirror sweep from the bottom: parent[v] = the vertex above v in the
/// augmented split tree (kNone for the global maximum), downDegree[v] = components merged.
void splitSweep(const PaddedGrid& grid, const VertexOrder& order, std::uint32_t* uf,
                std::uint32_t* parent, std::uint8_t* downDegree);

}  // namespace isocurate::detail
