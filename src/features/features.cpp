// Clusters of exterior critical points, regions, mouths, classification and the topology check
// (paper §3.2–§3.3, DESIGN.md §7).
#include "features/features.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include "common/scatter.hpp"
#include "features/detail_features.hpp"

namespace isocurate {
namespace detail {

SaddleIndex::SaddleIndex(const Tetrahedralization& t, const FlowComplex& fc) : byFacet_(4 * t.cells.size()) {
  // Filled in parallel: its first touch (4 ints a cell, ~300 MB on GroEL 256) is most of its cost.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, 4 * t.cells.size(), 1 << 16), [&](const auto& r) {
    std::fill(byFacet_.begin() + r.begin(), byFacet_.begin() + r.end(), -1);
  });
  for (int s = 0; s < int(fc.saddles.size()); ++s) {
    const IndexTwoSaddle& sd = fc.saddles[s];
    byFacet_[4 * std::size_t(sd.cell) + sd.facet] = s;
    const int n = t.neighbors[sd.cell][sd.facet];
    byFacet_[4 * std::size_t(n) + t.mirrorIndex(sd.cell, sd.facet)] = s;
  }
}

int SaddleIndex::find(int cell, int facet) const { return byFacet_[4 * std::size_t(cell) + facet]; }

double cellVolume(const Tetrahedralization& t, int c) {
  if (t.isInfinite(c)) return 0;
  const auto& v = t.cells[c];
  const Vec3 a = t.points[v[0]];
  return std::abs(dot(t.points[v[1]] - a, cross(t.points[v[2]] - a, t.points[v[3]] - a))) / 6.0;
}

double circumradius(const Tetrahedralization& t, int c) {
  if (t.isInfinite(c)) return std::numeric_limits<double>::infinity();
  return distance(circumcenter(t, c), t.points[t.cells[c][0]]);
}

}  // namespace detail

namespace {


/// Rule 2 (unconditional, DESIGN.md §7): finite exterior maxima joined by an exterior index-2
/// saddle whose two sides flow to them. Returns the clusters, each a sorted list of maxima.
std::vector<std::vector<int>> clusterMaxima(const FlowComplex& fc) {
  const int m = int(fc.maxima.size());
  UnionFind uf(m);
  auto finiteExterior = [&](int k) {
    return k != FlowComplex::kInfinityMaximum && fc.maxima[k].location == Location::Exterior;
  };
  for (const IndexTwoSaddle& s : fc.saddles)
    if (s.location == Location::Exterior && finiteExterior(s.maxima[0]) && finiteExterior(s.maxima[1]))
      uf.unite(s.maxima[0], s.maxima[1]);
  std::vector<int> clusterOfRoot(m, -1);
  std::vector<std::vector<int>> clusters;
  for (int k = 0; k < m; ++k) {
    if (!finiteExterior(k)) continue;
    int& id = clusterOfRoot[uf.find(k)];
    if (id < 0) id = int(clusters.size()), clusters.emplace_back();
    clusters[id].push_back(k);
  }
  return clusters;
}

/// Connected components through shared edges of a set of triangles given as (cell, facet).
std::vector<std::vector<std::array<int, 2>>> edgeComponents(const Tetrahedralization& t,
                                                            const std::vector<std::array<int, 2>>& tris) {
  std::vector<std::array<int, 3>> uses;  // (a, b, triangle)
  for (int k = 0; k < int(tris.size()); ++k) {
    const auto v = detail::facetVertices(t, tris[k][0], tris[k][1]);
    for (int j = 0; j < 3; ++j) {
      const auto [a, b] = std::minmax(v[j], v[(j + 1) % 3]);
      uses.push_back({a, b, k});
    }
  }
  std::sort(uses.begin(), uses.end());
  UnionFind uf(int(tris.size()));
  for (std::size_t i = 1; i < uses.size(); ++i)
    if (uses[i][0] == uses[i - 1][0] && uses[i][1] == uses[i - 1][1]) uf.unite(uses[i][2], uses[i - 1][2]);
  std::vector<int> idOfRoot(tris.size(), -1);
  std::vector<std::vector<std::array<int, 2>>> out;
  for (int k = 0; k < int(tris.size()); ++k) {
    int& id = idOfRoot[uf.find(k)];
    if (id < 0) id = int(out.size()), out.emplace_back();
    out[id].push_back(tris[k]);
  }
  return out;
}

/// A wall triangle at one of its corners v: the triangle, its feature, and its corners above v
/// (-1 for none).
struct WallCorner {
  int w, owner;
  std::array<int, 2> up;
};

/// Components, through shared edges, of every feature's wall; owner[w] is the feature whose wall
/// holds Σ_P triangle w, or -1. Each triangle is on at most one wall, so one table of the wall
/// triangles at each surface vertex serves all walls. Two triangles of the same wall sharing an
/// edge are joined at the edge's lower end (vertices in parallel), so a triangle is listed only at
/// its two lower corners, with what the joins read (read there, not at random through `owner` and
/// the corners). A wall has as many components as triangles less the joins that merged two of its
/// sets, a count that does not depend on the order of the joins (nor, then, on the table's order).
void countWallComponents(const RestrictedDelaunay& rd, const std::vector<int>& owner, std::vector<Feature>& features) {
  const std::vector<std::array<int, 3>>& corners = rd.surface.triangles;
  const int n = int(corners.size()), verts = int(rd.surface.vertices.size());
  constexpr int kGrain = 1 << 14;
  auto forWall = [&](auto&& fn) {  // fn(v, corner): the triangle's two lower corners
    tbb::parallel_for(tbb::blocked_range<int>(0, n, kGrain), [&](const tbb::blocked_range<int>& r) {
      for (int w = r.begin(); w != r.end(); ++w)
        if (owner[w] >= 0) {
          std::array<int, 3> c = corners[w];
          std::sort(c.begin(), c.end());
          fn(c[0], WallCorner{w, owner[w], {c[1], c[2]}});
          fn(c[1], WallCorner{w, owner[w], {c[2], -1}});
        }
    });
  };
  std::vector<int> start(verts + 1, 0);
  forWall([&](int v, const WallCorner&) { fetchAdd(start[v + 1]); });
  std::partial_sum(start.begin(), start.end(), start.begin());
  UninitializedVector<WallCorner> at(start.back());
  std::vector<int> fill(start.begin(), start.end() - 1);
  forWall([&](int v, const WallCorner& e) { at[fetchAdd(fill[v])] = e; });
  auto shareUp = [](const WallCorner& a, const WallCorner& b) {
    for (int u : a.up)
      if (u >= 0 && (u == b.up[0] || u == b.up[1])) return true;
    return false;
  };
  std::vector<int> merges(features.size(), 0);
  UnionFind uf(n);
  tbb::parallel_for(tbb::blocked_range<int>(0, verts, kGrain), [&](const tbb::blocked_range<int>& r) {
    for (int v = r.begin(); v != r.end(); ++v)
      for (int j = start[v]; j < start[v + 1]; ++j)
        for (int l = j + 1; l < start[v + 1]; ++l)
          if (at[j].owner == at[l].owner && shareUp(at[j], at[l]) && uf.uniteConcurrent(at[j].w, at[l].w))
            fetchAdd(merges[at[j].owner]);
  });
  for (int k = 0; k < int(features.size()); ++k) features[k].wallComponents = int(features[k].wall.size()) - merges[k];
}

/// Mouths of every feature (its region's cells set): the interface with m∞'s basin, by edge
/// components; its saddles; the feature's type by its number of mouths.
void findMouths(const Tetrahedralization& t, const FlowComplex& fc, const detail::SaddleIndex& si,
                const std::vector<std::vector<int>>& clusters, std::vector<Feature>& features) {
  tbb::parallel_for(0, int(clusters.size()), [&](int k) {
    Feature& f = features[k];
    f.maxima = clusters[k];
    std::vector<std::array<int, 2>> interface;
    for (int c : f.cells)
      for (int i = 0; i < 4; ++i)
        if (fc.basin[t.neighbors[c][i]] == FlowComplex::kInfinityMaximum) interface.push_back({c, i});
    for (auto& tris : edgeComponents(t, interface)) {
      Mouth m;
      m.triangles = std::move(tris);
      for (const auto& [c, i] : m.triangles)
        if (const int s = si.find(c, i); s >= 0) m.saddles.push_back(s);
      f.mouths.push_back(std::move(m));
    }
    f.type = f.mouths.empty() ? FeatureType::Void : (f.mouths.size() == 1 ? FeatureType::Pocket : FeatureType::Tunnel);
  });
}

/// Regions, walls, mouths and the cluster's saddles of every cluster.
std::vector<Feature> buildFeatures(const RestrictedDelaunay& rd, const FlowComplex& fc,
                                   const std::vector<std::vector<int>>& clusters, const detail::SaddleIndex& si) {
  const Tetrahedralization& t = rd.del;
  std::vector<int> clusterOfMax(fc.maxima.size(), -1);
  for (int k = 0; k < int(clusters.size()); ++k)
    for (int m : clusters[k]) clusterOfMax[m] = k;
  std::vector<int> clusterOfCell(t.cells.size());
  tbb::parallel_for(tbb::blocked_range<int>(0, t.cellCount(), 1 << 14), [&](const tbb::blocked_range<int>& r) {
    for (int c = r.begin(); c != r.end(); ++c) clusterOfCell[c] = rd.inside[c] ? -1 : clusterOfMax[fc.basin[c]];
  });
  std::vector<Feature> features(clusters.size());
  for (int c = 0; c < t.cellCount(); ++c)
    if (clusterOfCell[c] >= 0) features[clusterOfCell[c]].cells.push_back(c);
  std::vector<int> wallOwner(rd.facets.size());  // the feature on the outer side of each Σ_P triangle
  tbb::parallel_for(tbb::blocked_range<int>(0, int(wallOwner.size()), 1 << 14), [&](const tbb::blocked_range<int>& r) {
    for (int w = r.begin(); w != r.end(); ++w)
      wallOwner[w] = clusterOfCell[t.neighbors[rd.facets[w].cell][rd.facets[w].facet]];
  });
  for (int w = 0; w < int(wallOwner.size()); ++w)
    if (wallOwner[w] >= 0) features[wallOwner[w]].wall.push_back(w);
  // Mouths and the walls' components are independent (each writes its own members).
  tbb::parallel_invoke([&] { findMouths(t, fc, si, clusters, features); },
                       [&] { countWallComponents(rd, wallOwner, features); });
  for (int s = 0; s < int(fc.saddles.size()); ++s) {
    const IndexTwoSaddle& sd = fc.saddles[s];
    if (sd.location == Location::Interior) continue;
    const int a = clusterOfMax[sd.maxima[0]], b = clusterOfMax[sd.maxima[1]];
    if (a >= 0) features[a].saddles.push_back(s);
    if (b >= 0 && b != a) features[b].saddles.push_back(s);
  }
  return features;
}

/// Cells of the background: m∞'s basin and the regions of noise features; `outsideOnly` tells
/// whether they are all outside cells (noise regions are; m∞'s basin is when the flow is cut at Σ).
std::vector<std::uint8_t> backgroundCells(const RestrictedDelaunay& rd, const FlowComplex& fc,
                                          const std::vector<Feature>& features, bool& outsideOnly) {
  std::vector<std::uint8_t> bg(fc.basin.size());
  std::atomic<bool> crosses{false};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, bg.size(), 1 << 16), [&](const auto& r) {
    bool in = false;
    for (std::size_t c = r.begin(); c != r.end(); ++c) {
      bg[c] = fc.basin[c] == FlowComplex::kInfinityMaximum;
      in |= bg[c] && rd.inside[c];
    }
    if (in) crosses.store(true, std::memory_order_relaxed);
  });
  for (const Feature& f : features)
    if (f.noise)
      for (int c : f.cells) bg[c] = 1;
  outsideOnly = !crosses.load();
  return bg;
}

/// Throat saddles of the background's loops: the widest exterior saddles with background on both
/// sides, one per loop, greedily kept apart by their radii (several saddles can span one hole).
std::vector<ChamberlessTunnel> chamberlessTunnels(const RestrictedDelaunay& rd, const FlowComplex& fc,
                                                  const std::vector<std::uint8_t>& background, int loops) {
  const Tetrahedralization& t = rd.del;
  std::vector<int> candidates;
  for (int s = 0; s < int(fc.saddles.size()); ++s) {
    const IndexTwoSaddle& sd = fc.saddles[s];
    if (sd.location == Location::Exterior && background[sd.cell] && background[t.neighbors[sd.cell][sd.facet]])
      candidates.push_back(s);
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](int a, int b) { return fc.saddles[a].h > fc.saddles[b].h; });
  std::vector<ChamberlessTunnel> out;
  for (int s : candidates) {
    if (int(out.size()) >= loops) break;
    bool apart = true;
    for (const ChamberlessTunnel& c : out) {
      const IndexTwoSaddle& o = fc.saddles[c.throatSaddle];
      if (distance(o.position, fc.saddles[s].position) < o.h + fc.saddles[s].h) apart = false;
    }
    if (apart) out.push_back({s, fc.saddles[s].h});
  }
  return out;
}

/// What the topology check needs of the surface and the outside complex alone, independent of
/// the features (computed while they are built): the genus, the outside's homology, and its
/// components as cellSetHomology counts them (through the vertices of its cells, the infinite
/// vertex included) for the significant cavities.
struct OutsideTopology {
  int genus = 0;
  CellSetHomology homology;
  UnionFind vertexComponents{0};
  ComplementComponents inside;  // the inside cells' components, for the background's b2
};

OutsideTopology outsideTopology(const RestrictedDelaunay& rd) {
  const Tetrahedralization& t = rd.del;
  OutsideTopology o;
  // A closed Σ_P's components and χ are in the sampling report (the refinement's last check):
  // its genus is Σ (2 - χ_i) / 2 = C - χ/2, without analyzeMesh's passes (~1 s on GroEL 256).
  const SamplingReport& rep = rd.report;
  o.genus = rep.closedManifold ? rep.components - rep.euler / 2 : analyzeMesh(rd.surface).totalGenus();
  std::vector<std::uint8_t> outside(rd.inside.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, outside.size(), 1 << 16), [&](const auto& r) {
    for (std::size_t c = r.begin(); c != r.end(); ++c) outside[c] = !rd.inside[c];
  });
  o.homology = cellSetHomology(t, outside, &o.vertexComponents, &o.inside);
  return o;
}

/// Enclosed cavities (components of the outside complex other than the infinite vertex's) that
/// hold a cell of a significant feature.
int significantCavities(const RestrictedDelaunay& rd, const std::vector<Feature>& features, UnionFind& uf) {
  const Tetrahedralization& t = rd.del;
  const int infinite = int(t.points.size());
  auto vid = [&](int v) { return v == Tetrahedralization::kInfinite ? infinite : v; };
  std::vector<int> roots;
  for (const Feature& f : features)
    if (!f.noise)
      for (int c : f.cells)
        if (const int r = uf.find(vid(t.cells[c][0])); r != uf.find(infinite)) roots.push_back(r);
  std::sort(roots.begin(), roots.end());
  return int(std::unique(roots.begin(), roots.end()) - roots.begin());
}

TopologyCheck checkTopology(const RestrictedDelaunay& rd, const std::vector<Feature>& features, int chamberless,
                            OutsideTopology& outside) {
  TopologyCheck ck;
  ck.genus = outside.genus;
  ck.chamberless = chamberless;
  for (const Feature& f : features) {
    if (f.type == FeatureType::Tunnel && !f.noise) ck.tunnelTerm += int(f.mouths.size()) - 1;
    if (f.type == FeatureType::Void && !f.noise) ++ck.voidFeatures;
  }
  ck.outsideB1 = outside.homology.b1;
  ck.enclosedCavities = outside.homology.b0 - 1;
  ck.significantCavities = significantCavities(rd, features, outside.vertexComponents);
  ck.leftover = ck.genus - ck.tunnelTerm - ck.chamberless;
  if (ck.leftover != 0) {
    int bridging = 0;
    for (const Feature& f : features) bridging += !f.noise && f.bridging();
    ck.leftoverReason = std::to_string(bridging) +
                        " significant regions bridge separate parts of the surface; regions that touch "
                        "each other without an exterior saddle, or a knotted or linked handle, also leave "
                        "loops that mouths do not count";
  }
  return ck;
}

/// Features, measured and ranked; returns the background's cells.
std::vector<std::uint8_t> findFeatures(const RestrictedDelaunay& rd, const FlowComplex& fc, const FeatureOptions& opt,
                                       FeatureSet& set, bool& outsideOnly) {
  const detail::SaddleIndex si(rd.del, fc);
  set.features = buildFeatures(rd, fc, clusterMaxima(fc), si);
  std::vector<int> regionIndex(rd.del.cells.size(), -1);
  tbb::parallel_for(std::size_t(0), set.features.size(), [&](std::size_t j) {  // regions are disjoint
    const std::vector<int>& cells = set.features[j].cells;
    tbb::parallel_for(tbb::blocked_range<int>(0, int(cells.size()), 1 << 14), [&](const auto& r) {
      for (int k = r.begin(); k != r.end(); ++k) regionIndex[cells[k]] = k;
    });
  });
  // Features are measured independently, each writing only its own attributes.
  tbb::parallel_for(std::size_t(0), set.features.size(),
                    [&](std::size_t k) { detail::measureFeature(rd, fc, si, regionIndex, set.features[k]); });
  detail::rankFeatures(set, opt);
  return backgroundCells(rd, fc, set.features, outsideOnly);
}

}  // namespace

const char* featureTypeName(FeatureType t) {
  switch (t) {
    case FeatureType::Void: return "void";
    case FeatureType::Pocket: return "pocket";
    case FeatureType::Tunnel: return "tunnel";
  }
  return "?";
}

FeatureSet detectFeatures(const RestrictedDelaunay& rd, const FlowComplex& fc, const FeatureOptions& opt) {
  FeatureSet set;
  OutsideTopology outside;
  std::vector<std::uint8_t> background;
  bool outsideOnly = false;
  tbb::parallel_invoke([&] { outside = outsideTopology(rd); },
                       [&] { background = findFeatures(rd, fc, opt, set, outsideOnly); });
  // A background within the outside extends the components of the outside's complement (the
  // inside cells, joined once) instead of joining the inside cells again.
  const CellSetHomology bg = outsideOnly ? cellSetHomology(rd.del, background, nullptr, &outside.inside, &rd.inside)
                                         : cellSetHomology(rd.del, background);
  const int loops = std::max(0, bg.b1);
  set.chamberless = chamberlessTunnels(rd, fc, background, loops);
  set.check = checkTopology(rd, set.features, loops, outside);
  return set;
}

}  // namespace isocurate
