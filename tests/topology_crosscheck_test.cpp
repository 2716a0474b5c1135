// Two independent paths must agree (DESIGN.md §3): the contour tree and spectrum against the
// marching-tetrahedra surface of the isosurface stage (extractIsosurface, triangleComponents,
// analyzeMesh), at random isovalues, on the analytic shapes of the synth stage and on the real
// maps in ../shared/data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <set>

#include "isosurface/isosurface.hpp"
#include "synth/synth.hpp"
#include "topology/topology.hpp"
#include "volume/volume.hpp"

using namespace isocurate;

namespace {

const std::filesystem::path kData = ISOCURATE_DATA_DIR;

struct Tally {
  int isovalues = 0, contours = 0, seeded = 0;
};

// At `count` random isovalues in the data range: arcs crossing = surface components, the genus
// of each arc's contour = genus of the component its seed lies on (a bijection), and the
// spectrum's area and volume (whole level set and largest contour) = those of the mesh.
void crossCheck(const Volume& v, int count, unsigned seed, Tally& tally,
                std::size_t maxSeeds = 40) {
  const ContourTree t = computeContourTree(v);
  const Volume padded = padVolume(v);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(t.minValue, t.maxValue);
  std::vector<double> iso;
  for (int q = 0; q < count; ++q) iso.push_back(u(rng));
  const std::vector<SpectrumRow> rows = topologySpectrum(v, t, iso);
  for (int q = 0; q < count; ++q) {
    SCOPED_TRACE("isovalue " + std::to_string(iso[q]));
    const Mesh mesh = extractIsosurface(padded, iso[q]);
    const std::vector<int> labels = triangleComponents(mesh);
    const MeshTopology topo = analyzeMesh(mesh);
    EXPECT_TRUE(topo.closedManifold());
    const std::vector<int> crossing = t.arcsCrossing(iso[q]);
    ASSERT_EQ(crossing.size(), topo.components.size());
    const SpectrumRow& r = rows[q];
    EXPECT_EQ(r.components, int(crossing.size()));
    EXPECT_EQ(r.genus, topo.totalGenus());
    const double scale = std::max(1.0, topo.area);
    EXPECT_NEAR(r.area, topo.area, 1e-6 * scale);
    EXPECT_NEAR(r.volume, topo.volume, 1e-6 * std::max(1.0, std::abs(topo.volume)));
    if (!topo.components.empty()) {
      std::size_t big = 0;
      for (std::size_t c = 1; c < topo.components.size(); ++c)
        if (std::abs(topo.components[c].volume) > std::abs(topo.components[big].volume)) big = c;
      EXPECT_NEAR(r.largestVolume, std::abs(topo.components[big].volume),
                  1e-6 * std::max(1.0, std::abs(topo.components[big].volume)));
      EXPECT_NEAR(r.largestArea, topo.components[big].area,
                  1e-6 * std::max(1.0, topo.components[big].area));
    }
    // Genus multisets.
    std::multiset<int> arcGenus, meshGenus;
    for (int a : crossing) arcGenus.insert(t.arcs[a].genus());
    for (const auto& c : topo.components) meshGenus.insert(c.genus);
    EXPECT_EQ(arcGenus, meshGenus);
    // Seeds: each arc's seed lies on its own component, of the arc's genus.
    std::vector<int> some = crossing;
    std::shuffle(some.begin(), some.end(), rng);
    if (some.size() > maxSeeds) some.resize(maxSeeds);
    std::vector<int> vertexComponent(mesh.vertices.size(), -1);
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
      for (int x : mesh.triangles[f]) vertexComponent[x] = labels[f];
    const std::vector<ArcSeed> seeds = arcSeeds(v, t, some, iso[q]);
    std::map<int, int> componentOfArc;
    std::set<int> used;
    // Nearest mesh vertex of each seed in one pass over the vertices (seeds sorted by x; a
    // seed is within ~1e-12 Å of its vertex).
    std::vector<std::pair<double, std::size_t>> byX;
    for (std::size_t q = 0; q < seeds.size(); ++q) byX.push_back({seeds[q].point.x, q});
    std::sort(byX.begin(), byX.end());
    std::vector<double> nearest(seeds.size(), INFINITY);
    std::vector<std::size_t> nearestVertex(seeds.size(), 0);
    for (std::size_t x = 0; x < mesh.vertices.size(); ++x) {
      const Vec3 p = mesh.vertices[x];
      auto it = std::lower_bound(byX.begin(), byX.end(), std::pair{p.x - 1e-6, std::size_t(0)});
      for (; it != byX.end() && it->first <= p.x + 1e-6; ++it) {
        const double d = squaredNorm(p - seeds[it->second].point);
        if (d < nearest[it->second]) nearest[it->second] = d, nearestVertex[it->second] = x;
      }
    }
    for (std::size_t s = 0; s < some.size(); ++s) {
      const double bestD = nearest[s];
      const std::size_t best = nearestVertex[s];
      ASSERT_LT(std::sqrt(bestD), 1e-6) << "seed of arc " << some[s] << " is not a mesh vertex";
      const int c = vertexComponent[best];
      EXPECT_TRUE(used.insert(c).second) << "two arcs seeded on one component";
      EXPECT_EQ(t.arcs[some[s]].genus(), topo.components[c].genus) << "arc " << some[s];
      ++tally.seeded;
    }
    tally.contours += int(crossing.size());
    ++tally.isovalues;
  }
}

}  // namespace

TEST(TopologyCrossCheck, SynthShapes) {
  // Every shape, with and without bumps, rotated and offset: the random isovalues sweep through
  // the shapes' whole range (tunnels and cavities open and close).
  int total = 0;
  for (const std::string& name : shapeNames()) {
    ShapeOptions opt;
    opt.kind = *parseShapeKind(name);
    opt.size = 12.0;
    opt.spacing = 0.8;
    opt.rotationDeg = {17, -31, 8};
    opt.offset = {0.31, -0.17, 0.23};
    SCOPED_TRACE(name);
    const Shape clean = makeShape(opt);
    Tally a, b;
    crossCheck(clean.volume, 10, 1, a);
    opt.noise = 0.5 * maxNoiseAmplitude(opt);
    const Shape bumpy = makeShape(opt);
    crossCheck(bumpy.volume, 10, 2, b);
    total += a.isovalues + b.isovalues;
    // At the shape's own isovalue the tree tells its designed topology.
    const ContourTree t = computeContourTree(clean.volume);
    const LevelSetTopology top = levelSetTopology(t, clean.isovalue);
    EXPECT_EQ(top.components, clean.truth.components);  // surface components
    EXPECT_EQ(top.genus, clean.truth.genus);
    EXPECT_EQ(top.voids, clean.truth.voids);
  }
  EXPECT_GE(total, 50);
}

TEST(TopologyCrossCheck, RealMaps) {
  const struct {
    const char* file;
    int isovalues;
  } maps[] = {{"emd_3197.map", 60},
              {"emd_1832.map", 60},
              {"3PQR_xray_density.ccp4.gz", 50},
              {"betaGal_cryoEM_3.54A_vox.mrc", 50}};
  for (const auto& m : maps) {
    SCOPED_TRACE(m.file);
    const Volume v = readMap(kData / m.file);
    Tally tally;
    crossCheck(v, m.isovalues, 7, tally, 25);
    EXPECT_EQ(tally.isovalues, m.isovalues);
    EXPECT_GT(tally.contours, m.isovalues);  // noisy maps: many contours at low isovalues
  }
}
