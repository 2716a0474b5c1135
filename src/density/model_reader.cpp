// Reading atomic models with gemmi: PDB and mmCIF (optionally gzipped), first model, first
// altloc, polymer atoms by default (DESIGN.md §9: the density is built from protein atoms only
// so that a bound ligand marks where its pocket must be found).
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <string_view>

#include <gemmi/assembly.hpp>
#include <gemmi/cif.hpp>
#include <gemmi/elem.hpp>
#include <gemmi/mmcif.hpp>
#include <gemmi/model.hpp>
#include <gemmi/modify.hpp>
#include <gemmi/pdb.hpp>
#include <gemmi/polyheur.hpp>

#include "common/error.hpp"
#include "density/density.hpp"

namespace isocurate {
namespace {

namespace fs = std::filesystem;

// Model files larger than this (uncompressed) are refused: the largest PDB entries are a few
// hundred MB as mmCIF.
constexpr std::size_t kMaxModelBytes = std::size_t(4) << 30;

bool endsWith(std::string_view s, std::string_view suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i])
      return false;
  return true;
}

std::string withoutGz(const fs::path& path) {
  std::string s = path.filename().string();
  if (endsWith(s, ".gz")) s.resize(s.size() - 3);
  return s;
}

/// The whole file, decompressed when it is gzip (told by its magic bytes, not its name).
std::string readAllBytes(const fs::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(file, "no such file");
  if (fs::is_directory(path, ec)) throw InputError(file, "is a directory, not a model file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, "cannot open for reading");
  unsigned char magic[2] = {0, 0};
  in.read(reinterpret_cast<char*>(magic), 2);
  const bool gzip = in.gcount() == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
  in.close();

  std::string data;
  if (!gzip) {
    const auto size = fs::file_size(path, ec);
    if (ec) throw InputError(file, "cannot read the file size");
    if (size > kMaxModelBytes) throw InputError(file, "larger than 4 GiB, not a model file");
    data.resize(size);
    std::ifstream f(path, std::ios::binary);
    f.read(data.data(), std::streamsize(size));
    if (std::size_t(f.gcount()) != size) throw InputError(file, "read error");
    return data;
  }
  gzFile gz = gzopen(file.c_str(), "rb");
  if (!gz) throw InputError(file, "cannot open for reading");
  char buffer[1 << 16];
  for (;;) {
    const int n = gzread(gz, buffer, sizeof buffer);
    if (n < 0) {
      int err = 0;
      const std::string msg = gzerror(gz, &err);
      gzclose(gz);
      throw InputError(file, "corrupt gzip data (" + msg + ")");
    }
    if (n == 0) break;
    data.append(buffer, std::size_t(n));
    if (data.size() > kMaxModelBytes) {
      gzclose(gz);
      throw InputError(file, "more than 4 GiB uncompressed, not a model file");
    }
  }
  int err = 0;
  const std::string msg = gzerror(gz, &err);
  gzclose(gz);
  // zlib reports a stream cut short as Z_BUF_ERROR once the input is exhausted.
  if (err != Z_OK && err != Z_STREAM_END)
    throw InputError(file, "truncated or corrupt gzip data (" + msg + ")");
  return data;
}

enum class Format { Pdb, Mmcif };

Format detectFormat(const fs::path& path, const std::string& data) {
  const std::string name = withoutGz(path);
  if (endsWith(name, ".cif") || endsWith(name, ".mmcif")) return Format::Mmcif;
  if (endsWith(name, ".pdb") || endsWith(name, ".ent")) return Format::Pdb;
  // Unknown extension: a CIF file starts (after blanks and comments) with data_.
  std::size_t i = 0;
  while (i < data.size()) {
    const char c = data[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '#') {
      while (i < data.size() && data[i] != '\n') ++i;
    } else {
      return data.compare(i, 5, "data_") == 0 ? Format::Mmcif : Format::Pdb;
    }
  }
  return Format::Pdb;
}

bool isBlank(char c) { return c == ' ' || c == '\0'; }

/// Columns 77-78 of an ATOM/HETATM line: blank or a known element symbol.
bool validElementField(char a, char b) {
  if (isBlank(a) && isBlank(b)) return true;
  const bool la = std::isalpha(static_cast<unsigned char>(a)) != 0;
  const bool lb = std::isalpha(static_cast<unsigned char>(b)) != 0;
  if (!(la || isBlank(a)) || !(lb || isBlank(b))) return false;
  const char sym[3] = {a, b, '\0'};
  return gemmi::Element(sym).elem != gemmi::El::X;
}

/// Columns 79-80: blank, or a digit and a sign in either order ("2+", "+2").
bool validChargeField(char a, char b) {
  if (isBlank(a) && isBlank(b)) return true;
  const auto sign = [](char c) { return c == '+' || c == '-'; };
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  return (digit(a) && sign(b)) || (sign(a) && digit(b));
}

/// Old PDB files (before format 2.0, 1996) put the entry ID and a line sequence number in
/// columns 73-80, where the current format has the segment ID (73-76), element (77-78) and
/// charge (79-80). gemmi reads "1GRM 143" as element " 1" (not a letter, so it falls back to
/// the atom name) and charge "43", then throws "Wrong format for charge: 34" from
/// read_charge() (its digits are swapped first): the whole file is refused. We do not switch
/// off columns 73-80 for every file (gemmi's max_line_length = 72 would), which would drop the
/// element column of modern files; instead each ATOM/HETATM line whose columns 77-80 are not a
/// valid element/charge pair is cut at column 72, and the element comes from the atom name
/// (gemmi's rule for files without an element column). Returns the number of lines changed.
int repairOldPdbColumns(std::string& data) {
  int repaired = 0;
  std::size_t start = 0;
  std::string out;
  out.reserve(data.size());
  while (start < data.size()) {
    std::size_t end = data.find('\n', start);
    const bool hasNewline = end != std::string::npos;
    if (!hasNewline) end = data.size();
    std::string_view line(data.data() + start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const bool atomRecord = line.substr(0, 4) == "ATOM" || line.substr(0, 6) == "HETATM";
    if (atomRecord && line.size() > 76) {
      const auto col = [&](std::size_t i) { return i < line.size() ? line[i] : ' '; };
      const bool elementOk = validElementField(col(76), col(77));
      const bool chargeOk = validChargeField(col(78), col(79));
      if (!elementOk || !chargeOk) {
        ++repaired;
        // A real element symbol with a garbled charge keeps its element; otherwise the whole
        // 73-80 field is the old ID/sequence number.
        const bool keepElement =
            elementOk && !(isBlank(col(76)) && isBlank(col(77)));
        line = line.substr(0, keepElement ? 78 : 72);
      }
    }
    out.append(line);
    if (hasNewline) out.push_back('\n');
    start = end + 1;
  }
  if (repaired > 0) data.swap(out);
  return repaired;
}

std::string upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::size_t countAtoms(const gemmi::Model& m) {
  std::size_t n = 0;
  for (const gemmi::Chain& c : m.chains)
    for (const gemmi::Residue& r : c.residues) n += r.atoms.size();
  return n;
}

double electronsOf(const gemmi::Element& el) {
  return el.elem == gemmi::El::X ? 6.0 : double(el.atomic_number());
}

}  // namespace

bool isModelFile(const fs::path& path) {
  const std::string name = withoutGz(path);
  return endsWith(name, ".pdb") || endsWith(name, ".ent") || endsWith(name, ".cif") ||
         endsWith(name, ".mmcif");
}

double elementRadius(const std::string& element) {
  const gemmi::Element el(element.c_str());
  return el.elem == gemmi::El::X ? 1.7 : double(el.vdw_r());
}

Model readModel(const fs::path& path, const ModelSelection& sel) {
  const std::string file = path.string();
  std::string data = readAllBytes(path);
  if (data.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(file, data.empty() ? "empty file" : "file holds only blank space");
  if (data.find('\0') != std::string::npos)
    throw InputError(file, "binary data: not a PDB or mmCIF model");

  Model model;
  model.name = fs::path(withoutGz(path)).stem().string();
  gemmi::Structure st;
  const Format format = detectFormat(path, data);
  try {
    if (format == Format::Pdb) {
      model.repairedLines = repairOldPdbColumns(data);
      st = gemmi::read_pdb_from_memory(data.data(), data.size(), file);
    } else {
      st = gemmi::make_structure(gemmi::cif::read_memory(data.data(), data.size(), file.c_str()));
    }
  } catch (const std::exception& e) {
    std::string what = e.what();
    // gemmi prefixes some messages with the file name already.
    if (what.rfind(file + ":", 0) == 0) what = what.substr(file.size() + 1);
    while (!what.empty() && (what.front() == ' ')) what.erase(0, 1);
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw InputError(file, (format == Format::Pdb ? "PDB: " : "mmCIF: ") + what);
  }
  if (st.models.empty() || st.models[0].chains.empty())
    throw InputError(file, format == Format::Pdb ? "no ATOM/HETATM records: not a PDB model"
                                                 : "no _atom_site records: not an mmCIF model");
  model.otherModels = int(st.models.size()) - 1;
  st.models.erase(st.models.begin() + 1, st.models.end());
  // Entity types (polymer / non-polymer / water) where the file did not state them: gemmi's
  // heuristics (TER ends the polymer; else the leading run of amino-acid/nucleotide residues).
  gemmi::setup_entities(st);
  gemmi::Model& gm = st.models[0];
  // mmCIF files without _entity leave residues untyped: type them the same way.
  for (gemmi::Chain& chain : gm.chains) gemmi::add_entity_types(chain, /*overwrite=*/false);

  // 1. First altloc: gemmi keeps the first conformer of every atom (and of every residue with
  //    point microheterogeneity) in file order.
  std::size_t before = countAtoms(gm);
  gemmi::remove_alternative_conformations(gm);
  model.droppedAltlocs = int(before - countAtoms(gm));

  // 2. Waters, ligands, hydrogens.
  std::set<std::string> ligandNames;
  for (gemmi::Chain& chain : gm.chains) {
    for (gemmi::Residue& res : chain.residues) {
      const bool water = res.is_water() || res.entity_type == gemmi::EntityType::Water;
      const bool polymer = res.entity_type == gemmi::EntityType::Polymer && !water;
      if (water && !sel.keepWaters) {
        model.droppedWaters += int(res.atoms.size());
        ++model.droppedWaterMolecules;
        res.atoms.clear();
        continue;
      }
      if (!water && !polymer && !sel.keepLigands) {
        model.droppedLigands += int(res.atoms.size());
        ++model.droppedLigandGroups;
        ligandNames.insert(res.name);
        res.atoms.clear();
        continue;
      }
      if (!sel.keepHydrogens) {
        const std::size_t n = res.atoms.size();
        gemmi::remove_hydrogens(res);
        model.droppedHydrogens += int(n - res.atoms.size());
      }
    }
  }
  model.droppedLigandNames.assign(ligandNames.begin(), ligandNames.end());
  for (gemmi::Chain& chain : gm.chains) gemmi::remove_empty_children(chain);
  gemmi::remove_empty_children(gm);
  if (gm.chains.empty()) {
    std::string what = "no atoms left after dropping";
    if (model.droppedWaters) what += " " + std::to_string(model.droppedWaters) + " water";
    if (model.droppedLigands) what += " " + std::to_string(model.droppedLigands) + " ligand";
    if (model.droppedHydrogens) what += " " + std::to_string(model.droppedHydrogens) + " hydrogen";
    what += " atoms (keep them with the selection options)";
    throw InputError(file, what);
  }

  // 3. Biological assembly (REMARK 350 BIOMT / pdbx_struct_assembly): the first one.
  if (sel.applyAssembly) {
    if (st.assemblies.empty())
      throw InputError(file, "no biological assembly (REMARK 350 BIOMT or "
                             "_pdbx_struct_assembly) to apply");
    const gemmi::Assembly& assembly = st.assemblies[0];
    for (const auto& gen : assembly.generators) model.assemblyOperators += int(gen.operators.size());
    gemmi::Model expanded =
        gemmi::make_assembly(assembly, gm, gemmi::HowToNameCopiedChain::AddNumber, nullptr);
    if (expanded.chains.empty())
      throw InputError(file, "the biological assembly selects none of the kept chains");
    gm = std::move(expanded);
  }

  // 4. Flat atom list in file order.
  for (const gemmi::Chain& chain : gm.chains)
    for (const gemmi::Residue& res : chain.residues)
      for (const gemmi::Atom& a : res.atoms) {
        Atom atom;
        atom.position = {a.pos.x, a.pos.y, a.pos.z};
        if (!std::isfinite(atom.position.x) || !std::isfinite(atom.position.y) ||
            !std::isfinite(atom.position.z))
          throw InputError(file, "atom " + std::to_string(a.serial) +
                                     " has a non-finite coordinate");
        atom.element = upper(a.element.name());
        atom.name = a.name;
        atom.resName = res.name;
        atom.chain = chain.name;
        atom.resSeq = res.seqid.num.value;
        atom.insertionCode = res.seqid.icode == '\0' ? ' ' : res.seqid.icode;
        atom.serial = a.serial;
        atom.hetero = res.het_flag == 'H';
        if (a.element.elem == gemmi::El::X) ++model.unknownElements;
        atom.radius = elementRadius(atom.element);
        atom.electrons = electronsOf(a.element);
        model.atoms.push_back(std::move(atom));
      }
  return model;
}

}  // namespace isocurate
