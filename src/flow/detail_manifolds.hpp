#pragma once
// Internal pieces of the flow stage: stable-manifold patches with blue edges, index-1 saddles.
#include "flow/flow.hpp"

namespace isocurate {

/// Fills fc.patches, saddles' patch indices and fc.graph.blue (DESIGN.md §6).
void computePatches(const RestrictedDelaunay& rd, FlowComplex& fc);

/// Gabriel edges of Del(P), classified by the labels of the cells around them.
std::vector<IndexOneSaddle> findIndexOneSaddles(const RestrictedDelaunay& rd);

}  // namespace isocurate
