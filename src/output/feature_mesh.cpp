// Colored meshes of features and curation (paper §4 colors).
#include <unordered_map>

#include "output/output.hpp"

namespace isocurate {
namespace {

/// Builds a mesh over a subset of the triangulation's points, adding vertices on first use.
class MeshBuilder {
 public:
  explicit MeshBuilder(const Tetrahedralization& t) : t_(t) {}
  void add(const std::array<int, 3>& pointIds, Rgb color, int label) {
    std::array<int, 3> tri;
    for (int j = 0; j < 3; ++j) {
      auto [it, fresh] = index_.emplace(pointIds[j], int(out_.mesh.vertices.size()));
      if (fresh) out_.mesh.vertices.push_back(t_.points[pointIds[j]]);
      tri[j] = it->second;
    }
    out_.mesh.triangles.push_back(tri);
    out_.attributes.faceColors.push_back(color);
    out_.attributes.faceLabels.push_back(label);
  }
  ColoredMesh take() { return std::move(out_); }

 private:
  const Tetrahedralization& t_;
  std::unordered_map<int, int> index_;
  ColoredMesh out_;
};

std::array<int, 3> facetPoints(const Tetrahedralization& t, int c, int i) {
  return {t.cells[c][kOutwardFacet[i][0]], t.cells[c][kOutwardFacet[i][1]], t.cells[c][kOutwardFacet[i][2]]};
}

}  // namespace

ColoredMesh featureMesh(const RestrictedDelaunay& rd, const FeatureSet& fs) {
  std::vector<Rgb> color(rd.facets.size(), colors::kRest);
  std::vector<int> label(rd.facets.size(), 0);
  for (const Feature& f : fs.features) {
    if (f.noise) continue;
    const Rgb wall = f.type == FeatureType::Tunnel ? colors::kTunnelWall
                     : f.type == FeatureType::Pocket ? colors::kPocketWall
                                                     : colors::kVoidWall;
    for (int w : f.wall) color[w] = wall, label[w] = f.id;
  }
  MeshBuilder b(rd.del);
  for (std::size_t w = 0; w < rd.facets.size(); ++w)
    b.add(facetPoints(rd.del, rd.facets[w].cell, rd.facets[w].facet), color[w], label[w]);
  for (const Feature& f : fs.features) {
    if (f.noise) continue;
    const Rgb mouth = f.type == FeatureType::Tunnel ? colors::kTunnelMouth : colors::kPocketMouth;
    for (const Mouth& m : f.mouths)
      for (const auto& [c, i] : m.triangles) b.add(facetPoints(rd.del, c, i), mouth, -f.id);
  }
  return b.take();
}

ColoredMesh curatedMesh(const Curation& cu) {
  MeshBuilder b(cu.curated.del);
  for (std::size_t w = 0; w < cu.curated.facets.size(); ++w)
    b.add(facetPoints(cu.curated.del, cu.curated.facets[w].cell, cu.curated.facets[w].facet),
          cu.filledPatch[w] ? colors::kFilled : colors::kRest, cu.filledPatch[w] ? 1 : 0);
  return b.take();
}

}  // namespace isocurate
