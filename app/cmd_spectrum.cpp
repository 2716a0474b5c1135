// isocurate spectrum: the topology spectrum of a map (components, genus, cavities, area and
// volume per isovalue, whole level set and largest contour), from its contour tree and one sweep
// over the tetrahedra. A table on standard output, CSV with -o, the rows as JSON with --json.
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "topology/topology.hpp"
#include "topology_cli.hpp"

namespace isocurate::cli {
namespace {

struct SpectrumArgs {
  std::string input, output;
  int samples = 0;
  bool critical = false;
  std::string minPersistence, minVolume;
  bool noLargest = false;
  ModelOptions model;
  CommonOptions common;
};

const char* kHeader =
    "isovalue,components,solids,genus,voids,area,volume,largest_arc,largest_genus,largest_area,"
    "largest_volume";

void writeCsv(std::ostream& out, const std::vector<SpectrumRow>& rows) {
  out << kHeader << "\n";
  char line[512];
  for (const auto& r : rows) {
    std::snprintf(line, sizeof line, "%.9g,%d,%d,%d,%d,%.9g,%.9g,%d,%d,%.9g,%.9g\n", r.isovalue,
                  r.components, r.solids, r.genus, r.voids, r.area, r.volume, r.largestArc,
                  r.largestGenus, r.largestArea, r.largestVolume);
    out << line;
  }
}

nlohmann::json rowJson(const SpectrumRow& r, bool largest) {
  nlohmann::json j = {{"isovalue", r.isovalue}, {"components", r.components},
                      {"solids", r.solids},     {"genus", r.genus},
                      {"voids", r.voids},       {"area", r.area},
                      {"volume", r.volume}};
  if (largest)
    j["largest"] = {{"arc", r.largestArc},
                    {"genus", r.largestGenus},
                    {"area", r.largestArea},
                    {"volume", r.largestVolume}};
  return j;
}

void run(const SpectrumArgs& a) {
  if (a.samples < 0) throw InputError("", "--samples must be positive");
  if (a.critical && a.samples > 0)
    throw InputError("", "--samples and --critical are alternatives: give one");
  const ProgressFn progress = terminalProgress(a.common);
  const Input in = loadTopologyInput(a.input, a.model, progress);
  const Volume& v = in.volume;
  const ValueStats stats = computeStats(v);
  SimplificationOptions so;
  so.minPersistence = parseThreshold(a.minPersistence, stats.rms, "--min-persistence");
  so.minVolume = parseThreshold(a.minVolume, 0.0, "--min-volume");
  if (!a.critical && (so.minPersistence > 0 || so.minVolume > 0))
    throw InputError("", "--min-persistence and --min-volume choose the critical values of a "
                         "simplified tree: use them with --critical");

  const ContourTree tree = topologyTree(v, progress);
  std::vector<double> iso;
  std::size_t simplifiedArcs = tree.arcs.size();
  if (a.critical) {
    const SimplifiedTree s = simplifyContourTree(tree, v.voxelVolume(), so);
    simplifiedArcs = s.arcs.size();
    iso = criticalIsovalues(tree, &s);
  } else {
    iso = spectrumSamples(tree, a.samples > 0 ? a.samples : 50);
  }
  if (iso.empty()) throw InputError(a.input, "no isovalue to report (the tree has no node in the data range)");
  SpectrumOptions opt;
  opt.largestComponent = !a.noLargest;
  opt.progress = progress;
  std::vector<SpectrumRow> rows;
  try {
    rows = topologySpectrum(v, tree, iso, opt);
  } catch (const std::invalid_argument& e) {
    throw InputError(a.input, std::string(e.what()) + " (or --no-largest)");
  }
  if (!a.output.empty())
    writeFileAtomically(a.output, [&](std::ostream& out) { writeCsv(out, rows); }, false);

  if (a.common.json) {
    nlohmann::json j = {{"input", a.input},
                        {"min", tree.minValue},
                        {"max", tree.maxValue},
                        {"tree_nodes", tree.nodes.size()},
                        {"tree_arcs", tree.arcs.size()},
                        {"simplified_arcs", simplifiedArcs},
                        {"output", a.output.empty() ? nlohmann::json(nullptr) : nlohmann::json(a.output)}};
    nlohmann::json list = nlohmann::json::array();
    for (const auto& r : rows) list.push_back(rowJson(r, opt.largestComponent));
    j["rows"] = std::move(list);
    printJson(j);
    return;
  }
  if (a.common.quiet) return;
  std::FILE* out = humanStream(a.common);
  std::fprintf(out, "%s: values %.5g .. %.5g, contour tree %zu nodes, %zu arcs%s\n",
               a.input.c_str(), tree.minValue, tree.maxValue, tree.nodes.size(), tree.arcs.size(),
               a.critical ? (" (" + std::to_string(simplifiedArcs) + " after simplification)").c_str() : "");
  std::fprintf(out, "%12s %7s %6s %6s %6s %13s %13s %7s %6s %13s %13s\n", "isovalue", "contours",
               "solids", "genus", "voids", "area A^2", "volume A^3", "largest", "genus", "area A^2",
               "volume A^3");
  for (const auto& r : rows)
    std::fprintf(out, "%12.6g %7d %6d %6d %6d %13.6g %13.6g %7d %6d %13.6g %13.6g\n", r.isovalue,
                 r.components, r.solids, r.genus, r.voids, r.area, r.volume, r.largestArc,
                 r.largestGenus, r.largestArea, r.largestVolume);
  if (!a.output.empty()) std::fprintf(out, "written %s\n", a.output.c_str());
}

}  // namespace

void addSpectrumCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "spectrum",
      "Topology spectrum of a map: per isovalue the surface components, solids, genus, cavities, "
      "area and enclosed volume, for the whole level set and its largest contour (from the "
      "contour tree and one sweep, no surface extraction)");
  auto args = std::make_shared<SpectrumArgs>();
  addInputArgument(*cmd, args->input);
  cmd->add_option("-o,--output", args->output, "Write the table as CSV");
  cmd->add_option("--samples", args->samples,
                  "Number of isovalues evenly spaced over the data range (default 50)");
  cmd->add_flag("--critical", args->critical,
                "One row per critical value of the contour tree instead (a row at a critical "
                "value describes {f >= value})");
  cmd->add_option("--min-persistence", args->minPersistence,
                  "With --critical: prune branches of lower persistence first (map units, or "
                  "e.g. 2sigma)");
  cmd->add_option("--min-volume", args->minVolume,
                  "With --critical: then prune branches sweeping less than this volume (A^3)");
  cmd->add_flag("--no-largest", args->noLargest, "Skip the largest-contour columns");
  addModelOptions(*cmd, args->model);
  addCommonOptions(*cmd, args->common);
  cmd->callback([args] { run(*args); });
}

}  // namespace isocurate::cli
