#pragma once
// Running the isocurate binary from a test: a scratch directory per test, stdout and stderr
// captured to files (so neither is a terminal), the exit status.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace isocurate::testing {

namespace fs = std::filesystem;

/// A fresh directory named after the running test, removed afterwards.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "isocurate") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            (prefix + "_" + info->test_suite_name() + "_" + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path operator/(const std::string& name) const { return path_ / name; }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

inline std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Single-quotes an argument for /bin/sh.
inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct RunResult {
  int status = -1;
  std::string out, err;
};

/// Runs the shell command `cmd` with stdout and stderr redirected to files in `dir` (so
/// neither is a terminal) and returns both with the exit status.
inline RunResult runShell(const std::string& cmd, const TempDir& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const int raw = std::system((cmd + " > " + shellQuote(out.string()) + " 2> " + shellQuote(err.string())).c_str());
  RunResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = readText(out);
  r.err = readText(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

/// Runs `isocurate ARGS` (ARGS already shell-quoted where needed), as runShell does.
inline RunResult runCli(const std::string& args, const TempDir& dir) {
  return runShell(std::string(ISOCURATE_BINARY) + " " + args, dir);
}

/// Bad input: non-zero exit, nothing on stdout, one line on stderr holding `needle`.
inline void expectOneLineError(const RunResult& r, const std::string& needle) {
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

}  // namespace isocurate::testing
