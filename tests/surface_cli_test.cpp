// The CLI: isocurate surface. The report it prints is checked against the library computed
// here independently (readMap, padVolume, extractIsosurface, analyzeMesh), the mesh it writes
// is read back, and bad input must leave no output file behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "density/density.hpp"
#include "isosurface/isosurface.hpp"
#include "output/output.hpp"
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

TEST(SurfaceCommand, JsonReportMatchesTheLibraryAndTheWrittenMesh) {
  TempDir dir;
  const fs::path map = kData / "emd_1832.map";
  const fs::path ply = dir / "s.ply";
  const double iso = 0.3;
  const RunResult r = runCli("surface " + map.string() + " --iso 0.3 -o " + ply.string() + " --json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // nothing but JSON on stdout

  const Volume v = padVolume(readMap(map));
  const Mesh m = extractIsosurface(v, iso);
  const MeshTopology t = analyzeMesh(m);
  EXPECT_EQ(j["vertices"], t.vertices);
  EXPECT_EQ(j["triangles"], t.triangles);
  EXPECT_EQ(j["components"], int(t.components.size()));
  EXPECT_EQ(j["euler"], t.euler);
  EXPECT_EQ(j["genus"], t.totalGenus());
  EXPECT_EQ(j["boundary_edges"], 0);
  EXPECT_EQ(j["non_manifold_edges"], 0);
  EXPECT_EQ(j["closed_manifold"], true);
  EXPECT_NEAR(j["area"].get<double>(), t.area, 1e-9 * t.area);
  EXPECT_NEAR(j["volume"].get<double>(), t.volume, 1e-9 * t.volume);
  ASSERT_EQ(j["component_list"].size(), t.components.size());
  EXPECT_EQ(j["genus_per_component"][0], t.components[0].genus);

  const Mesh back = readPly(ply);
  EXPECT_EQ(back.vertices.size(), m.vertices.size());
  EXPECT_EQ(back.triangles, m.triangles);
  const MeshTopology bt = analyzeMesh(back);
  EXPECT_TRUE(bt.closedManifold());
  EXPECT_EQ(bt.euler, t.euler);
}

TEST(SurfaceCommand, ComponentSelection) {
  TempDir dir;
  const fs::path map = kData / "3PQR_xray_density.ccp4.gz";
  const RunResult all = runCli("surface " + map.string() + " --json", dir);
  ASSERT_EQ(all.status, 0) << all.err;
  const auto ja = nlohmann::json::parse(all.out);
  ASSERT_GT(ja["components"].get<int>(), 1);
  EXPECT_EQ(ja["output"], nullptr);

  const RunResult largest = runCli("surface " + map.string() + " --largest --json -o " +
                                       (dir / "l.off").string(), dir);
  ASSERT_EQ(largest.status, 0) << largest.err;
  const auto jl = nlohmann::json::parse(largest.out);
  EXPECT_EQ(jl["components"], 1);
  EXPECT_EQ(jl["surface_components"], ja["components"]);
  EXPECT_EQ(jl["triangles"], ja["component_list"][0]["triangles"]);
  EXPECT_EQ(jl["genus"], ja["component_list"][0]["genus"]);
  EXPECT_TRUE(fs::exists(dir / "l.off"));

  // A point far outside the map: the nearest surface, some component; the report is of it.
  const RunResult at = runCli("surface " + map.string() + " --component-at 0,0,0 --json", dir);
  ASSERT_EQ(at.status, 0) << at.err;
  const auto jt = nlohmann::json::parse(at.out);
  const int c = jt["selection"]["component"];
  EXPECT_EQ(jt["components"], 1);
  EXPECT_EQ(jt["triangles"], ja["component_list"][c]["triangles"]);

  EXPECT_NE(runCli("surface " + map.string() + " --largest --component-at 1,2,3", dir).status, 0);
}

TEST(SurfaceCommand, AtomicModelThroughItsDensity) {
  TempDir dir;
  const fs::path pdb = kData / "1GRM_gramicidinA_model1.pdb";
  const RunResult r = runCli("surface " + pdb.string() + " --json -o " + (dir / "g.obj").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["input_kind"], "model");
  // The same pipeline in the library: default density, its documented level.
  const DensityOptions opt;
  const Volume v = padVolume(synthesizeDensity(readModel(pdb), opt));
  const MeshTopology t = analyzeMesh(extractIsosurface(v, defaultIsovalue(opt)));
  EXPECT_EQ(j["isovalue"].get<double>(), defaultIsovalue(opt));
  EXPECT_EQ(j["triangles"], t.triangles);
  EXPECT_EQ(j["euler"], t.euler);
  EXPECT_EQ(j["closed_manifold"], true);
  EXPECT_TRUE(fs::exists(dir / "g.obj"));
}

TEST(SurfaceCommand, HumanReport) {
  TempDir dir;
  const RunResult r = runCli("surface " + (kData / "betaGal_cryoEM_3.54A_vox.mrc").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("closed 2-manifold"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Euler characteristic"), std::string::npos);
  EXPECT_NE(r.out.find("genus"), std::string::npos);
}

TEST(SurfaceCommand, BadInputFailsWithOneLineAndNoOutput) {
  TempDir dir;
  // A truncated map.
  const std::string bytes = readText(kData / "emd_3197.map");
  {
    std::ofstream out(dir / "cut.map", std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size() / 2));
  }
  { std::ofstream(dir / "notes.txt") << "not a structure\n"; }
  struct Bad {
    std::string args, output, mention;
  };
  const std::string good = (kData / "emd_3197.map").string();
  for (const Bad& b : {Bad{(dir / "cut.map").string(), "a.ply", "cut.map"},
                       Bad{good + " --iso 1e6", "b.ply", "no surface"},
                       Bad{good, "c.xyz", "unknown mesh format"},
                       Bad{(dir / "missing.map").string(), "d.ply", "missing.map"},
                       Bad{(dir / "notes.txt").string(), "e.ply", "neither a map"},
                       Bad{good + " --spacing 0", "f.ply", "--spacing"}}) {
    const fs::path out = dir / b.output;
    const RunResult r = runCli("surface " + b.args + " -o " + out.string(), dir);
    EXPECT_NE(r.status, 0) << b.args;
    EXPECT_FALSE(fs::exists(out)) << b.args;
    EXPECT_NE(r.err.find(b.mention), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

}  // namespace
}  // namespace isocurate
