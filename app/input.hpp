#pragma once
// Shared input loading of the command line: a map, or an atomic model turned into a density on
// the fly (issue 2: "Input may be a map or a model"). Composition of library stages only.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common/progress.hpp"
#include "density/density.hpp"
#include "volume/volume.hpp"

namespace isocurate::cli {

/// How a model becomes a density: the selection and the density options of `isocurate density`.
struct ModelOptions {
  std::string mode = "vdw";  // vdw | blurred
  ModelSelection selection;
  DensityOptions density;
  DensityOptions resolved() const;  // density with the mode applied
};
/// --mode --spacing --padding --resolution --blobbiness --keep-waters --keep-hydrogens
/// --keep-ligands --assembly, with their defaults shown in --help.
void addModelOptions(CLI::App& cmd, ModelOptions& opt);

/// A loaded input. For a model, `model` is set and `defaultIsovalue` is the density's documented
/// default (density.hpp); a map has neither.
struct Input {
  Volume volume;
  std::optional<Model> model;
  std::optional<double> defaultIsovalue;
};

/// Reads a map (isVolumeFile) or reads a model (isModelFile) and synthesizes its density.
/// Anything else: InputError naming the file. Progress of the synthesis goes to `progress`.
Input loadInput(const std::string& path, const ModelOptions& opt, const ProgressFn& progress = {});

/// What was made of a model, for --json (all counts) and for the human summary.
nlohmann::json modelJson(const Model& m, const ModelOptions& opt, const Volume& v);
void printModelSummary(std::FILE* out, const Model& m, const ModelOptions& opt, const Volume& v);

}  // namespace isocurate::cli
