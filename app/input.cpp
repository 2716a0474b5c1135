#include "input.hpp"

#include <cmath>
#include <sstream>

#include "common/error.hpp"

namespace isocurate::cli {

void addModelOptions(CLI::App& cmd, InputOptions& o) {
  cmd.add_option("--mode", o.mode,
                 "Models: vdw (blobby kernels whose level 1 approximates the van der Waals surface) "
                 "or blurred (Gaussians resembling a map at --resolution)")
      ->check(CLI::IsMember({"vdw", "blurred"}))
      ->capture_default_str();
  cmd.add_option("--spacing", o.density.spacing, "Models: grid spacing (A)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_option("--padding", o.density.padding, "Models: margin around the atom centres (A)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option("--resolution", o.density.resolution, "Models: resolution of the blurred mode (A)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_option("--blobbiness", o.density.blobbiness,
                 "Models: B of the vdw mode (larger: closer to the union of spheres)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_flag("--keep-waters", o.selection.keepWaters, "Models: keep water molecules");
  cmd.add_flag("--keep-hydrogens", o.selection.keepHydrogens, "Models: keep hydrogen atoms");
  cmd.add_flag("--keep-ligands", o.selection.keepLigands,
               "Models: keep non-polymer groups (ligands, ions, glycans)");
  cmd.add_flag("--assembly", o.selection.applyAssembly,
               "Models: build the first biological assembly (BIOMT / pdbx_struct_assembly)");
}

void addInputOptions(CLI::App& cmd, InputOptions& o) {
  cmd.add_option("--iso", o.iso,
                 "Isovalue (default: models 1 for vdw, 0.2 e/A^3 for blurred; maps mean + SIGMA x rms)");
  cmd.add_option("--sigma", o.sigma, "Maps without --iso: isovalue in rms above the mean")
      ->capture_default_str();
  addModelOptions(cmd, o);
}

LoadedInput loadInput(const std::string& path, InputOptions& o, const ProgressFn& progress) {
  if (o.iso && !std::isfinite(*o.iso)) throw InputError("", "--iso must be a finite number");
  LoadedInput in;
  in.path = path;
  if (isModelFile(path)) {
    o.density.mode = o.mode == "blurred" ? DensityMode::Blurred : DensityMode::VanDerWaals;
    o.density.progress = progress;
    in.model = readModel(path, o.selection);
    in.volume = synthesizeDensity(*in.model, o.density);
    in.isovalue = o.iso ? *o.iso : defaultIsovalue(o.density);
    in.isoSource = o.iso ? "user" : "density default";
  } else if (isVolumeFile(path)) {
    in.volume = readVolume(path);
    in.stats = computeStats(in.volume);
    std::ostringstream s;
    s << "mean + " << o.sigma << " x rms";
    in.isovalue = o.iso ? *o.iso : in.stats.mean + o.sigma * in.stats.rms;
    in.isoSource = o.iso ? "user" : s.str();
  } else {
    throw InputError(path, "neither a map (.mrc .map .ccp4 [.gz], .vti) nor an atomic model "
                           "(.pdb .ent .cif .mmcif [.gz])");
  }
  if (in.model) in.stats = computeStats(in.volume);
  if (!(in.isovalue > in.stats.min && in.isovalue <= in.stats.max)) {
    std::ostringstream msg;
    msg << "no surface at isovalue " << in.isovalue << ": the values span [" << in.stats.min << ", "
        << in.stats.max << "]";
    throw InputError(path, msg.str());
  }
  return in;
}

nlohmann::json LoadedInput::describe() const {
  nlohmann::json j = {{"path", path},
                      {"kind", model ? "model" : "map"},
                      {"dims", volume.dims},
                      {"spacing", {volume.spacing().x, volume.spacing().y, volume.spacing().z}},
                      {"isovalue", isovalue},
                      {"isovalue_source", isoSource},
                      {"min", stats.min},
                      {"max", stats.max}};
  if (model) j["atoms"] = model->atoms.size();
  return j;
}

std::string describeInputLine(const LoadedInput& in, const InputOptions& o) {
  std::ostringstream s;
  const Vec3 sp = in.volume.spacing();
  if (in.model) {
    s << "model " << in.model->name << ": " << in.model->atoms.size() << " atoms, "
      << (o.density.mode == DensityMode::Blurred ? "blurred density" : "van der Waals density") << " at "
      << sp.x << " A";
  } else {
    s << "map " << in.path << ": " << in.volume.dims[0] << " x " << in.volume.dims[1] << " x "
      << in.volume.dims[2] << " at " << sp.x << " A";
  }
  s << ", isovalue " << in.isovalue << " (" << in.isoSource << ")";
  return s.str();
}

}  // namespace isocurate::cli
