// isocurate density: an atomic model (PDB/mmCIF) to a density map (MRC), readModel +
// synthesizeDensity + writeMrc.
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "cli.hpp"
#include "commands.hpp"
#include "common/error.hpp"
#include "density/density.hpp"
#include "volume/volume.hpp"

namespace isocurate::cli {
namespace {

struct DensityArgs {
  std::string model, output, mode = "vdw";
  ModelSelection selection;
  DensityOptions density;
};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

bool endsWithMapExtension(std::string p) {
  for (char& c : p) c = char(std::tolower(static_cast<unsigned char>(c)));
  return p.ends_with(".mrc") || p.ends_with(".map") || p.ends_with(".ccp4");
}

nlohmann::json summaryJson(const DensityArgs& a, const Model& m, const Volume& v, double iso,
                           const ValueStats& s) {
  const bool vdw = a.density.mode == DensityMode::VanDerWaals;
  nlohmann::json kernel = vdw ? nlohmann::json{{"blobbiness", a.density.blobbiness}}
                              : nlohmann::json{{"resolution", a.density.resolution},
                                               {"sigma", 0.225 * a.density.resolution}};
  return {{"model", a.model},
          {"name", m.name},
          {"atoms", m.atoms.size()},
          {"dropped",
           {{"water_atoms", m.droppedWaters},
            {"water_molecules", m.droppedWaterMolecules},
            {"hydrogens", m.droppedHydrogens},
            {"ligand_atoms", m.droppedLigands},
            {"ligand_groups", m.droppedLigandGroups},
            {"ligand_names", m.droppedLigandNames},
            {"altloc_atoms", m.droppedAltlocs},
            {"other_models", m.otherModels}}},
          {"assembly_operators", m.assemblyOperators},
          {"repaired_lines", m.repairedLines},
          {"unknown_elements", m.unknownElements},
          {"mode", vdw ? "vdw" : "blurred"},
          {"kernel", kernel},
          {"cutoff_level", a.density.cutoffLevel},
          {"spacing", a.density.spacing},
          {"padding", a.density.padding},
          {"dims", v.dims},
          {"origin", {v.origin.x, v.origin.y, v.origin.z}},
          {"default_isovalue", iso},
          {"min", s.min},
          {"max", s.max},
          {"output", a.output}};
}

void printSummary(std::FILE* out, const DensityArgs& a, const Model& m, const Volume& v,
                  double iso, const ValueStats& s) {
  const bool vdw = a.density.mode == DensityMode::VanDerWaals;
  std::string kept = "protein";
  if (a.selection.keepLigands) kept += " + ligands";
  if (a.selection.keepWaters) kept += " + waters";
  if (a.selection.keepHydrogens) kept += " with hydrogens";
  std::fprintf(out, "%s: %zu atoms used (%s)", m.name.c_str(), m.atoms.size(), kept.c_str());
  if (m.assemblyOperators > 0)
    std::fprintf(out, ", biological assembly of %d copies", m.assemblyOperators);
  std::fprintf(out, "\n  dropped   %d water atoms (%d molecules), %d hydrogens, %d ligand atoms",
               m.droppedWaters, m.droppedWaterMolecules, m.droppedHydrogens, m.droppedLigands);
  if (!m.droppedLigandNames.empty())
    std::fprintf(out, " (%d groups: %s)", m.droppedLigandGroups, join(m.droppedLigandNames).c_str());
  std::fprintf(out, ", %d altloc atoms", m.droppedAltlocs);
  if (m.otherModels > 0) std::fprintf(out, ", %d further models", m.otherModels);
  std::fprintf(out, "\n");
  if (m.repairedLines > 0)
    std::fprintf(out, "  note      %d lines hold an old ID/sequence field in columns 73-80; elements "
                      "taken from atom names\n", m.repairedLines);
  if (m.unknownElements > 0)
    std::fprintf(out, "  note      %d atoms of unknown element, treated as carbon\n",
                 m.unknownElements);
  if (vdw)
    std::fprintf(out, "  density   van der Waals (blobby, B = %g)\n", a.density.blobbiness);
  else
    std::fprintf(out, "  density   blurred to %g A resolution (Gaussian sigma %g A), e/A^3\n",
                 a.density.resolution, 0.225 * a.density.resolution);
  std::fprintf(out, "  grid      %d x %d x %d at %g A, origin %g %g %g A, padding %g A\n",
               v.dims[0], v.dims[1], v.dims[2], a.density.spacing, v.origin.x, v.origin.y,
               v.origin.z, a.density.padding);
  std::fprintf(out, "  values    min %.5g  max %.5g\n", s.min, s.max);
  std::fprintf(out, "  isovalue  %g (default: %s)\n", iso,
               vdw ? "each isolated atom's van der Waals sphere"
                   : "half the mean electron density of protein heavy atoms");
  std::fprintf(out, "  wrote     %s\n", a.output.c_str());
}

}  // namespace

void addDensityCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "density", "Synthesize a density map from an atomic model (PDB/mmCIF, optionally .gz)");
  auto a = std::make_shared<DensityArgs>();
  auto common = std::make_shared<CommonOptions>();
  cmd->add_option("model", a->model, "Model file (.pdb .ent .cif .mmcif, optionally .gz)")
      ->required();
  cmd->add_option("-o,--output", a->output, "Output map (.mrc .map .ccp4)")->required();
  cmd->add_option("--mode", a->mode,
                  "vdw: blobby kernels whose level 1 approximates the van der Waals surface; "
                  "blurred: Gaussians resembling a map at --resolution")
      ->check(CLI::IsMember({"vdw", "blurred"}))
      ->capture_default_str();
  cmd->add_option("--spacing", a->density.spacing, "Grid spacing (A)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--padding", a->density.padding, "Margin around the atom centres (A)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--resolution", a->density.resolution, "Resolution of the blurred mode (A)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--blobbiness", a->density.blobbiness,
                  "B of the vdw mode: larger is closer to the union of spheres, smaller smoother")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--keep-waters", a->selection.keepWaters, "Keep water molecules");
  cmd->add_flag("--keep-hydrogens", a->selection.keepHydrogens, "Keep hydrogen atoms");
  cmd->add_flag("--keep-ligands", a->selection.keepLigands,
                "Keep non-polymer groups (ligands, ions, glycans)");
  cmd->add_flag("--assembly", a->selection.applyAssembly,
                "Build the first biological assembly (REMARK 350 BIOMT / pdbx_struct_assembly)");
  addCommonOptions(*cmd, *common);
  cmd->callback([a, common] {
    if (!endsWithMapExtension(a->output))
      throw InputError(a->output, "the output map must be named .mrc, .map or .ccp4");
    a->density.mode = a->mode == "blurred" ? DensityMode::Blurred : DensityMode::VanDerWaals;
    a->density.progress = terminalProgress(*common);
    const Model m = readModel(a->model, a->selection);
    const Volume v = synthesizeDensity(m, a->density);
    const double iso = defaultIsovalue(a->density);
    const ValueStats s = computeStats(v);
    writeMrc(v, a->output);  // atomic: nothing is left behind on failure
    if (common->json) {
      printJson(summaryJson(*a, m, v, iso, s));
      return;
    }
    if (!common->quiet) printSummary(humanStream(*common), *a, m, v, iso, s);
  });
}

}  // namespace isocurate::cli
