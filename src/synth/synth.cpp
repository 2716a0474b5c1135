// Sampling the shapes of shapes.cpp: rotation, offset, random surface bumps and the grid.
#include "synth/synth.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <stdexcept>

#include "synth/detail_sdf.hpp"
#include "synth/detail_shapes.hpp"

namespace isocurate {
namespace {

using synth_detail::LocalShape;

struct ShapeInfo {
  ShapeKind kind;
  const char* name;
  const char* description;
};

constexpr ShapeInfo kShapes[] = {
    {ShapeKind::Sphere, "sphere", "ball of radius s: one component, genus 0, no features"},
    {ShapeKind::Torus, "torus", "solid torus (ring 0.7s, tube 0.3s): genus 1, its ring hole"},
    {ShapeKind::DoubleTorus, "double-torus",
     "two fused rings (ring 0.4s, tube 0.2s): genus 2, two ring holes"},
    {ShapeKind::ThroughHoleBlock, "through-hole-block",
     "2s x 2s x s block with a straight hole of radius 0.25s: 1 tunnel, 2 mouths, genus 1"},
    {ShapeKind::BlindHoleBlock, "blind-hole-block",
     "2s x 2s x s block with a blind hole (radius 0.25s, depth 0.6s): 1 pocket"},
    {ShapeKind::HollowBall, "hollow-ball",
     "ball of radius s with a cavity of radius 0.5s: 2 surface components, 1 void"},
    {ShapeKind::YChannelBlock, "y-channel-block",
     "hexagonal block with a Y channel of radius 0.25s: 1 tunnel, 3 mouths, genus 2"},
    {ShapeKind::BallWithBlindHoles, "ball-with-blind-holes",
     "ball of radius s with 3 blind holes (radius 0.25s/0.2s/0.15s, deeper than wide): 3 pockets"},
};

// Uniform double in [0, 1) from the standard-specified mt19937 stream (std::uniform_real_
// distribution is implementation-defined; this keeps a seed's shape the same everywhere).
double uniform01(std::mt19937& rng) {
  return double(rng()) * (1.0 / 4294967296.0);
}

/// Gaussian bumps centred on the (local) surface, found through a uniform grid of cells of the
/// cut-off radius 3σ (where the Gaussian has fallen to 1%).
class Bumps {
 public:
  Bumps() = default;
  Bumps(const LocalShape& shape, const ShapeOptions& opt);
  double operator()(Vec3 q) const;
  int count() const { return int(centers_.size()); }
  /// Distance beyond which a bump contributes nothing (0 without bumps).
  double reach() const { return centers_.empty() ? 0.0 : cutoff_; }

 private:
  std::vector<Vec3> centers_;
  std::vector<double> heights_;
  double sigma_ = 1, cutoff_ = 4;
  Vec3 lo_;
  std::array<int, 3> cells_{0, 0, 0};
  std::vector<std::vector<int>> grid_;
  int cellIndex(std::array<int, 3> c) const { return c[0] + cells_[0] * (c[1] + cells_[1] * c[2]); }
  std::array<int, 3> cellOf(Vec3 q) const {
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(int(std::floor((q[a] - lo_[a]) / cutoff_)), 0, cells_[a] - 1);
    return c;
  }
};

Bumps::Bumps(const LocalShape& shape, const ShapeOptions& opt)
    : sigma_(opt.noiseWidth), cutoff_(3 * opt.noiseWidth) {
  const Vec3 ext = shape.halfExtent + Vec3{1, 1, 1};
  lo_ = -ext;
  for (int a = 0; a < 3; ++a) cells_[a] = std::max(1, int(std::ceil(2 * ext[a] / cutoff_)));
  grid_.assign(std::size_t(cells_[0]) * cells_[1] * cells_[2], {});

  // Dart throwing on the surface: uniform points of the box, pulled onto the zero set by Newton
  // steps on the distance, kept when at least 3σ from every kept centre (so neighbouring bumps
  // add at most ~7% to a bump's height). The number of trials grows with the box's area.
  std::mt19937 rng(opt.seed);
  const double minSep = 3 * sigma_, minSep2 = minSep * minSep;
  const double boxArea = 8 * (ext.x * ext.y + ext.x * ext.z + ext.y * ext.z);
  const long trials = std::max(20000L, long(40 * boxArea / (minSep * minSep)));
  const int maxCount = opt.noiseBumps > 0 ? opt.noiseBumps : INT32_MAX;
  const double eps = 1e-4;
  for (long n = 0; n < trials && count() < maxCount; ++n) {
    Vec3 q{(2 * uniform01(rng) - 1) * ext.x, (2 * uniform01(rng) - 1) * ext.y,
           (2 * uniform01(rng) - 1) * ext.z};
    const double u = uniform01(rng), sign = uniform01(rng) < 0.5 ? -1.0 : 1.0;
    bool onSurface = false;
    for (int it = 0; it < 12; ++it) {
      const double f = shape.sd(q);
      if (std::abs(f) < 1e-6) {
        onSurface = true;
        break;
      }
      const Vec3 g{(shape.sd(q + Vec3{eps, 0, 0}) - shape.sd(q - Vec3{eps, 0, 0})) / (2 * eps),
                   (shape.sd(q + Vec3{0, eps, 0}) - shape.sd(q - Vec3{0, eps, 0})) / (2 * eps),
                   (shape.sd(q + Vec3{0, 0, eps}) - shape.sd(q - Vec3{0, 0, eps})) / (2 * eps)};
      const double g2 = squaredNorm(g);
      if (g2 < 0.25) break;  // on a crease or the medial axis: drop this trial
      q -= (f / g2) * g;
    }
    if (!onSurface) continue;
    bool free = true;
    const auto c = cellOf(q);
    for (int dz = -1; dz <= 1 && free; ++dz)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dx = -1; dx <= 1 && free; ++dx) {
          const std::array<int, 3> nc{c[0] + dx, c[1] + dy, c[2] + dz};
          if (nc[0] < 0 || nc[1] < 0 || nc[2] < 0 || nc[0] >= cells_[0] || nc[1] >= cells_[1] ||
              nc[2] >= cells_[2])
            continue;
          for (int b : grid_[cellIndex(nc)])
            if (squaredNorm(centers_[b] - q) < minSep2) {
              free = false;
              break;
            }
        }
    if (!free) continue;
    grid_[cellIndex(c)].push_back(count());
    centers_.push_back(q);
    heights_.push_back(sign * opt.noise * (0.5 + 0.5 * u));
  }
}

double Bumps::operator()(Vec3 q) const {
  if (centers_.empty()) return 0;
  // Truncated at 3σ and shifted so the profile reaches 0 there continuously.
  const double floor = std::exp(-4.5), scale = 1.0 / (1.0 - floor);
  const double inv2s2 = 1.0 / (2 * sigma_ * sigma_), cut2 = cutoff_ * cutoff_;
  const auto c = cellOf(q);
  double sum = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const std::array<int, 3> nc{c[0] + dx, c[1] + dy, c[2] + dz};
        if (nc[0] < 0 || nc[1] < 0 || nc[2] < 0 || nc[0] >= cells_[0] || nc[1] >= cells_[1] ||
            nc[2] >= cells_[2])
          continue;
        for (int b : grid_[cellIndex(nc)]) {
          const double d2 = squaredNorm(q - centers_[b]);
          if (d2 < cut2) sum += heights_[b] * (std::exp(-d2 * inv2s2) - floor) * scale;
        }
      }
  return sum;
}

/// The placed shape: world point -> local point -> signed distance, plus bumps.
struct Model {
  LocalShape local;
  Mat3 rotation, inverseRotation;
  Vec3 offset;
  Bumps bumps;
  ShapeTruth truth;  // in world coordinates

  double field(Vec3 world) const {
    const Vec3 q = inverseRotation * (world - offset);
    const double sd = local.sd(q);
    // Bump centres lie on the surface and sd is 1-Lipschitz, so no centre is nearer to q than
    // |sd|: beyond the cut-off no bump reaches q.
    return std::abs(sd) >= bumps.reach() ? -sd : -sd + bumps(q);
  }
};

void validate(const ShapeOptions& opt, const ShapeTruth& local) {
  auto finite = [](Vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  };
  if (!(std::isfinite(opt.size) && opt.size > 0))
    throw std::invalid_argument(fmt::format("shape size must be positive (got {})", opt.size));
  if (!(std::isfinite(opt.spacing) && opt.spacing > 0))
    throw std::invalid_argument(fmt::format("grid spacing must be positive (got {})", opt.spacing));
  if (!finite(opt.rotationDeg) || !finite(opt.offset))
    throw std::invalid_argument("rotation and offset must be finite");
  if (opt.spacing > 0.5 * local.minFeatureSize)
    throw std::invalid_argument(fmt::format(
        "grid spacing {} Å is too coarse for {} of size {} Å: its smallest feature is {:.3g} Å, "
        "use a spacing of at most {:.3g} Å or a larger size",
        opt.spacing, shapeName(opt.kind), opt.size, local.minFeatureSize,
        0.5 * local.minFeatureSize));
  if (!(std::isfinite(opt.margin) && opt.margin >= opt.spacing))
    throw std::invalid_argument(
        fmt::format("margin must be at least one grid spacing (got {} Å)", opt.margin));
  if (!(std::isfinite(opt.noise) && opt.noise >= 0))
    throw std::invalid_argument(fmt::format("noise amplitude must be >= 0 (got {})", opt.noise));
  if (opt.noise > 0) {
    if (!(std::isfinite(opt.noiseWidth) && opt.noiseWidth >= opt.spacing))
      throw std::invalid_argument(
          fmt::format("noise width must be at least the grid spacing {} Å (got {})", opt.spacing,
                      opt.noiseWidth));
    if (opt.noiseBumps < 0) throw std::invalid_argument("the number of noise bumps must be >= 0");
    const double limit = std::min(0.8 * opt.noiseWidth, 0.25 * local.minFeatureSize);
    if (opt.noise > limit)
      throw std::invalid_argument(fmt::format(
          "noise amplitude {} Å exceeds the limit {:.3g} Å for {} of size {} (min(0.8 × width, "
          "smallest feature / 4)): the named features might not survive",
          opt.noise, limit, shapeName(opt.kind), opt.size));
  }
}

std::shared_ptr<const Model> buildModel(const ShapeOptions& opt, bool withBumps) {
  auto model = std::make_shared<Model>();
  model->local = synth_detail::buildLocalShape(opt.kind, opt.size);
  validate(opt, model->local.truth);
  model->rotation = synth_detail::rotationXYZ(opt.rotationDeg);
  model->inverseRotation = synth_detail::transpose(model->rotation);
  model->offset = opt.offset;
  if (withBumps && opt.noise > 0) model->bumps = Bumps(model->local, opt);

  ShapeTruth t = model->local.truth;
  for (ExpectedFeature& f : t.features) {
    f.center = model->rotation * f.center + opt.offset;
    f.axis = model->rotation * f.axis;
  }
  std::stable_sort(t.features.begin(), t.features.end(),
                   [](const ExpectedFeature& a, const ExpectedFeature& b) {
                     if (a.ring != b.ring) return b.ring;
                     return a.volume > b.volume;
                   });
  if (opt.noise > 0) {
    // The bumps change area and volume by amounts with no closed form.
    t.area = 0;
    t.volume = 0;
    t.noiseBumps = model->bumps.count();
  }
  model->truth = std::move(t);
  return model;
}

}  // namespace

double maxNoiseAmplitude(const ShapeOptions& opt) {
  const LocalShape local = synth_detail::buildLocalShape(opt.kind, opt.size);
  return std::min(0.8 * opt.noiseWidth, 0.25 * local.truth.minFeatureSize);
}

ShapeTruth shapeTruth(const ShapeOptions& opt) {
  // The truth's counts do not depend on the bumps, only its noiseBumps field does.
  return buildModel(opt, /*withBumps=*/true)->truth;
}

std::function<double(Vec3)> shapeField(const ShapeOptions& opt) {
  auto model = buildModel(opt, true);
  return [model](Vec3 world) { return model->field(world); };
}

Shape makeShape(const ShapeOptions& opt) {
  const auto model = buildModel(opt, true);
  // The grid: multiples of the spacing covering the rotated, offset box plus the margin (and
  // the bumps' reach), so the lattice never moves with the shape.
  const Mat3& R = model->rotation;
  const Vec3 e = model->local.halfExtent + Vec3{1, 1, 1} * (1.1 * opt.noise);
  std::array<int, 3> dims{};
  Vec3 origin;
  std::uint64_t total = 1;
  for (int a = 0; a < 3; ++a) {
    // The tighter of the rotated box and the bounding ball.
    const double reach =
        std::min(std::abs(R(a, 0)) * e.x + std::abs(R(a, 1)) * e.y + std::abs(R(a, 2)) * e.z,
                 model->local.boundingRadius + 1.1 * opt.noise);
    const double lo = opt.offset[a] - reach - opt.margin, hi = opt.offset[a] + reach + opt.margin;
    const double first = std::floor(lo / opt.spacing), last = std::ceil(hi / opt.spacing);
    if (last - first + 1 > 4096)
      throw std::invalid_argument(fmt::format(
          "the grid would have {} samples along axis {} (at most 4096): use a larger spacing",
          last - first + 1, "xyz"[a]));
    dims[a] = int(last - first) + 1;
    origin[a] = first * opt.spacing;
    total *= std::uint64_t(dims[a]);
  }
  if (total > (std::uint64_t(1) << 30))
    throw std::invalid_argument(fmt::format(
        "the grid would have {} samples (at most 2^30): use a larger spacing or smaller size",
        total));

  Shape shape;
  shape.volume = makeVolume(dims, {opt.spacing, opt.spacing, opt.spacing}, origin);
  shape.isovalue = 0.0;
  shape.truth = model->truth;
  Volume& v = shape.volume;
  tbb::parallel_for(tbb::blocked_range<int>(0, dims[2]), [&](const tbb::blocked_range<int>& r) {
    for (int k = r.begin(); k < r.end(); ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i) v.at(i, j, k) = float(model->field(v.position(i, j, k)));
  });
  return shape;
}

std::optional<ShapeKind> parseShapeKind(const std::string& name) {
  std::string key;
  for (char c : name) key += c == '_' ? '-' : char(std::tolower(static_cast<unsigned char>(c)));
  for (const ShapeInfo& s : kShapes)
    if (key == s.name) return s.kind;
  return std::nullopt;
}

std::string shapeName(ShapeKind kind) {
  for (const ShapeInfo& s : kShapes)
    if (s.kind == kind) return s.name;
  return "unknown";
}

std::vector<std::string> shapeNames() {
  std::vector<std::string> names;
  for (const ShapeInfo& s : kShapes) names.emplace_back(s.name);
  return names;
}

std::string shapeDescription(ShapeKind kind) {
  for (const ShapeInfo& s : kShapes)
    if (s.kind == kind) return s.description;
  return {};
}

}  // namespace isocurate
