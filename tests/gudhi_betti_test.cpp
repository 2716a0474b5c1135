// Betti numbers of the solid {f >= t} from the contour tree (components, total genus = b1 by
// Alexander duality, cavities) against GUDHI's cubical persistent homology (Debian libgudhi-dev,
// header-only, used by this test only) on smooth analytic fields. GUDHI sees the union of the
// closed voxels centred at the samples with f >= t, the tree the Freudenthal PL superlevel set:
// different complexes with the same homology away from critical values on smooth, well-sampled
// fields, so the test uses levels where neither the tree nor GUDHI's intervals have an event
// nearby. (Without the GUDHI-side condition, two levels of the random sums differ in b1: a ring
// a few voxels thick that the 26-connected voxel union closes and the 14-connected PL set does
// not, or the reverse; these are short-lived in both.)
#include <gtest/gtest.h>

#include <gudhi/Bitmap_cubical_complex.h>
#include <gudhi/Persistent_cohomology.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "synth/synth.hpp"
#include "topology/topology.hpp"

using namespace isocurate;

namespace {

using Base = Gudhi::cubical_complex::Bitmap_cubical_complex_base<double>;
using Cubical = Gudhi::cubical_complex::Bitmap_cubical_complex<Base>;
using Field = Gudhi::persistent_cohomology::Field_Zp;
using Persistence = Gudhi::persistent_cohomology::Persistent_cohomology<Cubical, Field>;

struct Betti {
  int b0 = 0, b1 = 0, b2 = 0;
  bool operator==(const Betti&) const = default;
};

std::ostream& operator<<(std::ostream& os, const Betti& b) {
  return os << "(" << b.b0 << ", " << b.b1 << ", " << b.b2 << ")";
}

// Superlevel sets of f are sublevel sets of -f: a class is alive at t when birth <= -t < death.
class GudhiBetti {
 public:
  explicit GudhiBetti(const Volume& v) {
    std::vector<unsigned> sizes(v.dims.begin(), v.dims.end());
    std::vector<double> cells(v.values.size());
    for (std::size_t q = 0; q < cells.size(); ++q) cells[q] = -double(v.values[q]);  // x fastest
    complex_ = std::make_unique<Cubical>(sizes, cells);
    persistence_ = std::make_unique<Persistence>(*complex_);
    persistence_->init_coefficients(2);
    persistence_->compute_persistent_cohomology();
    for (int d = 0; d < 3; ++d) intervals_[d] = persistence_->intervals_in_dimension(d);
  }
  /// No birth or death within `margin` of the level t.
  bool stable(double t, double margin) const {
    for (int d = 0; d < 3; ++d)
      for (const auto& [birth, death] : intervals_[d])
        if (std::abs(birth + t) < margin || std::abs(death + t) < margin) return false;
    return true;
  }
  Betti at(double t) const {
    int b[3] = {0, 0, 0};
    for (int d = 0; d < 3; ++d)
      for (const auto& [birth, death] : intervals_[d])
        if (birth <= -t && -t < death) ++b[d];
    return {b[0], b[1], b[2]};
  }

 private:
  std::unique_ptr<Cubical> complex_;
  std::unique_ptr<Persistence> persistence_;
  std::vector<std::pair<double, double>> intervals_[3];
};

Betti treeBetti(const ContourTree& t, double iso) {
  const LevelSetTopology top = levelSetTopology(t, iso);
  return {top.solids, top.genus, top.voids};
}

// True when no node of the tree lies within `margin` of t (the topology is stable around t).
bool stable(const ContourTree& t, double iso, double margin) {
  for (int q = 0; q < t.outside; ++q)
    if (std::abs(t.nodes[q].value - iso) < margin) return false;
  return true;
}

// Compares at every level of `levels` that is stable; returns how many were compared.
int compare(const Volume& v, const std::vector<double>& levels, double margin) {
  const ContourTree t = computeContourTree(v);
  const GudhiBetti gudhi(v);
  int compared = 0;
  for (double iso : levels) {
    if (!stable(t, iso, margin) || !gudhi.stable(iso, margin)) continue;
    EXPECT_EQ(treeBetti(t, iso), gudhi.at(iso)) << "isovalue " << iso;
    ++compared;
  }
  return compared;
}

}  // namespace

TEST(GudhiBetti, SynthShapesAtSeveralLevels) {
  // Signed-distance fields: inside by t Å is the shape eroded by t. Topology is designed at 0.
  struct Case {
    ShapeKind kind;
    Betti atZero;
  };
  const Case cases[] = {
      {ShapeKind::Sphere, {1, 0, 0}},           {ShapeKind::Torus, {1, 1, 0}},
      {ShapeKind::DoubleTorus, {1, 2, 0}},      {ShapeKind::ThroughHoleBlock, {1, 1, 0}},
      {ShapeKind::HollowBall, {1, 0, 1}},       {ShapeKind::YChannelBlock, {1, 2, 0}},
      {ShapeKind::BallWithBlindHoles, {1, 0, 0}},
  };
  int compared = 0;
  for (const Case& c : cases) {
    ShapeOptions opt;
    opt.kind = c.kind;
    opt.size = 12.0;
    opt.spacing = 0.8;
    opt.rotationDeg = {11, 23, -7};
    opt.offset = {0.13, 0.29, -0.21};
    const Shape shape = makeShape(opt);
    SCOPED_TRACE(shapeName(c.kind));
    const ContourTree t = computeContourTree(shape.volume);
    EXPECT_EQ(treeBetti(t, 0.0), c.atZero);
    compared += compare(shape.volume, {-2.0, -1.0, -0.5, 0.0, 0.4, 0.8}, 0.1);
  }
  EXPECT_GE(compared, 30);
}

TEST(GudhiBetti, SmoothRandomSumsOfGaussians) {
  // Sums of wide Gaussians and a Gaussian shell, smooth at the voxel scale (σ = 3.5 voxels):
  // components merge, rings and cavities appear, across the range of levels.
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(7.0, 33.0), w(0.5, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<std::pair<Vec3, double>> bumps;
    for (int q = 0; q < 8; ++q) bumps.push_back({{u(rng), u(rng), u(rng)}, w(rng)});
    const Vec3 shellCentre{20.3 + trial, 19.6, 20.2 - trial};
    Volume v = makeVolume({41, 41, 41}, {1, 1, 1});
    for (int k = 0; k < 41; ++k)
      for (int j = 0; j < 41; ++j)
        for (int i = 0; i < 41; ++i) {
          const Vec3 p{double(i), double(j), double(k)};
          double f = 0;
          for (const auto& [c, a] : bumps) f += a * std::exp(-squaredNorm(p - c) / (2 * 3.5 * 3.5));
          f += std::exp(-std::pow(norm(p - shellCentre) - 10.0, 2) / (2 * 2.0 * 2.0));
          v.at(i, j, k) = float(f);
        }
    std::vector<double> levels;
    for (int q = 1; q < 20; ++q) levels.push_back(0.08 * q);
    compared += compare(v, levels, 0.01);
  }
  EXPECT_GE(compared, 20);
}
