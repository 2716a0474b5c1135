// `isocurate synth`: the map it writes is makeShape's volume, the truth JSON matches the library
// truth, and bad requests fail with one line and no files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "synth/synth.hpp"
#include "volume/volume.hpp"

using namespace isocurate;
namespace fs = std::filesystem;

namespace {

struct CliRun {
  int status = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class SynthCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("isocurate_synth_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs the CLI with arguments (already shell-quoted where needed); stdout captured, stderr
  /// to a file.
  CliRun run(const std::string& args) {
    const fs::path errFile = dir_.parent_path() / (dir_.filename().string() + ".stderr");
    const std::string cmd = std::string(ISOCURATE_BINARY) + " " + args + " 2>" + errFile.string();
    CliRun r;
    FILE* pipe = ::popen(cmd.c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buf;
    std::size_t n;
    while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
    const int status = ::pclose(pipe);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.err = slurp(errFile);
    fs::remove(errFile);
    return r;
  }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
};

}  // namespace

TEST_F(SynthCli, WritesTheShapesMapAndTruth) {
  const fs::path map = dir_ / "hole.mrc", truth = dir_ / "hole.json";
  const CliRun r =
      run("synth through-hole-block -o " + map.string() + " --truth " + truth.string() +
          " --json --spacing 0.8 --rotate 10,20,30 --offset 0.1,0.2,0.3 --noise 0.5 "
          "--seed 7");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // stdout holds the JSON and nothing else
  EXPECT_EQ(nlohmann::json::parse(slurp(truth)), j);

  ShapeOptions o;
  o.kind = ShapeKind::ThroughHoleBlock;
  o.spacing = 0.8;
  o.rotationDeg = {10, 20, 30};
  o.offset = {0.1, 0.2, 0.3};
  o.noise = 0.5;
  o.seed = 7;
  const Shape s = makeShape(o);
  EXPECT_EQ(j["shape"], "through-hole-block");
  EXPECT_EQ(j["truth"]["genus"], 1);
  EXPECT_EQ(j["truth"]["components"], 1);
  EXPECT_EQ(j["truth"]["noise_bumps"], s.truth.noiseBumps);
  EXPECT_TRUE(j["truth"]["volume"].is_null());  // no closed form with bumps
  ASSERT_EQ(j["truth"]["features"].size(), 1u);
  const auto& f = j["truth"]["features"][0];
  EXPECT_EQ(f["type"], "tunnel");
  EXPECT_EQ(f["mouths"], 2);
  EXPECT_DOUBLE_EQ(f["volume"].template get<double>(), s.truth.features[0].volume);
  for (int a = 0; a < 3; ++a) {
    EXPECT_DOUBLE_EQ(f["center"][a].template get<double>(), s.truth.features[0].center[a]);
    EXPECT_EQ(j["grid"]["dims"][a], s.volume.dims[a]);
  }

  // The map is the library's volume, sample for sample, where the library puts it.
  const Volume v = readMap(map);
  ASSERT_EQ(v.dims, s.volume.dims);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(v.origin[a], s.volume.origin[a], 1e-4);
    EXPECT_NEAR(v.spacing()[a], 0.8, 1e-6);
  }
  EXPECT_EQ(v.values, s.volume.values);
  EXPECT_EQ(files(), (std::vector<std::string>{"hole.json", "hole.mrc"}));
}

TEST_F(SynthCli, PrintsAReadableSummaryAndTheList) {
  const CliRun r = run("synth y-channel-block");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("genus 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 mouths"), std::string::npos) << r.out;
  const CliRun list = run("synth --list");
  ASSERT_EQ(list.status, 0);
  for (const auto& name : shapeNames()) EXPECT_NE(list.out.find(name), std::string::npos);
  const CliRun listJson = run("synth --list --json");
  ASSERT_EQ(listJson.status, 0);
  EXPECT_EQ(nlohmann::json::parse(listJson.out).size(), shapeNames().size());
  EXPECT_TRUE(files().empty());  // nothing written without -o / --truth
}

TEST_F(SynthCli, BadRequestsFailWithOneLineAndNoFiles) {
  auto expectFailure = [&](const std::string& args, const std::string& problem) {
    const CliRun r = run(args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_NE(r.err.find(problem), std::string::npos) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args << ": " << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  const std::string out =
      " -o " + (dir_ / "m.mrc").string() + " --truth " + (dir_ / "m.json").string();
  expectFailure("synth ball-with-blind-holes --spacing 2" + out, "too coarse");
  expectFailure("synth sphere --noise 5" + out, "noise amplitude");
  expectFailure("synth cube" + out, "unknown shape 'cube'");
  expectFailure("synth sphere --size -3" + out, "size must be positive");
  expectFailure("synth sphere -o " + (dir_ / "m.vti").string(), "unsupported map format");
  EXPECT_TRUE(files().empty());
  // The map cannot be written (its parent is a file): the truth written first goes too.
  std::ofstream(dir_ / "plain") << "x";
  expectFailure("synth sphere -o " + (dir_ / "plain" / "m.mrc").string() + " --truth " +
                    (dir_ / "t.json").string(),
                (dir_ / "plain" / "m.mrc").string());
  EXPECT_EQ(files(), std::vector<std::string>{"plain"});
}
