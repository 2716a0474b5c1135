#include "pipeline/pipeline.hpp"

#include <chrono>
#include <stdexcept>
#include <string>

namespace isocurate {
namespace {

template <class F>
auto timed(std::vector<StepTime>& times, const char* step, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  auto result = f();
  times.push_back({step, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
  return result;
}

SurfaceAnalysis analyzeOnce(const Volume& padded, double iso, const PipelineOptions& opt, double regularize) {
  SurfaceAnalysis a;
  a.volume = padded;
  a.regularized = regularize;
  if (regularize > 0) regularizeNearIsovalue(a.volume, iso, regularize);
  a.isovalue = effectiveIsovalue(a.volume, iso);
  IsosurfaceOptions io;
  io.progress = opt.progress;
  a.isosurface = timed(a.times, "isosurface", [&] { return extractIsosurface(a.volume, a.isovalue, io); });
  if (a.isosurface.triangles.empty())
    throw std::runtime_error("the level set at isovalue " + std::to_string(iso) + " is empty");
  a.isosurfaceTopology = analyzeMesh(a.isosurface);
  SamplingOptions so = opt.sampling;
  if (!so.progress) so.progress = opt.progress;
  a.restricted = timed(a.times, "delaunay", [&] { return buildRestrictedDelaunay(a.volume, a.isovalue, a.isosurface, so); });
  return a;
}

/// `a` replaces an earlier attempt: the earlier steps' times go first, labelled with `label`
/// (appended to the labels of attempts before it, so that every key of the report stays unique).
void keepEarlierTimes(SurfaceAnalysis& a, std::vector<StepTime> earlier, const char* label) {
  for (StepTime& t : earlier) t.step += label;
  a.times.insert(a.times.begin(), earlier.begin(), earlier.end());
}

/// Surface and samples, with the regularization retry: first without, then (if Σ_P fails its
/// guard) with kAutoRegularize, unless the options fix the fraction.
SurfaceAnalysis sampleSurface(const Volume& padded, double iso, const PipelineOptions& opt) {
  SurfaceAnalysis a = analyzeOnce(padded, iso, opt, std::max(0.0, opt.regularize));
  if (opt.regularize < 0 && !a.restricted.report.ok()) {
    std::vector<StepTime> first = std::move(a.times);
    a = analyzeOnce(padded, iso, opt, PipelineOptions::kAutoRegularize);
    keepEarlierTimes(a, std::move(first), " (unregularized attempt)");
  }
  return a;
}

PipelineOptions fullSampling(const PipelineOptions& opt) {
  PipelineOptions full = opt;
  full.sampling.decimation = 0;
  return full;
}

constexpr int kRoundedLayers = 3;

/// A decimated sampling whose Σ_P fails its guard after every refinement round is replaced by
/// the full sampling (the reference: the features must not rest on a wrong surface when a right
/// one is within reach). Only Σ_P's guard decides: the features' own check (genus = tunnels +
/// chamber-less + leftover) fails on proteins with every sampling (1EVE at 0.5 Å: leftover -5
/// with every vertex), so it cannot tell a bad sampling from a bridging region.
void fallBackToFullSampling(SurfaceAnalysis& a, const Volume& padded, double iso, const PipelineOptions& opt) {
  if (opt.sampling.decimation <= 0 || !opt.fullSamplingFallback || a.restricted.report.ok()) return;
  std::vector<StepTime> first = std::move(a.times);
  std::string failure = a.restricted.report.failure;
  a = sampleSurface(padded, iso, fullSampling(opt));
  keepEarlierTimes(a, std::move(first), " (decimated attempt)");
  a.sparseFallback = std::move(failure);
}

/// Once more after a failure, on `padded` with the cap rounded or not and with the regularization
/// `regularize` (the full sampling if the decimated one had failed). The retry replaces `a` if
/// its Σ_P passes and the isosurface's components and χ are unchanged (rounding the cap and
/// regularizing never change them: checked, not assumed), a's times going first labelled
/// `replaced`; else its times are appended to a's, labelled `failed`.
void retry(SurfaceAnalysis& a, const Volume& padded, double iso, const PipelineOptions& opt, bool rounded,
           double regularize, const char* replaced, const char* failed) {
  const PipelineOptions used = a.sparseFallback.empty() ? opt : fullSampling(opt);
  SurfaceAnalysis b = analyzeOnce(rounded ? roundedPadding(padded, iso, kRoundedLayers) : padded, iso, used, regularize);
  b.roundedPadding = rounded ? kRoundedLayers : 0;
  const MeshTopology &was = a.isosurfaceTopology, &now = b.isosurfaceTopology;
  const bool better =
      b.restricted.report.ok() && now.components.size() == was.components.size() && now.euler == was.euler;
  if (!better) {
    for (StepTime& t : b.times) t.step += failed;
    a.times.insert(a.times.end(), b.times.begin(), b.times.end());
    return;
  }
  keepEarlierTimes(b, std::move(a.times), replaced);
  b.sparseFallback = std::move(a.sparseFallback);
  a = std::move(b);
}

/// Whether the level set reaches the map's box and its cap may be rounded.
bool boxCut(const Volume& padded, double iso, const PipelineOptions& opt) {
  return opt.roundBoxCrease && levelSetTouchesBox(padded, iso);
}

/// A level set cut by the map's box is closed by the pad layer with a right-angled crease, which
/// restricted Delaunay refinement (made for smooth surfaces) cannot resolve: the 3PQR X-ray map
/// at 3σ stayed non-manifold at the box faces only (with the cap rounded: 795 points, 2 rounds).
/// Then try once more with the cap rounded; keep that result only if its Σ_P passes.
void roundBoxCutCap(SurfaceAnalysis& a, const Volume& padded, double iso, const PipelineOptions& opt) {
  if (a.restricted.report.ok() || !boxCut(padded, iso, opt)) return;
  retry(a, padded, iso, opt, true, a.regularized, " (box-cut attempt)", " (rounded padding attempt)");
}

/// The last resort when Σ_P still fails: regularize more strongly (opt.lastResortRegularize),
/// the cap of a box-cut level set rounded. 3PQR at 0.5σ: 0.2 left necks that stayed
/// non-manifold after 10 (and 25) rounds; 0.5 passes in 3 rounds with 700 points.
void regularizeMore(SurfaceAnalysis& a, const Volume& padded, double iso, const PipelineOptions& opt) {
  if (a.restricted.report.ok() || opt.lastResortRegularize <= a.regularized) return;
  retry(a, padded, iso, opt, boxCut(padded, iso, opt), opt.lastResortRegularize, " (weaker regularization attempt)",
        " (stronger regularization attempt)");
}

}  // namespace

SurfaceAnalysis analyzeSurface(const Volume& padded, double iso, const PipelineOptions& opt) {
  SurfaceAnalysis a = sampleSurface(padded, iso, opt);
  fallBackToFullSampling(a, padded, iso, opt);
  roundBoxCutCap(a, padded, iso, opt);
  regularizeMore(a, padded, iso, opt);
  // The flow and features steps have no inner progress of their own: report their start and end
  // so a terminal shows which step a long run is in and how long it took.
  report(opt.progress, "flow complex", 0.0);
  a.flow = timed(a.times, "flow", [&] { return computeFlow(a.restricted, opt.flow); });
  report(opt.progress, "flow complex", 1.0);
  report(opt.progress, "features", 0.0);
  a.features = timed(a.times, "features", [&] { return detectFeatures(a.restricted, a.flow, opt.features); });
  report(opt.progress, "features", 1.0);
  return a;
}

}  // namespace isocurate
