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

SurfaceAnalysis analyzeSurface(const Volume& padded, double iso, const PipelineOptions& opt) {
  SurfaceAnalysis a;
  a.volume = padded;
  if (opt.regularize > 0) regularizeNearIsovalue(a.volume, iso, opt.regularize);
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
  a.flow = timed(a.times, "flow", [&] { return computeFlow(a.restricted, opt.flow); });
  FeatureOptions fo = opt.features;
  a.features = timed(a.times, "features", [&] { return detectFeatures(a.restricted, a.flow, fo); });
  return a;
}

}  // namespace isocurate
