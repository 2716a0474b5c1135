#include "input.hpp"

#include <cstdio>
#include <string>
#include <vector>

#include "common/error.hpp"

namespace isocurate::cli {
namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

DensityOptions ModelOptions::resolved() const {
  DensityOptions d = density;
  d.mode = mode == "blurred" ? DensityMode::Blurred : DensityMode::VanDerWaals;
  return d;
}

void addModelOptions(CLI::App& cmd, ModelOptions& opt) {
  cmd.add_option("--mode", opt.mode,
                 "Density of a model. vdw: blobby kernels whose level 1 approximates the van der "
                 "Waals surface; blurred: Gaussians resembling a map at --resolution")
      ->check(CLI::IsMember({"vdw", "blurred"}))
      ->capture_default_str();
  cmd.add_option("--spacing", opt.density.spacing, "Grid spacing of a model's density (A)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_option("--padding", opt.density.padding, "Margin around the atom centres (A)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option("--resolution", opt.density.resolution, "Resolution of the blurred mode (A)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_option("--blobbiness", opt.density.blobbiness,
                 "B of the vdw mode: larger is closer to the union of spheres, smaller smoother")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_flag("--keep-waters", opt.selection.keepWaters, "Keep water molecules");
  cmd.add_flag("--keep-hydrogens", opt.selection.keepHydrogens, "Keep hydrogen atoms");
  cmd.add_flag("--keep-ligands", opt.selection.keepLigands,
               "Keep non-polymer groups (ligands, ions, glycans)");
  cmd.add_flag("--assembly", opt.selection.applyAssembly,
               "Build the first biological assembly (REMARK 350 BIOMT / pdbx_struct_assembly)");
}

Input loadInput(const std::string& path, const ModelOptions& opt, const ProgressFn& progress) {
  Input in;
  if (isVolumeFile(path)) {
    in.volume = readVolume(path);
    return in;
  }
  if (!isModelFile(path))
    throw InputError(path, "neither a map (.mrc .map .ccp4 [.gz], .vti) nor a model (.pdb .ent "
                           ".cif .mmcif [.gz])");
  DensityOptions d = opt.resolved();
  d.progress = progress;
  in.model = readModel(path, opt.selection);
  in.volume = synthesizeDensity(*in.model, d);
  in.defaultIsovalue = defaultIsovalue(d);
  return in;
}

nlohmann::json modelJson(const Model& m, const ModelOptions& opt, const Volume& v) {
  const DensityOptions d = opt.resolved();
  const bool vdw = d.mode == DensityMode::VanDerWaals;
  nlohmann::json kernel = vdw ? nlohmann::json{{"blobbiness", d.blobbiness}}
                              : nlohmann::json{{"resolution", d.resolution},
                                               {"sigma", 0.225 * d.resolution}};
  return {{"name", m.name},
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
          {"cutoff_level", d.cutoffLevel},
          {"spacing", d.spacing},
          {"padding", d.padding},
          {"dims", v.dims},
          {"origin", {v.origin.x, v.origin.y, v.origin.z}},
          {"default_isovalue", defaultIsovalue(d)}};
}

void printModelSummary(std::FILE* out, const Model& m, const ModelOptions& opt, const Volume& v) {
  const DensityOptions d = opt.resolved();
  const bool vdw = d.mode == DensityMode::VanDerWaals;
  std::string kept = "protein";
  if (opt.selection.keepLigands) kept += " + ligands";
  if (opt.selection.keepWaters) kept += " + waters";
  if (opt.selection.keepHydrogens) kept += " with hydrogens";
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
    std::fprintf(out, "  density   van der Waals (blobby, B = %g)\n", d.blobbiness);
  else
    std::fprintf(out, "  density   blurred to %g A resolution (Gaussian sigma %g A), e/A^3\n",
                 d.resolution, 0.225 * d.resolution);
  std::fprintf(out, "  grid      %d x %d x %d at %g A, origin %g %g %g A, padding %g A\n",
               v.dims[0], v.dims[1], v.dims[2], d.spacing, v.origin.x, v.origin.y, v.origin.z,
               d.padding);
  std::fprintf(out, "  isovalue  %g (default: %s)\n", defaultIsovalue(d),
               vdw ? "each isolated atom's van der Waals sphere"
                   : "half the mean electron density of protein heavy atoms");
}

}  // namespace isocurate::cli
