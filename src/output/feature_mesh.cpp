// Colored meshes of features and curation (paper §4 colors).
#include <unordered_map>

#include "output/output.hpp"

namespace isocurate {
namespace {

/// Builds a mesh over a subset of the triangulation's points, adding vertices on first use.
class MeshBuilder {
 public:
  explicit MeshBuilder(const Tetrahedralization& t) : t_(t) {}
  void add(const std::array<int, 3>& pointIds) {
    std::array<int, 3> tri;
    for (int j = 0; j < 3; ++j) {
      auto [it, fresh] = index_.emplace(pointIds[j], int(mesh_.vertices.size()));
      if (fresh) mesh_.vertices.push_back(t_.points[pointIds[j]]);
      tri[j] = it->second;
    }
    mesh_.triangles.push_back(tri);
  }
  Mesh take() { return std::move(mesh_); }

 private:
  const Tetrahedralization& t_;
  std::unordered_map<int, int> index_;
  Mesh mesh_;
};

std::array<int, 3> facetPoints(const Tetrahedralization& t, int c, int i) {
  return {t.cells[c][kOutwardFacet[i][0]], t.cells[c][kOutwardFacet[i][1]], t.cells[c][kOutwardFacet[i][2]]};
}

Rgb wallColor(FeatureType t) {
  return t == FeatureType::Tunnel ? colors::kTunnelWall : t == FeatureType::Pocket ? colors::kPocketWall : colors::kVoidWall;
}
Rgb mouthColor(FeatureType t) { return t == FeatureType::Tunnel ? colors::kTunnelMouth : colors::kPocketMouth; }

}  // namespace

LabelledSurface labelledSurface(const RestrictedDelaunay& rd, const FeatureSet& fs) {
  LabelledSurface out;
  out.feature.assign(rd.facets.size(), -1);
  out.mouth.assign(rd.facets.size(), -1);
  for (std::size_t k = 0; k < fs.features.size(); ++k)
    for (int w : fs.features[k].wall) out.feature[w] = int(k);
  MeshBuilder b(rd.del);
  for (const RestrictedFacet& f : rd.facets) b.add(facetPoints(rd.del, f.cell, f.facet));
  for (std::size_t k = 0; k < fs.features.size(); ++k) {
    const Feature& f = fs.features[k];
    if (f.noise) continue;
    for (std::size_t m = 0; m < f.mouths.size(); ++m)
      for (const auto& [c, i] : f.mouths[m].triangles) {
        b.add(facetPoints(rd.del, c, i));
        out.feature.push_back(int(k));
        out.mouth.push_back(int(m));
      }
  }
  out.mesh = b.take();
  return out;
}

Rgb labelledColor(const LabelledSurface& ls, const FeatureSet& fs, std::size_t t) {
  if (ls.feature[t] < 0) return colors::kRest;
  const Feature& f = fs.features[ls.feature[t]];
  if (f.noise) return colors::kRest;
  return ls.mouth[t] >= 0 ? mouthColor(f.type) : wallColor(f.type);
}

ColoredMesh featureMesh(const RestrictedDelaunay& rd, const FeatureSet& fs) {
  LabelledSurface ls = labelledSurface(rd, fs);
  ColoredMesh out;
  for (std::size_t t = 0; t < ls.mesh.triangles.size(); ++t) {
    const Feature* f = ls.feature[t] >= 0 ? &fs.features[ls.feature[t]] : nullptr;
    out.attributes.faceColors.push_back(labelledColor(ls, fs, t));
    out.attributes.faceLabels.push_back(!f || f->noise ? 0 : ls.mouth[t] >= 0 ? -f->id : f->id);
  }
  out.mesh = std::move(ls.mesh);
  return out;
}

ColoredMesh curatedMesh(const Curation& cu) {
  MeshBuilder b(cu.curated.del);
  ColoredMesh out;
  for (std::size_t w = 0; w < cu.curated.facets.size(); ++w) {
    b.add(facetPoints(cu.curated.del, cu.curated.facets[w].cell, cu.curated.facets[w].facet));
    out.attributes.faceColors.push_back(cu.filledPatch[w] ? colors::kFilled : colors::kRest);
    out.attributes.faceLabels.push_back(cu.filledPatch[w] ? 1 : 0);
  }
  out.mesh = b.take();
  return out;
}

}  // namespace isocurate
