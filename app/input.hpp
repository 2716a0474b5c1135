#pragma once
// Input of every command that needs a volume: a map (read as it is) or an atomic model (turned
// into a density on the fly), with the isovalue the user gave or the documented default.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common/progress.hpp"
#include "density/density.hpp"
#include "volume/volume.hpp"

namespace isocurate::cli {

struct InputOptions {
  std::optional<double> iso;  // --iso
  double sigma = 1.5;         // maps without --iso: mean + sigma × rms
  std::string mode = "vdw";   // models: vdw | blurred
  ModelSelection selection;
  DensityOptions density;
};

/// --iso/--sigma and the model options (--mode --spacing --padding --resolution --blobbiness
/// --keep-waters --keep-hydrogens --keep-ligands --assembly).
void addInputOptions(CLI::App& cmd, InputOptions& opt);
/// Only the model options (for `density`).
void addModelOptions(CLI::App& cmd, InputOptions& opt);

struct LoadedInput {
  std::string path;
  Volume volume;               // unpadded
  std::optional<Model> model;  // when the input was an atomic model
  double isovalue = 0;
  std::string isoSource;       // "user", "density default", "mean + 1.5 x rms"
  ValueStats stats;
  nlohmann::json describe() const;  // for JSON reports
};

/// Reads the input and settles the isovalue; throws InputError when the file is neither a map
/// nor a model, or when no surface exists at the isovalue.
LoadedInput loadInput(const std::string& path, InputOptions& opt, const ProgressFn& progress);

/// One line for the human summary: "model 1GRM: 272 atoms (protein), vdw density 1 A, iso 1".
std::string describeInputLine(const LoadedInput& in, const InputOptions& opt);

}  // namespace isocurate::cli
