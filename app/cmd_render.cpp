// isocurate render: a PNG of the surface in the paper's colors (DESIGN.md §10), from a viewpoint
// that shows the most important feature; or of a colored PLY written by isocurate.
#include <cstdio>
#include <memory>
#include <regex>

#include "analysis.hpp"
#include "commands.hpp"
#include "common/error.hpp"
#include "output/output.hpp"
#include "render/render.hpp"

namespace isocurate::cli {
namespace {

struct RenderArgs {
  AnalysisOptions analysis;
  std::string output, size = "1000x800";
  double azimuth = 0, elevation = 0, fov = 30, mouthOpacity = 0.7;
  int supersample = 3;
  bool beforeAfter = false, orthographic = false, noOutlines = false;
};

void parseSize(const std::string& s, RenderOptions& ro) {
  std::smatch m;
  if (!std::regex_match(s, m, std::regex(R"((\d{1,5})[xX](\d{1,5}))")))
    throw InputError("", "--size " + s + ": expected WIDTHxHEIGHT, e.g. 1000x800");
  ro.width = std::stoi(m[1]), ro.height = std::stoi(m[2]);
  if (ro.width < 16 || ro.height < 16 || ro.width > 8192 || ro.height > 8192)
    throw InputError("", "--size " + s + ": each side must be 16..8192 pixels");
}

bool isPly(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".ply" || ext == ".PLY";
}

const char* featureWord(const View& v) {
  return v.feature == 0 ? "the whole surface" : v.mouths >= 2 ? "tunnel" : v.mouths == 1 ? "pocket" : "patch";
}

void run(RenderArgs& args) {
  if (std::filesystem::path(args.output).extension() != ".png")
    throw InputError(args.output, "the picture must be a .png file");
  RenderOptions ro;
  parseSize(args.size, ro);
  ro.supersample = args.supersample, ro.mouthOpacity = args.mouthOpacity, ro.outlines = !args.noOutlines;
  ViewOptions vo;
  vo.azimuthDeg = args.azimuth, vo.elevationDeg = args.elevation;
  vo.fovYDeg = args.orthographic ? 0 : args.fov, vo.aspect = double(ro.width) / ro.height;

  ColoredMesh shown;
  std::optional<ColoredMesh> curated;
  std::string summary;
  if (isPly(args.analysis.input)) {
    if (args.beforeAfter) throw InputError(args.analysis.input, "--before-after needs a map or model, not a mesh");
    shown.mesh = readPly(args.analysis.input, &shown.attributes);
  } else {
    Analysis a = runAnalysis(args.analysis);
    shown = featureMesh(a.result.restricted, a.result.features);
    if (args.beforeAfter) {
      const Curation cu = fillFeatures(a.result.restricted, a.result.features, noiseFeatureIds(a.result.features));
      curated = curatedMesh(cu);
    }
  }
  if (shown.mesh.triangles.empty()) throw InputError(args.analysis.input, "no surface to render");
  const View view = autoView(shown.mesh, shown.attributes);
  const Camera cam = autoCamera(shown.mesh, view, vo);
  Image img = renderMesh(shown.mesh, shown.attributes, cam, ro);
  if (curated) img = sideBySide(img, renderMesh(curated->mesh, curated->attributes, cam, ro));
  writePng(args.output, img.width, img.height, img.rgb);

  const nlohmann::json j = {{"picture", args.output},
                            {"width", img.width},
                            {"height", img.height},
                            {"triangles", shown.mesh.triangles.size()},
                            {"feature", view.feature},
                            {"mouths", view.mouths},
                            {"eye", {cam.eye.x, cam.eye.y, cam.eye.z}},
                            {"target", {cam.target.x, cam.target.y, cam.target.z}}};
  if (args.analysis.common.json) return printJson(j);
  if (args.analysis.common.quiet) return;
  std::FILE* out = humanStream(args.analysis.common);
  std::fprintf(out, "  wrote      %s (%dx%d, %zu triangles%s)\n", args.output.c_str(), img.width, img.height,
               shown.mesh.triangles.size(), curated ? "; left: features, right: curated, fills blue" : "");
  if (view.feature)
    std::fprintf(out, "  view       feature #%d (%s, %d mouths) from (%.1f, %.1f, %.1f)\n", view.feature, featureWord(view),
                 view.mouths, cam.eye.x, cam.eye.y, cam.eye.z);
  else
    std::fprintf(out, "  view       %s from (%.1f, %.1f, %.1f)\n", featureWord(view), cam.eye.x, cam.eye.y, cam.eye.z);
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "render", "Picture (PNG) of the surface with its features in the paper's colors: tunnel wall yellow, mouth red; "
                "pocket wall green, mouth purple; filled patches blue; the rest grey. INPUT may also be a PLY "
                "written by isocurate (features --ply, curate -o)");
  auto args = std::make_shared<RenderArgs>();
  addAnalysisOptions(*cmd, args->analysis);
  cmd->add_option("-o,--output", args->output, "The picture (.png)")->required();
  cmd->add_option("--size", args->size, "Picture size WIDTHxHEIGHT (each panel with --before-after)")->capture_default_str();
  cmd->add_option("--azimuth", args->azimuth, "Turn the automatic view about the up axis (degrees)")->capture_default_str();
  cmd->add_option("--elevation", args->elevation, "Tilt the automatic view upwards (degrees)")->capture_default_str();
  cmd->add_option("--fov", args->fov, "Vertical field of view (degrees)")->check(CLI::Range(1.0, 120.0))->capture_default_str();
  cmd->add_flag("--orthographic", args->orthographic, "Orthographic projection instead of perspective");
  cmd->add_option("--mouth-opacity", args->mouthOpacity, "Opacity of the mouth patches (0 hides them, 1 opaque)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--supersample", args->supersample, "Samples per pixel side (antialiasing)")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  cmd->add_flag("--no-outlines", args->noOutlines, "No dark silhouette lines");
  cmd->add_flag("--before-after", args->beforeAfter, "Features and the curated surface side by side, same view");
  cmd->callback([args] { run(*args); });
}

}  // namespace isocurate::cli
