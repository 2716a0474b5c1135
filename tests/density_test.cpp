// Tests of stage "density": reading atomic models and synthesizing densities from them.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>
#include <unistd.h>
#include <zlib.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>

#include <gemmi/pdb.hpp>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "common/error.hpp"
#include "density/density.hpp"
#include "density_support.hpp"
#include "isosurface/isosurface.hpp"
#include "volume/volume.hpp"

namespace fs = std::filesystem;
using namespace isocurate;

namespace {

const fs::path kData = ISOCURATE_DATA_DIR;
const fs::path k1GRM = kData / "1GRM_gramicidinA_model1.pdb";
const fs::path k1EVE = kData / "1EVE_TcAChE_donepezil_withH.pdb";
const fs::path k1OEL = kData / "1OEL_GroEL_heptamer.pdb";
const fs::path k1IHM = kData / "1IHM_Norwalk_virus_capsid.pdb";
const fs::path k3PQR = kData / "3PQR_metarhodopsinII.pdb";

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / ("isocurate_density_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void writeText(const fs::path& p, const std::string& s) {
  std::ofstream f(p, std::ios::binary);
  f << s;
}

std::string readText(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void writeGzip(const fs::path& p, const std::string& s) {
  gzFile gz = gzopen(p.string().c_str(), "wb");
  ASSERT_NE(gz, nullptr);
  ASSERT_EQ(gzwrite(gz, s.data(), unsigned(s.size())), int(s.size()));
  gzclose(gz);
}

/// One ATOM/HETATM record of a PDB file, parsed by hand from the fixed columns (independent of
/// gemmi, for counting).
struct PdbLine {
  bool hetatm;
  std::string name, resName, chain, element;
  int resSeq;
  char altloc;
  std::string x, y, z;
};
std::vector<PdbLine> parsePdbAtoms(const fs::path& p) {
  std::vector<PdbLine> out;
  std::istringstream in(readText(p));
  std::string line;
  const auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(' '));
    s.erase(s.find_last_not_of(' ') + 1);
    return s;
  };
  while (std::getline(in, line)) {
    if (line.rfind("ENDMDL", 0) == 0) break;  // first model only
    if (line.rfind("ATOM  ", 0) != 0 && line.rfind("HETATM", 0) != 0) continue;
    line.resize(std::max<std::size_t>(line.size(), 80), ' ');
    out.push_back({line[0] == 'H', trim(line.substr(12, 4)), trim(line.substr(17, 3)),
                   trim(line.substr(21, 1)), trim(line.substr(76, 2)),
                   std::stoi(line.substr(22, 4)), line[16], trim(line.substr(30, 8)),
                   trim(line.substr(38, 8)), trim(line.substr(46, 8))});
  }
  return out;
}

/// An mmCIF rendering of a PDB file's atoms with _entity and label_* fields as the wwPDB writes
/// them: the polymer, one entity per ligand name, water.
std::string mmcifFromPdbLines(const std::vector<PdbLine>& lines) {
  std::map<std::string, int> entityOf;  // "" = polymer
  std::ostringstream atoms;
  std::map<std::pair<std::string, int>, std::string> asymOf;
  int serial = 0;
  for (const PdbLine& l : lines) {
    const bool water = l.resName == "HOH";
    const std::string key = !l.hetatm ? "" : water ? "HOH" : l.resName;
    const int entity = entityOf.emplace(key, int(entityOf.size()) + 1).first->second;
    std::string asym = "A";
    if (l.hetatm) {
      if (water) asym = "W";
      else asym = asymOf.emplace(std::make_pair(l.chain, l.resSeq), "L" + std::to_string(asymOf.size() + 1)).first->second;
    }
    atoms << (l.hetatm ? "HETATM " : "ATOM ") << ++serial << " " << (l.element.empty() ? "C" : l.element)
          << " " << l.name << " " << (l.altloc == ' ' ? std::string(".") : std::string(1, l.altloc))
          << " " << l.resName << " " << asym << " " << entity << " "
          << (l.hetatm ? std::string(".") : std::to_string(l.resSeq)) << " " << l.x << " " << l.y
          << " " << l.z << " 1.0 20.0 " << l.resSeq << " " << l.chain << " 1\n";
  }
  std::ostringstream out;
  out << "data_test\nloop_\n_entity.id\n_entity.type\n";
  for (const auto& [key, id] : entityOf)
    out << id << " " << (key.empty() ? "polymer" : key == "HOH" ? "water" : "non-polymer") << "\n";
  out << "loop_\n_atom_site.group_PDB\n_atom_site.id\n_atom_site.type_symbol\n"
         "_atom_site.label_atom_id\n_atom_site.label_alt_id\n_atom_site.label_comp_id\n"
         "_atom_site.label_asym_id\n_atom_site.label_entity_id\n_atom_site.label_seq_id\n"
         "_atom_site.Cartn_x\n_atom_site.Cartn_y\n_atom_site.Cartn_z\n_atom_site.occupancy\n"
         "_atom_site.B_iso_or_equiv\n_atom_site.auth_seq_id\n_atom_site.auth_asym_id\n"
         "_atom_site.pdbx_PDB_model_num\n"
      << atoms.str();
  return out.str();
}

void expectInputError(const fs::path& p, const std::string& fragment,
                      const ModelSelection& sel = {}) {
  try {
    readModel(p, sel);
    ADD_FAILURE() << "no error for " << p;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), p.string());
    EXPECT_NE(what.find(p.string()), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
  }
}

Model singleAtom(const std::string& element, Vec3 at) {
  Model m;
  m.name = "one";
  Atom a;
  a.position = at;
  a.element = element;
  a.radius = elementRadius(element);
  a.electrons = element == "C" ? 6 : element == "O" ? 8 : element == "N" ? 7 : 16;
  m.atoms.push_back(a);
  return m;
}

/// Kernel of one atom straight from the definitions in density.hpp (not from atomKernel).
double kernelByDefinition(const Atom& a, const DensityOptions& o, double d2) {
  if (o.mode == DensityMode::VanDerWaals)
    return std::exp(-o.blobbiness * (d2 / (a.radius * a.radius) - 1));
  const double sigma = 0.225 * o.resolution;
  return a.electrons * std::exp(-d2 / (2 * sigma * sigma)) /
         (std::pow(2 * std::numbers::pi, 1.5) * sigma * sigma * sigma);
}
/// Squared cut-off radius from its definition: kernel(R) = cutoffLevel × default isovalue.
double cutoffSquaredByDefinition(const Atom& a, const DensityOptions& o) {
  const double level = o.cutoffLevel * defaultIsovalue(o);
  if (o.mode == DensityMode::VanDerWaals)
    return a.radius * a.radius * (1 - std::log(level) / o.blobbiness);
  const double sigma = 0.225 * o.resolution;
  const double peak = kernelByDefinition(a, o, 0.0);
  return 2 * sigma * sigma * std::log(peak / level);
}

std::vector<Vec3> fibonacciDirections(int n) {
  std::vector<Vec3> d;
  const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1 - 2 * (i + 0.5) / n, r = std::sqrt(1 - z * z);
    d.push_back({r * std::cos(golden * i), r * std::sin(golden * i), z});
  }
  return d;
}

/// Radius along `dir` from `c` where the PL interpolant crosses iso (bisection; f decreasing).
double crossingRadius(const Interpolant& f, Vec3 c, Vec3 dir, double iso, double lo, double hi) {
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(c + dir * mid) >= iso ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Reading models

TEST(ReadModel, GemmiAloneRefusesTheOld1GRMFile) {
  // Documents why readModel repairs columns 73-80: gemmi reads "1GRM 125" there as element " 1"
  // and charge "25", and read_charge() throws on the digit pair.
  try {
    gemmi::read_pdb_file(k1GRM.string());
    FAIL() << "gemmi accepted 1GRM as is; the repair may no longer be needed";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("Wrong format for charge"), std::string::npos)
        << e.what();
  }
}

TEST(ReadModel, Gramicidin1GRMHas272HeavyAtomsWithEthanolamineCaps) {
  const Model m = readModel(k1GRM);
  const auto lines = parsePdbAtoms(k1GRM);
  EXPECT_EQ(lines.size(), 272u);
  ASSERT_EQ(m.atoms.size(), 272u);
  EXPECT_EQ(m.repairedLines, 272);  // every ATOM/HETATM line carries "1GRM nnn"
  EXPECT_EQ(m.droppedLigands, 0);   // ETA is before TER and in SEQRES: part of the polymer
  int eta = 0;
  std::map<std::string, int> elements, expected;
  for (const Atom& a : m.atoms) {
    eta += a.resName == "ETA";
    ++elements[a.element];
  }
  // Old files have no element column: the element is the atom name's first letter here.
  for (const PdbLine& l : lines) ++expected[l.name.substr(0, 1)];
  EXPECT_EQ(eta, 8);
  EXPECT_EQ(elements, expected);
  EXPECT_EQ(elements["C"], 198);
  for (const Atom& a : m.atoms) {
    EXPECT_DOUBLE_EQ(a.radius, elementRadius(a.element));
    EXPECT_TRUE(a.chain == "A" || a.chain == "B");
  }
  // Bondi radii and atomic numbers.
  EXPECT_DOUBLE_EQ(elementRadius("C"), double(1.70f));
  EXPECT_DOUBLE_EQ(elementRadius("N"), double(1.55f));
  EXPECT_DOUBLE_EQ(elementRadius("O"), double(1.52f));
  EXPECT_DOUBLE_EQ(elementRadius("S"), double(1.80f));
  EXPECT_DOUBLE_EQ(elementRadius("h"), double(1.20f));
  EXPECT_DOUBLE_EQ(elementRadius("Xx"), 1.70);
  EXPECT_EQ(m.atoms.front().electrons, 6);  // C of the formyl group
}

TEST(ReadModel, Acetylcholinesterase1EVEDropsWatersHydrogensAndLigands) {
  const auto lines = parsePdbAtoms(k1EVE);
  // Independent counts from the fixed columns.
  int polymerHeavy = 0, polymerH = 0, waterAtoms = 0, waterO = 0, ligandHeavy = 0,
      ligandAtoms = 0, e20 = 0;
  std::set<std::pair<std::string, int>> waters, ligands;
  for (const PdbLine& l : lines) {
    const bool h = l.element == "H";
    if (l.resName == "HOH") {
      ++waterAtoms;
      waterO += !h;
      waters.insert({l.chain, l.resSeq});
    } else if (l.hetatm) {
      ++ligandAtoms;
      ligandHeavy += !h;
      e20 += l.resName == "E20";
      ligands.insert({l.chain, l.resSeq});
    } else {
      (h ? polymerH : polymerHeavy) += 1;
    }
  }
  ASSERT_EQ(lines.size(), 6464u);

  const Model m = readModel(k1EVE);
  EXPECT_EQ(int(m.atoms.size()), polymerHeavy);
  EXPECT_EQ(m.atoms.size(), 4254u);
  EXPECT_EQ(m.droppedWaters, waterAtoms);  // atoms, hydrogens of the waters included
  EXPECT_EQ(m.droppedWaters, 1188);
  EXPECT_EQ(m.droppedWaterMolecules, int(waters.size()));
  EXPECT_EQ(m.droppedWaterMolecules, 396);
  EXPECT_EQ(m.droppedHydrogens, polymerH);  // of the kept (polymer) residues
  EXPECT_EQ(m.droppedHydrogens, 905);
  EXPECT_EQ(m.droppedLigands, ligandAtoms);
  EXPECT_EQ(m.droppedLigandGroups, int(ligands.size()));
  EXPECT_EQ(m.droppedLigandGroups, 6);  // E20 and five NAG
  EXPECT_EQ(m.droppedLigandNames, (std::vector<std::string>{"E20", "NAG"}));
  EXPECT_EQ(m.droppedAltlocs, 0);  // occupancies of 0.5 but no altloc letters in this file
  for (const Atom& a : m.atoms) {
    EXPECT_NE(a.element, "H");
    EXPECT_FALSE(a.hetero);
  }

  ModelSelection sel;
  sel.keepLigands = true;
  const Model withLigands = readModel(k1EVE, sel);
  EXPECT_EQ(int(withLigands.atoms.size()), polymerHeavy + ligandHeavy);
  int keptE20 = 0;
  for (const Atom& a : withLigands.atoms) keptE20 += a.resName == "E20";
  EXPECT_EQ(keptE20, e20);
  EXPECT_EQ(keptE20, 28);

  sel = {};
  sel.keepWaters = true;
  EXPECT_EQ(int(readModel(k1EVE, sel).atoms.size()), polymerHeavy + waterO);
  sel = {};
  sel.keepHydrogens = true;
  EXPECT_EQ(int(readModel(k1EVE, sel).atoms.size()), polymerHeavy + polymerH);
  sel.keepWaters = sel.keepLigands = true;
  const Model all = readModel(k1EVE, sel);
  EXPECT_EQ(all.atoms.size(), lines.size());
  EXPECT_EQ(all.droppedWaters + all.droppedHydrogens + all.droppedLigands, 0);
}

TEST(ReadModel, FirstModelOnlyAndColumnRepairOnlyWhereNeeded) {
  const fs::path dir = tempDir();
  // Two NMR models; the second is shifted by 100 Å.
  const std::string model1 =
      "ATOM      1  N   ALA A   1       1.000   2.000   3.000  1.00 10.00           N\n"
      "ATOM      2  CA  ALA A   1       2.400   2.000   3.000  1.00 10.00           C\n";
  const std::string model2 =
      "ATOM      1  N   ALA A   1     101.000   2.000   3.000  1.00 10.00           N\n"
      "ATOM      2  CA  ALA A   1     102.400   2.000   3.000  1.00 10.00           C\n";
  writeText(dir / "nmr.pdb", "MODEL        1\n" + model1 + "ENDMDL\nMODEL        2\n" + model2 +
                                 "ENDMDL\nEND\n");
  const Model nmr = readModel(dir / "nmr.pdb");
  ASSERT_EQ(nmr.atoms.size(), 2u);
  EXPECT_EQ(nmr.otherModels, 1);
  EXPECT_EQ(nmr.atoms[1].position, (Vec3{2.4, 2.0, 3.0}));
  EXPECT_EQ(nmr.repairedLines, 0);
  // Old-style columns 73-80 (ID + line number): cut off, element from the name (here "SE",
  // left-justified, is selenium). A real element with a garbled charge keeps its element.
  writeText(dir / "old.pdb",
            "ATOM      1  N   MSE A   1       1.000   2.000   3.000  1.00 10.00      1ABC 123\n"
            "ATOM      2 SE   MSE A   1       2.400   2.000   3.000  1.00 10.00      1ABC 124\n"
            "ATOM      3  CA  MSE A   1       3.000   2.000   3.000  1.00 10.00       C  9x\n"
            "ATOM      4  CB  MSE A   1       3.000   3.000   3.000  1.00 10.00           C1-\n");
  const Model old = readModel(dir / "old.pdb");
  ASSERT_EQ(old.atoms.size(), 4u);
  EXPECT_EQ(old.repairedLines, 3);
  EXPECT_EQ(old.atoms[0].element, "N");
  EXPECT_EQ(old.atoms[1].element, "SE");
  EXPECT_DOUBLE_EQ(old.atoms[1].radius, double(1.90f));
  EXPECT_EQ(old.atoms[1].electrons, 34);
  EXPECT_EQ(old.atoms[2].element, "C");
  EXPECT_EQ(old.atoms[3].element, "C");
  EXPECT_EQ(readModel(k1EVE).repairedLines, 0);  // modern files are left alone
  fs::remove_all(dir);
}

TEST(ReadModel, FirstAltlocOnly) {
  const auto lines = parsePdbAtoms(k3PQR);
  int altB = 0;
  for (const PdbLine& l : lines) altB += l.altloc == 'B';
  ASSERT_GT(altB, 0);
  ModelSelection all;
  all.keepWaters = all.keepLigands = all.keepHydrogens = true;
  const Model m = readModel(k3PQR, all);
  EXPECT_EQ(m.droppedAltlocs, altB);
  EXPECT_EQ(m.atoms.size() + altB, lines.size());
  std::set<std::tuple<std::string, int, char, std::string>> ids;
  for (const Atom& a : m.atoms)
    EXPECT_TRUE(ids.insert({a.chain, a.resSeq, a.insertionCode, a.name}).second)
        << "atom kept twice: " << a.chain << a.resSeq << " " << a.name;
}

TEST(ReadModel, GzipAndMmcifGiveTheSameAtoms) {
  const fs::path dir = tempDir();
  const Model ref = readModel(k1EVE);

  const fs::path gz = dir / "1eve.pdb.gz";
  writeGzip(gz, readText(k1EVE));
  const Model fromGz = readModel(gz);
  ASSERT_EQ(fromGz.atoms.size(), ref.atoms.size());
  EXPECT_EQ(fromGz.name, "1eve");
  for (std::size_t i = 0; i < ref.atoms.size(); ++i)
    ASSERT_EQ(fromGz.atoms[i].position, ref.atoms[i].position);

  // The same atoms as mmCIF (with _entity, as the wwPDB writes it).
  const std::string cif = mmcifFromPdbLines(parsePdbAtoms(k1EVE));
  const fs::path cifPath = dir / "1eve.cif";
  writeText(cifPath, cif);
  const Model fromCif = readModel(cifPath);
  ASSERT_EQ(fromCif.atoms.size(), ref.atoms.size());
  EXPECT_EQ(fromCif.droppedWaters, ref.droppedWaters);
  EXPECT_EQ(fromCif.droppedLigands, ref.droppedLigands);
  EXPECT_EQ(fromCif.droppedHydrogens, ref.droppedHydrogens);
  for (std::size_t i = 0; i < ref.atoms.size(); ++i) {
    ASSERT_NEAR(distance(fromCif.atoms[i].position, ref.atoms[i].position), 0, 1e-9);
    ASSERT_EQ(fromCif.atoms[i].element, ref.atoms[i].element);
  }
  const fs::path cifGz = dir / "1eve.cif.gz";
  writeGzip(cifGz, cif);
  EXPECT_EQ(readModel(cifGz).atoms.size(), ref.atoms.size());
  // Unknown extension: told from the content.
  const fs::path noExt = dir / "model.txt";
  writeText(noExt, cif);
  EXPECT_EQ(readModel(noExt).atoms.size(), ref.atoms.size());
  fs::remove_all(dir);
}

TEST(ReadModel, AssemblyOperatorsAreApplied) {
  ModelSelection sel;
  const Model ring = readModel(k1OEL, sel);
  sel.applyAssembly = true;
  const Model both = readModel(k1OEL, sel);
  EXPECT_EQ(both.assemblyOperators, 2);
  ASSERT_EQ(both.atoms.size(), 2 * ring.atoms.size());
  // The second ring is a rigid copy of the first: distances within it are preserved and it
  // lies elsewhere.
  const std::size_t n = ring.atoms.size();
  for (std::size_t i = 0; i < n; i += 997) {
    const std::size_t j = (i * 7 + 13) % n;
    EXPECT_NEAR(distance(both.atoms[n + i].position, both.atoms[n + j].position),
                distance(ring.atoms[i].position, ring.atoms[j].position), 1e-3);
  }
  EXPECT_GT(distance(both.atoms[n].position, ring.atoms[0].position), 10.0);

  const Model capsid = readModel(k1IHM, sel);
  const std::size_t asu = readModel(k1IHM).atoms.size();
  EXPECT_EQ(capsid.assemblyOperators, 60);
  ASSERT_EQ(capsid.atoms.size(), 60 * asu);
  // Icosahedral operators are rotations about the particle centre (BIOMT translations are 0):
  // every copy of an atom is at the same distance from the origin, and the copies are distinct.
  std::set<std::tuple<long, long, long>> copies;
  for (int c = 0; c < 60; ++c) {
    const Vec3 p = capsid.atoms[c * asu].position;
    EXPECT_NEAR(norm(p), norm(capsid.atoms[0].position), 1e-2);
    copies.insert({std::lround(p.x), std::lround(p.y), std::lround(p.z)});
  }
  EXPECT_EQ(copies.size(), 60u);

  expectInputError(k1EVE, "no biological assembly", sel);
}

TEST(ReadModel, BadFilesGiveOneLineErrorsNamingTheFile) {
  const fs::path dir = tempDir();
  expectInputError(dir / "missing.pdb", "no such file");
  writeText(dir / "empty.pdb", "");
  expectInputError(dir / "empty.pdb", "empty file");
  writeText(dir / "blank.cif", "  \n\n");
  expectInputError(dir / "blank.cif", "blank");
  writeText(dir / "prose.pdb", "This is a letter, not a model.\nRegards\n");
  expectInputError(dir / "prose.pdb", "not a PDB model");
  writeText(dir / "prose.cif", "data_x\n_cell.length_a 10\n");
  expectInputError(dir / "prose.cif", "not an mmCIF model");
  std::string binary(4096, '\0');
  for (std::size_t i = 0; i < binary.size(); ++i) binary[i] = char((i * 131) % 256);
  writeText(dir / "map.pdb", binary);
  expectInputError(dir / "map.pdb", "binary");
  writeText(dir / "short.pdb", "ATOM      1  N   ALA A   1       1.000   1.000\n");
  expectInputError(dir / "short.pdb", "too short");
  writeText(dir / "nan.pdb",
            "ATOM      1  N   ALA A   1         nan   1.000   2.000  1.00 10.00           N\n");
  expectInputError(dir / "nan.pdb", "non-finite");
  // Only waters: nothing left by default, and the message says what was dropped.
  std::string waters;
  for (const std::string& l : {"HETATM    1  O   HOH A 101       1.000   2.000   3.000  1.00 10.00           O",
                               "HETATM    2  O   HOH A 102       4.000   2.000   3.000  1.00 10.00           O"})
    waters += l + "\n";
  writeText(dir / "waters.pdb", waters);
  expectInputError(dir / "waters.pdb", "no atoms left after dropping 2 water");
  ModelSelection keep;
  keep.keepWaters = true;
  EXPECT_EQ(readModel(dir / "waters.pdb", keep).atoms.size(), 2u);
  // A gzip file cut in half.
  std::string gz;
  writeGzip(dir / "full.pdb.gz", readText(k1GRM));
  gz = readText(dir / "full.pdb.gz");
  writeText(dir / "cut.pdb.gz", gz.substr(0, gz.size() / 2));
  expectInputError(dir / "cut.pdb.gz", "gzip");
  fs::remove_all(dir);

  EXPECT_TRUE(isModelFile("a/b/1abc.pdb"));
  EXPECT_TRUE(isModelFile("1ABC.CIF.GZ"));
  EXPECT_TRUE(isModelFile("x.ent.gz"));
  EXPECT_TRUE(isModelFile("x.mmcif"));
  EXPECT_FALSE(isModelFile("map.mrc"));
  EXPECT_FALSE(isModelFile("map.ccp4.gz"));
}

// ---------------------------------------------------------------------------------------------
// Synthesizing densities

TEST(Density, GridIsOrthogonalCoversThePaddingAndSitsOnTheSpacingLattice) {
  const Model m = readModel(k1GRM);
  Box3 box;
  for (const Atom& a : m.atoms) box.add(a.position);
  for (double s : {1.0, 0.7, 0.5}) {
    DensityOptions o;
    o.spacing = s;
    o.padding = 4.0;
    const Volume v = densityGrid(m, o);
    EXPECT_TRUE(v.values.empty());
    EXPECT_EQ(v.axes, Mat3::diagonal({s, s, s}));
    for (int a = 0; a < 3; ++a) {
      const double q = v.origin[a] / s;
      EXPECT_NEAR(q, std::round(q), 1e-9);
      EXPECT_LE(v.origin[a], box.lo[a] - o.padding + 1e-9);
      EXPECT_GT(v.origin[a], box.lo[a] - o.padding - s);
      const double last = v.origin[a] + (v.dims[a] - 1) * s;
      EXPECT_GE(last, box.hi[a] + o.padding - 1e-9);
      EXPECT_LT(last - s, box.hi[a] + o.padding);
    }
  }
  DensityOptions bad;
  bad.spacing = 0;
  EXPECT_THROW(densityGrid(m, bad), std::invalid_argument);
  bad.spacing = std::nan("");
  EXPECT_THROW(densityGrid(m, bad), std::invalid_argument);
  DensityOptions huge;
  huge.spacing = 0.001;  // 3e13 samples
  try {
    synthesizeDensity(m, huge);
    ADD_FAILURE() << "no error for a grid over the memory limit";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("coarser spacing"), std::string::npos) << e.what();
  }
  EXPECT_THROW(synthesizeDensity(Model{}, DensityOptions{}), std::invalid_argument);
}

TEST(Density, IsolatedAtomLevelSetIsItsVanDerWaalsSphere) {
  for (const std::string el : {"C", "O", "S"}) {
    const Vec3 c{0.31, -0.17, 0.43};  // off the lattice
    const Model m = singleAtom(el, c);
    const double r = m.atoms[0].radius;
    DensityOptions o;
    o.spacing = 0.1;
    o.padding = 3.0;
    const Volume v = synthesizeDensity(m, o);
    // Samples equal the kernel's definition inside the cut-off and 0 beyond.
    const double R2 = cutoffSquaredByDefinition(m.atoms[0], o);
    double worst = 0;
    for (int k = 0; k < v.dims[2]; ++k)
      for (int j = 0; j < v.dims[1]; ++j)
        for (int i = 0; i < v.dims[0]; ++i) {
          const double d2 = squaredNorm(v.position(i, j, k) - c);
          const double expected = d2 <= R2 ? kernelByDefinition(m.atoms[0], o, d2) : 0.0;
          worst = std::max(worst, std::abs(v.at(i, j, k) - expected) / std::max(1.0, expected));
        }
    EXPECT_LT(worst, 1e-6) << el;

    // The PL level set at 1 crosses every ray at r within the interpolation error bound:
    // |f - PL f| <= M R_c² / 2 on a tetrahedron with circumradius R_c = (√3/2) h (Waldron 1998),
    // M the largest Hessian eigenvalue magnitude, and a value error δ moves the crossing by
    // δ / |f'|. For f = e^B exp(-α d²): radial f'' = f (4α²d² - 2α), tangential -2α f.
    const double B = o.blobbiness, alpha = B / (r * r), h = o.spacing;
    double M = 0, minSlope = 1e9;
    for (double d = r - 0.05; d <= r + 0.05; d += 0.001) {
      const double f = std::exp(-B * (d * d / (r * r) - 1));
      M = std::max({M, std::abs(f * (4 * alpha * alpha * d * d - 2 * alpha)), 2 * alpha * f});
      minSlope = std::min(minSlope, 2 * alpha * d * f);
    }
    const double tolerance = M * (0.75 * h * h) / 2 / minSlope;
    ASSERT_LT(tolerance, 0.05);
    const Interpolant f(v);
    double maxErr = 0;
    for (const Vec3& dir : fibonacciDirections(200))
      maxErr = std::max(maxErr, std::abs(crossingRadius(f, c, dir, 1.0, 0.2, 2.9) - r));
    EXPECT_LE(maxErr, tolerance) << el;
    RecordProperty("max_radius_error_" + el, std::to_string(maxErr));
  }
}

TEST(Density, IsolatedCarbonBlurredLevelSetRadiusIsAnalytic) {
  const Vec3 c{-0.23, 0.41, 0.07};
  const Model m = singleAtom("C", c);
  DensityOptions o;
  o.mode = DensityMode::Blurred;
  o.spacing = 0.1;
  o.padding = 4.0;
  const Volume v = synthesizeDensity(m, o);
  const double sigma = 0.225 * o.resolution, iso = defaultIsovalue(o);
  EXPECT_DOUBLE_EQ(iso, 0.2);
  const double peak = 6 / (std::pow(2 * std::numbers::pi, 1.5) * std::pow(sigma, 3));
  const double r = std::sqrt(2 * sigma * sigma * std::log(peak / iso));
  // Integral of the kernel = Z: the map is an electron density.
  double total = 0;
  for (float x : v.values) total += x;
  EXPECT_NEAR(total * v.voxelVolume(), 6.0, 6.0 * 2e-3);
  const double alpha = 1 / (2 * sigma * sigma), h = o.spacing;
  double M = 0, minSlope = 1e9;
  for (double d = r - 0.05; d <= r + 0.05; d += 0.001) {
    const double fv = peak * std::exp(-alpha * d * d);
    M = std::max({M, std::abs(fv * (4 * alpha * alpha * d * d - 2 * alpha)), 2 * alpha * fv});
    minSlope = std::min(minSlope, 2 * alpha * d * fv);
  }
  const double tolerance = M * (0.75 * h * h) / 2 / minSlope;
  const Interpolant f(v);
  double maxErr = 0;
  for (const Vec3& dir : fibonacciDirections(200))
    maxErr = std::max(maxErr, std::abs(crossingRadius(f, c, dir, iso, 0.1, 3.5) - r));
  EXPECT_LE(maxErr, tolerance);
}

TEST(Density, SuperpositionWithCutoffMatchesBruteForceSumOverAllAtoms) {
  const Model m = readModel(k1GRM);
  for (const DensityMode mode : {DensityMode::VanDerWaals, DensityMode::Blurred}) {
    DensityOptions o;
    o.mode = mode;
    o.spacing = 0.7;
    const Volume v = synthesizeDensity(m, o);
    const double iso = defaultIsovalue(o);
    // Brute force: every atom at every grid point, in double.
    std::vector<double> R2;
    for (const Atom& a : m.atoms) R2.push_back(cutoffSquaredByDefinition(a, o));
    double maxCut = 0, maxFull = 0, peak = 0;
    for (int k = 0; k < v.dims[2]; ++k)
      for (int j = 0; j < v.dims[1]; ++j)
        for (int i = 0; i < v.dims[0]; ++i) {
          const Vec3 x = v.position(i, j, k);
          double cut = 0, full = 0;
          for (std::size_t q = 0; q < m.atoms.size(); ++q) {
            const double d2 = squaredNorm(x - m.atoms[q].position);
            const double kv = kernelByDefinition(m.atoms[q], o, d2);
            full += kv;
            if (d2 <= R2[q]) cut += kv;
          }
          peak = std::max(peak, full);
          maxCut = std::max(maxCut, std::abs(v.at(i, j, k) - cut));
          maxFull = std::max(maxFull, std::abs(v.at(i, j, k) - full));
        }
    // Same cut-off: only float rounding (relative 2^-24 per addition) separates the two.
    EXPECT_LT(maxCut, 1e-5 * peak);
    // No cut-off: each omitted atom contributes < ε iso (ε = cutoffLevel), and the terms decay
    // as exp(-α(d² - R²)) beyond R: summed over a shell of atom density ρ that is about
    // ρ 2πR/α · ε iso, 2-4 ε iso for protein packing (ρ ≈ 0.05-0.1 Å⁻³, R ≈ 4 Å, α ≈ 0.65).
    // Measured 7 ε iso on 1GRM; allowed 20 ε iso.
    EXPECT_LT(maxFull, 20 * o.cutoffLevel * iso);
    EXPECT_GT(maxFull, 0.0);  // the cut-off does cut something
    RecordProperty(mode == DensityMode::VanDerWaals ? "vdw_cutoff_error_over_iso"
                                                    : "blurred_cutoff_error_over_iso",
                   std::to_string(maxFull / iso));
  }
}

TEST(Density, VanDerWaalsModeContainsTheSphereUnionAndStaysWithinHalfAVoxelOfIt) {
  // The default B was chosen from this measurement (bench/density_bench prints the sweep):
  // at B = 2 the excess over the union of van der Waals balls reaches 0.56 Å (1GRM) and 0.65 Å
  // (1EVE) from it, about half the default spacing, mean 0.14 Å, +24-26% volume filling the
  // crevices; B = 1.5 is smoother but reaches 0.8 Å, B = 1 1.2 Å. Monte-Carlo, 200 000
  // samples, fixed seed (the sampled maximum is a lower bound of the true one).
  for (const fs::path& file : {k1GRM, k1EVE}) {
    const Model m = readModel(file);
    const DensityOptions o;
    const auto c = testsupport::compareBlobbyWithUnion(m.atoms, o.blobbiness, 200000);
    EXPECT_EQ(c.unionOutsideBlob, 0.0);  // exp(-B(d²/r²-1)) >= 1 inside every ball
    EXPECT_GT(c.blobVolume, 1.15 * c.unionVolume);
    EXPECT_LT(c.blobVolume, 1.35 * c.unionVolume);
    EXPECT_LT(c.maxExcessDistance, 0.75);
    EXPECT_LT(c.meanExcessDistance, 0.2);
    // A sharper kernel is closer: the same measurement at B = 4.
    const auto sharp = testsupport::compareBlobbyWithUnion(m.atoms, 4.0, 200000);
    EXPECT_LT(sharp.symmetricDifference, 0.5 * c.symmetricDifference);
    EXPECT_LT(sharp.maxExcessDistance, c.maxExcessDistance);
    // On the default grid the samples inside the union are all >= 1 as well, and the superlevel
    // voxel volume matches the continuous measurement within a few percent.
    const Volume v = synthesizeDensity(m, o);
    const auto g = testsupport::compareGridWithUnion(m.atoms, v, 1.0);
    EXPECT_EQ(g.unionOutsideBlob, 0.0);
    EXPECT_NEAR(g.blobVolume / g.unionVolume, c.blobVolume / c.unionVolume, 0.03);
    RecordProperty(m.name + "_volume_ratio", std::to_string(c.blobVolume / c.unionVolume));
    RecordProperty(m.name + "_max_excess_distance", std::to_string(c.maxExcessDistance));
  }
}

TEST(Density, AgreesWithGemmiDensityCalculator) {
  // gemmi splats the same kernels with its own loops (periodic grid, float b_iso); the maps
  // agree to float rounding except where a sample sits on an atom's cut-off sphere, where one
  // side may include a term of at most cutoffLevel × iso (and b_iso is rounded to float).
  const Model m = readModel(k1EVE);
  for (const DensityMode mode : {DensityMode::VanDerWaals, DensityMode::Blurred}) {
    DensityOptions o;
    o.mode = mode;
    const double iso = defaultIsovalue(o);
    const Volume ours = synthesizeDensity(m, o);
    const Volume theirs = testsupport::gemmiDensity(m, o);
    ASSERT_EQ(ours.dims, theirs.dims);
    double maxDiff = 0, peak = 0;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      maxDiff = std::max(maxDiff, double(std::abs(ours.values[i] - theirs.values[i])));
      peak = std::max(peak, double(ours.values[i]));
    }
    EXPECT_LT(maxDiff, 1e-5 * peak + 2 * o.cutoffLevel * iso);
    RecordProperty(mode == DensityMode::VanDerWaals ? "vdw_max_diff_over_iso" : "blurred_max_diff_over_iso", std::to_string(maxDiff / iso));
    EXPECT_GT(peak, iso);
  }
}

TEST(Density, BitIdenticalAcrossRunsAndThreadCounts) {
  const Model m = readModel(k1EVE);
  for (const DensityMode mode : {DensityMode::VanDerWaals, DensityMode::Blurred}) {
    DensityOptions o;
    o.mode = mode;
    const Volume ref = synthesizeDensity(m, o);
    for (int threads : {1, 2, 3}) {
      tbb::task_arena arena(threads);
      Volume v;
      arena.execute([&] { v = synthesizeDensity(m, o); });
      ASSERT_EQ(v.dims, ref.dims);
      EXPECT_EQ(std::memcmp(v.values.data(), ref.values.data(), v.values.size() * sizeof(float)), 0)
          << threads << " threads";
    }
  }
}

TEST(Density, ProgressIsReportedUpToOne) {
  const Model m = readModel(k1GRM);
  DensityOptions o;
  std::vector<double> seen;
  o.progress = [&](std::string_view stage, double f) {
    EXPECT_EQ(stage, "density");
    seen.push_back(f);
  };
  synthesizeDensity(m, o);
  ASSERT_FALSE(seen.empty());
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
}

// Every protein in the shared data gives one connected molecule at the default isovalue, in
// both modes (the superlevel set {f >= iso} of the PL interpolant is one component).
class DefaultsOneComponent : public ::testing::TestWithParam<const char*> {};

TEST_P(DefaultsOneComponent, SuperlevelSetIsConnected) {
  const Model m = readModel(kData / GetParam());
  for (const DensityMode mode : {DensityMode::VanDerWaals, DensityMode::Blurred}) {
    DensityOptions o;
    o.mode = mode;
    const Volume v = synthesizeDensity(m, o);
    const auto t = testsupport::superlevelTopology(v, defaultIsovalue(o));
    EXPECT_EQ(t.components, 1) << (mode == DensityMode::VanDerWaals ? "vdw" : "blurred");
    // The marching-tetrahedra surface of the same PL interpolant (stage isosurface) agrees with
    // the count from the grid: closed, with as many components and the same total genus.
    const MeshTopology mt = analyzeMesh(extractIsosurface(padVolume(v), defaultIsovalue(o)));
    EXPECT_TRUE(mt.closedManifold());
    EXPECT_EQ(int(mt.components.size()), t.surfaceComponents());
    EXPECT_EQ(mt.totalGenus(), t.genus());
    const std::string tag = mode == DensityMode::VanDerWaals ? "vdw_" : "blurred_";
    RecordProperty(tag + "surface_components", t.surfaceComponents());
    RecordProperty(tag + "genus", int(t.genus()));
  }
}

INSTANTIATE_TEST_SUITE_P(Proteins, DefaultsOneComponent,
                         ::testing::Values("1GRM_gramicidinA_model1.pdb",
                                           "1EVE_TcAChE_donepezil_withH.pdb",
                                           "1OEL_GroEL_heptamer.pdb",
                                           "3PQR_metarhodopsinII.pdb",
                                           "1IHM_Norwalk_virus_capsid.pdb"));

TEST(Density, EulerCharacteristicCountsOfKnownShapes) {
  // The support check itself: a ball, a hollow ball and a solid torus sampled on a grid.
  Volume v = makeVolume({40, 40, 40}, {0.5, 0.5, 0.5}, {-10, -10, -10});
  const auto fill = [&](auto&& fn) {
    for (int k = 0; k < 40; ++k)
      for (int j = 0; j < 40; ++j)
        for (int i = 0; i < 40; ++i) v.at(i, j, k) = float(fn(v.position(i, j, k)));
  };
  fill([](Vec3 p) { return 8 - norm(p); });
  auto t = testsupport::superlevelTopology(v, 0.0);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.surfaceComponents(), 1);
  EXPECT_EQ(t.genus(), 0);
  fill([](Vec3 p) { return 2 - std::abs(norm(p) - 6); });
  t = testsupport::superlevelTopology(v, 0.0);
  EXPECT_EQ(t.surfaceComponents(), 2);
  EXPECT_EQ(t.euler, 2);
  EXPECT_EQ(t.genus(), 0);
  fill([](Vec3 p) { return 2 - std::hypot(std::hypot(p.x, p.y) - 6, p.z); });
  t = testsupport::superlevelTopology(v, 0.0);
  EXPECT_EQ(t.surfaceComponents(), 1);
  EXPECT_EQ(t.genus(), 1);
}

TEST(Density, GramicidinChannelAndDonepezilGorgeStayOpenAtTheDefaults) {
  // DESIGN.md §9: the channel must be a tunnel along the helix axis, and the ligand must sit
  // outside the protein-only density. Checked on the PL interpolant of the default maps.
  const Model g = readModel(k1GRM);
  Vec3 c{};
  for (const Atom& a : g.atoms) c += a.position;
  c = c / double(g.atoms.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Atom& a : g.atoms) {
    const Eigen::Vector3d d(a.position.x - c.x, a.position.y - c.y, a.position.z - c.z);
    cov += d * d.transpose();
  }
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(2);
  const Vec3 axis{e[0], e[1], e[2]};
  ModelSelection withLigand;
  withLigand.keepLigands = true;
  std::vector<Vec3> donepezil;
  for (const Atom& a : readModel(k1EVE, withLigand).atoms)
    if (a.resName == "E20") donepezil.push_back(a.position);
  ASSERT_EQ(donepezil.size(), 28u);
  const Model ache = readModel(k1EVE);

  for (const DensityMode mode : {DensityMode::VanDerWaals, DensityMode::Blurred}) {
    DensityOptions o;
    o.mode = mode;
    const double iso = defaultIsovalue(o);
    const Volume gv = synthesizeDensity(g, o);
    const Interpolant gf(gv);
    double along = 0;
    for (double t = -20; t <= 20; t += 0.1) along = std::max(along, gf(c + axis * t));
    EXPECT_LT(along, 0.5 * iso) << "gramicidin channel closed";

    const Volume av = synthesizeDensity(ache, o);
    const Interpolant af(av);
    int outside = 0;
    for (const Vec3& p : donepezil) outside += af(p) < iso;
    EXPECT_EQ(outside, 28) << "donepezil atoms inside the protein density";
  }
}

// ---------------------------------------------------------------------------------------------
// The CLI: isocurate density.

namespace {

struct RunResult {
  int status = -1;
  std::string out, err;
};

RunResult runCli(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = std::string(ISOCURATE_BINARY) + " " + args + " > " + out.string() +
                          " 2> " + err.string();
  RunResult r;
  const int raw = std::system(cmd.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = readText(out);
  r.err = readText(err);
  return r;
}

}  // namespace

TEST(DensityCommand, WritesTheMapItSummarizes) {
  const fs::path dir = tempDir();
  const fs::path map = dir / "1grm.mrc";
  const RunResult r = runCli("density " + k1GRM.string() + " -o " + map.string() +
                                 " --mode blurred --resolution 5 --spacing 0.8 --json",
                             dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // nothing but JSON on stdout
  EXPECT_EQ(j["atoms"], 272);
  EXPECT_EQ(j["repaired_lines"], 272);
  EXPECT_EQ(j["mode"], "blurred");
  EXPECT_DOUBLE_EQ(j["default_isovalue"].get<double>(), 0.2);
  DensityOptions o;
  o.mode = DensityMode::Blurred;
  o.resolution = 5;
  o.spacing = 0.8;
  const Volume expected = synthesizeDensity(readModel(k1GRM), o);
  EXPECT_EQ(j["dims"], expected.dims);
  const Volume back = readMap(map);
  ASSERT_EQ(back.dims, expected.dims);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(back.origin[a], expected.origin[a], 1e-4);
    EXPECT_NEAR(back.spacing()[a], 0.8, 1e-6);
  }
  EXPECT_EQ(back.values, expected.values);

  // Human summary names what was kept, dropped and the isovalue.
  const RunResult h = runCli("density " + k1EVE.string() + " -o " + (dir / "e.map").string(), dir);
  ASSERT_EQ(h.status, 0) << h.err;
  EXPECT_NE(h.out.find("4254 atoms used (protein)"), std::string::npos) << h.out;
  EXPECT_NE(h.out.find("1188 water atoms (396 molecules), 905 hydrogens, 117 ligand atoms (6 groups: E20, NAG)"),
            std::string::npos) << h.out;
  EXPECT_NE(h.out.find("isovalue  1 "), std::string::npos) << h.out;
  fs::remove_all(dir);
}

TEST(DensityCommand, BadInputGivesOneErrorLineAndNoOutput) {
  const fs::path dir = tempDir();
  writeText(dir / "empty.pdb", "");
  const fs::path map = dir / "out.mrc";
  for (const std::string flags : {"", " --json"}) {
    const RunResult r = runCli("density " + (dir / "empty.pdb").string() + " -o " + map.string() + flags, dir);
    EXPECT_NE(r.status, 0);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find((dir / "empty.pdb").string() + ": empty file"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(map));
  }
  // A grid over the memory limit is refused before anything is written.
  const RunResult big = runCli("density " + k1EVE.string() + " -o " + map.string() + " --spacing 0.002", dir);
  EXPECT_NE(big.status, 0);
  EXPECT_NE(big.err.find("coarser spacing"), std::string::npos) << big.err;
  EXPECT_FALSE(fs::exists(map));
  const RunResult ext = runCli("density " + k1GRM.string() + " -o " + (dir / "out.pdb").string(), dir);
  EXPECT_NE(ext.status, 0);
  EXPECT_NE(ext.err.find(".mrc"), std::string::npos) << ext.err;
  EXPECT_FALSE(fs::exists(dir / "out.pdb"));
  const RunResult notModel = runCli("density " + (kData / "emd_3197.map").string() + " -o " + map.string(), dir);
  EXPECT_NE(notModel.status, 0);
  EXPECT_NE(notModel.err.find("not a model file"), std::string::npos) << notModel.err;
  EXPECT_FALSE(fs::exists(map));
  const RunResult mode = runCli("density " + k1GRM.string() + " -o " + map.string() + " --mode sharp", dir);
  EXPECT_NE(mode.status, 0);
  EXPECT_FALSE(fs::exists(map));
  fs::remove_all(dir);
}
