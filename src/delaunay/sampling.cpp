// Initial samples, manifold check and refinement points of the delaunay stage (DESIGN.md §4).
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <optional>
#include <span>

#include "common/rows.hpp"
#include "common/union_find.hpp"
#include "common/scatter.hpp"
#include "delaunay/detail_cgal.hpp"
#include "delaunay/detail_sampling.hpp"

namespace isocurate::detail {
namespace {

/// Key of the cubic hash cell of side h holding p.
struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};
CellKey keyOf(Vec3 p, double h) {
  return {std::int64_t(std::floor(p.x / h)), std::int64_t(std::floor(p.y / h)), std::int64_t(std::floor(p.z / h))};
}

/// Point indices bucketed by cubic cell of side h: an open-addressing table cell -> last point
/// added, the points of a cell chained through `next`. 4x4x4 blocks of cells take consecutive
/// slots, so the spatially coherent queries of marching-tetrahedra vertices stay in cache
/// (std::unordered_map's node chasing cost 20% of the sparse path on 1EVE at 0.5 A).
class CellGrid {
 public:
  explicit CellGrid(double h) : h_(h) { rehash(1 << 12); }
  CellKey key(Vec3 p) const { return keyOf(p, h_); }
  /// Calls visit(i) for the points of the cells that meet the cube of half side r around p
  /// (8 cells when r <= h/2) until it returns false; false then.
  template <class F>
  bool forWithin(Vec3 p, double r, F&& visit) const {
    const CellKey lo = keyOf(p - Vec3{r, r, r}, h_), hi = keyOf(p + Vec3{r, r, r}, h_);
    for (std::int64_t z = lo.z; z <= hi.z; ++z)
      for (std::int64_t y = lo.y; y <= hi.y; ++y)
        for (std::int64_t x = lo.x; x <= hi.x; ++x)
          for (int i = heads_[find({x, y, z})]; i >= 0; i = next_[i])
            if (!visit(i)) return false;
    return true;
  }
  void add(CellKey k, int i) {
    if (2 * (used_ + 1) > keys_.size()) rehash(2 * keys_.size());
    if (next_.size() <= std::size_t(i)) next_.resize(std::max<std::size_t>(i + 1, 2 * next_.size()), -1);
    const std::size_t s = find(k);
    if (heads_[s] < 0) keys_[s] = k, ++used_;
    next_[i] = heads_[s];
    heads_[s] = i;
  }

 private:
  /// The slot of k, or the empty slot where it would go (linear probing; never full).
  std::size_t find(CellKey k) const {
    std::uint64_t h = std::uint64_t(k.x >> 2) * 0x9E3779B97F4A7C15ull ^ std::uint64_t(k.y >> 2) * 0xC2B2AE3D27D4EB4Full ^
                      std::uint64_t(k.z >> 2) * 0x165667B19E3779F9ull;
    h = ((h ^ (h >> 29)) << 6) | std::uint64_t((k.x & 3) | (k.y & 3) << 2 | (k.z & 3) << 4);
    for (std::size_t s = h & (keys_.size() - 1);; s = (s + 1) & (keys_.size() - 1))
      if (heads_[s] < 0 || keys_[s] == k) return s;
  }
  void rehash(std::size_t capacity) {
    std::vector<CellKey> keys = std::move(keys_);
    std::vector<int> heads = std::move(heads_);
    keys_.assign(capacity, CellKey{});
    heads_.assign(capacity, -1);
    for (std::size_t s = 0; s < keys.size(); ++s)
      if (heads[s] >= 0) {
        const std::size_t t = find(keys[s]);
        keys_[t] = keys[s];
        heads_[t] = heads[s];
      }
  }
  double h_;
  std::size_t used_ = 0;
  std::vector<CellKey> keys_;
  std::vector<int> heads_, next_;
};

/// Keeps points in order, dropping each one that lies within r of a point already kept.
class PoissonFilter {
 public:
  explicit PoissonFilter(double r) : r_(r), grid_(2 * r) {}
  bool tryKeep(Vec3 p) {
    if (!grid_.forWithin(p, r_, [&](int i) { return squaredNorm(p - kept_[i]) >= r_ * r_; })) return false;
    grid_.add(grid_.key(p), int(kept_.size()));
    kept_.push_back(p);
    return true;
  }

 private:
  double r_;
  CellGrid grid_;
  std::vector<Vec3> kept_;
};

/// Parameters on a segment a-b (either order) between which it crosses {f = iso}.
struct Bracket {
  double lo, hi;
};
Vec3 pointAt(Vec3 a, Vec3 b, double t) { return a + (b - a) * t; }

/// The first bracket of the segment a-b's crossing with {f = iso} nearest the parameter t0:
/// sampled outwards from t0 in both directions at `step`.
std::optional<Bracket> bracketNear(const Interpolant& f, double iso, Vec3 a, Vec3 b, double t0, double step) {
  const double len = distance(a, b);
  if (len <= 0) return std::nullopt;
  const double dt = std::min(1.0, step / len);
  auto in = [&](double t) { return f(pointAt(a, b, t)) >= iso; };
  const bool centre = in(t0);
  for (double d = dt;; d += dt) {
    const double up = std::min(1.0, t0 + d), down = std::max(0.0, t0 - d);
    if (in(up) != centre) return Bracket{std::min(1.0, t0 + d - dt), up};
    if (in(down) != centre) return Bracket{std::max(0.0, t0 - d + dt), down};
    if (up >= 1.0 && down <= 0.0) return std::nullopt;
  }
}

/// The crossing in a bracket, by 40 bisections.
Vec3 bisect(const Interpolant& f, double iso, Vec3 a, Vec3 b, Bracket br) {
  auto in = [&](double t) { return f(pointAt(a, b, t)) >= iso; };
  const bool loIn = in(br.lo);
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (br.lo + br.hi);
    (in(mid) == loIn ? br.lo : br.hi) = mid;
  }
  return pointAt(a, b, 0.5 * (br.lo + br.hi));
}

/// Whether bisect's point is certainly within `bound` of p: the distance to p is convex along
/// the segment, so both bracket ends within it, by more than the rounding of the points and
/// distances (orders of magnitude below 1e-9 of the coordinates), put every point between them
/// there too.
bool bracketWithin(Vec3 a, Vec3 b, Bracket br, Vec3 p, double bound) {
  const double margin = 1e-9 * (norm(a) + norm(b) + bound);
  return std::max(distance(pointAt(a, b, br.lo), p), distance(pointAt(a, b, br.hi), p)) <= bound - margin;
}

/// Clips the segment a-b to the grid's box (outside it every point is outside Σ).
std::pair<Vec3, Vec3> clipToGrid(const Interpolant& f, const Volume& v, Vec3 a, Vec3 b) {
  const Vec3 ga = f.toGrid(a), gb = f.toGrid(b);
  double t0 = 0, t1 = 1;
  for (int k = 0; k < 3; ++k) {
    const double d = gb[k] - ga[k], hi = v.dims[k] - 1;
    if (std::abs(d) < 1e-300) {
      if (ga[k] < 0 || ga[k] > hi) return {a, a};
      continue;
    }
    double s0 = (0 - ga[k]) / d, s1 = (hi - ga[k]) / d;
    if (s0 > s1) std::swap(s0, s1);
    t0 = std::max(t0, s0);
    t1 = std::min(t1, s1);
  }
  if (t1 <= t0) return {a, a};
  return {a + (b - a) * t0, a + (b - a) * t1};
}

}  // namespace

/// Outward unit normals at the vertices: minus the gradient of the interpolant by central
/// differences one voxel wide along the grid axes. The field is smoother over that stencil
/// than the marching-tetrahedra facets are (their slivers turn the facet normals by tens of
/// degrees), and curvature from normal differences needs smooth normals.
std::vector<Vec3> vertexNormals(const Mesh& m, const Interpolant& f, const Volume& padded) {
  std::vector<Vec3> n(m.vertices.size(), Vec3{});
  const Mat3 inv = inverse(padded.axes);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m.vertices.size(), 4096), [&](const auto& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      const Vec3 g = f.toGrid(m.vertices[v]);
      Vec3 d{};  // gradient in grid coordinates
      for (int a = 0; a < 3; ++a) {
        Vec3 e{};
        e[a] = 1.0;
        d[a] = 0.5 * (f.atGrid(g + e) - f.atGrid(g - e));
      }
      // World gradient = A^-T d for world = A g + origin.
      const Vec3 w{dot(inv.col[0], d), dot(inv.col[1], d), dot(inv.col[2], d)};
      if (squaredNorm(w) > 0) n[v] = normalized(w) * -1.0;
    }
  });
  return n;
}

namespace {

/// Per grid cube: 0 when all 8 corners are outside (< iso), 1 when all are inside, 2 mixed. The
/// interpolant inside a cube is a convex combination of its corners, so a uniform cube holds
/// no crossing and a march can jump across it.
std::vector<std::uint8_t> cubeSides(const Volume& v, double iso) {
  const int nx = v.dims[0] - 1, ny = v.dims[1] - 1, nz = v.dims[2] - 1;
  std::vector<std::uint8_t> side(std::size_t(std::max(nx, 0)) * std::max(ny, 0) * std::max(nz, 0));
  tbb::parallel_for(tbb::blocked_range<int>(0, std::max(nz, 0)), [&](const tbb::blocked_range<int>& r) {
    for (int k = r.begin(); k != r.end(); ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          int in = 0;
          for (int c = 0; c < 8; ++c) in += v.at(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2)) >= iso;
          side[i + std::size_t(nx) * (j + std::size_t(ny) * k)] = in == 0 ? 0 : in == 8 ? 1 : 2;
        }
  });
  return side;
}

/// The first d in d0, d0 + step, ... <= dmax where g + dir d is on the other side of iso than
/// `inside`, the same d as evaluating every step, but steps in uniform cubes of that side are
/// skipped (the march mostly crosses solid or solvent).
std::optional<double> firstSideChange(const Interpolant& f, const Volume& v, const std::vector<std::uint8_t>& side,
                                      double iso, Vec3 g, Vec3 dir, bool inside, double d0, double step,
                                      double dmax) {
  for (double d = d0; d <= dmax;) {
    const Vec3 p = g + dir * d;
    int c[3];
    bool inGrid = true;
    for (int a = 0; a < 3; ++a) {
      inGrid = inGrid && p[a] >= 0 && p[a] < v.dims[a] - 1;
      c[a] = inGrid ? int(p[a]) : 0;
    }
    if (inGrid && side[c[0] + std::size_t(v.dims[0] - 1) * (c[1] + std::size_t(v.dims[1] - 1) * c[2])] == inside) {
      // Exit parameter of this (closed) cube; every step up to it is on the start side.
      double exit = INFINITY;
      for (int a = 0; a < 3; ++a)
        if (dir[a] != 0) exit = std::min(exit, d + ((dir[a] > 0 ? c[a] + 1 : c[a]) - p[a]) / dir[a]);
      d += step * std::max(1.0, std::floor((exit - d) / step) + 1);
      continue;
    }
    if ((f.atGrid(p) >= iso) != inside) return d;
    d += step;
  }
  return std::nullopt;
}

}  // namespace

std::vector<double> localFeatureSize(const Mesh& m, const Volume& padded, double iso, double reach,
                                     double voxel) {
  const Interpolant f(padded);
  const std::vector<Vec3> normal = vertexNormals(m, f, padded);
  std::vector<double> lfs(m.vertices.size(), reach);
  // Curvature: for points p, q on a sphere of radius R with exact normals |n_p - n_q| = |p - q| / R.
  // Edges much shorter than a voxel (marching tetrahedra cut grid edges near their ends) carry
  // mostly noise in their normals, so only edges of at least 0.3 voxel vote.
  for (const auto& t : m.triangles)
    for (int j = 0; j < 3; ++j) {
      const int a = t[j], b = t[(j + 1) % 3];
      const double len = distance(m.vertices[a], m.vertices[b]);
      const double turn = norm(normal[a] - normal[b]);
      if (len < 0.3 * voxel || turn <= 0) continue;
      const double radius = len / turn;
      lfs[a] = std::min(lfs[a], radius);
      lfs[b] = std::min(lfs[b], radius);
    }
  // Thickness and gap: march along the normal (from half a voxel off the own sheet) to the
  // first change of side; the medial axis lies at most half way there.
  const double step = 0.25 * voxel;
  const std::vector<std::uint8_t> side = cubeSides(padded, iso);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m.vertices.size(), 1024), [&](const auto& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      if (squaredNorm(normal[v]) == 0) continue;
      // In grid coordinates: the march then costs one interpolation per step, no transform.
      const Vec3 g = f.toGrid(m.vertices[v]), dir = f.toGrid(m.vertices[v] + normal[v]) - g;
      for (double sign : {-1.0, 1.0}) {  // inward: the solid ends; outward: the next sheet
        const bool startInside = sign < 0;
        if (const auto d = firstSideChange(f, padded, side, iso, g, dir * sign, startInside, 0.5 * voxel, step,
                                           2 * lfs[v]))
          lfs[v] = std::min(lfs[v], 0.5 * *d);
      }
    }
  });
  return lfs;
}

namespace {

/// Which of the merged points `unique` (taken from the marching-tetrahedra vertices `source`) the
/// decimation keeps, as ascending indices into `unique`.
std::vector<int> decimatedSamples(const Mesh& isosurface, const Volume& padded, double iso, const SamplingOptions& opt,
                                  double voxel, const std::vector<Vec3>& unique, const std::vector<int>& source) {
  std::vector<int> kept;
  const double rmax = opt.decimation * voxel;
  if (opt.featureSensitivity <= 0) {
    PoissonFilter sparse(rmax);
    for (int k = 0; k < int(unique.size()); ++k)
      if (sparse.tryKeep(unique[k])) kept.push_back(k);
    return kept;
  }
  // Variable-radius Poisson disk: points in increasing radius (dense regions first); a point is
  // dropped when a kept point lies within the kept point's radius (the smaller of the two), so
  // narrow regions stay dense right up to their border.
  if (unique.empty()) return kept;
  const std::vector<double> lfs = localFeatureSize(isosurface, padded, iso, rmax / opt.featureSensitivity, voxel);
  std::vector<double> radius(unique.size());
  for (std::size_t k = 0; k < unique.size(); ++k)
    radius[k] = lfs[source[k]] < opt.keepBelow * voxel ? 0.0 : std::min(rmax, opt.featureSensitivity * lfs[source[k]]);
  std::vector<int> order(unique.size());
  for (int k = 0; k < int(order.size()); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return radius[a] < radius[b]; });
  // Every kept q has radius[q] <= radius[p], so the search around p needs radius[p] only;
  // cells fitted to the typical radius keep the candidate lists short.
  CellGrid grid(std::max(2 * radius[order[order.size() / 2]], 0.5 * rmax));
  for (int k : order) {
    const Vec3 p = unique[k];
    if (!grid.forWithin(p, radius[k], [&](int q) { return squaredNorm(p - unique[q]) >= radius[q] * radius[q]; })) continue;
    grid.add(grid.key(p), k);
    kept.push_back(k);
  }
  // Back to the marching-tetrahedra order (spatially coherent, deterministic).
  std::sort(kept.begin(), kept.end());
  return kept;
}

}  // namespace

std::vector<Vec3> initialSamples(const Mesh& isosurface, const Volume& padded, double iso,
                                 const SamplingOptions& opt, double voxel, std::vector<int>* sourceOut) {
  // Merge near-duplicates first: marching-tetrahedra vertices on different grid edges can
  // nearly coincide next to a grid vertex whose value is just above the isovalue.
  PoissonFilter dedupe(0.1 * voxel);
  std::vector<Vec3> unique;
  std::vector<int> source;  // index of each unique point's vertex
  unique.reserve(isosurface.vertices.size());
  for (int v = 0; v < int(isosurface.vertices.size()); ++v)
    if (dedupe.tryKeep(isosurface.vertices[v])) unique.push_back(isosurface.vertices[v]), source.push_back(v);
  if (opt.decimation <= 0) {
    if (sourceOut) *sourceOut = std::move(source);
    return unique;
  }
  const std::vector<int> kept = decimatedSamples(isosurface, padded, iso, opt, voxel, unique, source);
  std::vector<Vec3> out;
  out.reserve(kept.size());
  if (sourceOut) sourceOut->clear();
  for (int k : kept) {
    out.push_back(unique[k]);
    if (sourceOut) sourceOut->push_back(source[k]);
  }
  return out;
}

namespace {

/// Whether the link edges (a -> b, in the triangles' orientation) of a vertex are one directed
/// cycle, i.e. its triangles form one disk: no two edges leave the same a, and the walk, which
/// may start anywhere, closes after exactly |link| steps (a hash map per vertex cost more).
bool linkEdgesAreCycle(std::span<const std::pair<int, int>> link) {
  for (std::size_t k = 1; k < link.size(); ++k)
    for (std::size_t i = 0; i < k; ++i)
      if (link[i].first == link[k].first) return false;
  if (link.empty()) return true;
  const int start = link.front().first;
  int steps = 0, cur = start;
  do {
    auto it = std::find_if(link.begin(), link.end(), [&](const auto& e) { return e.first == cur; });
    if (it == link.end()) return false;
    cur = it->second;
    ++steps;
  } while (cur != start && steps <= int(link.size()));
  return steps == int(link.size());
}

/// linkEdgesAreCycle for the triangles tri(0..n) around v (`link` is scratch).
template <class Tri>
bool linkIsCycle(int v, int n, Tri&& tri, std::vector<std::pair<int, int>>& link) {
  link.clear();
  for (int k = 0; k < n; ++k) {
    const std::array<int, 3>& t = tri(k);
    const int j = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    link.emplace_back(t[(j + 1) % 3], t[(j + 2) % 3]);
  }
  return linkEdgesAreCycle(link);
}

/// Edges between bad vertices not in exactly two of the triangles `around` v, counted from
/// their lower end (`bad` and the ids are those of the triangles).
template <class Bad>
int badEdgesFrom(int v, const std::vector<std::array<int, 3>>& around, Bad&& bad, std::vector<int>& partners) {
  partners.clear();
  for (const auto& t : around)
    for (int u : t)
      if (u > v && bad(u)) partners.push_back(u);
  std::sort(partners.begin(), partners.end());
  int count = 0;
  for (std::size_t i = 0; i < partners.size();) {
    std::size_t j = i;
    while (j < partners.size() && partners[j] == partners[i]) ++j;
    if (j - i != 2) ++count;
    i = j;
  }
  return count;
}

// Adds a bad vertex v, whose restricted triangles are `around` (numbered like v), to the check:
// its bad edges and the ring of samples around it. `point` maps that numbering to the points.
template <class Bad, class ToPoint>
void addBadVertex(ManifoldCheck& check, int v, const std::vector<std::array<int, 3>>& around, Bad&& bad,
                  ToPoint&& point, std::vector<int>& partners) {
  ++check.badVertices;
  check.badPoint[point(v)] = 1;
  check.nearBad[point(v)] = 1;
  check.badEdges += badEdgesFrom(v, around, bad, partners);
  for (const auto& t : around)
    for (int u : t) check.nearBad[point(u)] = 1;
}

}  // namespace

ManifoldCheck checkManifold(const RestrictedDelaunay& rd) {
  const Mesh& m = rd.surface;
  const int nv = int(m.vertices.size());
  ManifoldCheck check;
  check.badPoint.assign(rd.del.points.size(), 0);
  // The link edge of every vertex in each of its triangles (compressed rows): the tests read
  // their rows in order, where rows of triangle ids sent them to the triangles at random.
  const Rows<std::pair<int, int>> links =
      buildRows<std::pair<int, int>>(nv, int(m.triangles.size()), [&](int t, auto&& put) {
        const std::array<int, 3>& tri = m.triangles[t];
        for (int j = 0; j < 3; ++j) put(tri[j], std::pair(tri[(j + 1) % 3], tri[(j + 2) % 3]));
      });
  auto row = [&](int v) {
    return std::span(links.entries).subspan(links.start[v], links.start[v + 1] - links.start[v]);
  };
  // Vertices: the link of every vertex is one cycle (its triangles form one disk).
  std::vector<std::uint8_t> bad(nv, 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, nv, 2048), [&](const tbb::blocked_range<int>& r) {
    for (int v = r.begin(); v != r.end(); ++v) bad[v] = !linkEdgesAreCycle(row(v));
  });
  // Edges: every edge of Σ_P in exactly two triangles. An edge in one triangle, or in three or
  // more, leaves both its ends without a single-cycle link, so only edges between bad vertices
  // need counting (each from its lower end). Refinement also looks one ring around them.
  check.nearBad.assign(rd.del.points.size(), 0);
  std::vector<int> partners;
  std::vector<std::array<int, 3>> around;
  for (int v = 0; v < nv; ++v) {
    if (!bad[v]) continue;
    around.clear();
    for (const auto& [a, b] : row(v)) around.push_back({v, a, b});
    addBadVertex(check, v, around, [&](int u) { return bad[u] != 0; }, [&](int u) { return rd.surfaceSample[u]; },
                 partners);
  }
  return check;
}

namespace {

void pushFacets(const std::vector<std::uint8_t>& mask, int c, std::vector<RestrictedFacet>& out) {
  for (int i = 0; i < 4; ++i)
    if (mask[c] >> i & 1) out.push_back({c, i});
}

/// Σ_P in slot order from the facet masks of every slot, written once in place (per-block lists
/// grown and concatenated page in and copy the facets twice more).
void allFacets(const std::vector<std::uint8_t>& mask, std::vector<RestrictedFacet>& facets) {
  scatterSetBits(
      mask.size(), std::size_t(1) << 16, [&](std::size_t c) { return mask[c]; },
      [&](std::size_t total) { facets.resize(total); },
      [&](std::size_t c, int i, std::size_t k) { facets[k] = {int(c), i}; });
}

/// The indices of the set flags, in order, skipping clear flags 8 at a time.
std::vector<int> flaggedIndices(const std::vector<std::uint8_t>& flag) {
  std::vector<int> out;
  for (std::size_t w = 0; w < flag.size(); w += 8) {
    std::uint64_t word = 0;
    std::memcpy(&word, flag.data() + w, std::min<std::size_t>(8, flag.size() - w));
    if (word)
      for (std::size_t c = w; c < std::min(flag.size(), w + 8); ++c)
        if (flag[c]) out.push_back(int(c));
  }
  return out;
}

/// The slots whose masks may have changed in the last update (freed, created, rewired), in
/// order: sorted when few, else picked from flags (`dirty`, per slot, clear before and after).
std::vector<int> changedSlots(const SlotChanges& changes, std::vector<std::uint8_t>& dirty) {
  const std::size_t slots = dirty.size();
  std::vector<int> out(changes.freed.begin(), changes.freed.end());
  out.insert(out.end(), changes.created.begin(), changes.created.end());
  for (const auto& [s, i] : changes.rewired) out.push_back(s);
  if (out.size() * 64 < slots) {
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
  for (int s : out) dirty[s] = 1;
  out = flaggedIndices(dirty);
  for (int s : out) dirty[s] = 0;
  return out;
}

/// Σ_P in slot order after an update: the last list with the facets of the changed slots
/// replaced, the runs between them copied whole (a scan of every mask cost more than the rest
/// of a late round).
/// `out` is scratch: its memory, already paged in by an earlier round, takes the new list (a
/// fresh allocation's page faults cost more than the copy).
void replaceFacets(const std::vector<std::uint8_t>& mask, const SlotChanges& changes, std::vector<std::uint8_t>& dirty,
                   std::vector<RestrictedFacet>& facets, std::vector<RestrictedFacet>& out) {
  const std::vector<int> changed = changedSlots(changes, dirty);
  const std::size_t most = facets.size() + 4 * changed.size();
  out.clear();
  if (out.capacity() < most) out.reserve(most + most / 8);
  auto k = facets.begin();
  for (int c : changed) {
    const auto run = std::lower_bound(k, facets.end(), c, [](const RestrictedFacet& f, int s) { return f.cell < s; });
    out.insert(out.end(), k, run);
    for (k = run; k != facets.end() && k->cell == c;) ++k;
    pushFacets(mask, c, out);
  }
  out.insert(out.end(), k, facets.end());
  facets.swap(out);
}

}  // namespace

void SurfaceTracker::starTriangles(const Tetrahedralization& t, int p, std::vector<int>& star,
                                   std::vector<std::array<int, 3>>& out) const {
  star.assign(1, cellOf_[p]);
  out.clear();
  for (std::size_t k = 0; k < star.size(); ++k) {
    const int c = star[k];
    const auto& cv = t.cells[c];
    for (int i = 0; i < 4; ++i) {
      if (cv[i] == p) continue;
      if (mask_[c] >> i & 1)
        out.push_back({cv[kOutwardFacet[i][0]], cv[kOutwardFacet[i][1]], cv[kOutwardFacet[i][2]]});
      const int n = t.neighbors[c][i];  // shares the facet opposite i, which holds p
      if (std::find(star.begin(), star.end(), n) == star.end()) star.push_back(n);
    }
  }
}

ManifoldCheck SurfaceTracker::update(RestrictedDelaunay& rd, const SlotChanges& changes,
                                     const std::vector<int>& renamed, bool& meshBuilt) {
  const Tetrahedralization& t = rd.del;
  growTo(mask_, t.cells.size(), std::uint8_t(0));
  growTo(cellOf_, t.points.size(), -1);
  growTo(bad_, t.points.size(), std::uint8_t(0));
  growTo(dirty_, t.cells.size(), std::uint8_t(0));
  growTo(touched_, t.points.size(), std::uint8_t(0));
  auto restricted = [&](int c) {
    std::uint8_t m = 0;
    if (rd.inside[c])
      for (int i = 0; i < 4; ++i) m |= std::uint8_t(!rd.inside[t.neighbors[c][i]]) << i;
    return m;
  };
  for (int s : changes.freed) mask_[s] = 0;
  for (const auto& [s, i] : changes.rewired) mask_[s] = restricted(s);
  for (int p : renamed) bad_[p] = 0, cellOf_[p] = -1;
  // Many changes (the first round): the whole surface's check is faster than star walks, whose
  // cells are scattered in memory.
  meshBuilt = double(changes.created.size()) > wholeSurfaceAbove_ * double(t.cells.size());
  // Any live cell of a vertex starts its star walk (the walk's result does not depend on where
  // it starts), so concurrent stores may race to set it. The vertices of the changed cells
  // (their stars changed) are flagged, then listed in order.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, changes.created.size(), 4096), [&](const auto& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      const int c = changes.created[k];
      mask_[c] = restricted(c);
      for (int v : t.cells[c])
        if (v >= 0) {
          std::atomic_ref<int>(cellOf_[v]).store(c, std::memory_order_relaxed);
          if (!meshBuilt) std::atomic_ref<std::uint8_t>(touched_[v]).store(1, std::memory_order_relaxed);
        }
    }
  });
  const std::vector<int> touched = meshBuilt ? std::vector<int>{} : flaggedIndices(touched_);
  for (int p : touched) touched_[p] = 0;
  if (meshBuilt) allFacets(mask_, rd.facets);
  else replaceFacets(mask_, changes, dirty_, rd.facets, spare_);
  if (meshBuilt) {
    buildMesh(rd);
    ManifoldCheck check = checkManifold(rd);
    bad_ = check.badPoint;
    findNearBadCells(t, check);
    return check;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, touched.size(), 512), [&](const auto& r) {
    std::vector<int> star;
    std::vector<std::array<int, 3>> around;
    std::vector<std::pair<int, int>> link;
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      const int p = touched[k];
      starTriangles(t, p, star, around);
      bad_[p] = !linkIsCycle(p, int(around.size()), [&](int j) -> const std::array<int, 3>& { return around[j]; }, link);
    }
  });
  ManifoldCheck check;
  check.badPoint = bad_;
  check.nearBad = bad_;
  std::vector<int> star, partners;
  std::vector<std::array<int, 3>> around;
  for (int p = 0; p < int(bad_.size()); ++p) {
    if (!bad_[p]) continue;
    starTriangles(t, p, star, around);
    addBadVertex(check, p, around, [&](int u) { return bad_[u] != 0; }, [](int u) { return u; }, partners);
  }
  findNearBadCells(t, check);
  return check;
}

void SurfaceTracker::findNearBadCells(const Tetrahedralization& t, ManifoldCheck& check) {
  // The stars flag their cells (the same flag from any thread), listed in order from the flags
  // rather than sorted and deduplicated (each cell comes once per near-bad vertex of it).
  growTo(dirty_, t.cells.size(), std::uint8_t(0));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, check.nearBad.size(), 1 << 15), [&](const auto& r) {
    std::vector<int> star;
    std::vector<std::array<int, 3>> around;
    for (std::size_t p = r.begin(); p != r.end(); ++p)
      if (check.nearBad[p] && cellOf_[p] >= 0) {
        starTriangles(t, int(p), star, around);
        for (int c : star) std::atomic_ref<std::uint8_t>(dirty_[c]).store(1, std::memory_order_relaxed);
      }
  });
  check.nearBadCells = flaggedIndices(dirty_);
  for (int c : check.nearBadCells) dirty_[c] = 0;
  check.nearBadCellsKnown = true;
}

void relabelSlots(const Tetrahedralization& t, const SlotChanges& changes, CellCenters& cc, const Volume& padded,
                  double iso, std::vector<std::uint8_t>& inside) {
  const Interpolant f(padded);
  growUninitialized(cc.center, t.cells.size());
  growTo(cc.infinite, t.cells.size(), std::uint8_t(1));
  growTo(cc.settled, t.cells.size(), std::uint8_t(0));
  growTo(inside, t.cells.size(), std::uint8_t(0));
  for (int s : changes.freed) cc.infinite[s] = 1, cc.settled[s] = 0, inside[s] = 0;
  for (const auto& [s, i] : changes.rewired) cc.settled[s] &= std::uint8_t(~(1u << i));
  // Three stages kAhead cells apart: a cell's points are prefetched, then its circumcenter is
  // computed and the grid lines its label reads prefetched, then it is labelled. The reads are
  // scattered (points, grid) and each stage's misses overlap the others' work.
  constexpr std::size_t kAhead = 8;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, changes.created.size(), 4096), [&](const auto& r) {
    auto fetchPoints = [&](std::size_t k) {
      for (int v : t.cells[changes.created[k]])
        if (v >= 0) __builtin_prefetch(&t.points[v]);
    };
    auto centre = [&](std::size_t k) {
      const int c = changes.created[k];
      cc.infinite[c] = t.isInfinite(c);
      cc.settled[c] = 0;
      if (cc.infinite[c]) return;
      cc.center[c] = circumcenter(t, c);
      f.prefetch(cc.center[c]);
    };
    const std::size_t end = r.end();
    for (std::size_t k = r.begin(); k < std::min(end, r.begin() + 2 * kAhead); ++k) fetchPoints(k);
    for (std::size_t k = r.begin(); k < std::min(end, r.begin() + kAhead); ++k) centre(k);
    for (std::size_t k = r.begin(); k != end; ++k) {
      if (k + 2 * kAhead < end) fetchPoints(k + 2 * kAhead);
      if (k + kAhead < end) centre(k + kAhead);
      const int c = changes.created[k];
      inside[c] = !cc.infinite[c] && f(cc.center[c]) >= iso ? 1 : 0;
    }
  });
}

std::vector<Vec3> refinementPoints(const RestrictedDelaunay& rd, CellCenters& cc, const Volume& padded,
                                   double iso, const ManifoldCheck& check, double sizeBound, double voxel) {
  if (cc.settledBound != sizeBound) std::fill(cc.settled.begin(), cc.settled.end(), 0);
  cc.settledBound = sizeBound;
  const Tetrahedralization& t = rd.del;
  const Interpolant f(padded);
  const std::vector<std::uint8_t>& nearBad = check.nearBad;  // one ring around the trouble
  const Vec3 boxDiagonal = padded.axes * Vec3{double(padded.dims[0]), double(padded.dims[1]), double(padded.dims[2])};
  const double rayLength = 2.0 * norm(boxDiagonal);
  // Candidates per block of facets, concatenated in facet order (most facets are settled, so
  // a slot per facet would be mostly empty).
  constexpr std::size_t kBlock = 4096;
  std::vector<std::vector<Vec3>> candidates((rd.facets.size() + kBlock - 1) / kBlock);
  // Facets that yield no size-criterion point in this call, per block (settled facets skipped
  // already are).
  std::vector<std::vector<RestrictedFacet>> settled(candidates.size());
  const std::vector<int>& nearCells = check.nearBadCells;
  tbb::parallel_for(std::size_t(0), candidates.size(), [&](std::size_t block) {
    const std::size_t end = std::min(rd.facets.size(), (block + 1) * kBlock);
    auto near = std::lower_bound(nearCells.begin(), nearCells.end(), rd.facets[block * kBlock].cell);
    for (std::size_t k = block * kBlock; k < end; ++k) {
      const RestrictedFacet& rf = rd.facets[k];
      const bool isSettled = cc.settled[rf.cell] >> rf.facet & 1;
      if (check.nearBadCellsKnown && isSettled) {  // facets are in slot order, as nearBadCells
        while (near != nearCells.end() && *near < rf.cell) ++near;
        if (near == nearCells.end() || *near != rf.cell) continue;  // no vertex near trouble
      }
      const auto& cv = t.cells[rf.cell];
      const Vec3 p0 = t.points[cv[kOutwardFacet[rf.facet][0]]], p1 = t.points[cv[kOutwardFacet[rf.facet][1]]],
                 p2 = t.points[cv[kOutwardFacet[rf.facet][2]]];
      const bool nonManifold = nearBad[cv[kOutwardFacet[rf.facet][0]]] || nearBad[cv[kOutwardFacet[rf.facet][1]]] ||
                               nearBad[cv[kOutwardFacet[rf.facet][2]]];
      // Settled before, with the same Voronoi edge and bound: the search would find the same.
      if (!nonManifold && isSettled) continue;
      const Vec3 a = cc.center[rf.cell];
      const int n = t.neighbors[rf.cell][rf.facet];
      const bool infinite = cc.infinite[n];
      const Vec3 b = infinite ? a + normalized(cross(p1 - p0, p2 - p0)) * rayLength : cc.center[n];
      // Balls centred on the Voronoi edge grow towards its ends, so when both end balls are
      // within the bound the surface Delaunay ball is too: skip the crossing search.
      const bool small = !infinite && std::max(distance(a, p0), distance(b, p0)) <= sizeBound;
      if (!nonManifold && small) {
        settled[block].push_back(rf);
        continue;
      }
      const auto [ca, cb] = clipToGrid(f, padded, a, b);
      // The surface Delaunay ball: centred where the dual Voronoi edge crosses Σ, the crossing
      // nearest the triangle (the edge's point closest to the triangle's circumcenter).
      const Vec3 cf = toVec(CGAL::circumcenter(toPoint(p0), toPoint(p1), toPoint(p2)));
      const double along = squaredNorm(cb - ca) > 0 ? dot(cf - ca, cb - ca) / squaredNorm(cb - ca) : 0.0;
      const std::optional<Bracket> bracket = bracketNear(f, iso, ca, cb, std::clamp(along, 0.0, 1.0), 0.25 * voxel);
      // Most crossings are within the bound: then only a non-manifold facet needs the point.
      if (!bracket || (!nonManifold && bracketWithin(ca, cb, *bracket, p0, sizeBound))) {
        settled[block].push_back(rf);
        continue;
      }
      const Vec3 crossing = bisect(f, iso, ca, cb, *bracket);
      const bool tooBig = distance(crossing, p0) > sizeBound;
      if (!tooBig) settled[block].push_back(rf);
      if (tooBig || nonManifold) candidates[block].push_back(crossing);
    }
  });
  for (const auto& block : settled)
    for (const RestrictedFacet& rf : block) cc.settled[rf.cell] |= std::uint8_t(1u << rf.facet);
  // Several facets around one bad vertex propose nearly the same point: keep one per 0.1 voxel.
  PoissonFilter spread(0.1 * voxel);
  std::vector<Vec3> out;
  for (const auto& block : candidates)
    for (const Vec3& c : block)
      if (spread.tryKeep(c)) out.push_back(c);
  return out;
}

ManifoldComponents manifoldComponents(const Mesh& m) {
  UnionFind uf(m.vertices.size());
  for (const auto& t : m.triangles) uf.unite(t[0], t[1]), uf.unite(t[1], t[2]);
  ManifoldComponents mc;
  mc.of.assign(m.vertices.size(), -1);
  std::vector<int> idOfRoot(m.vertices.size(), -1);
  for (int v = 0; v < int(m.vertices.size()); ++v) {
    int& id = idOfRoot[uf.find(v)];
    if (id < 0) id = mc.count(), mc.size.push_back(0), mc.euler2.push_back(0);
    mc.of[v] = id;
    ++mc.size[id];
    mc.euler2[id] += 2;
  }
  for (const auto& t : m.triangles) --mc.euler2[mc.of[t[0]]];
  return mc;
}

namespace {

/// The component of each vertex from the components of its triangles (-1: in none).
std::vector<int> vertexComponents(const Mesh& m, const std::vector<int>& triangleLabels) {
  std::vector<int> out(m.vertices.size(), -1);
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int v : m.triangles[t]) out[v] = triangleLabels[t];
  return out;
}

/// The isosurface component each Σ_P component belongs to (-1: none near): the majority of its
/// samples' source vertices; a component of refinement points only (no source) by its vertices'
/// nearest marching-tetrahedra vertices, whose grid is built only then (on GroEL 256 the
/// nearest queries for every vertex cost 5 s per check, the sources 0.24 s).
std::vector<int> sigmaOwners(const RestrictedDelaunay& rd, const ManifoldComponents& sigma, const Mesh& isosurface,
                             const std::vector<int>& vertexComponent, const std::vector<int>& sampleSource,
                             double voxel) {
  const Mesh& m = rd.surface;
  std::vector<std::vector<std::pair<int, int>>> votes(sigma.count());  // (isosurface component, count)
  auto vote = [&](int s, int c) {
    auto& vs = votes[s];
    auto it = std::find_if(vs.begin(), vs.end(), [&](const auto& e) { return e.first == c; });
    if (it == vs.end()) vs.push_back({c, 1});
    else ++it->second;
  };
  for (int v = 0; v < int(m.vertices.size()); ++v)
    if (const int p = rd.surfaceSample[v]; p < int(sampleSource.size()) && sampleSource[p] >= 0)
      vote(sigma.of[v], vertexComponent[sampleSource[p]]);
  std::vector<std::uint8_t> unsourced(sigma.count());
  for (int s = 0; s < sigma.count(); ++s) unsourced[s] = votes[s].empty();
  std::optional<CellGrid> grid;
  for (int v = 0; v < int(m.vertices.size()); ++v) {
    if (!unsourced[sigma.of[v]]) continue;
    if (!grid) {
      grid.emplace(voxel);
      for (int w = 0; w < int(isosurface.vertices.size()); ++w)
        if (vertexComponent[w] >= 0) grid->add(grid->key(isosurface.vertices[w]), w);
    }
    int best = -1;
    double bestD = 0;
    for (double r = voxel; best < 0 && r <= 8 * voxel; r *= 2)
      grid->forWithin(m.vertices[v], r, [&](int w) {
        const double d = squaredNorm(isosurface.vertices[w] - m.vertices[v]);
        if (best < 0 || d < bestD) best = w, bestD = d;
        return true;
      });
    vote(sigma.of[v], best < 0 ? -1 : vertexComponent[best]);
  }
  std::vector<int> owner(sigma.count());
  for (int s = 0; s < sigma.count(); ++s)
    owner[s] = std::max_element(votes[s].begin(), votes[s].end(), [](const auto& a, const auto& b) {
                 return a.second < b.second || (a.second == b.second && a.first > b.first);
               })->first;
  return owner;
}

/// Which Σ_P components to refine: those of an unmatched isosurface component, except, when it
/// has several, its largest if that one has the right χ and over kSpuriousRatio times the
/// vertices of any other (they are spurious pieces beside a right surface: refining the whole of
/// the 3PQR X-ray map's main component for a 144-vertex sphere inserted 106k points). Pieces of
/// similar size are a split: both sides are refined (3PQR at 1σ: one side only did not converge).
std::vector<std::uint8_t> componentsToRefine(const ManifoldComponents& sigma, const std::vector<int>& owner,
                                             const std::vector<int>& count, const std::vector<std::uint8_t>& bad,
                                             const std::vector<ComponentTopology>& components) {
  constexpr int kSpuriousRatio = 10;
  std::vector<int> largest(components.size(), -1), second(components.size(), 0);
  for (int s = 0; s < sigma.count(); ++s)
    if (const int c = owner[s]; c >= 0 && (largest[c] < 0 || sigma.size[s] > sigma.size[largest[c]])) largest[c] = s;
  for (int s = 0; s < sigma.count(); ++s)
    if (const int c = owner[s]; c >= 0 && s != largest[c]) second[c] = std::max(second[c], sigma.size[s]);
  std::vector<std::uint8_t> refine(sigma.count(), 0);
  for (int s = 0; s < sigma.count(); ++s) {
    const int c = owner[s];
    const bool rightBesideSpurious = c >= 0 && count[c] > 1 && s == largest[c] &&
                                     sigma.euler2[s] == 2 * components[c].euler && sigma.size[s] > kSpuriousRatio * second[c];
    refine[s] = c < 0 || (bad[c] && !rightBesideSpurious);
  }
  return refine;
}

/// Per unmatched isosurface component with one Σ_P component (of the wrong χ: a handle too many
/// or too few), its samples that are not on Σ_P. The geometry agrees almost everywhere (3PQR at
/// 1σ: every facet within 0.21 voxel of the isosurface); these mark where it does not, so only
/// the Σ_P vertices within a voxel of them are refined, the whole component only when it has
/// none (one crossing per facet: 240k points for the 3PQR map's main component).
std::vector<std::vector<Vec3>> offSurfaceSamples(const RestrictedDelaunay& rd, const std::vector<int>& sampleSource,
                                                 const std::vector<int>& vertexComponent, const std::vector<int>& count,
                                                 const std::vector<std::uint8_t>& bad) {
  std::vector<std::uint8_t> onSigma(rd.del.points.size(), 0);
  for (int p : rd.surfaceSample) onSigma[p] = 1;
  std::vector<std::vector<Vec3>> off(count.size());
  for (int p = 0; p < int(std::min(sampleSource.size(), onSigma.size())); ++p)
    if (!onSigma[p] && sampleSource[p] >= 0)
      if (const int c = vertexComponent[sampleSource[p]]; c >= 0 && bad[c] && count[c] == 1)
        off[c].push_back(rd.del.points[p]);
  return off;
}

}  // namespace

TopologyMismatch locateTopologyMismatch(const RestrictedDelaunay& rd, const Mesh& isosurface,
                                        const std::vector<int>& isosurfaceComponent,
                                        const std::vector<ComponentTopology>& components,
                                        const std::vector<int>& sampleSource, const ManifoldComponents& sigma,
                                        double voxel) {
  const std::vector<int> vertexComponent = vertexComponents(isosurface, isosurfaceComponent);
  const Mesh& m = rd.surface;
  const std::vector<int> owner = sigmaOwners(rd, sigma, isosurface, vertexComponent, sampleSource, voxel);
  std::vector<int> count(components.size(), 0), euler2(components.size(), 0);
  for (int s = 0; s < sigma.count(); ++s)
    if (owner[s] >= 0) ++count[owner[s]], euler2[owner[s]] += sigma.euler2[s];
  TopologyMismatch out;
  std::vector<std::uint8_t> bad(components.size(), 0);
  for (std::size_t c = 0; c < components.size(); ++c) {
    bad[c] = count[c] != 1 || euler2[c] != 2 * components[c].euler;
    out.unmatched += bad[c];
    out.lost += count[c] == 0;
  }
  for (int v = 0; v < int(isosurface.vertices.size()); ++v)
    if (vertexComponent[v] >= 0 && count[vertexComponent[v]] == 0) out.lostVertices.push_back(isosurface.vertices[v]);
  const std::vector<std::uint8_t> refine = componentsToRefine(sigma, owner, count, bad, components);
  const std::vector<std::vector<Vec3>> off = offSurfaceSamples(rd, sampleSource, vertexComponent, count, bad);
  std::vector<std::optional<CellGrid>> offGrid(components.size());
  for (std::size_t c = 0; c < components.size(); ++c)
    if (!off[c].empty()) {
      offGrid[c].emplace(voxel);
      for (int k = 0; k < int(off[c].size()); ++k) offGrid[c]->add(offGrid[c]->key(off[c][k]), k);
    }
  out.samples.assign(rd.del.points.size(), 0);
  for (int v = 0; v < int(m.vertices.size()); ++v) {
    if (!refine[sigma.of[v]]) continue;
    const int c = owner[sigma.of[v]];
    const bool farFromOff = c >= 0 && offGrid[c] && offGrid[c]->forWithin(m.vertices[v], voxel, [&](int k) {
      return squaredNorm(m.vertices[v] - off[c][k]) > voxel * voxel;
    });
    if (!farFromOff) out.samples[rd.surfaceSample[v]] = 1;
  }
  return out;
}

int uncoveredSamples(const RestrictedDelaunay& rd, double reach) {
  const Tetrahedralization& t = rd.del;
  std::vector<std::uint8_t> onSurface(t.points.size(), 0);
  for (int s : rd.surfaceSample) onSurface[s] = 1;
  CellGrid grid(reach);
  for (int v = 0; v < int(rd.surface.vertices.size()); ++v) grid.add(grid.key(rd.surface.vertices[v]), v);
  int count = 0;
  for (int p = 0; p < int(t.points.size()); ++p) {
    if (onSurface[p]) continue;
    const Vec3 x = t.points[p];
    count += grid.forWithin(x, reach, [&](int v) { return squaredNorm(rd.surface.vertices[v] - x) > reach * reach; });
  }
  return count;
}

}  // namespace isocurate::detail

namespace isocurate {

SamplingSettings featureSensitiveSampling() {
  SamplingSettings s;
  s.decimation = 3.0;
  s.featureSensitivity = 0.2;
  s.keepBelow = 2.5;
  return s;
}

SamplingSettings defaultSampling(double voxel) {
  // The tolerance keeps a voxel stored as float32 (0.5 Å from a map header) on the fine side.
  return voxel <= kFeatureSensitiveMaxVoxel * (1 + 1e-6) ? featureSensitiveSampling() : SamplingSettings{};
}

std::vector<int> nonManifoldSamples(const RestrictedDelaunay& rd) {
  const detail::ManifoldCheck check = detail::checkManifold(rd);
  std::vector<int> out;
  for (int p = 0; p < int(check.badPoint.size()); ++p)
    if (check.badPoint[p]) out.push_back(p);
  return out;
}

}  // namespace isocurate
