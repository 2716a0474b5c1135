#pragma once
// A brute-force, independent computation of the topology of one level set of the Freudenthal PL
// interpolant of a padded volume, for cross-checking the contour tree: no sorting, no trees,
// just the cells the level set {f >= iso} cuts. Test-only (quadratic memory habits are fine).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <unordered_map>
#include <vector>

#include "volume/volume.hpp"

namespace isocurate::oracle {

struct UnionFind {
  std::vector<std::int64_t> p;
  explicit UnionFind(std::size_t n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  std::int64_t find(std::int64_t x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  }
  void unite(std::int64_t a, std::int64_t b) {
    a = find(a);
    b = find(b);
    if (a != b) p[std::max(a, b)] = std::min(a, b);
  }
};

struct Contour {
  int euler = 0;
  double area = 0;
  double volume = 0;  // signed volume enclosed (divergence theorem; > 0 for outer boundaries)
};

struct LevelSet {
  int contours = 0;              // components of the level set surface
  double area = 0;               // of the surface
  double volume = 0;             // of {f >= iso}, by cutting each tetrahedron
  std::vector<Contour> perContour;  // sorted by decreasing |volume|
  int solids = 0;                // components of {f >= iso}
  int complements = 0;           // components of {f < iso} (cavities + the outside)
  std::vector<int> euler;        // χ of each contour, sorted
  int voids() const { return complements - 1; }
  int genus() const {
    int g = 0;
    for (int e : euler) g += (2 - e) / 2;
    return g;
  }
};

inline double tetVolume(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  return std::abs(dot(b - a, cross(c - a, d - a))) / 6.0;
}

/// `padded` must already hold the padding layer (padVolume). Inside means value >= iso.
inline LevelSet levelSet(const Volume& padded, double iso) {
  const int nx = padded.dims[0], ny = padded.dims[1], nz = padded.dims[2];
  const std::size_t n = padded.size();
  auto inside = [&](std::size_t v) { return double(padded.values[v]) >= iso; };
  auto idx = [&](int i, int j, int k) { return padded.index(i, j, k); };
  LevelSet out;
  // Vertex components through Freudenthal edges.
  UnionFind vert(n);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& d : kFreudenthalNeighbours) {
          const int a = i + d[0], b = j + d[1], c = k + d[2];
          if (a < 0 || b < 0 || c < 0 || a >= nx || b >= ny || c >= nz) continue;
          const std::size_t u = idx(i, j, k), w = idx(a, b, c);
          if (inside(u) == inside(w)) vert.unite(std::int64_t(u), std::int64_t(w));
        }
  for (std::size_t v = 0; v < n; ++v)
    if (vert.find(std::int64_t(v)) == std::int64_t(v)) (inside(v) ? out.solids : out.complements)++;

  // Level-set cell complex: a vertex per crossed edge, an edge per crossed triangle, a face per
  // crossed tetrahedron. Contours are its components; χ = V - E + F per component.
  std::unordered_map<std::uint64_t, std::int64_t> edgeId;
  auto edgeKey = [&](std::size_t a, std::size_t b) {
    if (a > b) std::swap(a, b);
    return std::uint64_t(a) * n + b;
  };
  auto getEdge = [&](std::size_t a, std::size_t b) {
    auto [it, fresh] = edgeId.try_emplace(edgeKey(a, b), std::int64_t(edgeId.size()));
    return it->second;
  };
  std::vector<std::array<std::size_t, 3>> triangles;  // crossed triangles (deduplicated below)
  std::vector<std::int64_t> tetEdge;                    // one crossed edge per crossed tet
  std::vector<double> pieceArea, pieceVolume;           // per crossed tet
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i)
        for (const auto& tet : kFreudenthalTetrahedra) {
          std::array<std::size_t, 4> v;
          for (int q = 0; q < 4; ++q)
            v[q] = idx(i + (tet[q] & 1), j + (tet[q] >> 1 & 1), k + (tet[q] >> 2 & 1));
          int nin = 0;
          for (auto x : v) nin += inside(x);
          if (nin == 4) {
            Vec3 P[4];
            for (int q = 0; q < 4; ++q)
              P[q] = padded.position(i + (tet[q] & 1), j + (tet[q] >> 1 & 1), k + (tet[q] >> 2 & 1));
            out.volume += tetVolume(P[0], P[1], P[2], P[3]);
          }
          if (nin == 0 || nin == 4) continue;
          std::int64_t first = -1;
          for (int a = 0; a < 4; ++a)
            for (int b = a + 1; b < 4; ++b)
              if (inside(v[a]) != inside(v[b])) {
                const std::int64_t e = getEdge(v[a], v[b]);
                if (first < 0) first = e;
              }
          tetEdge.push_back(first);
          // Geometry at iso, computed directly: sort the vertices, cut the tetrahedron.
          {
            std::array<int, 4> o{0, 1, 2, 3};
            std::sort(o.begin(), o.end(), [&](int x, int y) {
              return padded.values[v[x]] < padded.values[v[y]];
            });
            Vec3 P[4];
            double F[4];
            for (int q = 0; q < 4; ++q) {
              const std::size_t w = v[o[q]];
              const int wi = int(w % nx), wj = int(w / nx % ny), wk = int(w / (std::size_t(nx) * ny));
              P[q] = padded.position(wi, wj, wk);
              F[q] = padded.values[w];
            }
            auto X = [&](int a, int b) {  // crossing on edge (a below, b above)
              const double lam = (iso - F[a]) / (F[b] - F[a]);
              return P[a] + (P[b] - P[a]) * lam;
            };
            const int below = 4 - nin;
            std::vector<Vec3> poly;
            double solid = 0;
            if (below == 3) {  // v3 above
              poly = {X(0, 3), X(1, 3), X(2, 3)};
              solid = tetVolume(P[3], poly[0], poly[1], poly[2]);
            } else if (below == 1) {  // v0 below
              poly = {X(0, 1), X(0, 2), X(0, 3)};
              solid = tetVolume(P[0], P[1], P[2], P[3]) - tetVolume(P[0], poly[0], poly[1], poly[2]);
            } else {  // prism (v2, X02, X12) - (v3, X03, X13)
              const Vec3 a = P[2], b = X(0, 2), c = X(1, 2), a2 = P[3], b2 = X(0, 3), c2 = X(1, 3);
              solid = tetVolume(a, b, c, a2) + tetVolume(b, c, a2, b2) + tetVolume(c, a2, b2, c2);
              poly = {X(0, 2), X(0, 3), X(1, 3), X(1, 2)};
            }
            // Area and divergence volume of the piece, oriented out of {f >= iso}.
            Vec3 area{0, 0, 0};
            for (std::size_t q = 1; q + 1 < poly.size(); ++q)
              area += cross(poly[q] - poly[0], poly[q + 1] - poly[0]) * 0.5;
            Vec3 n = normalized(area);
            if (dot(n, P[0] - P[3]) < 0) n = -n;
            const double a = norm(area);
            pieceArea.push_back(a);
            pieceVolume.push_back(dot(n, poly[0]) * a / 3.0);
            out.area += a;
            out.volume += solid;
          }
          for (int skip = 0; skip < 4; ++skip) {
            std::array<std::size_t, 3> f;
            int m = 0;
            for (int q = 0; q < 4; ++q)
              if (q != skip) f[m++] = v[q];
            const int fin = inside(f[0]) + inside(f[1]) + inside(f[2]);
            if (fin == 0 || fin == 3) continue;
            std::sort(f.begin(), f.end());
            triangles.push_back(f);
          }
        }
  std::sort(triangles.begin(), triangles.end());
  triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
  UnionFind comp(edgeId.size());
  // A crossed triangle's level-set segment joins its two crossed edges; tets add nothing new
  // (their crossed edges are already joined through their crossed faces).
  std::vector<std::int64_t> triEdge(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& f = triangles[t];
    std::int64_t ends[2];
    int m = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b)
        if (inside(f[a]) != inside(f[b])) ends[m++] = getEdge(f[a], f[b]);
    comp.unite(ends[0], ends[1]);
    triEdge[t] = ends[0];
  }
  std::map<std::int64_t, int> chi;
  for (std::size_t e = 0; e < edgeId.size(); ++e) ++chi[comp.find(std::int64_t(e))];
  for (std::int64_t e : triEdge) --chi[comp.find(e)];
  for (std::int64_t e : tetEdge) ++chi[comp.find(e)];
  std::map<std::int64_t, Contour> contour;
  for (auto& [root, x] : chi) {
    out.euler.push_back(x);
    contour[root].euler = x;
  }
  for (std::size_t q = 0; q < tetEdge.size(); ++q) {
    Contour& c = contour[comp.find(tetEdge[q])];
    c.area += pieceArea[q];
    c.volume += pieceVolume[q];
  }
  for (auto& [root, c] : contour) out.perContour.push_back(c);
  std::sort(out.perContour.begin(), out.perContour.end(), [](const Contour& a, const Contour& b) {
    return std::abs(a.volume) > std::abs(b.volume);
  });
  std::sort(out.euler.begin(), out.euler.end());
  out.contours = int(out.euler.size());
  return out;
}

}  // namespace isocurate::oracle
