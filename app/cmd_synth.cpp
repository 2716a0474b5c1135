// isocurate synth: a map of a shape with known answers (DESIGN.md §8) and its truth.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "cli.hpp"
#include "commands.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "synth/synth.hpp"
#include "volume/volume.hpp"

namespace isocurate::cli {
namespace {

struct SynthArgs {
  std::string shape;
  std::string output;
  std::string truthPath;
  double size = 20.0, spacing = 1.0, noise = 0.0, noiseWidth = 2.0, margin = 4.0;
  std::vector<double> rotate, offset;
  unsigned seed = 1;
  int bumps = 0;
  bool list = false;
};

nlohmann::json vec(Vec3 v) {
  return {v.x, v.y, v.z};
}
// 0 stands for "not closed-form" in ShapeTruth; JSON says so with null.
nlohmann::json orNull(double v) {
  return v == 0 ? nlohmann::json(nullptr) : nlohmann::json(v);
}

nlohmann::json truthJson(const ShapeOptions& o, const Shape* shape, const ShapeTruth& t) {
  nlohmann::json features = nlohmann::json::array();
  for (const ExpectedFeature& f : t.features)
    features.push_back({{"type", f.type},
                        {"mouths", f.mouths},
                        {"volume", orNull(f.volume)},
                        {"mouth_area", orNull(f.mouthArea)},
                        {"radius", f.radius},
                        {"center", vec(f.center)},
                        {"axis", f.length > 0 ? vec(f.axis) : nlohmann::json(nullptr)},
                        {"length", orNull(f.length)},
                        {"ring", f.ring}});
  nlohmann::json j = {{"shape", shapeName(o.kind)},
                      {"options",
                       {{"size", o.size},
                        {"spacing", o.spacing},
                        {"rotation_deg", vec(o.rotationDeg)},
                        {"offset", vec(o.offset)},
                        {"noise", o.noise},
                        {"noise_width", o.noiseWidth},
                        {"noise_bumps_max", o.noiseBumps},
                        {"seed", o.seed},
                        {"margin", o.margin}}},
                      {"isovalue", 0.0},
                      {"truth",
                       {{"components", t.components},
                        {"genus", t.genus},
                        {"voids", t.voids},
                        {"area", orNull(t.area)},
                        {"volume", orNull(t.volume)},
                        {"min_feature_size", t.minFeatureSize},
                        {"noise_bumps", t.noiseBumps},
                        {"features", features}}}};
  if (shape) {
    const Volume& v = shape->volume;
    j["grid"] = {{"dims", v.dims}, {"origin", vec(v.origin)}, {"spacing", vec(v.spacing())}};
  }
  return j;
}

void printTruth(std::FILE* out, const ShapeOptions& o, const Shape* shape, const ShapeTruth& t) {
  std::fprintf(out, "%s: %s\n", shapeName(o.kind).c_str(), shapeDescription(o.kind).c_str());
  std::fprintf(
      out, "  size %.6g A, spacing %.6g A, rotation %.6g,%.6g,%.6g deg, offset %.6g,%.6g,%.6g A\n",
      o.size, o.spacing, o.rotationDeg.x, o.rotationDeg.y, o.rotationDeg.z, o.offset.x, o.offset.y,
      o.offset.z);
  if (o.noise > 0)
    std::fprintf(out, "  noise     %d bumps of height up to %.6g A, width %.6g A, seed %u\n",
                 t.noiseBumps, o.noise, o.noiseWidth, o.seed);
  if (shape) {
    const Volume& v = shape->volume;
    std::fprintf(out, "  grid      %d x %d x %d, origin %.6g %.6g %.6g A, isovalue 0\n", v.dims[0],
                 v.dims[1], v.dims[2], v.origin.x, v.origin.y, v.origin.z);
  }
  std::fprintf(out, "  topology  %d component%s, genus %d, %d void%s\n", t.components,
               t.components == 1 ? "" : "s", t.genus, t.voids, t.voids == 1 ? "" : "s");
  if (t.area > 0) std::fprintf(out, "  area      %.6g A^2\n", t.area);
  if (t.volume > 0) std::fprintf(out, "  volume    %.6g A^3\n", t.volume);
  for (std::size_t i = 0; i < t.features.size(); ++i) {
    const ExpectedFeature& f = t.features[i];
    std::fprintf(out, "  feature %zu %s%s, %d mouth%s, radius %.4g A", i + 1, f.ring ? "ring " : "",
                 f.type.c_str(), f.mouths, f.mouths == 1 ? "" : "s", f.radius);
    if (f.volume > 0) std::fprintf(out, ", volume %.6g A^3", f.volume);
    if (f.mouthArea > 0) std::fprintf(out, ", mouth area %.4g A^2", f.mouthArea);
    if (f.length > 0) std::fprintf(out, ", length %.4g A", f.length);
    std::fprintf(out, ", centre %.4g %.4g %.4g\n", f.center.x, f.center.y, f.center.z);
  }
}

Vec3 triple(const std::vector<double>& v, const char* name) {
  if (v.empty()) return {};
  if (v.size() != 3) throw std::invalid_argument(std::string(name) + " needs three numbers X,Y,Z");
  return {v[0], v[1], v[2]};
}

bool isMapPath(const std::string& path) {
  std::string p = path;
  for (char& c : p) c = char(std::tolower(static_cast<unsigned char>(c)));
  return p.ends_with(".mrc") || p.ends_with(".map") || p.ends_with(".ccp4");
}

void run(const SynthArgs& a, const CommonOptions& common) {
  if (a.list) {
    if (common.json) {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& n : shapeNames())
        j.push_back({{"name", n}, {"description", shapeDescription(*parseShapeKind(n))}});
      printJson(j);
    } else {
      for (const auto& n : shapeNames())
        std::fprintf(humanStream(common), "%-22s %s\n", n.c_str(),
                     shapeDescription(*parseShapeKind(n)).c_str());
    }
    return;
  }
  if (a.shape.empty()) throw std::invalid_argument("no shape given (see --list)");
  const auto kind = parseShapeKind(a.shape);
  if (!kind) throw std::invalid_argument("unknown shape '" + a.shape + "' (see --list)");
  if (!a.output.empty() && !isMapPath(a.output))
    throw InputError(a.output, "unsupported map format: use .mrc, .map or .ccp4");
  if (!a.output.empty() && !a.truthPath.empty() &&
      std::filesystem::absolute(a.output) == std::filesystem::absolute(a.truthPath))
    throw std::invalid_argument("the map and the truth file must differ");

  ShapeOptions o;
  o.kind = *kind;
  o.size = a.size;
  o.spacing = a.spacing;
  o.rotationDeg = triple(a.rotate, "--rotate");
  o.offset = triple(a.offset, "--offset");
  o.noise = a.noise;
  o.noiseWidth = a.noiseWidth;
  o.noiseBumps = a.bumps;
  o.seed = a.seed;
  o.margin = a.margin;

  // Everything is computed before anything is written.
  std::optional<Shape> shape;
  ShapeTruth truth;
  if (!a.output.empty()) {
    const ProgressFn progress = terminalProgress(common);
    report(progress, "sampling the shape", 0.0);
    shape = makeShape(o);
    report(progress, "sampling the shape", 1.0);
    truth = shape->truth;
  } else {
    truth = shapeTruth(o);
  }
  const nlohmann::json j = truthJson(o, shape ? &*shape : nullptr, truth);

  // The truth first (small), then the map; if the map fails, the truth written for it goes too,
  // so a failed run leaves no output behind.
  if (!a.truthPath.empty())
    writeFileAtomically(
        a.truthPath, [&](std::ostream& out) { out << j.dump(2) << '\n'; }, false);
  if (shape) {
    try {
      writeMrc(shape->volume, a.output);
    } catch (...) {
      if (!a.truthPath.empty()) {
        std::error_code ec;
        std::filesystem::remove(a.truthPath, ec);
      }
      throw;
    }
  }

  if (common.json) {
    printJson(j);
    return;
  }
  if (common.quiet) return;
  std::FILE* out = humanStream(common);
  printTruth(out, o, shape ? &*shape : nullptr, truth);
  if (shape) std::fprintf(out, "  wrote     %s\n", a.output.c_str());
  if (!a.truthPath.empty()) std::fprintf(out, "  wrote     %s\n", a.truthPath.c_str());
}

}  // namespace

void addSynthCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "synth", "Write the map of a synthetic shape with known topology and features (its truth)");
  auto args = std::make_shared<SynthArgs>();
  auto common = std::make_shared<CommonOptions>();
  cmd->add_option("shape", args->shape, "Shape name (see --list)");
  cmd->add_option("-o,--output", args->output, "Map to write (.mrc, .map, .ccp4); isovalue 0");
  cmd->add_option("--truth", args->truthPath, "Also write the truth as JSON to this file");
  cmd->add_option("--size", args->size, "Characteristic size s in A (see --list)")
      ->capture_default_str();
  cmd->add_option("--spacing", args->spacing, "Grid spacing in A")->capture_default_str();
  cmd->add_option("--rotate", args->rotate, "Rotation about x, then y, then z, in degrees: X,Y,Z")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--offset", args->offset, "Translation of the shape in A: X,Y,Z")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--noise", args->noise,
                  "Height of random surface bumps in A (0: none; limited so features survive)")
      ->capture_default_str();
  cmd->add_option("--noise-width", args->noiseWidth, "Gaussian width of a bump in A")
      ->capture_default_str();
  cmd->add_option("--bumps", args->bumps, "At most this many bumps (0: as many as fit)")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the bumps")->capture_default_str();
  cmd->add_option("--margin", args->margin, "Empty space around the shape in A")
      ->capture_default_str();
  cmd->add_flag("--list", args->list, "List the shapes and exit");
  addCommonOptions(*cmd, *common);
  cmd->callback([args, common] { run(*args, *common); });
}

}  // namespace isocurate::cli
