#include "analysis.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/error.hpp"

namespace isocurate::cli {

void addAnalysisOptions(CLI::App& cmd, AnalysisOptions& o) {
  o.model.density.blobbiness = 1.0;
  addInputArgument(cmd, o.input);
  cmd.add_option("--iso", o.iso, "Isovalue (default: models their density's level, maps mean + SIGMA x rms)");
  cmd.add_option("--sigma", o.sigma, "Maps without --iso: isovalue in rms above the mean")->capture_default_str();
  addModelOptions(cmd, o.model);
  cmd.add_option("--decimate", o.decimate,
                 "Drop marching-tetrahedra vertices closer than this many voxels to a kept one (0 keeps all; "
                 "refinement restores what the topology needs). Default: the feature-sensitive sampling "
                 "(--decimate 3 --feature-sensitivity 0.2 --keep-below 2.5) on grids of 0.5 A or finer, 0 otherwise")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--feature-sensitivity", o.featureSensitivity,
                 "With --decimate: sample radius min(DECIMATE voxels, this x local feature size), dense in "
                 "narrow channels and creases (0: uniform)")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--keep-below", o.keepBelow,
                 "With --feature-sensitivity: keep every vertex whose local feature size is below this many voxels")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--max-rounds", o.pipeline.sampling.maxRounds, "Refinement passes before giving up")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option("--importance", o.pipeline.features.importance,
                 "Ranking: volume, mouth_area, opening_radius, or an expression over volume, wall_area, "
                 "mouth_area, mouths, opening_radius, bottleneck_radius, inscribed_radius, depth, length, "
                 "is_tunnel, is_pocket, is_void")
      ->capture_default_str();
  cmd.add_option("--min-volume", o.minVolume,
                 "Noise cut-off: features below this volume (A^3; default 30 x spacing^1.5)");
  cmd.add_option("--min-mouth-area", o.pipeline.features.cutoff.minMouthArea, "Noise cut-off: mouth area (A^2)");
  cmd.add_option("--min-opening", o.pipeline.features.cutoff.minOpeningRadius, "Noise cut-off: opening radius (A)");
  cmd.add_option("--keep-top", o.pipeline.features.cutoff.keepTop, "Keep only the N most important features");
  cmd.add_option("--keep", o.pipeline.features.cutoff.keep, "Feature ids never treated as noise")->delimiter(',');
  cmd.add_option("--noise-expression", o.pipeline.features.cutoff.expression,
                 "Noise when this expression (attribute names as in --importance) is below --noise-min");
  cmd.add_option("--noise-min", o.pipeline.features.cutoff.expressionMin, "Threshold of --noise-expression");
  addCommonOptions(cmd, o.common);
}

namespace {

/// The sampling a run uses: the grid's default unless the user set any of the three options
/// (then exactly those, the others 0: `--decimate 3` alone is the uniform decimation).
void setSampling(SamplingSettings& s, const AnalysisOptions& o, double voxel) {
  const SamplingSettings chosen = o.decimate || o.featureSensitivity || o.keepBelow
                                      ? SamplingSettings{}
                                      : defaultSampling(voxel);
  s.decimation = o.decimate.value_or(chosen.decimation);
  s.featureSensitivity = o.featureSensitivity.value_or(chosen.featureSensitivity);
  s.keepBelow = o.keepBelow.value_or(chosen.keepBelow);
}

}  // namespace

Analysis runAnalysis(AnalysisOptions& o) {
  // Refuse a bad expression before minutes of work, not after.
  checkImportance(o.pipeline.features.importance);
  if (const std::string& e = o.pipeline.features.cutoff.expression; !e.empty()) {
    try {
      checkImportance(e);
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument(std::string("--noise-expression: ") + err.what());
    }
  }
  const ProgressFn progress = terminalProgress(o.common);
  Analysis a;
  a.input = loadInput(o.input, o.model, progress);
  const ValueStats s = computeStats(a.input.volume);
  if (o.iso) {
    if (!std::isfinite(*o.iso)) throw InputError("", "--iso must be a finite number");
    a.isovalue = *o.iso, a.isoSource = "given";
  } else if (a.input.defaultIsovalue) {
    a.isovalue = *a.input.defaultIsovalue, a.isoSource = "density default";
  } else {
    std::ostringstream src;
    src << "mean + " << o.sigma << " x rms";
    a.isovalue = s.mean + o.sigma * s.rms, a.isoSource = src.str();
  }
  if (!(a.isovalue > s.min && a.isovalue <= s.max)) {
    std::ostringstream msg;
    msg << "no surface at isovalue " << a.isovalue << ": the values span [" << s.min << ", " << s.max << "]";
    throw InputError(o.input, msg.str());
  }
  a.padded = padVolume(a.input.volume);
  PipelineOptions po = o.pipeline;
  po.progress = progress;
  po.features.gridSpacing = std::min({a.input.volume.spacing().x, a.input.volume.spacing().y, a.input.volume.spacing().z});
  setSampling(po.sampling, o, po.features.gridSpacing);
  po.features.cutoff.minVolume = o.minVolume;
  // Molecular densities are rough at the isovalue: regularize at once rather than after a failure.
  if (a.input.model && po.regularize < 0) po.regularize = PipelineOptions::kAutoRegularize;
  a.result = analyzeSurface(a.padded, a.isovalue, po);
  if (!a.result.sparseFallback.empty() && !o.common.quiet)
    std::fprintf(stderr, "isocurate: the decimated sampling failed its guard (%s); the results are the full sampling's\n",
                 a.result.sparseFallback.c_str());
  if (a.result.roundedPadding > 0 && !o.common.quiet)
    std::fprintf(stderr, "isocurate: the level set reaches the map's box; its cap there was rounded over %d voxels "
                         "(Σ_P failed with the box's right-angled edge; components and genus unchanged)\n",
                 a.result.roundedPadding);
  if (a.result.regularized > PipelineOptions::kAutoRegularize && !o.common.quiet)
    std::fprintf(stderr, "isocurate: Σ_P passed only with the stronger regularization (grid samples within %.2g of a "
                         "crossing jump of the isovalue moved that far off it; components and genus unchanged)\n",
                 a.result.regularized);
  const SamplingReport& r = a.result.restricted.report;
  if (!r.ok() && !o.common.quiet)
    std::fprintf(stderr, "isocurate: WARNING: %s; features below are computed on a surface that is not what it "
                         "must be (try a finer --spacing or a smoother density)\n", r.failure.c_str());
  return a;
}

std::FILE* openSummary(const Analysis& a, const AnalysisOptions& o, const nlohmann::json& j, bool topologyCheck) {
  if (o.common.json) {
    printJson(j);
    return nullptr;
  }
  if (o.common.quiet) return nullptr;
  std::FILE* out = humanStream(o.common);
  printAnalysisHeader(out, a, o);
  if (topologyCheck) printTopologyCheck(out, a.result.features);
  return out;
}

void printAnalysisHeader(std::FILE* out, const Analysis& a, const AnalysisOptions& o) {
  const Vec3 sp = a.input.volume.spacing();
  if (a.input.model)
    std::fprintf(out, "%s: model, %zu atoms, %s density at %g A (blobbiness %g)\n", o.input.c_str(),
                 a.input.model->atoms.size(), o.model.mode.c_str(), sp.x, o.model.density.blobbiness);
  else
    std::fprintf(out, "%s: map %d x %d x %d at %.4g A\n", o.input.c_str(), a.input.volume.dims[0],
                 a.input.volume.dims[1], a.input.volume.dims[2], sp.x);
  const SurfaceAnalysis& r = a.result;
  const MeshTopology t = analyzeMesh(r.restricted.surface);
  std::fprintf(out, "  isovalue   %.6g (%s)\n", a.isovalue, a.isoSource.c_str());
  std::fprintf(out, "  surface    %zu components, genus %d, area %.1f A^2, volume %.1f A^3\n", t.components.size(),
               t.totalGenus(), t.area, t.volume);
  const SamplingReport& s = r.restricted.report;
  const char* kind = s.settings.decimation <= 0           ? ""
                     : s.settings.featureSensitivity > 0 ? ", feature-sensitive"
                                                         : ", decimated";
  std::fprintf(out, "  sampling   %d samples (%d isosurface vertices%s, %d inserted in %d rounds%s): %s\n",
               s.vertices, s.isosurfaceVertices, kind, s.insertedPoints, s.rounds,
               r.regularized > 0 ? ", regularized" : "", s.ok() ? "closed 2-manifold, topology verified" : s.failure.c_str());
}

void printTopologyCheck(std::FILE* out, const FeatureSet& fs) {
  const TopologyCheck& c = fs.check;
  std::fprintf(out, "  topology   genus %d = tunnels %d + chamber-less %d + leftover %d; voids %d, enclosed cavities %d "
               "(%d significant)%s\n",
               c.genus, c.tunnelTerm, c.chamberless, c.leftover, c.voidFeatures, c.enclosedCavities, c.significantCavities,
               c.ok() ? "" : "  <-- MISMATCH");
  if (!c.leftoverReason.empty()) std::fprintf(out, "             leftover: %s\n", c.leftoverReason.c_str());
}

}  // namespace isocurate::cli
