// Importance functions, ranking and the noise cut-off (paper §3.4).
#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "features/detail_features.hpp"

namespace isocurate {

std::vector<std::string> attributeNames() {
  return {"volume",          "wall_area", "mouth_area", "mouths",   "opening_radius", "bottleneck_radius",
          "inscribed_radius", "depth",     "length",     "is_tunnel", "is_pocket",      "is_void"};
}

double attribute(const Feature& f, const std::string& name) {
  if (name == "volume") return f.volume;
  if (name == "wall_area") return f.wallArea;
  if (name == "mouth_area") return f.mouthArea;
  if (name == "mouths") return double(f.mouths.size());
  if (name == "opening_radius") return f.openingRadius;
  if (name == "bottleneck_radius") return f.bottleneckRadius;
  if (name == "inscribed_radius") return f.inscribedRadius;
  if (name == "depth") return f.depth;
  if (name == "length") return f.length;
  if (name == "is_tunnel") return f.type == FeatureType::Tunnel;
  if (name == "is_pocket") return f.type == FeatureType::Pocket;
  if (name == "is_void") return f.type == FeatureType::Void;
  throw std::invalid_argument("unknown feature attribute '" + name + "'");
}

namespace detail {
namespace {

/// Evaluates an expression over the attribute names for every feature (muparser: arithmetic,
/// comparisons, min/max/sqrt/..., no side effects).
std::vector<double> evaluate(const std::string& expr, const std::vector<Feature>& features) {
  const std::vector<std::string> names = attributeNames();
  std::vector<double> vars(names.size());
  mu::Parser p;
  try {
    for (std::size_t k = 0; k < names.size(); ++k) p.DefineVar(names[k], &vars[k]);
    p.SetExpr(expr);
    std::vector<double> out;
    for (const Feature& f : features) {
      for (std::size_t k = 0; k < names.size(); ++k) vars[k] = attribute(f, names[k]);
      out.push_back(p.Eval());
    }
    if (features.empty()) p.Eval();  // still report syntax errors
    return out;
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument("importance expression '" + expr + "': " + e.GetMsg());
  }
}

bool builtIn(const std::string& name) { return name == "volume" || name == "mouth_area" || name == "opening_radius"; }

std::vector<double> importanceOf(const std::string& name, const std::vector<Feature>& features) {
  if (builtIn(name)) {
    std::vector<double> out;
    for (const Feature& f : features) out.push_back(attribute(f, name));
    return out;
  }
  return evaluate(name, features);
}

}  // namespace

void rankFeatures(FeatureSet& set, const FeatureOptions& opt) {
  std::vector<Feature>& fs = set.features;
  set.importanceName = opt.importance;
  const std::vector<double> imp = importanceOf(opt.importance, fs);
  for (std::size_t k = 0; k < fs.size(); ++k) fs[k].importance = imp[k];
  // Stable order: importance, then volume, then the region's first cell (deterministic).
  std::stable_sort(fs.begin(), fs.end(), [](const Feature& a, const Feature& b) {
    if (a.importance != b.importance) return a.importance > b.importance;
    if (a.volume != b.volume) return a.volume > b.volume;
    return a.cells.front() < b.cells.front();
  });
  const NoiseCutoff& cut = opt.cutoff;
  const double minVolume = cut.minVolume ? *cut.minVolume : 30.0 * std::pow(opt.gridSpacing, 1.5);
  const std::vector<double> expr = cut.expression.empty() ? std::vector<double>{} : evaluate(cut.expression, fs);
  for (std::size_t k = 0; k < fs.size(); ++k) {
    Feature& f = fs[k];
    f.id = int(k) + 1;
    const bool narrow = f.type != FeatureType::Void &&
                        (f.mouthArea < cut.minMouthArea || f.openingRadius < cut.minOpeningRadius);
    f.noise = f.volume < minVolume || narrow || (cut.keepTop && int(k) >= *cut.keepTop) ||
              (!expr.empty() && expr[k] < cut.expressionMin);
    if (std::find(cut.keep.begin(), cut.keep.end(), f.id) != cut.keep.end()) f.noise = false;
  }
}

}  // namespace detail

void checkImportance(const std::string& importance) {
  if (!detail::builtIn(importance)) detail::evaluate(importance, {});
}

}  // namespace isocurate
