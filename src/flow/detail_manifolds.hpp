#pragma once
// Internal pieces of the flow stage: stable-manifold patches with blue edges, index-1 saddles.
#include "flow/flow.hpp"

namespace isocurate {

/// The six edges of a cell as vertex positions, and for each the two positions off it (the
/// facets opposite those hold the edge).
constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
constexpr int kOffEdge[6][2] = {{2, 3}, {1, 3}, {1, 2}, {0, 3}, {0, 2}, {0, 1}};

/// Fills fc.patches (patch s for saddle s) and fc.graph.blue (DESIGN.md §6).
void computePatches(const RestrictedDelaunay& rd, FlowComplex& fc);

/// What the saddle searches need from cell c's own geometry, computed in computeFlow's pass over
/// the cells: bits 0-5 the Gabriel bit of each edge (kEdges order: both vertices
/// of the cell off the edge lie outside its diametral ball), bit kInsideBit the cell's label,
/// bits kFacetCentreShift + i (finite cells) facet i contains its circumcenter (no obtuse angle).
constexpr int kInsideBit = 6, kFacetCentreShift = 8;
std::uint16_t cellSaddleBits(const Tetrahedralization& t, int c, bool inside);

/// Gabriel edges of Del(P), classified by the labels of the cells around them; `state` holds
/// cellSaddleBits of every cell.
std::vector<IndexOneSaddle> findIndexOneSaddles(const RestrictedDelaunay& rd, std::vector<std::uint16_t> state);

}  // namespace isocurate
