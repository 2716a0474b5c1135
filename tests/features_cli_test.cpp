// `isocurate features --importance` and `isocurate curate` with its cut-offs, run as a user
// would on generator shapes (DESIGN.md §8) with known features: which features rank where,
// which are filled, the curated genus and components, and the curated map read back through
// `features` (issue 5: the removed features are gone, the kept ones are all there).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace isocurate {
namespace {

using nlohmann::json;
using namespace isocurate::testing;

/// The shapes, written once for the suite (size 16 Å, 1 Å grid): the ball's three blind holes
/// are pockets of about 420, 230 and 100 Å³; the block's hole is a 2-mouth tunnel of about
/// 770 Å³ (mouth area ≈ 100 Å²); the hollow ball's cavity is a void of about 2100 Å³.
class FeaturesCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("isocurate_features_cli_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    for (const char* shape : {"ball-with-blind-holes", "through-hole-block", "hollow-ball"}) {
      const std::string cmd = std::string(ISOCURATE_BINARY) + " synth " + shape + " --size 16 -q -o " +
                              (*dir_ / (std::string(shape) + ".mrc")).string();
      ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    }
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static std::string map(const char* shape) { return (*dir_ / (std::string(shape) + ".mrc")).string(); }

  json features(const std::string& input, const std::string& options = "") {
    const RunResult r = runCli("features " + input + " --iso 0 --json " + options, tmp_);
    EXPECT_EQ(r.status, 0) << r.err;
    return r.status == 0 ? json::parse(r.out) : json();
  }

  /// `curate` with a report: the report's features (with their noise flags) and its curation.
  json curate(const char* shape, const std::string& options) {
    const fs::path report = tmp_ / "report.json";
    const RunResult r = runCli("curate " + map(shape) + " --iso 0 -q --report " + report.string() + " " + options, tmp_);
    EXPECT_EQ(r.status, 0) << r.err;
    if (r.status != 0) return json();
    json j = json::parse(readText(report));
    fs::remove(report);
    return j;
  }

  static fs::path* dir_;
  TempDir tmp_{"isocurate_features_cli"};
};

fs::path* FeaturesCli::dir_ = nullptr;

std::vector<const json*> significant(const json& report) {
  std::vector<const json*> out;
  for (const json& f : report["features"])
    if (!f["noise"].get<bool>()) out.push_back(&f);
  return out;
}

std::set<int> ids(const json& list) {
  std::set<int> s;
  for (const json& v : list) s.insert(v.get<int>());
  return s;
}

/// What curation must fill: exactly the noise features that are not bridging.
std::set<int> noiseIds(const json& report) {
  std::set<int> s;
  for (const json& f : report["features"])
    if (f["noise"].get<bool>() && !f["bridging"].get<bool>()) s.insert(f["id"].get<int>());
  return s;
}

const json& byId(const json& report, int id) {
  for (const json& f : report["features"])
    if (f["id"] == id) return f;
  throw std::runtime_error("no feature " + std::to_string(id));
}

double num(const json& f, const char* key) { return f[key].get<double>(); }

/// The ranking is by the reported importance (non-increasing), ids are the ranks, and each
/// feature's importance is `expected` of its attributes.
template <class F>
void expectRankedBy(const json& report, F expected) {
  const json& fs = report["features"];
  ASSERT_FALSE(fs.empty());
  for (std::size_t k = 0; k < fs.size(); ++k) {
    EXPECT_EQ(fs[k]["id"], int(k) + 1);
    EXPECT_NEAR(num(fs[k], "importance"), expected(fs[k]), 1e-9 * (1 + std::abs(expected(fs[k]))));
    if (k > 0) EXPECT_GE(num(fs[k - 1], "importance"), num(fs[k], "importance"));
  }
}

/// The curated map contoured again has the curated surface's topology, and its volume grew by
/// what the curation filled (within 10%): the raised samples fill the regions, not just touch them.
void expectFillReproduced(const json& curated, const json& again) {
  const json& after = curated["curation"]["after"];
  EXPECT_EQ(again["surface"]["genus"], after["genus"]);
  EXPECT_EQ(again["surface"]["components"], after["components"]);
  const double filled = num(after, "volume") - num(curated["surface"], "volume");
  EXPECT_GT(filled, 0);
  EXPECT_NEAR(num(again["surface"], "volume") - num(curated["surface"], "volume"), filled, 0.1 * filled);
}

}  // namespace

// The sampling default follows the grid (issue 4): on a 0.5 Å grid the feature-sensitive
// sampling, at most half the marching-tetrahedra vertices with the full sampling's features (the
// three blind holes: same class, mouths, centroid within 1 Å, volume within 15%); on the 1 Å grid
// every vertex; any sampling option given replaces the default (--decimate 0: full sampling).
TEST_F(FeaturesCli, SamplingDefaultFollowsTheGrid) {
  const fs::path fine = tmp_ / "fine.mrc";
  ASSERT_EQ(runCli("synth ball-with-blind-holes --size 16 --spacing 0.5 -q -o " + fine.string(), tmp_).status, 0);
  const json sparse = features(fine.string());
  const json full = features(fine.string(), "--decimate 0");
  const json coarse = features(map("ball-with-blind-holes"));
  ASSERT_FALSE(sparse.is_null() || full.is_null() || coarse.is_null());
  for (const char* key : {"decimate", "feature_sensitivity", "keep_below"}) {
    EXPECT_EQ(num(full["sampling"], key), 0.0) << key;
    EXPECT_EQ(num(coarse["sampling"], key), 0.0) << key;
  }
  EXPECT_EQ(num(sparse["sampling"], "decimate"), 3.0);
  EXPECT_EQ(num(sparse["sampling"], "feature_sensitivity"), 0.2);
  EXPECT_EQ(num(sparse["sampling"], "keep_below"), 2.5);
  for (const json* j : {&sparse, &full, &coarse}) EXPECT_TRUE((*j)["sampling"]["ok"].get<bool>());
  EXPECT_LE(num(sparse["sampling"], "samples"), 0.5 * num(sparse["sampling"], "isosurface_vertices"));
  // Welding merges near-duplicate vertices (here 15% of them): the full sampling keeps the rest.
  EXPECT_GE(num(full["sampling"], "samples"), 0.75 * num(full["sampling"], "isosurface_vertices"));
  EXPECT_LE(num(sparse["sampling"], "samples"), 0.5 * num(full["sampling"], "samples"));
  const auto a = significant(full), b = significant(sparse);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    const json &f = *a[k], &g = *b[k];
    EXPECT_EQ(f["type"], g["type"]);
    EXPECT_EQ(f["mouths"].size(), g["mouths"].size());
    double d2 = 0;
    for (int c = 0; c < 3; ++c) d2 += std::pow(f["centroid"][c].get<double>() - g["centroid"][c].get<double>(), 2);
    EXPECT_LT(std::sqrt(d2), 1.0) << "feature " << k + 1;
    EXPECT_NEAR(num(g, "volume"), num(f, "volume"), 0.15 * num(f, "volume")) << "feature " << k + 1;
  }
}

TEST_F(FeaturesCli, ImportanceExpressionChangesTheRanking) {
  const std::string ball = map("ball-with-blind-holes");
  const json byVolume = features(ball);
  EXPECT_EQ(byVolume["importance"], "volume");
  expectRankedBy(byVolume, [](const json& f) { return num(f, "volume"); });
  const std::vector<const json*> sig = significant(byVolume);
  ASSERT_EQ(sig.size(), 3u);  // the three blind holes, largest first
  EXPECT_GT(num(*sig[0], "volume"), num(*sig[1], "volume"));
  EXPECT_GT(num(*sig[1], "volume"), num(*sig[2], "volume"));
  EXPECT_EQ((*sig[0])["id"], 1);

  // Reversed by a custom expression: the same three pockets (noise is decided by the cut-off,
  // not by the rank), now smallest first and after the tiny noise pockets.
  const json reversed = features(ball, "--importance '0 - volume'");
  EXPECT_EQ(reversed["importance"], "0 - volume");
  expectRankedBy(reversed, [](const json& f) { return -num(f, "volume"); });
  const std::vector<const json*> rsig = significant(reversed);
  ASSERT_EQ(rsig.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(num(*rsig[k], "volume"), num(*sig[2 - k], "volume"));
  EXPECT_GT((*rsig[0])["id"].get<int>(), 3);

  // An expression over several attributes, evaluated per feature as documented.
  const json mixed = features(ball, "--importance '2*mouth_area + depth - volume/100 + 5*is_pocket'");
  expectRankedBy(mixed, [](const json& f) {
    return 2 * num(f, "mouth_area") + num(f, "depth") - num(f, "volume") / 100 + 5 * (f["type"] == "pocket");
  });
  // A built-in.
  expectRankedBy(features(ball, "--importance opening_radius"), [](const json& f) { return num(f, "opening_radius"); });
}

TEST_F(FeaturesCli, InvalidImportanceExpressionIsAOneLineError) {
  const fs::path report = tmp_ / "report.json";
  for (const std::string& bad : {"volume +* 2", "no_such_attribute * 2", "(volume"}) {
    const RunResult r =
        runCli("features " + map("ball-with-blind-holes") + " --iso 0 --json -o " + report.string() + " --importance " +
                   shellQuote(bad),
               tmp_);
    expectOneLineError(r, "importance expression '" + bad + "'");
    EXPECT_FALSE(fs::exists(report));
  }
  const RunResult r = runCli("curate " + map("ball-with-blind-holes") + " --iso 0 --noise-expression 'depth >'", tmp_);
  expectOneLineError(r, "--noise-expression");
}

TEST_F(FeaturesCli, CurateMinVolumeFillsTheSmallPocket) {
  const json j = curate("ball-with-blind-holes", "--min-volume 150");
  const std::vector<const json*> sig = significant(j);
  ASSERT_EQ(sig.size(), 2u);  // 420 and 230 Å³ stay; the 100 Å³ pocket is now noise
  for (const json& f : j["features"]) EXPECT_EQ(f["noise"].get<bool>(), num(f, "volume") < 150) << f["id"];
  const std::set<int> filled = ids(j["curation"]["filled"]);
  EXPECT_EQ(filled, noiseIds(j));
  EXPECT_TRUE(filled.count(3));
  EXPECT_FALSE(filled.count(1) || filled.count(2));
  // Filling pockets leaves the topology.
  EXPECT_EQ(j["curation"]["after"]["genus"], 0);
  EXPECT_EQ(j["curation"]["after"]["components"], 1);
  EXPECT_TRUE(j["curation"]["after"]["closed_manifold"].get<bool>());
  EXPECT_GT(num(j["curation"]["after"], "volume"), num(j["surface"], "volume") + 0.8 * num(byId(j, 3), "volume"));
}

TEST_F(FeaturesCli, CurateKeepTopAndKeep) {
  const json top = curate("ball-with-blind-holes", "--keep-top 2");
  std::set<int> filled = ids(top["curation"]["filled"]);
  EXPECT_EQ(filled, noiseIds(top));
  EXPECT_TRUE(filled.count(3));
  EXPECT_FALSE(filled.count(1) || filled.count(2));
  for (const json& f : top["features"])
    if (f["id"].get<int>() > 2) EXPECT_TRUE(f["noise"].get<bool>()) << f["id"];

  // --keep overrides every cut-off for the ids it names.
  const json kept = curate("ball-with-blind-holes", "--keep-top 2 --keep 3");
  filled = ids(kept["curation"]["filled"]);
  EXPECT_EQ(filled, noiseIds(kept));
  EXPECT_FALSE(filled.count(1) || filled.count(2) || filled.count(3));
  EXPECT_TRUE(filled.count(4));  // the first noise pocket is still filled
  EXPECT_EQ(significant(kept).size(), 3u);
}

TEST_F(FeaturesCli, CurateCutOffsOnATunnelAndAVoid) {
  // The block's hole: 2 mouths, so filling it lowers the genus by 1.
  const json small = curate("through-hole-block", "--min-volume 1000");
  ASSERT_EQ(small["features"][0]["type"], "tunnel");
  ASSERT_LT(num(small["features"][0], "volume"), 1000);
  EXPECT_TRUE(ids(small["curation"]["filled"]).count(1));
  EXPECT_EQ(small["curation"]["before"]["genus"], 1);
  EXPECT_EQ(small["curation"]["after"]["genus"], 0);
  EXPECT_EQ(small["curation"]["after"]["components"], 1);
  EXPECT_TRUE(small["curation"]["after"]["closed_manifold"].get<bool>());

  const json keep = curate("through-hole-block", "--min-volume 1000 --keep 1");
  EXPECT_FALSE(ids(keep["curation"]["filled"]).count(1));
  EXPECT_EQ(keep["curation"]["after"]["genus"], 1);

  // Mouth area: about 100 Å² in all.
  const json narrow = curate("through-hole-block", "--min-mouth-area 150");
  EXPECT_TRUE(ids(narrow["curation"]["filled"]).count(1));
  EXPECT_EQ(narrow["curation"]["after"]["genus"], 0);
  const json wide = curate("through-hole-block", "--min-mouth-area 50");
  EXPECT_FALSE(ids(wide["curation"]["filled"]).count(1));
  EXPECT_EQ(wide["curation"]["after"]["genus"], 1);

  // The hollow ball's void: filling it removes the inner component.
  const json hollow = curate("hollow-ball", "--min-volume 5000");
  ASSERT_EQ(hollow["features"][0]["type"], "void");
  EXPECT_TRUE(ids(hollow["curation"]["filled"]).count(1));
  EXPECT_EQ(hollow["curation"]["before"]["components"], 2);
  EXPECT_EQ(hollow["curation"]["after"]["components"], 1);
  EXPECT_TRUE(hollow["curation"]["after"]["closed_manifold"].get<bool>());
}

TEST_F(FeaturesCli, DetectingAgainOnTheCuratedMapFindsTheKeptFeaturesOnly) {
  // Keep the two largest pockets; the third and the noise are filled in the map.
  const fs::path curated = tmp_ / "curated.mrc";
  const json before = curate("ball-with-blind-holes", "--keep-top 2 --map " + curated.string());
  ASSERT_TRUE(fs::exists(curated));
  const json again = features(curated.string());
  expectFillReproduced(before, again);
  const std::vector<const json*> sig = significant(again);
  ASSERT_EQ(sig.size(), 2u);
  auto dist = [](const json& a, const json& b) {
    double d = 0;
    for (int k = 0; k < 3; ++k) d += std::pow(a["centroid"][k].get<double>() - b["centroid"][k].get<double>(), 2);
    return std::sqrt(d);
  };
  // All the kept ones, where they were and about as large.
  for (int id : {1, 2}) {
    const json& kept = byId(before, id);
    const auto found = std::find_if(sig.begin(), sig.end(), [&](const json* f) { return dist(*f, kept) < 2.0; });
    ASSERT_NE(found, sig.end()) << "kept pocket " << id << " not found again";
    EXPECT_NEAR(num(**found, "volume"), num(kept, "volume"), 0.15 * num(kept, "volume"));
    EXPECT_EQ((**found)["type"], "pocket");
  }
  // None of the removed ones: nothing of the filled pocket's size anywhere near it.
  const json& removed = byId(before, 3);
  for (const json& f : again["features"])
    if (dist(f, removed) < num(removed, "depth")) EXPECT_LT(num(f, "volume"), 0.1 * num(removed, "volume")) << f["id"];

  // The filled tunnel does not come back either.
  const fs::path blockMap = tmp_ / "block.mrc";
  const json block = curate("through-hole-block", "--min-volume 1000 --map " + blockMap.string());
  const json blockAgain = features(blockMap.string());
  EXPECT_EQ(blockAgain["surface"]["genus"], 0);
  expectFillReproduced(block, blockAgain);
  for (const json& f : blockAgain["features"]) {
    EXPECT_TRUE(f["noise"].get<bool>() || f["type"] != "tunnel") << f["id"];
    // The raised samples sit a fraction of a voxel inside the new level set, not on it: no
    // near-flat cells with infinite circumradii (null in JSON).
    EXPECT_TRUE(f["inscribed_radius"].is_number() && f["length"].is_number()) << f.dump().substr(0, 300);
  }
}

}  // namespace isocurate
