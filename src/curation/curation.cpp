// Filling features (paper §3.4): "we remove the topological noise by marking the outside
// tetrahedra as inside and updating the surface triangles".
#include "curation/curation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isocurate {
namespace {

std::vector<std::uint8_t> filledCells(const RestrictedDelaunay& rd, const FeatureSet& fs, const std::vector<int>& ids) {
  std::vector<std::uint8_t> filled(rd.inside.size(), 0);
  for (const Feature& f : fs.features)
    if (std::find(ids.begin(), ids.end(), f.id) != ids.end())
      for (int c : f.cells) filled[c] = 1;
  return filled;
}

/// Raises the samples inside tetrahedron (a, b, c, d) to at least `value`.
void raiseInsideTetrahedron(Volume& v, const Interpolant& grid, const std::array<Vec3, 4>& p, float value) {
  std::array<Vec3, 4> g;
  for (int k = 0; k < 4; ++k) g[k] = grid.toGrid(p[k]);
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    double mn = g[0][a], mx = g[0][a];
    for (int k = 1; k < 4; ++k) mn = std::min(mn, g[k][a]), mx = std::max(mx, g[k][a]);
    lo[a] = std::max(0, int(std::ceil(mn)));
    hi[a] = std::min(v.dims[a] - 1, int(std::floor(mx)));
  }
  const Vec3 e1 = g[1] - g[0], e2 = g[2] - g[0], e3 = g[3] - g[0];
  const double det = dot(e1, cross(e2, e3));
  if (std::abs(det) < 1e-300) return;
  const double eps = 1e-9;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const Vec3 q = Vec3{double(i), double(j), double(k)} - g[0];
        // Barycentric coordinates by Cramer's rule; a sample on a face counts as inside.
        const double b1 = dot(q, cross(e2, e3)) / det, b2 = dot(e1, cross(q, e3)) / det,
                     b3 = dot(e1, cross(e2, q)) / det;
        if (b1 >= -eps && b2 >= -eps && b3 >= -eps && b1 + b2 + b3 <= 1 + eps)
          v.at(i, j, k) = std::max(v.at(i, j, k), value);
      }
}

}  // namespace

std::vector<int> noiseFeatureIds(const FeatureSet& features) {
  std::vector<int> ids;
  for (const Feature& f : features.features)
    if (f.noise && f.wallComponents == 1) ids.push_back(f.id);
  return ids;
}

namespace {

/// Filling regions can pinch Σ_P: a filled region touching the solid, or another filled region,
/// only at an edge or a vertex. Each pinch is undone by returning the filled cells around the
/// offending samples to the outside; at worst this converges to the original surface, which is a
/// closed 2-manifold, so the curated surface is one too (DESIGN.md §7 invariant). Filling the
/// outside cells instead was tried and does not converge: it makes new pinches as fast as it
/// closes old ones. Returns the cells returned to the outside.
int undoPinches(RestrictedDelaunay& rd, const RestrictedDelaunay& original, std::vector<std::uint8_t>& filled) {
  const Tetrahedralization& t = rd.del;
  int undone = 0;
  for (int round = 0; round < 64; ++round) {
    const std::vector<int> bad = nonManifoldSamples(rd);
    if (bad.empty()) break;
    std::vector<std::uint8_t> isBad(t.points.size(), 0);
    for (int p : bad) isBad[p] = 1;
    int changed = 0;
    for (int c = 0; c < t.cellCount(); ++c) {
      if (!filled[c]) continue;
      bool touches = false;
      for (int v : t.cells[c]) touches |= v >= 0 && isBad[v] != 0;
      if (!touches) continue;
      filled[c] = 0, rd.inside[c] = original.inside[c], ++changed;
    }
    if (changed == 0) break;
    undone += changed;
    extractRestrictedSurface(rd);
  }
  return undone;
}

}  // namespace

Curation fillFeatures(const RestrictedDelaunay& rd, const FeatureSet& fs, const std::vector<int>& ids) {
  Curation cu;
  cu.curated = rd;
  cu.filledIds = ids;
  std::vector<std::uint8_t> filled = filledCells(rd, fs, ids);
  for (std::size_t c = 0; c < filled.size(); ++c)
    if (filled[c]) cu.curated.inside[c] = 1, ++cu.filledCells;
  extractRestrictedSurface(cu.curated);
  if (!ids.empty()) cu.repairCells = undoPinches(cu.curated, rd, filled);
  cu.filledPatch.assign(cu.curated.facets.size(), 0);
  for (std::size_t t = 0; t < cu.curated.facets.size(); ++t) cu.filledPatch[t] = filled[cu.curated.facets[t].cell];
  cu.filled = std::move(filled);
  return cu;
}

Volume curateMap(const Volume& volume, double iso, const Curation& cu, double raise) {
  Volume out = volume;
  // Marching tetrahedra's combinatorics depend only on the sides of the samples, so any raise
  // above iso gives the curated topology. Its size sets the geometry: raised a hair above iso,
  // the level set hugs every raised sample and the next sampling of it is made of near-flat
  // cells (infinite circumradii, fake features); half the map's typical step across the surface
  // puts it a fraction of a voxel out, like the rest of the surface.
  if (raise <= 0) raise = 0.5 * medianCrossingJump(volume, iso);
  const ValueStats s = computeStats(volume);
  raise = std::max({raise, 1e-6 * (s.max - s.min), 4.0 * std::numeric_limits<float>::epsilon() * std::abs(iso)});
  if (raise <= 0) raise = 1e-6;
  float value = float(iso + raise);
  if (double(value) < iso) value = std::nextafter(float(iso), INFINITY);
  const Interpolant grid(out);
  const Tetrahedralization& t = cu.curated.del;
  for (int c = 0; c < t.cellCount(); ++c) {
    if (!cu.filled[c] || t.isInfinite(c)) continue;
    const auto& v = t.cells[c];
    raiseInsideTetrahedron(out, grid, {t.points[v[0]], t.points[v[1]], t.points[v[2]], t.points[v[3]]}, value);
  }
  return out;
}

}  // namespace isocurate
