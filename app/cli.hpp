#pragma once
// Shared plumbing of the command line: progress on a terminal, JSON on stdout, input loading.
// The commands only compose library stages; nothing here computes geometry.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "common/progress.hpp"

namespace isocurate::cli {

/// Options every subcommand takes.
struct CommonOptions {
  bool json = false;   // machine-readable result on stdout, nothing else there
  bool quiet = false;  // no progress, no summary on stderr
};
void addCommonOptions(CLI::App& cmd, CommonOptions& opt);

/// The required positional INPUT of the commands that take a map or a model.
void addInputArgument(CLI::App& cmd, std::string& input);

/// Progress to stderr, only when stderr is a terminal and not quiet: "stage  42%  1.3 s".
ProgressFn terminalProgress(const CommonOptions& opt);

/// Human-readable lines go to stdout normally and to stderr when --json is given.
std::FILE* humanStream(const CommonOptions& opt);

void printJson(const nlohmann::json& j);

}  // namespace isocurate::cli
