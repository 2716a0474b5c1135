// isocurate report: one self-contained, offline HTML page of a run (issue 6, "Interactive
// report"): the 3D view of the surface and its features, the ranked feature table (the JSON
// feature report's), the topology spectrum of the same volume with the analysed isovalue marked,
// the contour tree simplified by persistence with the chosen component's arc highlighted, and
// the run's parameters. Composition only: the analysis is `features`', the spectrum `spectrum`'s.
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "analysis.hpp"
#include "commands.hpp"
#include "common/error.hpp"
#include "output/output.hpp"
#include "topology/topology.hpp"
#include "topology_cli.hpp"

namespace isocurate::cli {
namespace {

// More arcs than this make an unreadable drawing (and a deep layout recursion in web/src/tree.js).
constexpr int kMaxDrawnArcs = 5000;

struct ReportArgs {
  AnalysisOptions analysis;
  std::string output;
  std::string title;
  int spectrumSamples = 120;
  int treeArcs = 160;
  std::string treePersistence;
};

nlohmann::json parameters(const Analysis& a, const AnalysisOptions& o, const ReportArgs& args, double treePersistence,
                          bool automatic) {
  const Volume& v = a.input.volume;
  const Vec3 sp = v.spacing();
  const NoiseCutoff& c = o.pipeline.features.cutoff;
  nlohmann::json p = {
      {"input", o.input},
      {"kind", a.input.model ? "model" : "map"},
      {"grid", {v.dims[0], v.dims[1], v.dims[2]}},
      {"spacing", {sp.x, sp.y, sp.z}},
      {"isovalue", a.isovalue},
      {"isovalue_source", a.isoSource},
      {"effective_isovalue", a.result.isovalue},
      {"regularized", a.result.regularized},
      {"sampling", samplingSettingsJson(a.result.restricted.report.settings)},
      {"features",
       {{"importance", o.pipeline.features.importance},
        {"min_volume", o.minVolume ? nlohmann::json(*o.minVolume) : nlohmann::json("default (30 x spacing^1.5 A^3)")},
        {"min_mouth_area", c.minMouthArea},
        {"min_opening", c.minOpeningRadius},
        {"keep_top", c.keepTop ? nlohmann::json(*c.keepTop) : nlohmann::json(nullptr)},
        {"keep", c.keep},
        {"noise_expression", c.expression.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.expression)},
        {"noise_min", c.expressionMin}}},
      {"report",
       {{"spectrum_samples", args.spectrumSamples},
        {"tree_max_arcs", args.treeArcs},
        {"tree_min_persistence", treePersistence},
        {"tree_min_persistence_source", automatic ? "automatic (readable tree)" : "given"}}}};
  if (!o.iso && !a.input.defaultIsovalue) p["sigma"] = o.sigma;
  if (a.input.model) p["model"] = modelJson(*a.input.model, o.model, v);
  return p;
}

void run(ReportArgs& args) {
  if (args.spectrumSamples < 2 || args.spectrumSamples > 5000)
    throw InputError("", "--spectrum-samples must be between 2 and 5000");
  if (args.treeArcs < 1 || args.treeArcs > kMaxDrawnArcs)
    throw InputError("", "--tree-arcs must be between 1 and " + std::to_string(kMaxDrawnArcs));
  {
    const std::filesystem::path dir = std::filesystem::absolute(args.output).parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) throw InputError(args.output, "its folder does not exist");
  }
  Analysis a = runAnalysis(args.analysis);
  const ProgressFn progress = terminalProgress(args.analysis.common);
  const Volume& v = a.input.volume;

  // The topology of the same volume the analysis ran on (the map, or the model's density).
  const ContourTree tree = topologyTree(v, progress);
  std::vector<double> iso = spectrumSamples(tree, args.spectrumSamples);
  SpectrumOptions so;
  so.largestComponent = false;
  so.progress = progress;
  const std::vector<SpectrumRow> rows = topologySpectrum(v, tree, iso, so);
  // The isovalue the surface was extracted at (effectiveIsovalue: moved off sample values, the
  // same {f >= iso}), as the feature report states it: the spectrum and the tree mark this one.
  const double analysed = a.result.isovalue;
  SpectrumOptions one;
  std::vector<SpectrumRow> chosenRows;
  const double chosenIso[] = {analysed};
  try {
    chosenRows = topologySpectrum(v, tree, chosenIso, one);
  } catch (const std::invalid_argument&) {  // too many arcs for the largest-contour columns
    chosenRows = topologySpectrum(v, tree, chosenIso, so);
  }
  const SpectrumRow& chosen = chosenRows.front();

  const ValueStats stats = computeStats(v);
  const bool automatic = args.treePersistence.empty();
  const double persistence = automatic ? readablePersistence(tree, v.voxelVolume(), std::size_t(args.treeArcs))
                                       : parseThreshold(args.treePersistence, stats.rms, "--tree-persistence");
  SimplificationOptions simp;
  simp.minPersistence = persistence;
  const SimplifiedTree simplified = simplifyContourTree(tree, v.voxelVolume(), simp);
  if (simplified.arcs.size() > std::size_t(kMaxDrawnArcs))
    throw InputError(args.analysis.input, "--tree-persistence " + args.treePersistence + " leaves " +
                                              std::to_string(simplified.arcs.size()) + " contour tree arcs, more than " +
                                              std::to_string(kMaxDrawnArcs) + " can be drawn: raise it");

  std::vector<MolecularAnnotation> mol;
  if (a.input.model) mol = annotateFeatures(a.result.restricted, a.result.features, *a.input.model);

  HtmlReport r;
  r.title = args.title.empty() ? args.analysis.input : args.title;
  r.features = featureReport(a.result, mol, a.input.model ? &*a.input.model : nullptr);
  r.mesh = displayMeshJson(a.result.restricted, a.result.features);
  r.spectrum = spectrumJson(tree, rows, chosen);
  r.contourTree = contourTreeJson(tree, simplified, v.voxelVolume(), analysed, chosen.largestArc, persistence, automatic);
  r.parameters = parameters(a, args.analysis, args, persistence, automatic);
  writeHtmlReport(args.output, r);

  const nlohmann::json summary{{"output", args.output},
                               {"isovalue", a.result.isovalue},
                               {"features", a.result.features.features.size()},
                               {"triangles", a.result.restricted.surface.triangles.size()},
                               {"spectrum_rows", rows.size()},
                               {"tree_arcs", tree.arcs.size()},
                               {"tree_arcs_drawn", simplified.arcs.size()},
                               {"tree_min_persistence", persistence}};
  std::FILE* out = openSummary(a, args.analysis, summary, true);
  if (!out) return;
  std::fprintf(out, "  features   %zu (see the report's table)\n", a.result.features.features.size());
  // The automatic threshold sits just above a branch's persistence; just above 0 (the flat
  // branches of a model's density) reads better as "> 0" than as a denormal.
  const std::string threshold = persistence < std::numeric_limits<double>::min()
                                    ? (persistence > 0 ? "> 0" : ">= 0")
                                    : fmt::format(">= {:.4g}", persistence);
  std::fprintf(out, "  spectrum   %zu isovalues; contour tree %zu arcs, %zu drawn (persistence %s)\n", rows.size(),
               tree.arcs.size(), simplified.arcs.size(), threshold.c_str());
  std::fprintf(out, "\n  wrote      %s\n", args.output.c_str());
}

}  // namespace

void addReportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("report",
                                 "Write an interactive, self-contained HTML report (works offline): 3D view of the "
                                 "surface and its features, ranked feature table, topology spectrum, contour tree "
                                 "and the run's parameters");
  auto args = std::make_shared<ReportArgs>();
  addAnalysisOptions(*cmd, args->analysis);
  cmd->add_option("-o,--output", args->output, "The HTML file to write")->required();
  cmd->add_option("--title", args->title, "Page title (default: the input's path)");
  cmd->add_option("--spectrum-samples", args->spectrumSamples, "Isovalues of the spectrum plot, evenly spaced")
      ->capture_default_str();
  cmd->add_option("--tree-arcs", args->treeArcs,
                  "Draw the contour tree simplified by the smallest persistence that leaves at most this many arcs")
      ->capture_default_str();
  cmd->add_option("--tree-persistence", args->treePersistence,
                  "Instead, prune the drawn tree's branches of persistence below this (map units, or e.g. 2sigma)");
  cmd->callback([args] { run(*args); });
}

}  // namespace isocurate::cli
