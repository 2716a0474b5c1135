// Lining atoms and residues, and the HOLE-style bottleneck against atoms, for molecular input.
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "features/detail_features.hpp"
#include "features/features.hpp"

namespace isocurate {
namespace {

/// Atoms bucketed on a cubic grid of side `cell` for nearest-sphere queries.
class AtomGrid {
 public:
  AtomGrid(const Model& m, double cell) : model_(m), cell_(cell) {
    for (int a = 0; a < int(m.atoms.size()); ++a) buckets_[key(m.atoms[a].position)].push_back(a);
    for (const Atom& a : m.atoms) maxRadius_ = std::max(maxRadius_, a.radius);
  }
  /// Atom whose sphere surface is nearest p (searching outwards ring by ring), and the distance
  /// from p to that surface (negative inside the sphere).
  std::pair<int, double> nearest(Vec3 p) const {
    int best = -1;
    double bestD = std::numeric_limits<double>::infinity();
    const auto k = key(p);
    for (int r = 0; r < 64; ++r) {
      for (int dz = -r; dz <= r; ++dz)
        for (int dy = -r; dy <= r; ++dy)
          for (int dx = -r; dx <= r; ++dx) {
            if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;
            auto it = buckets_.find({k[0] + dx, k[1] + dy, k[2] + dz});
            if (it == buckets_.end()) continue;
            for (int a : it->second) {
              const double d = distance(p, model_.atoms[a].position) - model_.atoms[a].radius;
              if (d < bestD) bestD = d, best = a;
            }
          }
      // Atoms in rings beyond r are at least r·cell − maxRadius away from their surfaces.
      if (best >= 0 && bestD <= r * cell_ - maxRadius_) break;
    }
    return {best, bestD};
  }

 private:
  struct KeyHash {
    std::size_t operator()(const std::array<long, 3>& k) const {
      return std::size_t(k[0] * 73856093L) ^ std::size_t(k[1] * 19349663L) ^ std::size_t(k[2] * 83492791L);
    }
  };
  std::array<long, 3> key(Vec3 p) const {
    return {long(std::floor(p.x / cell_)), long(std::floor(p.y / cell_)), long(std::floor(p.z / cell_))};
  }
  const Model& model_;
  double cell_;
  double maxRadius_ = 0;
  std::unordered_map<std::array<long, 3>, std::vector<int>, KeyHash> buckets_;
};

constexpr double kRecentreRadius = 1.5;  // Å

/// HOLE's step: the point of the plane through p normal to `dir`, within kRecentreRadius, with
/// the largest clearance (distance to the nearest sphere), by a grid search in 0.25 Å steps,
/// then halving steps around the best point.
double recentredClearance(const AtomGrid& grid, Vec3 p, Vec3 dir) {
  const Vec3 u = normalized(std::abs(dir.x) < 0.9 ? cross(dir, Vec3{1, 0, 0}) : cross(dir, Vec3{0, 1, 0}));
  const Vec3 w = cross(dir, u);
  Vec3 best = p;
  double bestC = grid.nearest(p).second;
  for (int a = -6; a <= 6; ++a)
    for (int b = -6; b <= 6; ++b) {
      const Vec3 q = p + u * (0.25 * a) + w * (0.25 * b);
      if (distance(q, p) > kRecentreRadius) continue;
      const double c = grid.nearest(q).second;
      if (c > bestC) bestC = c, best = q;
    }
  // Stay within the search disc: at a channel's ends the clearance grows without bound away
  // from the molecule, and the profile point must not wander off its path.
  for (double step = 0.125; step > 0.01; step *= 0.5)
    for (bool moved = true; moved;) {
      moved = false;
      for (const Vec3 d : {u, -u, w, -w}) {
        const Vec3 q = best + d * step;
        if (distance(q, p) > kRecentreRadius) continue;
        const double c = grid.nearest(q).second;
        if (c > bestC) bestC = c, best = q, moved = true;
      }
    }
  return bestC;
}

}  // namespace

std::vector<MolecularAnnotation> annotateFeatures(const RestrictedDelaunay& rd, const FeatureSet& fs,
                                                  const Model& model) {
  std::vector<MolecularAnnotation> out(fs.features.size());
  if (model.atoms.empty()) return out;
  const AtomGrid grid(model, 2.5);
  for (std::size_t k = 0; k < fs.features.size(); ++k) {
    const Feature& f = fs.features[k];
    MolecularAnnotation& an = out[k];
    for (int w : f.wall)
      for (int v : detail::facetVertices(rd.del, rd.facets[w].cell, rd.facets[w].facet))
        if (const int a = grid.nearest(rd.del.points[v]).first; a >= 0) an.atoms.push_back(a);
    std::sort(an.atoms.begin(), an.atoms.end());
    an.atoms.erase(std::unique(an.atoms.begin(), an.atoms.end()), an.atoms.end());
    for (int a : an.atoms) {
      const Atom& at = model.atoms[a];
      if (an.residues.empty() || an.residues.back().chain != at.chain || an.residues.back().resSeq != at.resSeq ||
          an.residues.back().insertionCode != at.insertionCode)
        an.residues.push_back({at.chain, at.resName, at.resSeq, at.insertionCode, 0});
      ++an.residues.back().atoms;
    }
    if (f.type != FeatureType::Tunnel || f.noise || f.profile.size() < 2) continue;  // significant tunnels
    an.vdwBottleneckRadius = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < f.profile.size(); ++i) {
      const Vec3 a = f.profile[i == 0 ? 0 : i - 1].position, b = f.profile[std::min(i + 1, f.profile.size() - 1)].position;
      const double c = recentredClearance(grid, f.profile[i].position, normalized(b - a));
      an.vdwProfile.push_back(c);
      an.vdwBottleneckRadius = std::min(an.vdwBottleneckRadius, c);
    }
  }
  return out;
}

}  // namespace isocurate
