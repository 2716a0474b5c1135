#pragma once
// Stage "density": atomic models (PDB/mmCIF via gemmi) and density maps synthesized from them.
#include <filesystem>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "common/progress.hpp"
#include "volume/volume.hpp"

namespace isocurate {

struct Atom {
  Vec3 position;
  std::string element;   // "C", "N", "FE", ...
  std::string name;      // atom name, e.g. "CA"
  std::string resName;   // residue name
  std::string chain;
  int resSeq = 0;
  char insertionCode = ' ';
  int serial = 0;
  bool hetero = false;
  double radius = 1.7;   // van der Waals radius (Å) of the element
  double electrons = 6;  // atomic number, weight in the blurred mode
};

struct ModelSelection {
  bool keepWaters = false;
  bool keepHydrogens = false;
  bool keepLigands = false;  // non-polymer HETATM groups other than waters
  bool applyAssembly = false;  // expand BIOMT/assembly operators (capsids, oligomers)
};

struct Model {
  std::string name;  // file stem
  std::vector<Atom> atoms;
  // What the reader dropped, for the summary line.
  int droppedWaters = 0, droppedHydrogens = 0, droppedLigands = 0, droppedAltlocs = 0;
};

/// Reads the first model of a PDB or mmCIF file (optionally gzipped), first altloc only.
/// Tolerates old PDB files (IDs in columns 73-80). Throws InputError on failure or no atoms.
Model readModel(const std::filesystem::path& path, const ModelSelection& sel = {});

/// True when the path names a model format readModel understands (.pdb .ent .cif .mmcif, .gz).
bool isModelFile(const std::filesystem::path& path);

enum class DensityMode {
  /// Blinn "blobby" sum exp(-B (|x-c|²/r² - 1)) over atoms with element radius r: at the
  /// default isovalue 1 an isolated atom's level set is exactly its van der Waals sphere.
  VanDerWaals,
  /// Sum of Gaussians weighted by atomic number with σ = 0.225 × resolution (the convention of
  /// ChimeraX molmap), resembling a map at that resolution.
  Blurred,
};

struct DensityOptions {
  DensityMode mode = DensityMode::VanDerWaals;
  double spacing = 1.0;      // grid spacing (Å)
  double padding = 5.0;      // empty margin around the atoms (Å)
  double blobbiness = 2.0;   // B of the VanDerWaals mode (larger: closer to the sphere union)
  double resolution = 4.0;   // Blurred mode (Å)
  double cutoffSigmas = 3.0; // kernel support in units of its width
  ProgressFn progress;
};

/// Documented default isovalue of a density made with `opt`.
double defaultIsovalue(const DensityOptions& opt);

/// Synthesizes the density. Cost ∝ atoms × kernel support (each atom touches only the grid
/// points within its cut-off radius), parallel over atoms with per-thread z-slabs.
Volume synthesizeDensity(const Model& model, const DensityOptions& opt = {});

}  // namespace isocurate
