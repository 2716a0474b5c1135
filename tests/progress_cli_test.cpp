// Progress and messages (issue 6): on a terminal, long steps show "stage  NN%  T s" on stderr;
// with pipes or --quiet nothing of the kind; with --json standard output is the JSON alone.
// The terminal is a pseudo-terminal from util-linux `script` (script -qc CMD /dev/null runs CMD
// with stdin/stdout/stderr on a fresh pty and copies what it writes to its own stdout).
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "cli_support.hpp"

namespace isocurate {
namespace {

using namespace isocurate::testing;

const std::string kModel = std::string(ISOCURATE_SAMPLE_DIR) + "/1GRM.pdb";

/// Runs `isocurate ARGS` on a pseudo-terminal; returns what the terminal showed.
std::string onTerminal(const std::string& args, const TempDir& dir) {
  const std::string inner = std::string(ISOCURATE_BINARY) + " " + args;
  const fs::path shown = dir / "terminal.txt";
  const std::string cmd = "script -qec " + shellQuote(inner) + " /dev/null > " + shown.string() + " 2>&1 < /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return readText(shown);
}

/// Progress lines as terminalProgress draws them: carriage return, clear line, stage, percent,
/// elapsed seconds.
const std::regex kProgress(R"(\r\x1b\[K([A-Za-z][A-Za-z ]*[a-z]) +(\d+)%  +\d+\.\d s)");

std::vector<std::string> stagesShown(const std::string& text) {
  std::vector<std::string> stages;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), kProgress); it != std::sregex_iterator(); ++it)
    if ((*it)[2] == "100") stages.push_back((*it)[1]);
  return stages;
}

bool has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

}  // namespace

TEST(ProgressCli, ATerminalShowsEveryStepAndJsonStaysClean) {
  TempDir dir("isocurate_progress");
  const fs::path json = dir / "report.json";
  // stdout to a file, stderr on the terminal: the progress goes to the terminal, the JSON to the file.
  const std::string shown = onTerminal("features " + kModel + " --json > " + json.string(), dir);
  const std::vector<std::string> stages = stagesShown(shown);
  for (const char* s : {"density", "isosurface", "flow complex", "features"}) EXPECT_TRUE(has(stages, s)) << s << "\n" << shown;
  const std::string out = readText(json);
  ASSERT_FALSE(out.empty());
  const auto j = nlohmann::json::parse(out);  // throws on anything but JSON
  EXPECT_EQ(j["schema"], "isocurate-features");
  EXPECT_EQ(out.find('\r'), std::string::npos);
  EXPECT_EQ(out.find('%'), std::string::npos);
}

TEST(ProgressCli, QuietOnATerminalShowsNoProgress) {
  TempDir dir("isocurate_progress");
  const std::string shown = onTerminal("features " + kModel + " --quiet", dir);
  EXPECT_TRUE(stagesShown(shown).empty()) << shown;
  EXPECT_EQ(shown.find('\r' + std::string("\x1b[K")), std::string::npos) << shown;
}

TEST(ProgressCli, PipesGetNoProgressAndJsonIsTheWholeStdout) {
  TempDir dir("isocurate_progress");
  const RunResult r = runCli("features " + kModel + " --json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(stagesShown(r.err).empty()) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["schema"], "isocurate-features");
  // The human table without --json goes to stdout, still without progress on stderr.
  const RunResult table = runCli("features " + kModel, dir);
  ASSERT_EQ(table.status, 0) << table.err;
  EXPECT_NE(table.out.find("features "), std::string::npos) << table.out;
  EXPECT_TRUE(stagesShown(table.err).empty()) << table.err;
}

}  // namespace isocurate
