// The restricted Delaunay surface Σ_P: closed 2-manifold with the isosurface's topology
// (DESIGN.md §4), close to the marching-tetrahedra surface, on analytic shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "delaunay/delaunay.hpp"
#include "flow/flow.hpp"
#include "isosurface/isosurface.hpp"

using namespace isocurate;

namespace {

using Field = std::function<double(Vec3)>;

Volume sampleField(const Field& f, double half, double h, Vec3 offset = {}) {
  const int n = int(std::ceil(2 * half / h)) + 1;
  Volume v = makeVolume({n, n, n}, {h, h, h}, Vec3{-half, -half, -half} + offset);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) v.at(i, j, k) = float(f(v.position(i, j, k)));
  return padVolume(v);
}

double box(Vec3 p, Vec3 b) {  // positive inside an axis-aligned box of half-sizes b
  return std::min({b.x - std::abs(p.x), b.y - std::abs(p.y), b.z - std::abs(p.z)});
}

struct Case {
  const char* name;
  Field f;
  double half;
  int genus, components;
};

std::vector<Case> cases() {
  return {
      {"sphere", [](Vec3 p) { return 8.0 - norm(p); }, 10, 0, 1},
      {"torus", [](Vec3 p) { return 2.5 - std::hypot(std::hypot(p.x, p.y) - 6.0, p.z); }, 10, 1, 1},
      {"hollow ball", [](Vec3 p) { return std::min(9.0 - norm(p), norm(p) - 4.5); }, 11, 0, 2},
      {"through-hole block",
       [](Vec3 p) { return std::min(box(p, {8, 8, 5}), std::hypot(p.x, p.y) - 3.0); }, 10, 1, 1},
      {"blind-hole block",
       [](Vec3 p) { return std::min(box(p, {8, 8, 5}), std::max(std::hypot(p.x, p.y) - 3.0, -(p.z - 0.0))); },
       10, 0, 1},
  };
}

}  // namespace

TEST(RestrictedDelaunay, ClosedManifoldWithTheIsosurfaceTopology) {
  for (const Case& c : cases())
    for (double h : {1.0, 0.6})
      for (Vec3 off : {Vec3{0, 0, 0}, Vec3{0.31, 0.17, 0.43}}) {
        const Volume v = sampleField(c.f, c.half, h, off);
        const Mesh mt = extractIsosurface(v, 0.0);
        const MeshTopology mtTopo = analyzeMesh(mt);
        ASSERT_EQ(int(mtTopo.components.size()), c.components) << c.name;
        ASSERT_EQ(mtTopo.totalGenus(), c.genus) << c.name;
        const RestrictedDelaunay rd = buildRestrictedDelaunay(v, 0.0, mt);
        SCOPED_TRACE(std::string(c.name) + " h=" + std::to_string(h));
        EXPECT_TRUE(rd.report.ok()) << rd.report.failure;
        const MeshTopology topo = analyzeMesh(rd.surface);
        EXPECT_TRUE(topo.closedManifold());
        EXPECT_EQ(topo.totalGenus(), c.genus);
        EXPECT_EQ(int(topo.components.size()), c.components);
        EXPECT_GT(topo.volume, 0.0);  // outward orientation
        // Alexander duality on the labelled triangulation.
        std::vector<std::uint8_t> outside(rd.inside.size());
        for (std::size_t k = 0; k < outside.size(); ++k) outside[k] = !rd.inside[k];
        EXPECT_EQ(cellSetHomology(rd.del, outside).b1, c.genus);
        // Σ_P is close to the isosurface: every sample is an isosurface vertex or a crossing of
        // Σ, and the enclosed volumes agree to a few percent.
        EXPECT_NEAR(topo.volume, mtTopo.volume, 0.05 * mtTopo.volume);
      }
}
