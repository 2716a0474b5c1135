// isocurate features: tunnels, pockets and voids of a surface, ranked (paper §3.2–§3.4).
#include <memory>

#include "analysis.hpp"
#include "commands.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "output/output.hpp"
#include "viewers.hpp"

namespace isocurate::cli {
namespace {

struct FeaturesArgs {
  AnalysisOptions analysis;
  std::string report, ply;
  bool all = false;
  ViewerOptions viewers;
};

std::vector<MolecularAnnotation> annotate(const Analysis& a) {
  if (!a.input.model) return {};
  return annotateFeatures(a.result.restricted, a.result.features, *a.input.model);
}

void printTable(std::FILE* out, const FeatureSet& fs, const std::vector<MolecularAnnotation>& mol, bool all) {
  int noise = 0;
  for (const Feature& f : fs.features) noise += f.noise;
  std::fprintf(out, "  features   %zu found, %zu significant, %d noise (ranked by %s)\n", fs.features.size(),
               fs.features.size() - noise, noise, fs.importanceName.c_str());
  std::fprintf(out, "\n   id  type     mouths  volume A^3  mouth A^2  opening A  bottleneck A  inscribed A  depth A\n");
  for (std::size_t k = 0; k < fs.features.size(); ++k) {
    const Feature& f = fs.features[k];
    if (f.noise && !all) continue;
    std::fprintf(out, "  %3d  %-7s  %6zu  %10.1f  %9.1f  %9.2f  %12s  %11.2f  %7.1f%s%s\n", f.id, featureTypeName(f.type),
                 f.mouths.size(), f.volume, f.mouthArea, f.openingRadius,
                 f.type == FeatureType::Tunnel ? std::to_string(f.bottleneckRadius).substr(0, 5).c_str() : "-",
                 f.inscribedRadius, f.depth, f.noise ? "  noise" : "", f.bridging() ? "  bridging" : "");
    if (k < mol.size() && !f.noise && !mol[k].residues.empty()) {
      std::string res;
      for (std::size_t r = 0; r < mol[k].residues.size() && r < 12; ++r)
        res += (r ? " " : "") + mol[k].residues[r].resName + mol[k].residues[r].chain + std::to_string(mol[k].residues[r].resSeq);
      if (mol[k].residues.size() > 12) res += " ... (" + std::to_string(mol[k].residues.size()) + " residues)";
      std::fprintf(out, "       lining: %s\n", res.c_str());
      if (f.type == FeatureType::Tunnel)
        std::fprintf(out, "       van der Waals bottleneck (HOLE-style): %.2f A\n", mol[k].vdwBottleneckRadius);
    }
    // A many-mouthed tunnel: name the channel inside it (the widest mouth-to-mouth passage).
    if (!f.noise && f.principal.found() && f.mouths.size() > 2) {
      const PrincipalTunnel& p = f.principal;
      std::fprintf(out,
                   "       principal tunnel: between the mouths of %.1f and %.1f A^2, bottleneck %.2f A, %.1f A^3, "
                   "axis (%.3f, %.3f, %.3f)\n",
                   f.mouths[p.mouths[0]].area, f.mouths[p.mouths[1]].area, p.bottleneckRadius, p.volume, p.axis.x,
                   p.axis.y, p.axis.z);
    }
  }
  for (const ChamberlessTunnel& c : fs.chamberless)
    std::fprintf(out, "  chamber-less tunnel: throat bottleneck %.2f A\n", c.bottleneckRadius);
}

void run(FeaturesArgs& args) {
  if (!args.ply.empty() && !meshFormatFromPath(args.ply))
    throw InputError(args.ply, "unknown mesh format (use .ply, .obj, .off or .stl)");
  checkViewerOptions(args.viewers);
  Analysis a = runAnalysis(args.analysis);
  const std::vector<MolecularAnnotation> mol = annotate(a);
  const nlohmann::json report = featureReport(a.result, mol, a.input.model ? &*a.input.model : nullptr);
  if (!args.report.empty())
    writeFileAtomically(args.report, [&](std::ostream& o) { o << report.dump(1) << '\n'; }, false);
  if (!args.ply.empty()) {
    const ColoredMesh cm = featureMesh(a.result.restricted, a.result.features);
    writeMesh(cm.mesh, args.ply, *meshFormatFromPath(args.ply), cm.attributes);
  }
  std::vector<std::string> wrote;
  if (args.viewers.any()) {
    const ViewerScene scene = featureScene(a.result, args.analysis.input, a.input.model.has_value());
    const PolyData pd = args.viewers.vtp.empty() ? PolyData{} : featurePolyData(a.result.restricted, a.result.features);
    wrote = writeViewerFiles(args.viewers, a, scene, &pd);
  }
  std::FILE* out = openSummary(a, args.analysis, report, true);
  if (!out) return;
  printTable(out, a.result.features, mol, args.all);
  if (!args.report.empty()) std::fprintf(out, "\n  wrote      %s\n", args.report.c_str());
  if (!args.ply.empty()) std::fprintf(out, "  wrote      %s (tunnel wall yellow, mouth red; pocket wall green, mouth purple)\n", args.ply.c_str());
  for (const std::string& w : wrote) std::fprintf(out, "  wrote      %s\n", w.c_str());
}

}  // namespace

void addFeaturesCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("features", "Detect, measure and rank the tunnels, pockets and voids of a surface");
  auto args = std::make_shared<FeaturesArgs>();
  addAnalysisOptions(*cmd, args->analysis);
  cmd->add_option("-o,--report", args->report, "Write the JSON feature report (schema isocurate-features)");
  cmd->add_option("--ply", args->ply, "Write the surface with the features colored (.ply/.obj/.off/.stl)");
  cmd->add_flag("--all", args->all, "List noise features too");
  addViewerOptions(*cmd, args->viewers);
  cmd->callback([args] { run(*args); });
}

}  // namespace isocurate::cli
