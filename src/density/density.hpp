#pragma once
// Stage "density": atomic models (PDB/mmCIF via gemmi) and density maps synthesized from them.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "common/progress.hpp"
#include "volume/volume.hpp"

namespace isocurate {

struct Atom {
  Vec3 position;
  std::string element;   // "C", "N", "FE", ... (upper case, as in PDB columns 77-78)
  std::string name;      // atom name, e.g. "CA"
  std::string resName;   // residue name
  std::string chain;
  int resSeq = 0;
  char insertionCode = ' ';
  int serial = 0;
  bool hetero = false;
  double radius = 1.7;   // van der Waals radius (Å) of the element (see elementRadius)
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
  // What the reader dropped, for the summary line. All counts are atoms; the categories are
  // exclusive and decided in this order: non-first altloc conformers, then water residues, then
  // ligand residues, then hydrogens of what is left. droppedWaterMolecules and
  // droppedLigandGroups count the residues behind droppedWaters / droppedLigands.
  int droppedWaters = 0, droppedHydrogens = 0, droppedLigands = 0, droppedAltlocs = 0;
  int droppedWaterMolecules = 0, droppedLigandGroups = 0;
  std::vector<std::string> droppedLigandNames;  // residue names, sorted, unique ("E20", "NAG")
  int otherModels = 0;        // models after the first one (NMR ensembles), ignored
  int assemblyOperators = 0;  // operators applied (0: asymmetric unit as stored)
  int unknownElements = 0;    // atoms whose element could not be told; given carbon's values
  int repairedLines = 0;      // PDB lines whose columns 73-80 held an old ID/sequence field
};

/// Reads the first model of a PDB or mmCIF file (optionally gzipped), first altloc only.
/// Keeps polymer atoms (gemmi's entity heuristics: SEQRES when present, else the residues
/// before TER) unless `sel` asks for more. Tolerates old PDB files whose columns 73-80 hold the
/// entry ID and a line number. Throws InputError naming the file on failure or no atoms.
Model readModel(const std::filesystem::path& path, const ModelSelection& sel = {});

/// True when the path names a model format readModel understands (.pdb .ent .cif .mmcif, .gz).
bool isModelFile(const std::filesystem::path& path);

/// Van der Waals radius (Å) of an element symbol (any case) as readModel assigns it: gemmi's
/// table, i.e. Bondi (1964) where Bondi gives one, Mantina et al. (2009) for the other
/// main-group elements, cctbx values for the rest. Unknown symbols: carbon's 1.70 Å.
double elementRadius(const std::string& element);

enum class DensityMode {
  /// Blinn "blobby" sum exp(-B (|x-c|²/r² - 1)) over atoms with element radius r: at the
  /// default isovalue 1 an isolated atom's level set is exactly its van der Waals sphere.
  VanDerWaals,
  /// Sum of normalized Gaussians Z exp(-|x-c|²/2σ²) / ((2π)^{3/2} σ³), σ = 0.225 × resolution
  /// (the convention of ChimeraX molmap), weighted by atomic number Z: an electron density in
  /// e/Å³ resembling a map at that resolution.
  Blurred,
};

struct DensityOptions {
  DensityMode mode = DensityMode::VanDerWaals;
  double spacing = 1.0;      // grid spacing (Å)
  double padding = 5.0;      // empty margin around the atom centres (Å)
  /// B of the VanDerWaals mode: larger is closer to the union of spheres, smaller is smoother.
  /// The default 2 keeps {f >= 1} within ~0.6 Å of the union everywhere (mean 0.14 Å, about
  /// half the default spacing; +24-26% volume, filling crevices) on 1GRM and 1EVE. B = 1.5
  /// halves the number of tiny tunnels (genus of 1EVE at 1 Å: 198 against 555) but moves the
  /// surface up to 0.8 Å out, B = 1 up to 1.2 Å; B = 4 is within 0.3 Å but twice as tunnelled.
  /// (DESIGN.md §4: a too sharp van der Waals density defeats the Delaunay stage.)
  double blobbiness = 2.0;
  double resolution = 4.0;   // Blurred mode (Å)
  /// Each atom's kernel is cut off at the radius where it falls to cutoffLevel × the default
  /// isovalue; beyond it the atom contributes nothing. (A cut-off in kernel widths would not
  /// do for the blobby kernel, whose peak e^B grows with B.)
  double cutoffLevel = 1e-4;
  /// Refuse grids whose samples need more memory than this (float32), before allocating.
  std::uint64_t maxBytes = std::uint64_t(8) << 30;
  ProgressFn progress;
};

/// Mean electron density of protein counting heavy atoms only (e/Å³): protein mass density
/// 1.35 g/cm³ (0.813 Da/Å³; Fischer et al. 2004, Protein Sci 13:2825) × 0.49 heavy-atom
/// electrons per dalton (the composition of acetylcholinesterase 1EVE with its hydrogens:
/// 28 030 e in 4 254 heavy atoms, 57 011 Da). The Blurred mode's default isovalue is half of it.
inline constexpr double kProteinHeavyElectronDensity = 0.40;

/// Documented default isovalue of a density made with `opt`.
/// VanDerWaals: 1, the level of every isolated atom's van der Waals sphere.
/// Blurred: kProteinHeavyElectronDensity / 2 = 0.2 e/Å³. Blurring a flat protein/solvent
/// interface by any Gaussian leaves it at the level halfway between the two densities, so this
/// level follows the molecular boundary once the blur exceeds the atomic spacing: at 4 Å it
/// encloses 0.97-1.03 × the van der Waals volume of 1GRM, 1EVE and 3PQR, 1.2-1.5 × at 6-10 Å
/// as crevices fill. Below ~3 Å the map resolves atoms and this level cuts inside them (0.47 ×
/// the van der Waals volume at 2 Å, and 1GRM and 3PQR fall apart into two pieces); use the
/// VanDerWaals mode for atomic detail.
double defaultIsovalue(const DensityOptions& opt);

/// The grid synthesizeDensity samples: orthogonal, cubic voxels of opt.spacing, origin at a
/// multiple of the spacing, covering every atom centre with at least opt.padding on each side.
/// The returned volume has no samples allocated (values empty). Throws std::invalid_argument
/// for bad options and for grids over opt.maxBytes.
Volume densityGrid(const Model& model, const DensityOptions& opt);

/// Kernel of one atom in the given mode: value weight × exp(-alpha d²) for d < cutoffRadius.
struct AtomKernel {
  double weight = 0, alpha = 0, cutoffRadius = 0;
};
AtomKernel atomKernel(const Atom& atom, const DensityOptions& opt);

/// Synthesizes the density on densityGrid(model, opt). Cost ∝ atoms × kernel support (each atom
/// touches only the grid points within its cut-off radius). Parallel over z-slabs; every sample
/// is summed over its atoms in model order, so the result is bit-identical for any number of
/// threads.
Volume synthesizeDensity(const Model& model, const DensityOptions& opt = {});

}  // namespace isocurate
