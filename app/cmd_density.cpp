// isocurate density: an atomic model (PDB/mmCIF) to a density map (MRC): readModel +
// synthesizeDensity (through cli::loadInput) + writeMrc.
#include <memory>
#include <string>

#include "cli.hpp"
#include "commands.hpp"
#include "common/error.hpp"
#include "input.hpp"
#include "volume/volume.hpp"

namespace isocurate::cli {
namespace {

struct DensityArgs {
  std::string model, output;
  ModelOptions options;
  CommonOptions common;
};

bool endsWithMapExtension(std::string p) {
  for (char& c : p) c = char(std::tolower(static_cast<unsigned char>(c)));
  return p.ends_with(".mrc") || p.ends_with(".map") || p.ends_with(".ccp4");
}

void run(const DensityArgs& a) {
  if (!endsWithMapExtension(a.output))
    throw InputError(a.output, "the output map must be named .mrc, .map or .ccp4");
  if (!isModelFile(a.model))
    throw InputError(a.model, "not a model file (.pdb .ent .cif .mmcif, optionally .gz)");
  const Input in = loadInput(a.model, a.options, terminalProgress(a.common));
  const ValueStats s = computeStats(in.volume);
  writeMrc(in.volume, a.output);  // atomic: nothing is left behind on failure
  if (a.common.json) {
    nlohmann::json j = modelJson(*in.model, a.options, in.volume);
    j["model"] = a.model;
    j["min"] = s.min;
    j["max"] = s.max;
    j["output"] = a.output;
    printJson(j);
    return;
  }
  if (a.common.quiet) return;
  std::FILE* out = humanStream(a.common);
  printModelSummary(out, *in.model, a.options, in.volume);
  std::fprintf(out, "  values    min %.5g  max %.5g\n", s.min, s.max);
  std::fprintf(out, "  wrote     %s\n", a.output.c_str());
}

}  // namespace

void addDensityCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "density", "Synthesize a density map from an atomic model (PDB/mmCIF, optionally .gz)");
  auto a = std::make_shared<DensityArgs>();
  cmd->add_option("model", a->model, "Model file (.pdb .ent .cif .mmcif, optionally .gz)")
      ->required();
  cmd->add_option("-o,--output", a->output, "Output map (.mrc .map .ccp4)")->required();
  addModelOptions(*cmd, a->options);
  addCommonOptions(*cmd, a->common);
  cmd->callback([a] { run(*a); });
}

}  // namespace isocurate::cli
