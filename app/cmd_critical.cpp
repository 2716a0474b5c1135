// isocurate critical: the restricted Delaunay surface and the critical points of h_P (paper
// §2.3, §3.1–§3.2), for inspection.
#include <memory>

#include "analysis.hpp"
#include "commands.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "output/output.hpp"

namespace isocurate::cli {
namespace {

struct CriticalArgs {
  AnalysisOptions analysis;
  std::string points, markers, ply;
};

void run(CriticalArgs& args) {
  if (!args.ply.empty() && !meshFormatFromPath(args.ply))
    throw InputError(args.ply, "unknown mesh format (use .ply, .obj, .off or .stl)");
  // The stable-manifold patches are read only by the blue-edge count of the points file.
  args.analysis.pipeline.flow.computePatches = !args.points.empty();
  Analysis a = runAnalysis(args.analysis);
  if (!args.points.empty()) {
    const nlohmann::json full = criticalReport(a.result, true);
    writeFileAtomically(args.points, [&](std::ostream& o) { o << full.dump(1) << '\n'; }, false);
  }
  if (!args.markers.empty()) writeCriticalPointsPdb(a.result, args.markers);
  if (!args.ply.empty()) {
    // Σ_P, faces labelled by component.
    MeshAttributes attr;
    attr.faceLabels = triangleComponents(a.result.restricted.surface);
    writeMesh(a.result.restricted.surface, args.ply, *meshFormatFromPath(args.ply), attr);
  }
  const nlohmann::json j = criticalReport(a.result, false);
  std::FILE* out = openSummary(a, args.analysis, j, false);
  if (!out) return;
  const auto& c = j["critical_points"];
  std::fprintf(out, "  minima     %d (the samples)\n", c["minima"].get<int>());
  for (const char* k : {"index1_saddles", "index2_saddles"})
    std::fprintf(out, "  %-10s interior %d, exterior %d, straddling %d\n", k[5] == '1' ? "index-1" : "index-2",
                 c[k]["interior"].get<int>(), c[k]["exterior"].get<int>(), c[k]["straddling"].get<int>());
  std::fprintf(out, "  maxima     interior %d, exterior %d (+ m_inf), %d ending flows cut at the surface\n",
               c["maxima"]["interior"].get<int>(), c["maxima"]["exterior"].get<int>(),
               c["maxima"]["cut_at_surface"].get<int>());
  for (const auto* p : {&args.points, &args.markers, &args.ply})
    if (!p->empty()) std::fprintf(out, "  wrote      %s\n", p->c_str());
}

}  // namespace

void addCriticalCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("critical", "Restricted Delaunay surface and critical points of the distance function");
  auto args = std::make_shared<CriticalArgs>();
  addAnalysisOptions(*cmd, args->analysis);
  cmd->add_option("-o,--points", args->points, "Write every critical point (JSON)");
  cmd->add_option("--markers", args->markers, "Write the critical points as PDB pseudo-atoms (h as B-factor)");
  cmd->add_option("--ply", args->ply, "Write the restricted Delaunay surface (faces labelled by component)");
  cmd->callback([args] { run(*args); });
}

}  // namespace isocurate::cli
