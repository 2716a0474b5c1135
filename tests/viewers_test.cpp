// Files for the viewers people use (issue 6), checked by the viewers' own readers: PyMOL runs the
// .pml (Debian's pymol -cq, no errors) and renders it, the PNG carries the feature colors and
// they come from the feature objects; Debian's VTK reads the .vtp back; the .cxc is parsed
// (ChimeraX is not installable here): every file it opens exists and every piece gets its color;
// the marker files are parsed back against the JSON feature report of the same run.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "output/output.hpp"
#include "cli_support.hpp"

namespace isocurate {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSamples = ISOCURATE_SAMPLE_DIR;
const fs::path kHelpers = kSamples.parent_path() / "tests" / "viewers";
// Debian's pymol wrapper runs `python3 -m pymol`: keep a pyenv python3 off the PATH.
const std::string kDebianPath = "PATH=/usr/bin:/bin";

/// A fresh directory per test whose name holds a space, so quoting in the scripts is exercised.
struct TempDir : testing::TempDir {
  TempDir() : testing::TempDir("isocurate viewers") {}
};
using testing::readText;
using testing::RunResult;

std::string q(const fs::path& p) { return testing::shellQuote(p.string()); }
RunResult sh(const std::string& cmd, const TempDir& dir) { return testing::runShell(cmd, dir); }
RunResult cli(const std::string& args, const TempDir& dir) { return testing::runCli(args, dir); }

/// A synthetic map (isovalue 0) from `isocurate synth`.
fs::path synthMap(const std::string& shape, const std::string& options, const TempDir& dir) {
  const fs::path map = dir / (shape + ".mrc");
  const RunResult r = cli("synth " + shape + " " + options + " -q -o " + q(map), dir);
  EXPECT_EQ(r.status, 0) << r.err;
  return map;
}

/// Runs `isocurate features ARGS -q -o report.json` in `dir` and returns the report; a failed run
/// fails the test and returns an empty report.
json featuresReport(const std::string& args, const TempDir& dir) {
  const fs::path report = dir / "report.json";
  const RunResult r = cli("features " + args + " -q -o " + q(report), dir);
  EXPECT_EQ(r.status, 0) << r.err;
  return r.status == 0 ? json::parse(readText(report)) : json::object();
}

/// PyMOL runs the script then `extra` (pml commands separated by ';'). Any error line fails.
void runPymol(const fs::path& pml, const std::string& extra, const TempDir& dir) {
  const RunResult r = sh(kDebianPath + " pymol -cq " + q(pml) + " -d \"" + extra + "\"", dir);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  for (const std::string& bad : {"Error", "error:", "Traceback", "Exception", "Invalid", "Unknown"}) {
    EXPECT_EQ(r.out.find(bad), std::string::npos) << bad << " in PyMOL output:\n" << r.out;
    EXPECT_EQ(r.err.find(bad), std::string::npos) << bad << " in PyMOL errors:\n" << r.err;
  }
}

struct PngColors {
  int width = 0, height = 0, background = 0, distinct = 0, yellowish = 0;
  std::vector<int> counts;  // per reference color
};

PngColors pngColors(const fs::path& png, const std::vector<Rgb>& refs, const TempDir& dir) {
  std::string args;
  for (const Rgb& c : refs) args += " " + std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]);
  const RunResult r = sh("/usr/bin/python3 " + q(kHelpers / "png_colors.py") + " " + q(png) + args, dir);
  EXPECT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  return {j["width"], j["height"], j["background"], j["distinct"], j["yellowish"], j["counts"].get<std::vector<int>>()};
}

/// PyMOL renders the scene (ray-traced: -c has no OpenGL context) after `extra`.
PngColors render(const fs::path& pml, const std::string& extra, const std::vector<Rgb>& refs, const TempDir& dir,
                 const std::string& name) {
  const fs::path png = dir / (name + ".png");
  runPymol(pml, extra + "png " + png.string() + ", width=240, height=180, ray=1", dir);
  EXPECT_TRUE(fs::exists(png)) << png;
  return pngColors(png, refs, dir);
}

/// The significant features of a feature report.
std::vector<json> significant(const json& report) {
  std::vector<json> out;
  for (const json& f : report["features"])
    if (!f["noise"]) out.push_back(f);
  return out;
}

std::string nameOf(const json& f) { return f["type"].get<std::string>() + "_" + std::to_string(f["id"].get<int>()); }

int facetCount(const json& report) { return report["surface"]["triangles"]; }

TEST(PymolScript, RunsAndRendersTheTunnelColorsFromTheFeatureObjects) {
  TempDir dir;
  const fs::path map = synthMap("through-hole-block", "--size 12", dir);
  const fs::path pml = dir / "scene.pml";
  const std::vector<json> sig = significant(featuresReport(q(map) + " --iso 0 --pymol " + q(pml), dir));
  ASSERT_EQ(sig.size(), 1u);
  ASSERT_EQ(sig[0]["type"], "tunnel");
  // Every piece the script reads lies beside it, and carries the feature's name.
  const std::string text = readText(pml);
  for (const std::string piece : {"surface", "tunnel_1_wall", "tunnel_1_mouths"}) {
    EXPECT_TRUE(fs::exists(scenePiecePath(pml, piece))) << piece;
    EXPECT_NE(text.find("\"" + piece + "\""), std::string::npos) << piece;
  }
  EXPECT_NE(text.find("group tunnel_1,"), std::string::npos);

  const std::vector<Rgb> refs{colors::kTunnelWall, colors::kTunnelMouth, colors::kRest};
  const PngColors all = render(pml, "", refs, dir, "all");
  EXPECT_EQ(all.width, 240);
  EXPECT_EQ(all.height, 180);
  EXPECT_GT(all.distinct, 100);                         // shaded, not flat
  EXPECT_LT(all.background, all.width * all.height * 9 / 10);  // not blank
  EXPECT_GT(all.counts[2], 500);                        // the grey surface
  EXPECT_GT(all.yellowish, 300);                        // the yellow wall through it
  // Features alone from the side (the script orients the mouth-to-mouth axis across): the wall
  // yellow. Along the axis: the near mouth patch, red, in front of the wall.
  const PngColors side = render(pml, "disable surface; disable tunnel_1_marks; ", refs, dir, "side");
  EXPECT_GT(side.counts[0], 300);
  const PngColors along = render(pml, "disable tunnel_1_marks; turn y, 90; ", refs, dir, "along");
  EXPECT_GT(along.counts[1], 300);
  // The colors come from those objects: without them neither is drawn.
  const PngColors none = render(pml, "disable surface; disable tunnel_1_wall; disable tunnel_1_mouths; disable tunnel_1_marks; ", refs, dir, "none");
  EXPECT_EQ(none.counts[0], 0);
  EXPECT_EQ(none.counts[1], 0);
  EXPECT_EQ(none.yellowish, 0);
  EXPECT_GT(none.background, none.width * none.height * 99 / 100);
}

TEST(PymolScript, ModelInputLoadsTheAtomsAndLabelsTheMouths) {
  TempDir dir;
  const fs::path pml = dir / "grm.pml";
  const std::vector<json> sig = significant(featuresReport(q(kSamples / "1GRM.pdb") + " --pymol " + q(pml), dir));
  ASSERT_FALSE(sig.empty());
  // PyMOL counts what the script made: the atoms of the model and one pseudo-atom per mouth.
  const fs::path counts = dir / "counts.txt";
  std::size_t mouths = 0;
  for (const json& f : sig) mouths += f["mouths"].size();
  std::string extra = "n = {'input': cmd.count_atoms('input')}; ";
  for (const json& f : sig) extra += "n['" + nameOf(f) + "'] = cmd.count_atoms('" + nameOf(f) + "_marks'); ";
  extra += "open('" + counts.string() + "', 'w').write(json.dumps(n)); ";
  runPymol(pml, "import json; " + extra, dir);
  const json n = json::parse(readText(counts));
  EXPECT_EQ(n["input"], 272);  // every atom of data/1GRM.pdb (it has no waters or hydrogens)
  std::size_t marks = 0;
  for (const json& f : sig) {
    EXPECT_EQ(n[nameOf(f)], f["mouths"].size()) << nameOf(f);
    marks += n[nameOf(f)].get<std::size_t>();
  }
  EXPECT_EQ(marks, mouths);
}

/// A ChimeraX command line: its command word and the rest.
struct CxLine {
  std::string command, rest;
};

std::vector<CxLine> cxLines(const fs::path& cxc) {
  std::vector<CxLine> lines;
  std::istringstream in(readText(cxc));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto space = line.find(' ');
    lines.push_back({line.substr(0, space), space == std::string::npos ? "" : line.substr(space + 1)});
  }
  return lines;
}

std::string hex(Rgb c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

/// The color a piece must have from its name alone (the paper's colors).
Rgb expectedColor(const std::string& piece) {
  auto ends = [&](const std::string& s) { return piece.size() >= s.size() && piece.compare(piece.size() - s.size(), s.size(), s) == 0; };
  if (piece == "filled") return colors::kFilled;
  if (piece.rfind("tunnel_", 0) == 0) return ends("_mouths") ? colors::kTunnelMouth : colors::kTunnelWall;
  if (piece.rfind("pocket_", 0) == 0) return ends("_mouths") ? colors::kPocketMouth : colors::kPocketWall;
  if (piece.rfind("void_", 0) == 0) return colors::kVoidWall;
  return colors::kRest;
}

/// Parses the script as ChimeraX would number its models (after `close session`, each `open` of
/// one file makes the next model); checks the commands, the files and the colors. Returns the
/// pieces by name with their meshes read back.
std::map<std::string, Mesh> checkChimeraxScript(const fs::path& cxc, const fs::path& input, std::size_t markers) {
  const std::set<std::string> known{"close", "open", "volume", "color", "hide", "show", "label",
                                    "transparency", "set", "lighting", "view"};
  const std::vector<CxLine> lines = cxLines(cxc);
  EXPECT_FALSE(lines.empty());
  EXPECT_EQ(lines.front().command, "close");
  EXPECT_EQ(lines.front().rest, "session");
  std::map<int, std::string> modelName;  // model number -> piece name ("" for input / markers)
  std::map<std::string, Mesh> pieces;
  std::map<int, Rgb> colored;
  int model = 0, markerModel = -1;
  std::size_t labels = 0;
  const std::regex openRe(R"re(^"([^"]+)"( name ([A-Za-z0-9_]+))?$)re"), colorRe(R"(^#(\d+) (#[0-9a-f]{6})$)"),
      labelRe(R"re(^#(\d+):(\d+) text "([^"]+)"$)re");
  for (const CxLine& l : lines) {
    EXPECT_TRUE(known.count(l.command)) << "unknown command: " << l.command;
    std::smatch m;
    if (l.command == "open") {
      EXPECT_TRUE(std::regex_match(l.rest, m, openRe)) << l.rest;
      if (m.empty()) continue;
      const fs::path file = m[1].str();
      EXPECT_TRUE(file.is_absolute()) << file;
      EXPECT_TRUE(fs::exists(file)) << file;
      ++model;
      if (model == 1) EXPECT_EQ(fs::canonical(file), fs::canonical(input));
      if (file.extension() == ".ply") {
        EXPECT_TRUE(m[3].matched) << "piece without a name: " << file;
        modelName[model] = m[3];
        pieces[m[3]] = readPly(file);
        EXPECT_EQ(file.filename().string(), cxc.stem().string() + "." + m[3].str() + ".ply");
      } else if (file.extension() == ".cmm") {
        markerModel = model;
      }
    } else if (l.command == "color") {
      EXPECT_TRUE(std::regex_match(l.rest, m, colorRe)) << l.rest;
      if (m.empty()) continue;
      const int id = std::stoi(m[1]);
      EXPECT_TRUE(modelName.count(id)) << "color before open: #" << id;
      if (modelName.count(id)) EXPECT_EQ(m[2].str(), hex(expectedColor(modelName[id]))) << modelName[id];
      colored[id] = {};
    } else if (l.command == "label") {
      EXPECT_TRUE(std::regex_match(l.rest, m, labelRe)) << l.rest;
      if (m.empty()) continue;
      EXPECT_EQ(std::stoi(m[1]), markerModel);
      EXPECT_EQ(std::stoul(m[2]), ++labels);  // one label per marker, in order
    }
  }
  for (const auto& [id, name] : modelName) EXPECT_TRUE(colored.count(id)) << name << " never colored";
  EXPECT_EQ(labels, markers);
  EXPECT_EQ(markerModel < 0, markers == 0);
  return pieces;
}

/// Markers of a .cmm, by set name: (id, x, y, z, r, g, b, radius).
std::map<std::string, std::vector<std::array<double, 8>>> readCmm(const fs::path& cmm) {
  std::map<std::string, std::vector<std::array<double, 8>>> sets;
  const std::string text = readText(cmm);
  EXPECT_EQ(text.rfind("<marker_sets>\n", 0), 0u);
  const std::regex setRe(R"re(<marker_set name="([^"]*)">)re"),
      markerRe(R"re(<marker id="(\d+)" x="([-\d.]+)" y="([-\d.]+)" z="([-\d.]+)" r="([\d.]+)" g="([\d.]+)" b="([\d.]+)" radius="([\d.]+)" note="[^"]*"/>)re");
  std::string current;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_match(line, m, setRe)) current = m[1];
    else if (std::regex_match(line, m, markerRe)) {
      std::array<double, 8> v;
      for (int k = 0; k < 8; ++k) v[k] = std::stod(m[k + 1]);
      sets[current].push_back(v);
    } else {
      EXPECT_TRUE(line == "</marker_set>" || line == "<marker_sets>" || line == "</marker_sets>") << line;
    }
  }
  return sets;
}

TEST(ChimeraxScript, OpensEveryPieceInItsColorAndLabelsEveryMouth) {
  TempDir dir;
  const fs::path map = synthMap("ball-with-blind-holes", "", dir);
  const fs::path cxc = dir / "scene.cxc";
  const json rep = featuresReport(q(map) + " --iso 0 --chimerax " + q(cxc), dir);
  const std::vector<json> sig = significant(rep);
  ASSERT_EQ(sig.size(), 3u);  // the three blind holes (features_test checks they are right)
  std::size_t mouths = 0;
  for (const json& f : sig) mouths += f["mouths"].size();
  const std::map<std::string, Mesh> pieces = checkChimeraxScript(cxc, map, mouths);
  // The pieces tile Σ_P (plus the mouth patches): each feature's wall is its wall triangles.
  std::size_t walls = 0, total = 0;
  for (const json& f : sig) {
    const std::string name = nameOf(f);
    ASSERT_TRUE(pieces.count(name + "_wall")) << name;
    ASSERT_TRUE(pieces.count(name + "_mouths")) << name;
    EXPECT_EQ(pieces.at(name + "_wall").triangles.size(), f["wall_triangles"].get<std::size_t>());
    walls += f["wall_triangles"].get<std::size_t>();
  }
  ASSERT_TRUE(pieces.count("surface"));
  for (const auto& [name, mesh] : pieces)
    if (name.find("_mouths") == std::string::npos) total += mesh.triangles.size();
  EXPECT_EQ(total, std::size_t(facetCount(rep)));
  EXPECT_EQ(pieces.at("surface").triangles.size(), facetCount(rep) - walls);
  // The markers it opens: one per mouth at the report's centroid, radius the opening radius.
  const auto cmm = readCmm(dir / "scene.mouths.cmm");
  ASSERT_EQ(cmm.size(), 1u);
  const auto& ms = cmm.at("mouths");
  ASSERT_EQ(ms.size(), mouths);
  std::size_t k = 0;
  for (const json& f : sig)
    for (const json& m : f["mouths"]) {
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(ms[k][1 + c], m["centroid"][c].get<double>(), 1e-3);
      EXPECT_NEAR(ms[k][7], m["opening_radius"].get<double>(), 1e-3);
      EXPECT_NEAR(ms[k][4] * 255, colors::kPocketMouth[0], 0.05);
      EXPECT_EQ(ms[k][0], double(k + 1));
      ++k;
    }
}

json vtpSummary(const fs::path& vtp, const TempDir& dir) {
  const RunResult r = sh("/usr/bin/python3 " + q(kHelpers / "vtp_summary.py") + " " + q(vtp), dir);
  EXPECT_EQ(r.status, 0) << r.err;
  return json::parse(r.out);
}

TEST(Vtp, VtkReadsBackTheSurfaceAndTheFeatureOfEveryCell) {
  TempDir dir;
  const fs::path map = synthMap("y-channel-block", "--size 12 --noise 0.4", dir);
  const fs::path vtp = dir / "s.vtp", ply = dir / "s.ply";
  const json rep = featuresReport(q(map) + " --iso 0 --ply " + q(ply) + " --vtp " + q(vtp), dir);
  MeshAttributes attr;
  const Mesh mesh = readPly(ply, &attr);  // featureMesh: the same cells in the same order
  const json v = vtpSummary(vtp, dir);
  ASSERT_EQ(v["points"], mesh.vertices.size());
  ASSERT_EQ(v["cells"], mesh.triangles.size());
  EXPECT_EQ(v["polys"], mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(v["xyz"][i][c].get<double>(), mesh.vertices[i][c], 1e-4);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(v["triangles"][t][c], mesh.triangles[t][c]);
  const json& a = v["arrays"];
  for (const std::string name : {"feature_id", "feature_type", "is_mouth", "mouth_index", "noise", "color",
                                 "mouth_opening_radius", "importance", "volume", "opening_radius"})
    ASSERT_TRUE(a.contains(name)) << name;
  EXPECT_EQ(a["feature_id"]["type"], "int");
  EXPECT_EQ(a["is_mouth"]["type"], "unsigned char");
  EXPECT_EQ(a["volume"]["type"], "double");
  EXPECT_EQ(a["color"]["components"], 3);
  // Per cell, against the report and the colored PLY of the same run.
  const std::size_t n = mesh.triangles.size(), facets = facetCount(rep);
  std::map<int, json> byId;
  for (const json& f : rep["features"]) byId[f["id"]] = f;
  std::map<int, std::size_t> wallCells, mouthCells;
  const std::map<std::string, int> code{{"void", 1}, {"pocket", 2}, {"tunnel", 3}};
  for (std::size_t t = 0; t < n; ++t) {
    const int id = int(a["feature_id"]["values"][t].get<double>());
    const bool mouth = a["is_mouth"]["values"][t].get<double>() != 0;
    EXPECT_EQ(mouth, t >= facets) << t;  // Σ_P first, then the mouth patches
    for (int c = 0; c < 3; ++c) ASSERT_EQ(a["color"]["values"][3 * t + c].get<double>(), attr.faceColors[t][c]);
    const int label = attr.faceLabels[t];  // featureMesh: id on significant walls, -id on mouths
    if (id == 0) {
      EXPECT_EQ(label, 0);
      EXPECT_EQ(a["feature_type"]["values"][t].get<double>(), 0);
      EXPECT_EQ(a["volume"]["values"][t].get<double>(), 0);
      continue;
    }
    ASSERT_TRUE(byId.count(id)) << id;
    const json& f = byId[id];
    EXPECT_EQ(a["noise"]["values"][t].get<double>(), f["noise"].get<bool>() ? 1 : 0);
    EXPECT_EQ(label, f["noise"].get<bool>() ? 0 : mouth ? -id : id);
    EXPECT_EQ(a["feature_type"]["values"][t].get<double>(), code.at(f["type"]));
    EXPECT_DOUBLE_EQ(a["volume"]["values"][t].get<double>(), f["volume"].get<double>());
    EXPECT_DOUBLE_EQ(a["opening_radius"]["values"][t].get<double>(), f["opening_radius"].get<double>());
    EXPECT_DOUBLE_EQ(a["importance"]["values"][t].get<double>(), f["importance"].get<double>());
    if (mouth) {
      const int mi = int(a["mouth_index"]["values"][t].get<double>());
      ASSERT_GE(mi, 1);
      ASSERT_LE(mi, int(f["mouths"].size()));
      EXPECT_DOUBLE_EQ(a["mouth_opening_radius"]["values"][t].get<double>(),
                       f["mouths"][mi - 1]["opening_radius"].get<double>());
      ++mouthCells[id];
    } else {
      EXPECT_EQ(a["mouth_index"]["values"][t].get<double>(), 0);
      ++wallCells[id];
    }
  }
  int tunnels = 0;
  for (const auto& [id, f] : byId) {
    EXPECT_EQ(wallCells[id], f["wall_triangles"].get<std::size_t>()) << id;
    EXPECT_EQ(mouthCells[id] > 0, !f["noise"].get<bool>() && !f["mouths"].empty()) << id;
    tunnels += !f["noise"].get<bool>() && f["type"] == "tunnel";
  }
  EXPECT_EQ(tunnels, 1);  // the Y channel
}

TEST(Markers, PdbAndCmmMatchTheReport) {
  TempDir dir;
  const fs::path map = synthMap("blind-hole-block", "--size 12", dir);
  const fs::path pdb = dir / "m.pdb", cmm = dir / "m.cmm";
  const json rep = featuresReport(q(map) + " --iso 0 --markers " + q(pdb) + " --cmm " + q(cmm), dir);
  std::vector<json> mouths;
  for (const json& f : significant(rep))
    for (const json& m : f["mouths"]) mouths.push_back(m);
  ASSERT_EQ(mouths.size(), 1u);  // the blind hole
  const json& cp = rep["critical_points"];
  const std::size_t critical = cp["maxima"]["interior"].get<std::size_t>() + cp["maxima"]["exterior"].get<std::size_t>() +
                               cp["index2_saddles"]["interior"].get<std::size_t>() +
                               cp["index2_saddles"]["exterior"].get<std::size_t>() +
                               cp["index2_saddles"]["straddling"].get<std::size_t>();
  ASSERT_GT(critical, 0u);
  // PDB: fixed columns, chain A the mouths (B-factor the opening radius), chain B the critical points.
  std::map<char, std::vector<std::string>> chains;
  std::istringstream in(readText(pdb));
  for (std::string line; std::getline(in, line);)
    if (line.rfind("HETATM", 0) == 0) {
      ASSERT_EQ(line.size(), 78u) << line;
      chains[line[21]].push_back(line);
    }
  ASSERT_EQ(chains['A'].size(), mouths.size());
  ASSERT_EQ(chains['B'].size(), critical);
  for (std::size_t k = 0; k < mouths.size(); ++k) {
    const std::string& l = chains['A'][k];
    EXPECT_EQ(l.substr(17, 3), "MPK");
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(std::stod(l.substr(30 + 8 * c, 8)), mouths[k]["centroid"][c].get<double>(), 1e-3);
    EXPECT_NEAR(std::stod(l.substr(60, 6)), mouths[k]["opening_radius"].get<double>(), 0.005 + 1e-9);
  }
  std::map<std::string, std::size_t> classes;
  for (const std::string& l : chains['B']) ++classes[l.substr(17, 3)];
  EXPECT_EQ(classes["MXI"], cp["maxima"]["interior"].get<std::size_t>());
  EXPECT_EQ(classes["MXE"], cp["maxima"]["exterior"].get<std::size_t>());
  EXPECT_EQ(classes["S2S"], cp["index2_saddles"]["straddling"].get<std::size_t>());
  // CMM: the same two sets.
  const auto sets = readCmm(cmm);
  ASSERT_EQ(sets.size(), 2u);
  ASSERT_EQ(sets.at("mouths").size(), mouths.size());
  EXPECT_EQ(sets.at("critical_points").size(), critical);
  EXPECT_NEAR(sets.at("mouths")[0][7], mouths[0]["opening_radius"].get<double>(), 1e-3);
}

TEST(CurationScene, FilledPatchesAreBlueInPymolAndFlaggedInTheVtp) {
  TempDir dir;
  const fs::path map = synthMap("through-hole-block", "--size 12 --noise 0.6", dir);
  const fs::path pml = dir / "cu.pml", vtp = dir / "cu.vtp", ply = dir / "cu.ply", cxc = dir / "cu.cxc";
  const RunResult r = cli("curate " + q(map) + " --iso 0 --json -o " + q(ply) + " --pymol " + q(pml) + " --vtp " +
                              q(vtp) + " --chimerax " + q(cxc),
                          dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_FALSE(j["filled"].empty());  // noise bumps to fill
  MeshAttributes attr;
  const Mesh curated = readPly(ply, &attr);
  std::size_t blue = 0;
  for (int l : attr.faceLabels) blue += l == 1;
  ASSERT_GT(blue, 0u);
  // VTK sees the curated surface with the same filled cells.
  const json v = vtpSummary(vtp, dir);
  ASSERT_EQ(v["cells"], curated.triangles.size());
  ASSERT_EQ(v["points"], curated.vertices.size());
  std::size_t flagged = 0;
  for (std::size_t t = 0; t < curated.triangles.size(); ++t) {
    const double f = v["arrays"]["filled"]["values"][t];
    EXPECT_EQ(f, attr.faceLabels[t]);
    flagged += f == 1;
  }
  EXPECT_EQ(flagged, blue);
  // ChimeraX: pieces original_surface, curated_surface, filled; the filled piece is the blue cells.
  const auto pieces = checkChimeraxScript(cxc, map, 2);  // the kept tunnel's two mouths
  ASSERT_TRUE(pieces.count("filled"));
  EXPECT_EQ(pieces.at("filled").triangles.size(), blue);
  EXPECT_EQ(pieces.at("curated_surface").triangles.size(), curated.triangles.size() - blue);
  // PyMOL draws blue only from the filled patches.
  const std::vector<Rgb> refs{colors::kFilled, colors::kRest};
  const PngColors withFilled = render(pml, "disable curated_surface; ", refs, dir, "filled");
  EXPECT_GT(withFilled.counts[0], 0);
  const PngColors without = render(pml, "disable curated_surface; disable filled; ", refs, dir, "nofill");
  EXPECT_EQ(without.counts[0], 0);
}

TEST(ViewerOptions, BadPathsFailBeforeTheAnalysisAndWriteNothing) {
  TempDir dir;
  const fs::path map = synthMap("sphere", "--size 6", dir);
  const std::vector<std::pair<std::string, std::string>> bad{
      {"--pymol", (dir / "x.png").string()},
      {"--chimerax", (dir / "x.pml").string()},
      {"--vtp", (dir / "no such dir" / "x.vtp").string()},
      {"--markers", (dir / "x.cmm").string()},
      {"--cmm", (dir / "x.pdb").string()}};
  for (const auto& [option, path] : bad) {
    const RunResult r = cli("features " + q(map) + " --iso 0 -q " + option + " " + q(path), dir);
    EXPECT_NE(r.status, 0) << option;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) files += e.path() != map;
  EXPECT_EQ(files, 0u);
}

TEST(Vtp, MismatchedArrayThrowsAndLeavesNoFile) {
  TempDir dir;
  PolyData pd;
  pd.mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  pd.mesh.triangles = {{0, 1, 2}};
  pd.cellData.push_back({"x", CellArray::Type::Float64, 1, {1.0, 2.0}});
  EXPECT_THROW(writeVtp(pd, dir / "x.vtp"), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "x.vtp"));
  pd.cellData.front().values = {0.25};
  writeVtp(pd, dir / "x.vtp");
  const json v = vtpSummary(dir / "x.vtp", dir);
  EXPECT_EQ(v["cells"], 1);
  EXPECT_EQ(v["arrays"]["x"]["values"][0], 0.25);
}

}  // namespace
}  // namespace isocurate
