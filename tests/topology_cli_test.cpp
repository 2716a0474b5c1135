// The CLI: isocurate spectrum, select and surface --arc, checked against the library computed
// here (readMap, computeContourTree, topologySpectrum, selectIsovalue, extractIsosurface), and
// bad input: one line on stderr, non-zero exit, no output file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "isosurface/isosurface.hpp"
#include "topology/topology.hpp"
#include "volume/volume.hpp"
#include "cli_support.hpp"

namespace isocurate {
namespace {

namespace fs = std::filesystem;
const fs::path kData = ISOCURATE_DATA_DIR;
using testing::readText;
using testing::RunResult;
using testing::runCli;
using testing::TempDir;
using testing::expectOneLineError;


}  // namespace

TEST(SpectrumCommand, JsonAndCsvMatchTheLibrary) {
  TempDir dir;
  const fs::path map = kData / "emd_1832.map";
  const fs::path csv = dir / "spectrum.csv";
  const RunResult r = runCli("spectrum " + map.string() + " --samples 12 --json -o " + csv.string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const Volume v = readMap(map);
  const ContourTree t = computeContourTree(v);
  const std::vector<double> iso = spectrumSamples(t, 12);
  const auto rows = topologySpectrum(v, t, iso);
  ASSERT_EQ(j["rows"].size(), rows.size());
  for (std::size_t q = 0; q < rows.size(); ++q) {
    const auto& row = j["rows"][q];
    EXPECT_EQ(row["isovalue"].get<double>(), rows[q].isovalue);
    EXPECT_EQ(row["components"], rows[q].components);
    EXPECT_EQ(row["genus"], rows[q].genus);
    EXPECT_EQ(row["voids"], rows[q].voids);
    EXPECT_EQ(row["area"].get<double>(), rows[q].area);
    EXPECT_EQ(row["volume"].get<double>(), rows[q].volume);
    EXPECT_EQ(row["largest"]["arc"], rows[q].largestArc);
  }
  // CSV: header and one line per row, parseable back.
  std::istringstream in(readText(csv));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("isovalue,components,solids,genus,voids,area,volume", 0), 0u);
  int lines = 0;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::string cell;
    std::getline(cells, cell, ',');
    EXPECT_NEAR(std::stod(cell), rows[lines].isovalue, 1e-8 * std::abs(rows[lines].isovalue) + 1e-12);
    std::getline(cells, cell, ',');
    EXPECT_EQ(std::stoi(cell), rows[lines].components);
    ++lines;
  }
  EXPECT_EQ(lines, 12);
  // Critical values of a simplified tree, human table.
  const RunResult c = runCli("spectrum " + map.string() + " --critical --min-persistence 3sigma", dir);
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.out.find("after simplification"), std::string::npos) << c.out;
}

TEST(SelectCommand, RecommendedIsovalueMatchesTheLibrary) {
  TempDir dir;
  const fs::path map = kData / "betaGal_cryoEM_3.54A_vox.mrc";
  const RunResult r = runCli("select " + map.string() +
                                 " --components 1 --min-persistence 2sigma --min-volume 50000 "
                                 "--objective recommended --json",
                             dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const Volume v = readMap(map);
  const ContourTree t = computeContourTree(v);
  const ValueStats s = computeStats(v);
  const SimplifiedTree st = simplifyContourTree(t, v.voxelVolume(), {2 * s.rms, 50000});
  SelectionConstraints c;
  c.minComponents = c.maxComponents = 1;
  const Selection sel = selectIsovalue(v, t, st, c, SelectionObjective::ClosestToValue,
                                       defaultRecommendedLevel(v));
  EXPECT_EQ(j["isovalue"].get<double>(), sel.isovalue);
  EXPECT_EQ(j["chosen"], sel.chosen);
  ASSERT_EQ(j["intervals"].size(), sel.intervals.size());
  const auto& chosen = j["intervals"][sel.chosen];
  EXPECT_EQ(chosen["components"], 1);
  EXPECT_EQ(chosen["arcs"].size(), 1u);
  // The arc printed by select extracts with surface --arc: one component of the arc's genus.
  const int arc = chosen["arcs"][0];
  const RunResult sa = runCli("surface " + map.string() + " --iso " + std::to_string(sel.isovalue) +
                                  " --arc " + std::to_string(arc) + " --json -o " +
                                  (dir / "arc.ply").string(),
                              dir);
  ASSERT_EQ(sa.status, 0) << sa.err;
  const auto js = nlohmann::json::parse(sa.out);
  EXPECT_EQ(js["components"], 1);
  EXPECT_EQ(js["selection"]["mode"], "arc");
  EXPECT_EQ(js["genus"], t.arcs[arc].genus());
  EXPECT_EQ(js["genus"], js["selection"]["arc_genus"]);
  EXPECT_TRUE(fs::exists(dir / "arc.ply"));
  // Human output names the recommended isovalue.
  const RunResult h = runCli("select " + map.string() + " --components 1 --min-persistence 2sigma", dir);
  ASSERT_EQ(h.status, 0) << h.err;
  EXPECT_NE(h.out.find("recommended isovalue"), std::string::npos) << h.out;
}

TEST(SelectCommand, AModelIsMadeIntoADensity) {
  // Gramicidin A: one component at the density's documented level.
  TempDir dir;
  const fs::path model = kData / "1GRM_gramicidinA_model1.pdb";
  const RunResult r = runCli("select " + model.string() + " --components 1 --objective recommended --json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["target"].get<double>(), 1.0);  // the vdw density's level (density.hpp)
  EXPECT_EQ(j["intervals"][j["chosen"].get<int>()]["components"], 1);
}

TEST(TopologyCommands, BadInputFailsWithOneLineAndNoOutput) {
  TempDir dir;
  const fs::path map = kData / "emd_3197.map";
  const fs::path csv = dir / "out.csv";
  // A constant map.
  const fs::path flat = dir / "flat.mrc";
  writeMrc(makeVolume({4, 4, 4}, {1, 1, 1}, {}, 2.0f), flat);
  expectOneLineError(runCli("spectrum " + flat.string() + " -o " + csv.string(), dir), "constant");
  expectOneLineError(runCli("select " + flat.string() + " --components 1", dir), "constant");
  EXPECT_FALSE(fs::exists(csv));
  // A missing file, a model file, a truncated map.
  expectOneLineError(runCli("spectrum " + (dir / "none.mrc").string(), dir), "none.mrc");
  expectOneLineError(runCli("select " + (dir / "notes.txt").string(), dir), "neither a map");
  const std::string bytes = readText(map);
  {
    std::ofstream cut(dir / "cut.map", std::ios::binary);
    cut.write(bytes.data(), std::streamsize(bytes.size() / 2));
  }
  expectOneLineError(runCli("spectrum " + (dir / "cut.map").string() + " -o " + csv.string(), dir), "cut.map");
  EXPECT_FALSE(fs::exists(csv));
  // Options out of range.
  expectOneLineError(runCli("select " + map.string() + " --iso-min 1000", dir), "outside the data range");
  expectOneLineError(runCli("select " + map.string() + " --min-persistence -1", dir), "--min-persistence");
  expectOneLineError(runCli("select " + map.string() + " --objective closest", dir), "--target");
  expectOneLineError(runCli("select " + map.string() + " --contains 1e6,0,0", dir), "outside the map");
  expectOneLineError(runCli("select " + map.string() + " --components 1000000", dir), "no isovalue");
  expectOneLineError(runCli("spectrum " + map.string() + " --samples 5 --critical", dir), "alternatives");
  // surface --arc: an arc that does not exist, one that does not cross the isovalue.
  expectOneLineError(runCli("surface " + map.string() + " --arc 999999 -o " + (dir / "a.ply").string(), dir), "no contour tree arc");
  EXPECT_FALSE(fs::exists(dir / "a.ply"));
  const Volume v = readMap(map);
  const ContourTree t = computeContourTree(v);
  const double iso = t.maxValue - 1e-3 * (t.maxValue - t.minValue);
  int notCrossing = 0;
  while (t.crosses(notCrossing, iso)) ++notCrossing;
  expectOneLineError(runCli("surface " + map.string() + " --iso " + std::to_string(iso) + " --arc " +
                                std::to_string(notCrossing),
                            dir),
                     "spans isovalues");
}

}  // namespace isocurate
