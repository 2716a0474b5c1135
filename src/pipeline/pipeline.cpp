#include "pipeline/pipeline.hpp"

#include <chrono>
#include <stdexcept>

namespace isocurate {
namespace {

template <class F>
auto timed(std::vector<StepTime>& times, const char* step, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  auto result = f();
  times.push_back({step, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
  return result;
}

}  // namespace

namespace {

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

}  // namespace

SurfaceAnalysis analyzeSurface(const Volume& padded, double iso, const PipelineOptions& opt) {
  SurfaceAnalysis a = analyzeOnce(padded, iso, opt, std::max(0.0, opt.regularize));
  if (opt.regularize < 0 && !a.restricted.report.ok()) {
    std::vector<StepTime> first = a.times;
    a = analyzeOnce(padded, iso, opt, PipelineOptions::kAutoRegularize);
    for (StepTime& t : first) t.step += " (unregularized attempt)";
    a.times.insert(a.times.begin(), first.begin(), first.end());
  }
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
