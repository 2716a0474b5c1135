// Connected components and the topology report of an indexed triangle mesh.
//
// Everything is combinatorial except area, volume and the point queries. A PL level set of a
// generic isovalue on the Freudenthal grid is a closed 2-manifold, so for extractIsosurface
// output every "bad" count here must be 0: the counts are computed independently of how the
// mesh was made, so that they can catch a bug in the extraction.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "common/union_find.hpp"
#include "isosurface/detail_edges.hpp"
#include "isosurface/isosurface.hpp"

namespace isocurate {
namespace detail {

EdgeTable buildEdgeTable(const Mesh& mesh) {
  const int nv = int(mesh.vertices.size());
  const std::size_t nt = mesh.triangles.size();
  // Edge uses are counted in int (3 per triangle).
  if (nt > std::size_t(INT_MAX / 3))
    throw std::invalid_argument("mesh: more than " + std::to_string(INT_MAX / 3) + " triangles");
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
  // Buckets are small (about half the vertex degree): insertion sort, in parallel. Entries
  // were filled in triangle order, so sorting by hi alone (stable) keeps triangles ascending.
  tbb::parallel_for(tbb::blocked_range<int>(0, nv, 4096), [&](const tbb::blocked_range<int>& r) {
    for (int v = r.begin(); v < r.end(); ++v) {
      EdgeUse* b = table.uses.data() + table.start[v];
      EdgeUse* e = table.uses.data() + table.start[v + 1];
      for (EdgeUse* x = b + 1; x < e; ++x) {
        const EdgeUse key = *x;
        EdgeUse* y = x;
        for (; y > b && (y - 1)->hi > key.hi; --y) *y = *(y - 1);
        *y = key;
      }
    }
  });
  return table;
}

}  // namespace detail

namespace {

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
      uf.unite(table.uses[first].triangle(), table.uses[u].triangle());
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
    if (std::abs(winding[c]) / (4.0 * std::numbers::pi) <= 0.5) continue;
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

namespace {

// analyzeMesh works on fixed blocks (independent of the thread count) whose results are merged
// in block order, so every sum, including the floating-point ones, is deterministic.
constexpr int kBlock = 1 << 14;

/// Run-length accumulation per component: consecutive items mostly share their component.
template <class T>
struct Runs {
  std::vector<std::pair<int, T>> runs;
  T& at(int component) {
    if (runs.empty() || runs.back().first != component) runs.push_back({component, T{}});
    return runs.back().second;
  }
};

struct EdgeBlock {
  int edges = 0, boundary = 0, nonManifold = 0, inconsistent = 0;
  std::vector<std::array<int, 4>> irregular;  // (lo, hi, uses, component) for uses != 2
};

struct VertexBlock {
  int vertices = 0, isolated = 0, nonManifold = 0;
  Runs<int> perComponent;
};

struct Geometry {
  double area = 0, volume = 0;
};

/// Whether the fan of v is one disc (interior vertex) or one half-disc (boundary vertex): its
/// link, the edges (a, b) of the triangles (v, a, b), is a single cycle or a single path.
bool fanIsDiscGeneral(const Mesh& mesh, int v, const int* fan, int count);

/// Fast path for the common case, an interior vertex of a consistently oriented manifold: the
/// link edges a -> b (in each triangle's own orientation) form one directed cycle. True only if
/// they do (every a distinct, following b -> next a visits all edges once and closes); false
/// means "not this case", not "not a disc".
bool fanIsOrientedCycle(const Mesh& mesh, int v, const int* fan, int count) {
  constexpr int kMax = 32;
  if (count < 3 || count > kMax) return false;
  int from[kMax], to[kMax];
  for (int f = 0; f < count; ++f) {
    const auto& t = mesh.triangles[fan[f]];
    const int c = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    from[f] = t[(c + 1) % 3];
    to[f] = t[(c + 2) % 3];
    for (int g = 0; g < f; ++g)
      if (from[g] == from[f]) return false;
  }
  // Distinct `from` nodes: the successor of each edge is unique if it exists.
  int q = 0;
  for (int step = 1; step < count; ++step) {
    int next = -1;
    for (int g = 0; g < count; ++g)
      if (from[g] == to[q]) {
        next = g;
        break;
      }
    if (next <= 0) return false;  // a dead end, or back at the start too early
    q = next;
  }
  return to[q] == from[0];
}

bool fanIsDiscGeneral(const Mesh& mesh, int v, const int* fan, int count) {
  // Links are small (the vertex degree): fixed arrays and linear search, no allocation.
  constexpr int kMax = 64;
  int node[kMax], degree[kMax], parent[kMax];
  int n = 0, pieces = 0;
  if (2 * count > kMax) {  // a vertex of very high degree: the general (sorting) way
    std::vector<int> nodes;
    for (int f = 0; f < count; ++f)
      for (int c : mesh.triangles[fan[f]])
        if (c != v) nodes.push_back(c);
    std::sort(nodes.begin(), nodes.end());
    std::vector<int> deg(nodes.size(), 0), par(nodes.size());
    std::iota(par.begin(), par.end(), 0);
    auto find = [&](int x) {
      while (par[x] != x) x = par[x] = par[par[x]];
      return x;
    };
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    int comps = int(nodes.size());
    for (int f = 0; f < count; ++f) {
      const auto& t = mesh.triangles[fan[f]];
      int c = 0;
      while (t[c] != v) ++c;
      const int x = int(std::lower_bound(nodes.begin(), nodes.end(), t[(c + 1) % 3]) - nodes.begin());
      const int y = int(std::lower_bound(nodes.begin(), nodes.end(), t[(c + 2) % 3]) - nodes.begin());
      if (++deg[x] > 2 || ++deg[y] > 2) return false;
      const int rx = find(x), ry = find(y);
      if (rx != ry) {
        par[rx] = ry;
        --comps;
      }
    }
    return comps == 1;
  }
  auto local = [&](int x) {
    for (int q = 0; q < n; ++q)
      if (node[q] == x) return q;
    node[n] = x;
    degree[n] = 0;
    parent[n] = n;
    ++pieces;
    return n++;
  };
  auto root = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int f = 0; f < count; ++f) {
    const auto& t = mesh.triangles[fan[f]];
    int c = 0;
    while (t[c] != v) ++c;
    const int x = local(t[(c + 1) % 3]), y = local(t[(c + 2) % 3]);
    if (++degree[x] > 2 || ++degree[y] > 2) return false;  // an edge (v, .) in > 2 triangles
    const int rx = root(x), ry = root(y);
    if (rx != ry) {
      parent[rx] = ry;
      --pieces;
    }
  }
  return pieces == 1;
}

}  // namespace

MeshTopology analyzeMesh(const Mesh& mesh) {
  const detail::EdgeTable table = detail::buildEdgeTable(mesh);
  const std::vector<int> labels = componentsFromTable(mesh, table);
  const int nv = int(mesh.vertices.size());
  const std::size_t nt = mesh.triangles.size();
  const int nc = componentCount(labels);
  auto blocks = [](std::size_t n) { return int((n + kBlock - 1) / kBlock); };
  auto forBlocks = [](int count, auto&& fn) {
    tbb::parallel_for(tbb::blocked_range<int>(0, count, 1),
                      [&](const tbb::blocked_range<int>& r) {
                        for (int b = r.begin(); b < r.end(); ++b) fn(b);
                      });
  };

  MeshTopology report;
  report.triangles = int(nt);
  report.components.resize(nc);
  std::vector<std::uint8_t> componentOpen(nc, 0);
  // F: degenerate triangles each form a component of their own in `labels` (they share no
  // edge); they count in their component's triangles but not in χ, and make it "not closed".
  for (std::size_t t = 0; t < nt; ++t) {
    ComponentTopology& comp = report.components[labels[t]];
    comp.triangles++;
    if (table.degenerate[t]) {
      report.degenerateTriangles++;
      componentOpen[labels[t]] = 1;
    } else {
      comp.euler++;
    }
  }

  // E: 2E = 3F + Σ_e (2 - uses_e), so only the irregular edges (uses != 2) need per-edge work.
  std::vector<EdgeBlock> eb(blocks(std::size_t(nv)));
  forBlocks(int(eb.size()), [&](int b) {
    EdgeBlock& out = eb[b];
    table.forEachEdge(b * kBlock, std::min(nv, (b + 1) * kBlock), [&](int lo, int hi, int first, int count) {
      out.edges++;
      if (count == 2) {
        if (table.uses[first].forward() == table.uses[first + 1].forward()) out.inconsistent++;
        return;
      }
      (count == 1 ? out.boundary : out.nonManifold)++;
      out.irregular.push_back({lo, hi, count, labels[table.uses[first].triangle()]});
    });
  });
  std::vector<int> twiceEdges(nc, 0);  // 2 E_c
  for (std::size_t t = 0; t < nt; ++t)
    if (!table.degenerate[t]) twiceEdges[labels[t]] += 3;
  UnionFind boundaryUf{std::size_t(nv)};  // joins the vertices of boundary edges into loops
  std::vector<std::pair<int, int>> boundaryEdges;  // (component, lower vertex)
  for (const EdgeBlock& b : eb) {
    report.edges += b.edges;
    report.boundaryEdges += b.boundary;
    report.nonManifoldEdges += b.nonManifold;
    report.inconsistentEdges += b.inconsistent;
    for (const auto& [lo, hi, uses, comp] : b.irregular) {
      twiceEdges[comp] += 2 - uses;
      componentOpen[comp] = 1;
      if (uses == 1) {
        boundaryUf.unite(lo, hi);
        boundaryEdges.emplace_back(comp, lo);
      }
    }
  }
  for (int c = 0; c < nc; ++c) {
    report.components[c].edges = twiceEdges[c] / 2;
    report.components[c].euler -= twiceEdges[c] / 2;
  }
  // Boundary loops per component: distinct (component, loop root) pairs.
  for (auto& [comp, v] : boundaryEdges) v = boundaryUf.find(v);
  std::sort(boundaryEdges.begin(), boundaryEdges.end());
  boundaryEdges.erase(std::unique(boundaryEdges.begin(), boundaryEdges.end()), boundaryEdges.end());
  for (const auto& [comp, root] : boundaryEdges) report.components[comp].boundaryLoops++;

  // V and the vertex fans. A vertex counts once in each component it touches.
  std::vector<int> fanStart(std::size_t(nv) + 1, 0);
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
  std::vector<VertexBlock> vb(blocks(std::size_t(nv)));
  forBlocks(int(vb.size()), [&](int b) {
    VertexBlock& out = vb[b];
    std::vector<int> comps;  // reused: no allocation per vertex
    for (int v = b * kBlock; v < std::min(nv, (b + 1) * kBlock); ++v) {
      const int first = fanStart[v], count = fanStart[v + 1] - first;
      if (count == 0) {
        out.isolated++;
        continue;
      }
      out.vertices++;
      const int* vfan = fan.data() + first;
      if (fanIsOrientedCycle(mesh, v, vfan, count)) {
        // One cycle of triangles joined by edges: all in one component.
        out.perComponent.at(labels[vfan[0]])++;
        continue;
      }
      // Distinct components around v (one, except at a pinch between components).
      comps.clear();
      for (int f = 0; f < count; ++f) {
        const int c = labels[vfan[f]];
        if (std::find(comps.begin(), comps.end(), c) == comps.end()) comps.push_back(c);
      }
      for (int c : comps) out.perComponent.at(c)++;
      if (!fanIsDiscGeneral(mesh, v, vfan, count)) out.nonManifold++;
    }
  });
  for (const VertexBlock& b : vb) {
    report.vertices += b.vertices;
    report.isolatedVertices += b.isolated;
    report.nonManifoldVertices += b.nonManifold;
    for (const auto& [c, n] : b.perComponent.runs) {
      report.components[c].vertices += n;
      report.components[c].euler += n;
    }
  }

  // Area and signed volume (divergence theorem about a reference point near the mesh).
  const Vec3 r = referencePoint(mesh);
  std::vector<Runs<Geometry>> gb(blocks(nt));
  forBlocks(int(gb.size()), [&](int b) {
    for (std::size_t t = std::size_t(b) * kBlock; t < std::min(nt, std::size_t(b + 1) * kBlock); ++t) {
      if (table.degenerate[t]) continue;
      const auto& tri = mesh.triangles[t];
      const Vec3 a = mesh.vertices[tri[0]] - r, p = mesh.vertices[tri[1]] - r,
                 c = mesh.vertices[tri[2]] - r;
      Geometry& g = gb[b].at(labels[t]);
      g.area += 0.5 * norm(cross(p - a, c - a));
      g.volume += dot(a, cross(p, c)) / 6.0;
    }
  });
  for (const auto& b : gb)
    for (const auto& [c, g] : b.runs) {
      report.components[c].area += g.area;
      report.components[c].volume += g.volume;
    }

  for (int c = 0; c < nc; ++c) {
    ComponentTopology& comp = report.components[c];
    comp.closed = !componentOpen[c];
    // χ = 2 - 2g - b for an orientable surface with b boundary loops.
    comp.genus = (2 - comp.euler - comp.boundaryLoops) / 2;
    report.area += comp.area;
    report.volume += comp.volume;
  }
  report.euler = report.vertices - report.edges + (report.triangles - report.degenerateTriangles);
  return report;
}

}  // namespace isocurate
