// Connected components and the topology report of an indexed triangle mesh.
//
// Everything is combinatorial except area, volume and the point queries. A PL level set of a
// generic isovalue on the Freudenthal grid is a closed 2-manifold, so for extractIsosurface
// output every "bad" count here must be 0: the counts are computed independently of how the
// mesh was made, so that they can catch a bug in the extraction.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "isosurface/detail_edges.hpp"
#include "isosurface/isosurface.hpp"

namespace isocurate {
namespace detail {

EdgeTable buildEdgeTable(const Mesh& mesh) {
  const int nv = int(mesh.vertices.size());
  const std::size_t nt = mesh.triangles.size();
  EdgeTable table;
  table.degenerate.assign(nt, 0);
  table.start.assign(std::size_t(nv) + 1, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    for (int c = 0; c < 3; ++c)
      if (tri[c] < 0 || tri[c] >= nv)
        throw std::invalid_argument("mesh: triangle " + std::to_string(t) + " uses vertex " +
                                    std::to_string(tri[c]) + " of " + std::to_string(nv));
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) {
      table.degenerate[t] = 1;
      continue;
    }
    for (int c = 0; c < 3; ++c) ++table.start[std::min(tri[c], tri[(c + 1) % 3]) + 1];
  }
  std::partial_sum(table.start.begin(), table.start.end(), table.start.begin());
  table.uses.resize(std::size_t(table.start[nv]));
  std::vector<int> fill(table.start.begin(), table.start.end() - 1);
  for (std::size_t t = 0; t < nt; ++t) {
    if (table.degenerate[t]) continue;
    const auto& tri = mesh.triangles[t];
    for (int c = 0; c < 3; ++c) {
      const int a = tri[c], b = tri[(c + 1) % 3];
      table.uses[std::size_t(fill[std::min(a, b)]++)] = EdgeUse{std::max(a, b), int(t), a < b};
    }
  }
  // Buckets are small (the vertex degree); sorting each keeps the uses of an edge together.
  for (int v = 0; v < nv; ++v)
    std::sort(table.uses.begin() + table.start[v], table.uses.begin() + table.start[v + 1],
              [](const EdgeUse& x, const EdgeUse& y) {
                return x.hi != y.hi ? x.hi < y.hi : x.triangle < y.triangle;
              });
  return table;
}

}  // namespace detail

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // root = smallest member
  }
};

/// Labels from a union-find over triangles: by decreasing size, ties by smallest first triangle.
std::vector<int> labelComponents(UnionFind& uf, std::size_t nt) {
  std::vector<int> size(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) ++size[uf.find(int(t))];
  std::vector<int> roots;
  for (std::size_t t = 0; t < nt; ++t)
    if (uf.find(int(t)) == int(t)) roots.push_back(int(t));  // the root is the first triangle
  std::stable_sort(roots.begin(), roots.end(),
                   [&](int a, int b) { return size[a] > size[b]; });
  std::vector<int> rank(nt, -1);
  for (std::size_t r = 0; r < roots.size(); ++r) rank[roots[r]] = int(r);
  std::vector<int> labels(nt);
  for (std::size_t t = 0; t < nt; ++t) labels[t] = rank[uf.find(int(t))];
  return labels;
}

std::vector<int> componentsFromTable(const Mesh& mesh, const detail::EdgeTable& table) {
  UnionFind uf(mesh.triangles.size());
  table.forEachEdge([&](int, int, int first, int count) {
    for (int u = first + 1; u < first + count; ++u)
      uf.unite(table.uses[first].triangle, table.uses[u].triangle);
  });
  return labelComponents(uf, mesh.triangles.size());
}

int componentCount(const std::vector<int>& labels) {
  return labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
}

void checkLabels(const Mesh& mesh, const std::vector<int>& labels) {
  if (labels.size() != mesh.triangles.size())
    throw std::invalid_argument("mesh: one component label per triangle expected");
}

/// Signed solid angle of triangle abc seen from the origin (Van Oosterom & Strackee 1983).
double solidAngle(Vec3 a, Vec3 b, Vec3 c) {
  const double la = norm(a), lb = norm(b), lc = norm(c);
  const double num = dot(a, cross(b, c));
  const double den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
  return 2.0 * std::atan2(num, den);
}

/// Reference point for the divergence-theorem volume: the bounding-box centre keeps the
/// per-triangle terms small (maps sit hundreds of Å from the origin).
Vec3 referencePoint(const Mesh& mesh) {
  Box3 box;
  for (const Vec3& p : mesh.vertices) box.add(p);
  return box.empty() ? Vec3{} : 0.5 * (box.lo + box.hi);
}

}  // namespace

std::vector<int> triangleComponents(const Mesh& mesh) {
  return componentsFromTable(mesh, detail::buildEdgeTable(mesh));
}

Mesh extractComponent(const Mesh& mesh, const std::vector<int>& labels, int component) {
  checkLabels(mesh, labels);
  Mesh sub;
  std::vector<int> map(mesh.vertices.size(), -1);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (labels[t] == component)
      for (int v : mesh.triangles[t]) {
        if (v < 0 || v >= int(mesh.vertices.size()))
          throw std::invalid_argument("mesh: vertex index out of range");
        map[v] = 0;
      }
  // Keep the original vertex order (deterministic, and the sub-mesh reads like the mesh).
  for (std::size_t v = 0; v < map.size(); ++v)
    if (map[v] == 0) {
      map[v] = int(sub.vertices.size());
      sub.vertices.push_back(mesh.vertices[v]);
    }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (labels[t] == component) {
      const auto& tri = mesh.triangles[t];
      sub.triangles.push_back({map[tri[0]], map[tri[1]], map[tri[2]]});
    }
  return sub;
}

int componentNearPoint(const Mesh& mesh, const std::vector<int>& labels, Vec3 point) {
  checkLabels(mesh, labels);
  const int nc = componentCount(labels);
  if (nc == 0) return -1;
  for (const auto& tri : mesh.triangles)
    for (int v : tri)
      if (v < 0 || v >= int(mesh.vertices.size()))
        throw std::invalid_argument("mesh: vertex index out of range");
  std::vector<double> winding(nc, 0.0), volume(nc, 0.0);
  const Vec3 r = referencePoint(mesh);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 a = mesh.vertices[tri[0]], b = mesh.vertices[tri[1]], c = mesh.vertices[tri[2]];
    winding[labels[t]] += solidAngle(a - point, b - point, c - point);
    volume[labels[t]] += dot(a - r, cross(b - r, c - r)) / 6.0;
  }
  int best = -1;
  for (int c = 0; c < nc; ++c) {
    if (std::abs(winding[c]) / (4.0 * M_PI) <= 0.5) continue;
    if (best < 0 || std::abs(volume[c]) < std::abs(volume[best])) best = c;
  }
  if (best >= 0) return best;
  // No component encloses the point: the nearest surface (CGAL's point-triangle distance).
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  auto P = [](Vec3 p) { return K::Point_3(p.x, p.y, p.z); };
  const K::Point_3 q = P(point);
  double bestD = INFINITY;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const K::Triangle_3 T(P(mesh.vertices[tri[0]]), P(mesh.vertices[tri[1]]),
                          P(mesh.vertices[tri[2]]));
    const double d = T.is_degenerate()
                         ? std::min({CGAL::squared_distance(q, T[0]), CGAL::squared_distance(q, T[1]),
                                     CGAL::squared_distance(q, T[2])})
                         : CGAL::squared_distance(q, T);
    if (d < bestD || (d == bestD && labels[t] < best)) {
      bestD = d;
      best = labels[t];
    }
  }
  return best;
}

MeshTopology analyzeMesh(const Mesh& mesh) {
  const detail::EdgeTable table = detail::buildEdgeTable(mesh);
  const std::vector<int> labels = componentsFromTable(mesh, table);
  const std::size_t nv = mesh.vertices.size(), nt = mesh.triangles.size();
  const int nc = componentCount(labels);

  MeshTopology report;
  report.triangles = int(nt);
  report.components.resize(nc);
  // Degenerate triangles each form a component of their own in `labels` (they share no edge);
  // they are counted in their component's triangles but not in its χ.
  for (std::size_t t = 0; t < nt; ++t) {
    report.components[labels[t]].triangles++;
    if (table.degenerate[t]) {
      report.degenerateTriangles++;
      report.components[labels[t]].euler--;  // undo the +F added below for every triangle
    }
  }
  for (auto& c : report.components) c.euler += c.triangles;

  // Edges: use counts and directions.
  UnionFind boundaryUf(nv);  // joins the vertices of boundary edges into loops
  std::vector<std::pair<int, int>> boundaryEdges;  // (component, lower vertex)
  table.forEachEdge([&](int lo, int hi, int first, int count) {
    report.edges++;
    ComponentTopology& comp = report.components[labels[table.uses[first].triangle]];
    comp.edges++;
    comp.euler--;
    if (count == 1) {
      report.boundaryEdges++;
      boundaryUf.unite(lo, hi);
      boundaryEdges.emplace_back(labels[table.uses[first].triangle], lo);
    } else if (count >= 3) {
      report.nonManifoldEdges++;
    } else if (table.uses[first].forward == table.uses[first + 1].forward) {
      report.inconsistentEdges++;
    }
  });
  std::vector<std::uint8_t> componentOpen(nc, 0);
  for (std::size_t t = 0; t < nt; ++t)
    if (table.degenerate[t]) componentOpen[labels[t]] = 1;
  table.forEachEdge([&](int, int, int first, int count) {
    if (count != 2) componentOpen[labels[table.uses[first].triangle]] = 1;
  });
  // Boundary loops per component: distinct (component, loop root) pairs.
  for (auto& [comp, v] : boundaryEdges) v = boundaryUf.find(v);
  std::sort(boundaryEdges.begin(), boundaryEdges.end());
  boundaryEdges.erase(std::unique(boundaryEdges.begin(), boundaryEdges.end()), boundaryEdges.end());
  for (const auto& [comp, root] : boundaryEdges) report.components[comp].boundaryLoops++;

  // Vertex fans: the link of v (edge (a, b) for each triangle (v, a, b)) must be one cycle or
  // one path. Vertices per component are counted once for each component they touch.
  std::vector<int> fanStart(nv + 1, 0);
  for (std::size_t t = 0; t < nt; ++t)
    if (!table.degenerate[t])
      for (int v : mesh.triangles[t]) ++fanStart[v + 1];
  std::partial_sum(fanStart.begin(), fanStart.end(), fanStart.begin());
  std::vector<int> fan(static_cast<std::size_t>(fanStart[nv]));
  {
    std::vector<int> fill(fanStart.begin(), fanStart.end() - 1);
    for (std::size_t t = 0; t < nt; ++t)
      if (!table.degenerate[t])
        for (int v : mesh.triangles[t]) fan[fill[v]++] = int(t);
  }
  std::vector<int> nodes, degree, parent, comps;
  for (std::size_t v = 0; v < nv; ++v) {
    const int b = fanStart[v], e = fanStart[v + 1];
    if (b == e) {
      report.isolatedVertices++;
      continue;
    }
    report.vertices++;
    comps.clear();
    nodes.clear();
    for (int f = b; f < e; ++f) {
      const int t = fan[f];
      comps.push_back(labels[t]);
      const auto& tri = mesh.triangles[t];
      for (int c = 0; c < 3; ++c)
        if (tri[c] != int(v)) nodes.push_back(tri[c]);
    }
    std::sort(comps.begin(), comps.end());
    comps.erase(std::unique(comps.begin(), comps.end()), comps.end());
    for (int c : comps) {
      report.components[c].vertices++;
      report.components[c].euler++;
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    const auto local = [&](int x) {
      return int(std::lower_bound(nodes.begin(), nodes.end(), x) - nodes.begin());
    };
    degree.assign(nodes.size(), 0);
    parent.resize(nodes.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto root = [&](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    int pieces = int(nodes.size());
    bool manifold = true;
    for (int f = b; f < e; ++f) {
      const auto& tri = mesh.triangles[fan[f]];
      int c = 0;
      while (tri[c] != int(v)) ++c;
      const int x = local(tri[(c + 1) % 3]), y = local(tri[(c + 2) % 3]);
      if (++degree[x] > 2 || ++degree[y] > 2) manifold = false;
      const int rx = root(x), ry = root(y);
      if (rx != ry) {
        parent[rx] = ry;
        --pieces;
      }
    }
    if (!manifold || pieces != 1) report.nonManifoldVertices++;
  }

  // Geometry.
  const Vec3 r = referencePoint(mesh);
  for (std::size_t t = 0; t < nt; ++t) {
    if (table.degenerate[t]) continue;
    const auto& tri = mesh.triangles[t];
    const Vec3 a = mesh.vertices[tri[0]] - r, b = mesh.vertices[tri[1]] - r,
               c = mesh.vertices[tri[2]] - r;
    ComponentTopology& comp = report.components[labels[t]];
    comp.area += 0.5 * norm(cross(b - a, c - a));
    comp.volume += dot(a, cross(b, c)) / 6.0;
  }

  for (int c = 0; c < nc; ++c) {
    ComponentTopology& comp = report.components[c];
    comp.closed = !componentOpen[c] && comp.boundaryLoops == 0;
    // χ = 2 - 2g - b for an orientable surface with b boundary loops.
    comp.genus = (2 - comp.euler - comp.boundaryLoops) / 2;
    report.area += comp.area;
    report.volume += comp.volume;
  }
  report.euler = report.vertices - report.edges + (report.triangles - report.degenerateTriangles);
  return report;
}

}  // namespace isocurate
