// Geometric attributes of a feature (paper §3.4, DESIGN.md §7): volume, areas, opening and
// bottleneck radii, inscribed radius, depth, length, centroid, axis, radius profile.
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <deque>
#include <cstdint>
#include <limits>
#include <unordered_map>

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

void measureShape(const RestrictedDelaunay& rd, Feature& f) {
  const Tetrahedralization& t = rd.del;
  Vec3 weighted{};
  for (int c : f.cells) {
    const double v = cellVolume(t, c);
    f.volume += v;
    const auto& p = t.cells[c];
    weighted += (t.points[p[0]] + t.points[p[1]] + t.points[p[2]] + t.points[p[3]]) * (v / 4.0);
  }
  f.centroid = f.volume > 0 ? weighted / f.volume : Vec3{};
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int c : f.cells) {
    const double v = cellVolume(t, c);
    const auto& p = t.cells[c];
    const Vec3 d = (t.points[p[0]] + t.points[p[1]] + t.points[p[2]] + t.points[p[3]]) / 4.0 - f.centroid;
    const Eigen::Vector3d e(d.x, d.y, d.z);
    cov += v * e * e.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d ax = eig.eigenvectors().col(2);
  f.axis = normalized(Vec3{ax.x(), ax.y(), ax.z()});
  for (int w : f.wall) {
    const RestrictedFacet& rf = rd.facets[w];
    f.wallArea += norm(facetVectorArea(t, rf.cell, rf.facet));
  }
}

/// Wall samples of the feature (vertices of its wall triangles).
std::vector<Vec3> wallPoints(const RestrictedDelaunay& rd, const Feature& f) {
  std::vector<int> ids;
  for (int w : f.wall)
    for (int v : facetVertices(rd.del, rd.facets[w].cell, rd.facets[w].facet)) ids.push_back(v);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<Vec3> out;
  for (int v : ids) out.push_back(rd.del.points[v]);
  return out;
}

struct PathResult {
  std::array<int, 2> mouths{-1, -1};  // indices into Feature::mouths; -1: no path
  std::vector<int> cells;             // the path's cells
  double bottleneck = 0;
  std::vector<ProfilePoint> profile;
  double length = 0;
};

/// Widest (max–min) path between two mouths through the region: a ball moving from cell to
/// cell along the Voronoi edge of their shared triangle shrinks to the triangle's circumradius
/// where the edge crosses it (an index-2 saddle) and otherwise stays above the smaller
/// circumradius of the two cells. Kruskal on the region's cells plus one node per mouth, edges by
/// decreasing width: the first edge that joins two different mouths gives the pair with the
/// widest passage and its bottleneck; the path is read off the spanning forest built so far.
PathResult widestPath(const RestrictedDelaunay& rd, const FlowComplex& fc, const SaddleIndex& si, const Feature& f) {
  const Tetrahedralization& t = rd.del;
  std::unordered_map<int, int> local;  // cell -> node; mouth nodes after the cells
  for (int c : f.cells) local.emplace(c, int(local.size()));
  const int firstMouth = int(f.cells.size()), nodes = firstMouth + int(f.mouths.size());
  struct Edge {
    double w;
    int u, v;
    Vec3 at;  // where the ball is narrowest on this step
  };
  std::vector<Edge> edges;
  auto stepWeight = [&](int c, int i, Vec3& at) {
    const int s = si.find(c, i);
    const int n = t.neighbors[c][i];
    if (s >= 0) {
      at = fc.saddles[s].position;
      return fc.saddles[s].h;
    }
    at = t.isInfinite(n) ? circumcenter(t, c) : (circumcenter(t, c) + circumcenter(t, n)) * 0.5;
    return std::min(circumradius(t, c), circumradius(t, n));
  };
  for (int c : f.cells)
    for (int i = 0; i < 4; ++i) {
      const int n = t.neighbors[c][i];
      auto it = local.find(n);
      if (it != local.end() && n > c) {
        Edge e{0, local[c], it->second, {}};
        e.w = stepWeight(c, i, e.at);
        edges.push_back(e);
      }
    }
  for (int k = 0; k < int(f.mouths.size()); ++k)
    for (const auto& [c, i] : f.mouths[k].triangles) {
      Edge e{0, local[c], firstMouth + k, {}};
      e.w = stepWeight(c, i, e.at);
      edges.push_back(e);
    }
  std::stable_sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) { return x.w > y.w; });
  UnionFind uf(nodes);
  std::vector<int> mouthOfRoot(nodes, -1);  // a mouth node in the component, if any
  for (int k = 0; k < int(f.mouths.size()); ++k) mouthOfRoot[firstMouth + k] = firstMouth + k;
  std::vector<std::vector<std::pair<int, int>>> tree(nodes);  // (neighbour, edge)
  PathResult r;
  int from = -1, to = -1;
  for (int e = 0; e < int(edges.size()) && from < 0; ++e) {
    const int ru = uf.find(edges[e].u), rv = uf.find(edges[e].v);
    if (ru == rv) continue;
    const int mu = mouthOfRoot[ru], mv = mouthOfRoot[rv];
    uf.unite(ru, rv);
    mouthOfRoot[uf.find(ru)] = mu >= 0 ? mu : mv;
    tree[edges[e].u].push_back({edges[e].v, e});
    tree[edges[e].v].push_back({edges[e].u, e});
    if (mu >= 0 && mv >= 0) from = mu, to = mv, r.bottleneck = edges[e].w;
  }
  if (from < 0) return r;
  r.mouths = {from - firstMouth, to - firstMouth};
  std::vector<int> prevNode(nodes, -1), prevEdge(nodes, -1);
  std::deque<int> q{from};
  prevNode[from] = from;
  while (!q.empty()) {
    const int u = q.front();
    q.pop_front();
    for (const auto& [v, e] : tree[u])
      if (prevNode[v] < 0) prevNode[v] = u, prevEdge[v] = e, q.push_back(v);
  }
  std::vector<ProfilePoint> rev;
  for (int v = to; v != from; v = prevNode[v]) {
    const Edge& e = edges[prevEdge[v]];
    if (v < firstMouth) {
      const int c = f.cells[v];
      r.cells.push_back(c);
      rev.push_back({0, circumradius(t, c), circumcenter(t, c)});
    }
    rev.push_back({0, e.w, e.at});
  }
  r.profile.assign(rev.rbegin(), rev.rend());
  for (std::size_t k = 1; k < r.profile.size(); ++k)
    r.profile[k].distance = r.profile[k - 1].distance + distance(r.profile[k].position, r.profile[k - 1].position);
  r.length = r.profile.empty() ? 0 : r.profile.back().distance;
  return r;
}

/// The principal tunnel of a path (see PrincipalTunnel): flood the cluster's maxima from the
/// path's through type-A saddles with h >= the bottleneck.
PrincipalTunnel principalTunnel(const RestrictedDelaunay& rd, const FlowComplex& fc, const Feature& f,
                                const PathResult& path) {
  PrincipalTunnel p;
  p.mouths = path.mouths;
  p.bottleneckRadius = path.bottleneck;
  std::unordered_map<int, int> local;  // maximum -> index in f.maxima
  for (int k = 0; k < int(f.maxima.size()); ++k) local.emplace(f.maxima[k], k);
  UnionFind uf(int(f.maxima.size()));
  for (int s : f.saddles) {
    const IndexTwoSaddle& sd = fc.saddles[s];
    // Exterior: both sides outside, so both maxima belong to this cluster unless one is m∞
    // (a type B/C saddle on a mouth).
    if (sd.location != Location::Exterior || sd.h < path.bottleneck) continue;
    const auto a = local.find(sd.maxima[0]), b = local.find(sd.maxima[1]);
    if (a != local.end() && b != local.end()) uf.unite(a->second, b->second);
  }
  std::vector<std::uint8_t> rootOnPath(f.maxima.size(), 0);
  for (int c : path.cells) rootOnPath[uf.find(local.at(fc.basin[c]))] = 1;
  std::unordered_map<int, bool> in;  // maximum -> in the sub-cluster
  for (int k = 0; k < int(f.maxima.size()); ++k) {
    in[f.maxima[k]] = rootOnPath[uf.find(k)];
    if (in[f.maxima[k]]) p.maxima.push_back(f.maxima[k]);
  }
  for (int c : f.cells)
    if (in.at(fc.basin[c])) p.volume += cellVolume(rd.del, c);
  p.axis = normalized(path.profile.back().position - path.profile.front().position);
  return p;
}

}  // namespace

void measureFeature(const RestrictedDelaunay& rd, const FlowComplex& fc, const SaddleIndex& si, Feature& f) {
  measureMouths(rd, fc, f);
  measureShape(rd, f);
  for (int m : f.maxima) f.inscribedRadius = std::max(f.inscribedRadius, fc.maxima[m].h);
  const std::vector<Vec3> wall = wallPoints(rd, f);
  // Depth: the wall point farthest from the nearest mouth plane (0 for voids).
  for (const Vec3& p : wall) {
    double nearest = f.mouths.empty() ? 0 : std::numeric_limits<double>::infinity();
    for (const Mouth& m : f.mouths) nearest = std::min(nearest, std::abs(dot(p - m.centroid, m.normal)));
    f.depth = std::max(f.depth, nearest);
  }
  if (f.type == FeatureType::Tunnel) {
    PathResult best = widestPath(rd, fc, si, f);
    if (best.mouths[0] >= 0) f.principal = principalTunnel(rd, fc, f, best);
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
