// Topology-guided isovalue selection (paper §1, §2.1: the contour tree guides the first choice of
// isovalue; DESIGN.md §1 step 1). Between consecutive node values the set of contours is fixed,
// so the topology of the level set is constant on each interval (b', b] of the data range cut at
// the node values. One sweep down the nodes gives, per interval, the counts of all contours and
// of the significant ones (those on arcs kept by the simplification), their total genus, and
// the cavities of the simplified tree; constraints select intervals, runs of equal topology are
// merged, and the objective picks one.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "topology/topology.hpp"

namespace isocurate {
namespace {

struct Elementary {
  double lower, upper;  // (lower, upper]
  int components, genus, voids, allComponents, allGenus;
};

bool admissible(const Elementary& e, const SelectionConstraints& c, double pointsMin) {
  if (c.minComponents && e.components < *c.minComponents) return false;
  if (c.maxComponents && e.components > *c.maxComponents) return false;
  if (c.minGenus && e.genus < *c.minGenus) return false;
  if (c.maxGenus && e.genus > *c.maxGenus) return false;
  if (c.minVoids && e.voids < *c.minVoids) return false;
  if (c.maxVoids && e.voids > *c.maxVoids) return false;
  // Every isovalue of the interval must satisfy the range and point constraints; breakpoints at
  // these values make that all-or-nothing per interval.
  if (c.isoMax && e.upper > *c.isoMax) return false;
  if (c.isoMin && e.lower < *c.isoMin) return false;
  if (e.upper > pointsMin) return false;
  return true;
}

}  // namespace

double defaultRecommendedLevel(const Volume& volume) {
  const ValueStats s = computeStats(volume);
  return std::clamp(s.mean + 3.0 * s.rms, s.min, s.max);
}

Selection selectIsovalue(const Volume& volume, const ContourTree& tree,
                         const SimplifiedTree& simplified, const SelectionConstraints& c,
                         SelectionObjective objective, double target) {
  if (tree.dims != volume.dims)
    throw std::invalid_argument("selection: the contour tree does not belong to this volume");
  if (simplified.arcOf.size() != tree.arcs.size())
    throw std::invalid_argument("selection: the simplified tree does not belong to this tree");
  if (!(tree.maxValue > tree.minValue))
    throw std::invalid_argument("selection: the volume is constant (every sample is " +
                                std::to_string(tree.minValue) + "); it has no isosurface to select");
  if (objective == SelectionObjective::ClosestToValue && !std::isfinite(target))
    throw std::invalid_argument("selection: the target isovalue must be finite");

  // Points: inside {f >= iso} iff iso <= f(point).
  double pointsMin = std::numeric_limits<double>::infinity();
  if (!c.containsPoints.empty()) {
    const Volume padded = padVolume(volume, float(tree.nodes[tree.outside].value));
    const Interpolant f(padded);
    for (const Vec3& p : c.containsPoints) {
      const double value = f(p);
      if (!std::isfinite(value) || value < tree.minValue)
        throw std::invalid_argument("selection: the point (" + std::to_string(p.x) + ", " +
                                    std::to_string(p.y) + ", " + std::to_string(p.z) +
                                    ") lies outside the map");
      pointsMin = std::min(pointsMin, value);
    }
  }

  // Breakpoints, descending: node values in the data range, the range's ends, the point and
  // range constraints.
  std::vector<double> breaks{tree.maxValue, tree.minValue};
  for (int q = 0; q < tree.outside; ++q) breaks.push_back(tree.nodes[q].value);
  if (std::isfinite(pointsMin)) breaks.push_back(pointsMin);
  if (c.isoMin) breaks.push_back(std::clamp(*c.isoMin, tree.minValue, tree.maxValue));
  if (c.isoMax) breaks.push_back(std::clamp(*c.isoMax, tree.minValue, tree.maxValue));
  std::sort(breaks.begin(), breaks.end(), std::greater<>());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());

  // Simplified tree: its node ids among the original nodes, for the cavity count.
  std::vector<char> kept(tree.nodes.size(), 0);
  for (int n : simplified.nodes) kept[n] = 1;
  const int sigNodes = int(simplified.nodes.size()), sigArcs = int(simplified.arcs.size());
  std::vector<int> sigUpperAt(tree.nodes.size(), 0), sigLowerAt(tree.nodes.size(), 0);
  for (const auto& a : simplified.arcs) {
    ++sigUpperAt[a.upper];
    ++sigLowerAt[a.lower];
  }

  std::vector<Elementary> cells;
  int node = 0, all = 0, allGenus = 0, sig = 0, sigGenus = 0;
  int sigNodesAbove = 0, sigUpperPassed = 0;
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
    for (; node < tree.outside && tree.nodes[node].value >= breaks[b]; ++node) {
      for (int a : tree.arcsAt(node)) {
        const int g = tree.arcs[a].genus();
        const int s = simplified.arcOf[a] >= 0;
        const int sign = tree.arcs[a].upper == node ? 1 : -1;
        all += sign;
        allGenus += sign * g;
        sig += sign * s;
        sigGenus += sign * s * g;
      }
      if (kept[node]) {
        ++sigNodesAbove;
        sigUpperPassed += sigUpperAt[node];
      }
    }
    Elementary e;
    e.upper = breaks[b];
    e.lower = breaks[b + 1];
    e.components = sig;
    e.genus = sigGenus;
    e.voids = (sigNodes - sigNodesAbove) - (sigArcs - sigUpperPassed) - 1;
    e.allComponents = all;
    e.allGenus = allGenus;
    cells.push_back(e);
  }

  // Maximal runs of admissible intervals, merged while the constrained quantities stay equal.
  const bool keyComponents = c.minComponents || c.maxComponents;
  const bool keyGenus = c.minGenus || c.maxGenus;
  const bool keyVoids = c.minVoids || c.maxVoids;
  Selection out;
  std::vector<std::pair<std::size_t, std::size_t>> runs;  // cells [first, last]
  for (std::size_t q = 0; q < cells.size(); ++q) {
    const Elementary& e = cells[q];
    if (!admissible(e, c, pointsMin)) continue;
    if (!runs.empty() && runs.back().second + 1 == q) {
      const Elementary& p = cells[runs.back().second];
      if ((!keyComponents || p.components == e.components) && (!keyGenus || p.genus == e.genus) &&
          (!keyVoids || p.voids == e.voids)) {
        runs.back().second = q;
        continue;
      }
    }
    runs.push_back({q, q});
  }
  for (const auto& [first, last] : runs) {
    AdmissibleInterval r;
    r.upper = cells[first].upper;
    r.lower = cells[last].lower;
    r.componentsRange = {cells[first].components, cells[first].components};
    r.genusRange = {cells[first].genus, cells[first].genus};
    r.voidsRange = {cells[first].voids, cells[first].voids};
    for (std::size_t q = first; q <= last; ++q) {
      const Elementary& e = cells[q];
      r.componentsRange = {std::min(r.componentsRange[0], e.components), std::max(r.componentsRange[1], e.components)};
      r.genusRange = {std::min(r.genusRange[0], e.genus), std::max(r.genusRange[1], e.genus)};
      r.voidsRange = {std::min(r.voidsRange[0], e.voids), std::max(r.voidsRange[1], e.voids)};
    }
    out.intervals.push_back(r);
  }
  if (out.intervals.empty()) return out;

  // The objective.
  auto inside = [](const AdmissibleInterval& r, double x) {
    // (lower, upper]: an isovalue a little above the open end keeps the interval's topology.
    return std::clamp(x, r.lower + 1e-3 * (r.upper - r.lower), r.upper);
  };
  std::vector<double> representative(out.intervals.size());
  for (std::size_t q = 0; q < out.intervals.size(); ++q)
    representative[q] = 0.5 * (out.intervals[q].lower + out.intervals[q].upper);
  if (objective == SelectionObjective::WidestInterval) {
    std::size_t best = 0;
    for (std::size_t q = 1; q < out.intervals.size(); ++q)
      if (out.intervals[q].upper - out.intervals[q].lower >
          out.intervals[best].upper - out.intervals[best].lower)
        best = q;
    out.chosen = int(best);
    out.isovalue = representative[best];
  } else {
    std::size_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t q = 0; q < out.intervals.size(); ++q) {
      const double x = inside(out.intervals[q], target);
      if (std::abs(x - target) < bestDistance) bestDistance = std::abs(x - target), best = q;
    }
    out.chosen = int(best);
    out.isovalue = inside(out.intervals[best], target);
    representative[best] = out.isovalue;
  }

  // Arcs of the significant contours and the full counts at each representative isovalue
  // (descending, like the intervals): one more sweep with the set of crossing arcs.
  std::vector<int> active, position(tree.arcs.size(), -1);
  auto insert = [&](int a) {
    position[a] = int(active.size());
    active.push_back(a);
  };
  auto erase = [&](int a) {
    const int p = position[a];
    active[p] = active.back();
    position[active[p]] = p;
    active.pop_back();
    position[a] = -1;
  };
  node = 0;
  int genusSum = 0;
  for (std::size_t q = 0; q < out.intervals.size(); ++q) {
    const double x = representative[q];
    for (; node < tree.outside && tree.nodes[node].value >= x; ++node)
      for (int a : tree.arcsAt(node)) {
        if (tree.arcs[a].upper == node) {
          insert(a);
          genusSum += tree.arcs[a].genus();
        } else {
          erase(a);
          genusSum -= tree.arcs[a].genus();
        }
      }
    AdmissibleInterval& r = out.intervals[q];
    r.allComponents = int(active.size());
    r.allGenus = genusSum;
    // The significant counts of the elementary interval holding x (cells descend).
    const auto cell = std::partition_point(cells.begin(), cells.end(),
                                           [&](const Elementary& e) { return e.lower >= x; });
    if (cell != cells.end()) {
      r.components = cell->components;
      r.genus = cell->genus;
      r.voids = cell->voids;
    }
    for (int a : active)
      if (simplified.arcOf[a] >= 0) r.arcs.push_back(a);
    std::sort(r.arcs.begin(), r.arcs.end());
  }
  return out;
}

}  // namespace isocurate
