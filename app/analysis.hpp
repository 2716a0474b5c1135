#pragma once
// Shared set-up of the commands that run the surface analysis (critical, features, curate):
// their options, input + isovalue, and the pipeline run with progress. Composition only.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "cli.hpp"
#include "input.hpp"
#include "pipeline/pipeline.hpp"

namespace isocurate::cli {

struct AnalysisOptions {
  std::string input;
  ModelOptions model;
  std::optional<double> iso;
  double sigma = 1.5;
  PipelineOptions pipeline;
  /// --decimate, --feature-sensitivity, --keep-below: when none is given, defaultSampling() of
  /// the grid's voxel; when any is, exactly these (the others 0).
  std::optional<double> decimate, featureSensitivity, keepBelow;
  std::optional<double> minVolume;
  CommonOptions common;
};

/// The input, --iso/--sigma, model options (for analysis the default blobbiness is 1: a smooth
/// molecular surface; 2 is the closer van der Waals approximation), sampling and noise options.
void addAnalysisOptions(CLI::App& cmd, AnalysisOptions& opt);

struct Analysis {
  Input input;
  Volume padded;
  double isovalue = 0;
  std::string isoSource;
  SurfaceAnalysis result;
};

/// Loads the input, settles the isovalue and runs the pipeline. Refuses (InputError) an
/// isovalue outside the data range. Reports Σ_P failures loudly on stderr (never silently).
Analysis runAnalysis(AnalysisOptions& opt);

/// The summary line of the input, isovalue and surface; and the topology-check line.
void printAnalysisHeader(std::FILE* out, const Analysis& a, const AnalysisOptions& opt);
void printTopologyCheck(std::FILE* out, const FeatureSet& fs);

/// The result of an analysis command: with --json, `j` on standard output and nullptr; with
/// --quiet, nullptr; else the summary stream, the analysis header (and, with `topologyCheck`,
/// the topology-check line) already printed on it, for the command to continue.
std::FILE* openSummary(const Analysis& a, const AnalysisOptions& o, const nlohmann::json& j, bool topologyCheck);

}  // namespace isocurate::cli
