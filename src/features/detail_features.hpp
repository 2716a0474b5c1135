#pragma once
// Internal steps of the features stage.
#include <map>
#include <numeric>

#include "common/uninitialized.hpp"
#include "common/union_find.hpp"
#include "features/features.hpp"

namespace isocurate::detail {

/// Lookup from a triangle of Del(P), given as (cell, facet) from either side, to a saddle.
class SaddleIndex {
 public:
  SaddleIndex(const Tetrahedralization& t, const FlowComplex& fc);
  int find(int cell, int facet) const;  // -1 when the triangle is not a saddle

 private:
  UninitializedVector<int> byFacet_;  // 4 × cell + facet -> saddle or -1
};

/// Vertices of facet i of cell c, outward from c.
inline std::array<int, 3> facetVertices(const Tetrahedralization& t, int c, int i) {
  return {t.cells[c][kOutwardFacet[i][0]], t.cells[c][kOutwardFacet[i][1]], t.cells[c][kOutwardFacet[i][2]]};
}
/// Vector area 0.5 (b−a)×(c−a) of facet i of cell c, outward from c.
inline Vec3 facetVectorArea(const Tetrahedralization& t, int c, int i) {
  const auto v = facetVertices(t, c, i);
  return 0.5 * cross(t.points[v[1]] - t.points[v[0]], t.points[v[2]] - t.points[v[0]]);
}
double cellVolume(const Tetrahedralization& t, int c);
double circumradius(const Tetrahedralization& t, int c);  // infinite for infinite cells

/// Geometric attributes of one feature whose cells, wall and mouths are set (paper §3.4).
/// regionIndex[c]: the position of cell c in its feature's cells, -1 for cells of no feature.
void measureFeature(const RestrictedDelaunay& rd, const FlowComplex& fc, const SaddleIndex& saddles,
                    const std::vector<int>& regionIndex, Feature& f);

/// Importance of every feature, ranking, ids, and noise marks.
void rankFeatures(FeatureSet& set, const FeatureOptions& opt);

}  // namespace isocurate::detail
