// isocurate curate: fill the insignificant features (paper §3.4) and write the curated surface
// and map. One command from a PDB file to a curated surface.
#include <algorithm>
#include <memory>

#include "analysis.hpp"
#include "commands.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "output/output.hpp"
#include "viewers.hpp"

namespace isocurate::cli {
namespace {

struct CurateArgs {
  AnalysisOptions analysis;
  std::string mesh, map, report;
  std::vector<int> fill;
  ViewerOptions viewers;
};

void run(CurateArgs& args) {
  if (!args.mesh.empty() && !meshFormatFromPath(args.mesh))
    throw InputError(args.mesh, "unknown mesh format (use .ply, .obj, .off or .stl)");
  checkViewerOptions(args.viewers);
  Analysis a = runAnalysis(args.analysis);
  const FeatureSet& fs = a.result.features;
  std::vector<int> ids = noiseFeatureIds(fs);
  for (int id : args.fill) {
    if (id < 1 || id > int(fs.features.size())) throw InputError("", "--fill " + std::to_string(id) + ": no such feature");
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  }
  const Curation cu = fillFeatures(a.result.restricted, fs, ids);
  const MeshTopology before = analyzeMesh(a.result.restricted.surface), after = analyzeMesh(cu.curated.surface);
  if (!args.mesh.empty()) {
    const ColoredMesh cm = curatedMesh(cu);
    writeMesh(cm.mesh, args.mesh, *meshFormatFromPath(args.mesh), cm.attributes);
  }
  if (!args.map.empty()) {
    // The curated map on the input's own grid (the analysis padded it by one sample), raised
    // above the isovalue the user asked for: a viewer contours at that one, not at the
    // analysis's nudged effectiveIsovalue, which lies below it.
    Volume curated = curateMap(a.input.volume, a.isovalue, cu);
    writeMrc(curated, args.map);
  }
  std::vector<std::string> wrote;
  if (args.viewers.any()) {
    const ViewerScene scene = curationScene(a.result, cu, args.analysis.input, a.input.model.has_value());
    const PolyData pd = args.viewers.vtp.empty() ? PolyData{} : curationPolyData(cu);
    wrote = writeViewerFiles(args.viewers, a, scene, &pd);
  }
  nlohmann::json j = {{"filled", ids},
                      {"filled_cells", cu.filledCells},
                      {"before", {{"components", before.components.size()}, {"genus", before.totalGenus()}}},
                      {"after",
                       {{"components", after.components.size()}, {"genus", after.totalGenus()},
                        {"closed_manifold", after.closedManifold()}, {"area", after.area}, {"volume", after.volume}}},
                      {"mesh", args.mesh},
                      {"map", args.map}};
  if (!args.report.empty()) {
    nlohmann::json full = featureReport(a.result, {}, nullptr);
    full["curation"] = j;
    writeFileAtomically(args.report, [&](std::ostream& o) { o << full.dump(1) << '\n'; }, false);
  }
  std::FILE* out = openSummary(a, args.analysis, j, true);
  if (!out) return;
  int kept = 0;
  for (const Feature& f : fs.features) kept += std::find(ids.begin(), ids.end(), f.id) == ids.end();
  std::fprintf(out, "  curation   filled %zu features (%d cells), kept %d\n", ids.size(), cu.filledCells, kept);
  std::fprintf(out, "             before: %zu components, genus %d; after: %zu components, genus %d, %s\n",
               before.components.size(), before.totalGenus(), after.components.size(), after.totalGenus(),
               after.closedManifold() ? "closed 2-manifold" : "NOT a closed 2-manifold");
  for (const Feature& f : fs.features)
    if (std::find(ids.begin(), ids.end(), f.id) == ids.end())
      std::fprintf(out, "             kept #%d %s, %zu mouths, %.1f A^3%s\n", f.id, featureTypeName(f.type), f.mouths.size(),
                   f.volume, f.bridging() ? " (bridging: filling it would add handles)" : "");
  if (!args.mesh.empty()) std::fprintf(out, "  wrote      %s (filled patches blue)\n", args.mesh.c_str());
  if (!args.map.empty()) std::fprintf(out, "  wrote      %s\n", args.map.c_str());
  for (const std::string& w : wrote) std::fprintf(out, "  wrote      %s\n", w.c_str());
}

}  // namespace

void addCurateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("curate",
                                 "Fill the insignificant features and write the curated surface and map");
  auto args = std::make_shared<CurateArgs>();
  addAnalysisOptions(*cmd, args->analysis);
  cmd->add_option("-o,--output", args->mesh, "Curated surface (.ply/.obj/.off/.stl; PLY carries the blue fills)");
  cmd->add_option("--map", args->map, "Curated map (MRC): samples in filled regions raised just above the isovalue");
  cmd->add_option("--report", args->report, "JSON feature report with the curation");
  cmd->add_option("--fill", args->fill, "Also fill these feature ids")->delimiter(',');
  addViewerOptions(*cmd, args->viewers);
  cmd->callback([args] { run(*args); });
}

}  // namespace isocurate::cli
