// Seeds (van Kreveld, van Oostrum, Bajaj, Pascucci & Schikore 1997): for an arc of the contour
// tree and an isovalue it crosses, one grid edge cut by that arc's contour, from which the one
// contour can be traced or picked out of an extracted surface.
//
// Why a monotone walk works: a regular vertex u of arc a maps into the interior of a; the image
// of a path descending from u can only move down along a (no node lies between u and a's lower
// end), so the first edge of the path crossing the level is cut by a's contour. The same holds
// ascending from a regular vertex below the level, and from a node whose only arc in the walk's
// direction is a.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "topology/detail_grid.hpp"
#include "topology/topology.hpp"

namespace isocurate {
namespace {

using detail::PaddedGrid;

struct Key {  // simulation of simplicity: (value, padded index)
  double value;
  std::size_t index;
  bool operator<(const Key& o) const { return value != o.value ? value < o.value : index < o.index; }
};

struct Walker {
  const PaddedGrid& g;
  Key key(int i, int j, int k) const { return {g.value(i, j, k), g.index(i, j, k)}; }

  // Steepest monotone walk from padded (i, j, k) until an edge crosses iso ({f >= iso} inside).
  // Returns {above, below} in padded coordinates.
  std::pair<std::array<int, 3>, std::array<int, 3>> walk(std::array<int, 3> x, bool down,
                                                         double iso) const {
    for (;;) {
      const Key kx = key(x[0], x[1], x[2]);
      std::array<int, 3> best = x;
      Key kb = kx;
      for (const auto& d : kFreudenthalNeighbours) {
        const std::array<int, 3> y{x[0] + d[0], x[1] + d[1], x[2] + d[2]};
        if (y[0] < 0 || y[1] < 0 || y[2] < 0 || y[0] >= g.nx || y[1] >= g.ny || y[2] >= g.nz)
          continue;
        const Key ky = key(y[0], y[1], y[2]);
        if (down ? ky < kb : kb < ky) kb = ky, best = y;
      }
      if (best == x) throw std::logic_error("arc seed: monotone walk stuck at an extremum");
      const bool xIn = kx.value >= iso, yIn = kb.value >= iso;
      if (xIn != yIn) return xIn ? std::pair{x, best} : std::pair{best, x};
      x = best;
    }
  }
};

}  // namespace

std::vector<ArcSeed> arcSeeds(const Volume& volume, const ContourTree& tree,
                              std::span<const int> arcs, double iso) {
  if (tree.dims != volume.dims || tree.vertexLabel.size() != volume.size())
    throw std::invalid_argument(
        "arc seed: the contour tree does not belong to this volume or has no vertex labels");
  const int A = int(tree.arcs.size());
  std::vector<int> slot(A, -1);
  for (std::size_t q = 0; q < arcs.size(); ++q) {
    const int a = arcs[q];
    if (a < 0 || a >= A)
      throw std::invalid_argument("arc seed: no arc " + std::to_string(a) + " (the tree has " +
                                  std::to_string(A) + ")");
    if (!tree.crosses(a, iso))
      throw std::invalid_argument("arc seed: arc " + std::to_string(a) +
                                  " does not cross isovalue " + std::to_string(iso));
    slot[a] = int(q);
  }
  const PaddedGrid g(volume, float(tree.nodes[tree.outside].value));
  // For each wanted arc: its lowest regular vertex at or above iso, its highest one below.
  constexpr std::int64_t kNoVertex = -1;
  std::vector<std::int64_t> above(arcs.size(), kNoVertex), below(arcs.size(), kNoVertex);
  auto lessSoS = [&](std::int64_t a, std::int64_t b) {
    const float fa = volume.values[a], fb = volume.values[b];
    return fa != fb ? fa < fb : a < b;
  };
  for (std::size_t q = 0; q < volume.size(); ++q) {
    const std::uint32_t l = tree.vertexLabel[q];
    if (l & ContourTree::kNodeLabel) continue;
    const int s = slot[l];
    if (s < 0) continue;
    const std::int64_t v = std::int64_t(q);
    if (double(volume.values[q]) >= iso) {
      if (above[s] == kNoVertex || lessSoS(v, above[s])) above[s] = v;
    } else if (below[s] == kNoVertex || lessSoS(below[s], v)) {
      below[s] = v;
    }
  }
  auto padded = [&](std::int64_t volumeIndex) {
    const int nx = volume.dims[0], ny = volume.dims[1];
    const int i = int(volumeIndex % nx), j = int(volumeIndex / nx % ny),
              k = int(volumeIndex / (std::int64_t(nx) * ny));
    return std::array<int, 3>{i + 1, j + 1, k + 1};
  };
  double level = effectiveIsovalue(volume, iso);
  if (level < tree.minValue) level = 0.5 * (tree.minValue + g.padValue);  // the padding is below
  const Walker walker{g};
  std::vector<ArcSeed> out(arcs.size());
  for (std::size_t q = 0; q < arcs.size(); ++q) {
    const ContourTreeArc& arc = tree.arcs[arcs[q]];
    std::pair<std::array<int, 3>, std::array<int, 3>> edge;
    if (above[q] != kNoVertex) {
      edge = walker.walk(padded(above[q]), true, iso);
    } else if (tree.nodes[arc.upper].downDegree == 1) {
      edge = walker.walk(padded(tree.nodes[arc.upper].vertex), true, iso);
    } else if (below[q] != kNoVertex) {
      edge = walker.walk(padded(below[q]), false, iso);
    } else if (arc.lower == tree.outside) {
      edge = walker.walk({0, 0, 0}, false, iso);  // Outside's only arc leads up into the data
    } else if (tree.nodes[arc.lower].upDegree == 1) {
      edge = walker.walk(padded(tree.nodes[arc.lower].vertex), false, iso);
    } else {
      throw std::invalid_argument("arc seed: arc " + std::to_string(arcs[q]) +
                                  " has no interior sample and both its nodes branch; no walk "
                                  "from a vertex is known to reach its contour");
    }
    ArcSeed& seed = out[q];
    const auto [hi, lo] = edge;
    for (int a = 0; a < 3; ++a) {
      seed.above[a] = hi[a] - 1;
      seed.below[a] = lo[a] - 1;
    }
    // Measured from the edge's lower-index end, as marching tetrahedra does.
    const bool hiFirst = g.index(hi[0], hi[1], hi[2]) < g.index(lo[0], lo[1], lo[2]);
    const auto& a0 = hiFirst ? hi : lo;
    const auto& a1 = hiFirst ? lo : hi;
    const double f0 = g.value(a0[0], a0[1], a0[2]), f1 = g.value(a1[0], a1[1], a1[2]);
    const double t = (level - f0) / (f1 - f0);
    const Vec3 p0 = g.position(a0[0], a0[1], a0[2]), p1 = g.position(a1[0], a1[1], a1[2]);
    seed.point = p0 + (p1 - p0) * t;
  }
  return out;
}

ArcSeed arcSeed(const Volume& volume, const ContourTree& tree, int arc, double iso) {
  const int one[1] = {arc};
  return arcSeeds(volume, tree, one, iso).front();
}

}  // namespace isocurate
