#include "cli.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

namespace isocurate::cli {

void addInputArgument(CLI::App& cmd, std::string& input) {
  cmd.add_option("input", input,
                 "Map (.mrc .map .ccp4 [.gz], .vti) or atomic model (.pdb .ent .cif .mmcif [.gz]; its "
                 "density is synthesized, protein atoms only by default)")
      ->required();
}

void addCommonOptions(CLI::App& cmd, CommonOptions& opt) {
  cmd.add_flag("--json", opt.json, "Print the machine-readable result on standard output");
  cmd.add_flag("-q,--quiet", opt.quiet, "No progress or summary on standard error");
}

ProgressFn terminalProgress(const CommonOptions& opt) {
  if (opt.quiet || !isatty(STDERR_FILENO)) return {};
  struct State {
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point last{};
    std::string stage;
  };
  auto state = std::make_shared<State>();
  return [state](std::string_view stage, double fraction) {
    const auto now = std::chrono::steady_clock::now();
    const bool newStage = stage != state->stage;
    if (newStage) {
      state->stage = std::string(stage);
      state->start = now;
    }
    if (!newStage && fraction < 1.0 && now - state->last < std::chrono::milliseconds(100)) return;
    state->last = now;
    const double elapsed = std::chrono::duration<double>(now - state->start).count();
    std::fprintf(stderr, "\r\033[K%-28s %3d%%  %6.1f s", state->stage.c_str(),
                 int(100.0 * fraction + 0.5), elapsed);
    if (fraction >= 1.0) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
}

std::FILE* humanStream(const CommonOptions& opt) { return opt.json ? stderr : stdout; }

void printJson(const nlohmann::json& j) { std::cout << j.dump(2) << std::endl; }

}  // namespace isocurate::cli
