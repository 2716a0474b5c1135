// Geometric attributes of a feature (paper §3.4, DESIGN.md §7): volume, areas, opening and
// bottleneck radii, inscribed radius, depth, length, centroid, axis, radius profile.
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <deque>
#include <cstdint>
#include <limits>

#include <tbb/parallel_for.h>

#include "common/scatter.hpp"
#include "features/detail_features.hpp"

namespace isocurate::detail {
namespace {

void measureMouths(const RestrictedDelaunay& rd, const FlowComplex& fc, Feature& f) {
  const Tetrahedralization& t = rd.del;
  for (Mouth& m : f.mouths) {
    Vec3 vectorArea{}, weighted{};
    for (const auto& [c, i] : m.triangles) {
      const Vec3 a = facetVectorArea(t, c, i);
      const double area = norm(a);
      vectorArea += a;
      m.patchArea += area;
      const auto v = facetVertices(t, c, i);
      weighted += (t.points[v[0]] + t.points[v[1]] + t.points[v[2]]) * (area / 3.0);
    }
    // The vector area depends only on the rim: for a flat rim it is the spanned disc's area,
    // free of the 10–25% excess of the jagged interface (DESIGN.md §7).
    m.area = norm(vectorArea);
    m.normal = normalized(vectorArea);
    m.centroid = m.patchArea > 0 ? weighted / m.patchArea : Vec3{};
    for (int s : m.saddles) m.openingRadius = std::max(m.openingRadius, fc.saddles[s].h);
    if (m.saddles.empty()) {
      m.openingFromSaddle = false;
      m.openingRadius = std::sqrt(m.area / M_PI);
    }
    f.mouthArea += m.area;
    f.openingRadius = std::max(f.openingRadius, m.openingRadius);
  }
}

/// Volume, centroid, axis and wall area; returns the cells' volumes. The per-cell and
/// per-triangle terms are evaluated in parallel; the sums run in the order of the cells, so they
/// do not depend on the threads.
std::vector<double> measureShape(const RestrictedDelaunay& rd, Feature& f) {
  const Tetrahedralization& t = rd.del;
  const std::size_t n = f.cells.size();
  std::vector<double> volume(n);
  std::vector<Vec3> corners(n);  // sum of the cell's four vertices
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      const auto& p = t.cells[f.cells[k]];
      volume[k] = cellVolume(t, f.cells[k]);
      corners[k] = t.points[p[0]] + t.points[p[1]] + t.points[p[2]] + t.points[p[3]];
    }
  });
  Vec3 weighted{};
  for (std::size_t k = 0; k < n; ++k) {
    f.volume += volume[k];
    weighted += corners[k] * (volume[k] / 4.0);
  }
  f.centroid = f.volume > 0 ? weighted / f.volume : Vec3{};
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 d = corners[k] / 4.0 - f.centroid;
    const Eigen::Vector3d e(d.x, d.y, d.z);
    cov += volume[k] * e * e.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d ax = eig.eigenvectors().col(2);
  f.axis = normalized(Vec3{ax.x(), ax.y(), ax.z()});
  std::vector<double> area(f.wall.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, f.wall.size(), 4096), [&](const auto& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k)
      area[k] = norm(facetVectorArea(t, rd.facets[f.wall[k]].cell, rd.facets[f.wall[k]].facet));
  });
  for (double a : area) f.wallArea += a;
  return volume;
}

/// Wall samples of the feature (vertices of its wall triangles).
/// In increasing order of sample: sorted for a small wall, marked in a table of all samples for a
/// wall with many.
std::vector<Vec3> wallPoints(const RestrictedDelaunay& rd, const Feature& f) {
  const std::vector<Vec3>& points = rd.del.points;
  std::vector<Vec3> out;
  if (16 * f.wall.size() > points.size()) {
    std::vector<std::uint8_t> onWall(points.size(), 0);
    for (int w : f.wall)
      for (int v : facetVertices(rd.del, rd.facets[w].cell, rd.facets[w].facet)) onWall[v] = 1;
    for (std::size_t v = 0; v < points.size(); ++v)
      if (onWall[v]) out.push_back(points[v]);
    return out;
  }
  std::vector<int> ids;
  for (int w : f.wall)
    for (int v : facetVertices(rd.del, rd.facets[w].cell, rd.facets[w].facet)) ids.push_back(v);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  for (int v : ids) out.push_back(points[v]);
  return out;
}

struct PathResult {
  std::array<int, 2> mouths{-1, -1};  // indices into Feature::mouths; -1: no path
  std::vector<int> cells;             // the path's cells
  double bottleneck = 0;
  std::vector<ProfilePoint> profile;
  double length = 0;
};

/// Per-cell circumcenters and circumradii of a feature's region, computed once (each step of
/// the widest-path search reads two cells).
struct RegionBalls {
  std::vector<Vec3> center;
  std::vector<double> radius;
  RegionBalls(const Tetrahedralization& t, const std::vector<int>& cells) : center(cells.size()), radius(cells.size()) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells.size(), 4096), [&](const auto& r) {
      for (std::size_t k = r.begin(); k != r.end(); ++k) {
        const int c = cells[k];
        if (t.isInfinite(c)) {
          radius[k] = std::numeric_limits<double>::infinity();
          continue;
        }
        center[k] = circumcenter(t, c);
        radius[k] = distance(center[k], t.points[t.cells[c][0]]);
      }
    });
  }
};

/// A step of the ball between two nodes: from region cell f.cells[u] through its facet `facet`
/// to node v (a region cell or a mouth). `seq` is its place in generation order, so sorting by
/// (width descending, seq) is the stable order by width.
struct Step {
  double w;
  int u, v, facet, seq;
};
bool wider(const Step& x, const Step& y) { return x.w > y.w || (x.w == y.w && x.seq < y.seq); }

/// Width of the step from region node u through facet i, and where the ball is narrowest (in
/// `at` unless null). `node` maps a cell to its region node or -1. An infinite cell's ball is
/// infinite: the width is u's radius and the narrowest place u's centre.
template <class NodeOf>
double stepWidth(const Tetrahedralization& t, const FlowComplex& fc, const SaddleIndex& si, const Feature& f,
                 const RegionBalls& balls, NodeOf node, int u, int i, Vec3* at) {
  const int c = f.cells[u];
  if (const int s = si.find(c, i); s >= 0) {
    if (at) *at = fc.saddles[s].position;
    return fc.saddles[s].h;
  }
  const int n = t.neighbors[c][i];
  if (t.isInfinite(n)) {  // in the region or not: its ball is infinite
    if (at) *at = balls.center[u];
    return balls.radius[u];
  }
  if (const int k = node(n); k >= 0) {
    if (at) *at = (balls.center[u] + balls.center[k]) * 0.5;
    return std::min(balls.radius[u], balls.radius[k]);
  }
  if (at) *at = (balls.center[u] + circumcenter(t, n)) * 0.5;
  return std::min(balls.radius[u], circumradius(t, n));
}

/// stepWidth from region node u through facet i to region node v, without the narrowest place:
/// an infinite cell's radius is infinite, so the smaller radius is the width stepWidth gives then
/// too, and v (found by the caller) need not be looked up again.
double regionStepWidth(const FlowComplex& fc, const SaddleIndex& si, const Feature& f, const RegionBalls& balls, int u,
                       int i, int v) {
  if (const int s = si.find(f.cells[u], i); s >= 0) return fc.saddles[s].h;
  return std::min(balls.radius[u], balls.radius[v]);
}

/// The steps between region cells, each once (from the lower cell), in order of cell and facet,
/// written in place by blocks of cells in parallel; `room` more steps are reserved.
template <class NodeOf>
std::vector<Step> regionSteps(const Tetrahedralization& t, const FlowComplex& fc, const SaddleIndex& si,
                              const Feature& f, const RegionBalls& balls, NodeOf node, std::size_t room) {
  auto forSteps = [&](std::size_t lo, std::size_t hi, auto&& fn) {
    for (std::size_t u = lo; u < hi; ++u)
      for (int i = 0; i < 4; ++i)
        if (const int n = t.neighbors[f.cells[u]][i]; n > f.cells[u])
          if (const int v = node(n); v >= 0) fn(int(u), i, v);
  };
  std::vector<Step> steps;
  scatterInBlocks(
      f.cells.size(), std::size_t(1) << 14,
      [&](std::size_t lo, std::size_t hi) {
        std::size_t k = 0;
        forSteps(lo, hi, [&](int, int, int) { ++k; });
        return k;
      },
      [&](std::size_t total) { steps.reserve(total + room), steps.resize(total); },
      [&](std::size_t lo, std::size_t hi, std::size_t k) {
        forSteps(lo, hi, [&](int u, int i, int v) {
          steps[k] = {regionStepWidth(fc, si, f, balls, u, i, v), u, v, i, int(k)};
          ++k;
        });
      });
  return steps;
}

/// The steps in order of decreasing width, sorted a slice at a time: Kruskal below stops at the
/// first edge joining two mouths, usually long before the narrow end.
class StepsByWidth {
 public:
  explicit StepsByWidth(std::vector<Step> steps) : steps_(std::move(steps)) {}
  const Step* next() {
    if (pos_ == sorted_) {
      if (pos_ == steps_.size()) return nullptr;
      const std::size_t slice = std::max<std::size_t>(std::size_t(1) << 16, (steps_.size() - pos_) / 16);
      sorted_ = std::min(steps_.size(), pos_ + slice);
      auto first = steps_.begin() + std::ptrdiff_t(pos_), mid = steps_.begin() + std::ptrdiff_t(sorted_);
      if (mid != steps_.end()) std::nth_element(first, mid, steps_.end(), wider);
      std::sort(first, mid, wider);
    }
    return &steps_[pos_++];
  }

 private:
  std::vector<Step> steps_;
  std::size_t pos_ = 0, sorted_ = 0;
};

/// Predecessors towards `from` in a forest given by its edges ((u, v, ·) triples), enough to walk
/// back from `to`; viaEdge[v] is the edge from v to its predecessor.
std::vector<int> forestPath(int nodes, const std::vector<std::array<int, 3>>& edges, int from, int to,
                            std::vector<int>& viaEdge) {
  std::vector<int> start(nodes + 1, 0), adj(2 * edges.size());
  for (const auto& e : edges) ++start[e[0] + 1], ++start[e[1] + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int k = 0; k < int(edges.size()); ++k) adj[fill[edges[k][0]]++] = k, adj[fill[edges[k][1]]++] = k;
  std::vector<int> prev(nodes, -1);
  viaEdge.assign(nodes, -1);
  std::deque<int> q{from};
  prev[from] = from;
  while (!q.empty() && prev[to] < 0) {
    const int u = q.front();
    q.pop_front();
    for (int j = start[u]; j < start[u + 1]; ++j) {
      const auto& e = edges[adj[j]];
      const int v = e[0] == u ? e[1] : e[0];
      if (prev[v] < 0) prev[v] = u, viaEdge[v] = adj[j], q.push_back(v);
    }
  }
  return prev;
}

/// Widest (max–min) path between two mouths through the region: a ball moving from cell to
/// cell along the Voronoi edge of their shared triangle shrinks to the triangle's circumradius
/// where the edge crosses it (an index-2 saddle) and otherwise stays above the smaller
/// circumradius of the two cells. Kruskal on the region's cells plus one node per mouth, edges by
/// decreasing width: the first edge that joins two different mouths gives the pair with the
/// widest passage and its bottleneck; the path is read off the spanning forest built so far.
/// `regionIndex[c]` is c's position in its feature's cells (or -1 outside every feature).
PathResult widestPath(const RestrictedDelaunay& rd, const FlowComplex& fc, const SaddleIndex& si, const Feature& f,
                      const std::vector<int>& regionIndex) {
  const Tetrahedralization& t = rd.del;
  // A cell of another feature has its place in that feature's list, which may lie beyond
  // f.cells: the bound is checked before f.cells is read there.
  auto node = [&](int c) {
    const int k = regionIndex[c];
    return k >= 0 && std::size_t(k) < f.cells.size() && f.cells[k] == c ? k : -1;
  };
  const RegionBalls balls(t, f.cells);
  const int firstMouth = int(f.cells.size()), nodes = firstMouth + int(f.mouths.size());
  std::size_t mouthSteps = 0;
  for (const Mouth& m : f.mouths) mouthSteps += m.triangles.size();
  std::vector<Step> steps = regionSteps(t, fc, si, f, balls, node, mouthSteps);
  for (int k = 0; k < int(f.mouths.size()); ++k)
    for (const auto& [c, i] : f.mouths[k].triangles) {
      const int u = node(c);
      steps.push_back({stepWidth(t, fc, si, f, balls, node, u, i, nullptr), u, firstMouth + k, i, int(steps.size())});
    }
  StepsByWidth order(std::move(steps));
  UnionFind uf(nodes);
  std::vector<int> mouthOfRoot(nodes, -1);  // a mouth node in the component, if any
  for (int k = 0; k < int(f.mouths.size()); ++k) mouthOfRoot[firstMouth + k] = firstMouth + k;
  std::vector<std::array<int, 3>> forest;  // (u, v, facet) of the steps taken
  std::vector<double> forestWidth;
  PathResult r;
  int from = -1, to = -1;
  while (from < 0) {
    const Step* e = order.next();
    if (!e) break;
    const int ru = uf.find(e->u), rv = uf.find(e->v);
    if (ru == rv) continue;
    const int mu = mouthOfRoot[ru], mv = mouthOfRoot[rv];
    uf.unite(ru, rv);
    mouthOfRoot[uf.find(ru)] = mu >= 0 ? mu : mv;
    forest.push_back({e->u, e->v, e->facet});
    forestWidth.push_back(e->w);
    if (mu >= 0 && mv >= 0) from = mu, to = mv, r.bottleneck = e->w;
  }
  if (from < 0) return r;
  r.mouths = {from - firstMouth, to - firstMouth};
  std::vector<int> viaEdge;
  const std::vector<int> prevNode = forestPath(nodes, forest, from, to, viaEdge);
  std::vector<ProfilePoint> rev;
  for (int v = to; v != from; v = prevNode[v]) {
    const auto& e = forest[viaEdge[v]];
    if (v < firstMouth) {
      r.cells.push_back(f.cells[v]);
      rev.push_back({0, balls.radius[v], balls.center[v]});
    }
    Vec3 narrowest;
    stepWidth(t, fc, si, f, balls, node, e[0], e[2], &narrowest);
    rev.push_back({0, forestWidth[viaEdge[v]], narrowest});
  }
  r.profile.assign(rev.rbegin(), rev.rend());
  for (std::size_t k = 1; k < r.profile.size(); ++k)
    r.profile[k].distance = r.profile[k - 1].distance + distance(r.profile[k].position, r.profile[k - 1].position);
  r.length = r.profile.empty() ? 0 : r.profile.back().distance;
  return r;
}

/// The principal tunnel of a path (see PrincipalTunnel): flood the cluster's maxima from the
/// path's through type-A saddles with h >= the bottleneck.
PrincipalTunnel principalTunnel(const FlowComplex& fc, const Feature& f, const std::vector<double>& volume,
                                const PathResult& path) {
  PrincipalTunnel p;
  p.mouths = path.mouths;
  p.bottleneckRadius = path.bottleneck;
  // Maximum -> index in f.maxima (sorted), over the range of its maxima; -1 for the others.
  const int first = f.maxima.front();
  std::vector<int> local(f.maxima.back() - first + 1, -1);
  for (int k = 0; k < int(f.maxima.size()); ++k) local[f.maxima[k] - first] = k;
  auto localOf = [&](int m) { return m < first || m - first >= int(local.size()) ? -1 : local[m - first]; };
  UnionFind uf(int(f.maxima.size()));
  for (int s : f.saddles) {
    const IndexTwoSaddle& sd = fc.saddles[s];
    // Exterior: both sides outside, so both maxima belong to this cluster unless one is m∞
    // (a type B/C saddle on a mouth).
    if (sd.location != Location::Exterior || sd.h < path.bottleneck) continue;
    const int a = localOf(sd.maxima[0]), b = localOf(sd.maxima[1]);
    if (a >= 0 && b >= 0) uf.unite(a, b);
  }
  std::vector<std::uint8_t> rootOnPath(f.maxima.size(), 0);
  for (int c : path.cells) rootOnPath[uf.find(local[fc.basin[c] - first])] = 1;
  std::vector<std::uint8_t> in(f.maxima.size());  // by index in f.maxima: in the sub-cluster
  for (int k = 0; k < int(f.maxima.size()); ++k)
    if ((in[k] = rootOnPath[uf.find(k)])) p.maxima.push_back(f.maxima[k]);
  for (std::size_t k = 0; k < f.cells.size(); ++k)
    if (in[local[fc.basin[f.cells[k]] - first]]) p.volume += volume[k];
  p.axis = normalized(path.profile.back().position - path.profile.front().position);
  return p;
}

/// Depth: the wall point farthest from the nearest mouth plane (0 for voids). A point is left as
/// soon as some plane is no farther than the depth so far (it cannot raise the maximum); the
/// plane that stopped or was nearest to the previous point is tried first (neighbouring wall
/// points are usually nearest the same mouth).
double depth(const Feature& f, const std::vector<Vec3>& wall) {
  if (f.mouths.empty()) return 0;
  double deepest = 0;
  std::size_t first = 0;
  for (const Vec3& p : wall) {
    double nearest = std::numeric_limits<double>::infinity();
    auto visit = [&](std::size_t m) {
      if (const double d = std::abs(dot(p - f.mouths[m].centroid, f.mouths[m].normal)); d < nearest) nearest = d, first = m;
    };
    visit(first);
    for (std::size_t m = 0; m < f.mouths.size() && nearest > deepest; ++m) visit(m);
    deepest = std::max(deepest, nearest);
  }
  return deepest;
}

}  // namespace

void measureFeature(const RestrictedDelaunay& rd, const FlowComplex& fc, const SaddleIndex& si,
                    const std::vector<int>& regionIndex, Feature& f) {
  measureMouths(rd, fc, f);
  const std::vector<double> volume = measureShape(rd, f);
  for (int m : f.maxima) f.inscribedRadius = std::max(f.inscribedRadius, fc.maxima[m].h);
  const std::vector<Vec3> wall = wallPoints(rd, f);
  f.depth = depth(f, wall);
  if (f.type == FeatureType::Tunnel) {
    PathResult best = widestPath(rd, fc, si, f, regionIndex);
    if (best.mouths[0] >= 0) f.principal = principalTunnel(fc, f, volume, best);
    f.bottleneckRadius = best.bottleneck;
    f.profile = std::move(best.profile);
    f.length = best.length;
  } else {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vec3& p : wall) lo = std::min(lo, dot(p, f.axis)), hi = std::max(hi, dot(p, f.axis));
    f.length = wall.empty() ? 0 : hi - lo;
  }
}

}  // namespace isocurate::detail
