// The whole pipeline from a PDB file to ranked features and a curated surface (issue 5,
// "Performance"), step by step, as `isocurate features/curate` run it for models: density
// (vdW mode, blobbiness 1, protein atoms only) -> regularize + marching tetrahedra ->
// restricted Delaunay -> flow complex -> features -> lining atoms -> curation (fill the noise,
// curated map). Gramicidin A (1GRM) and acetylcholinesterase (1EVE) at 1.0 and 0.5 Å.
//
// Counters: seconds and peak resident memory (MB above the step's start, VmHWM after
// clear_refs) of each step; features_over_delaunay = features / delaunay (the step after the
// flow complex must cost less than the triangulation: < 1); to_ranked_s = file to ranked
// features with lining. Reference: fpocket takes about 1.3 s on 1EVE at its defaults (not
// installed here; the number is the issue's); the original PocketTunnel took 250 s.
//
// Run: build/bench/pipeline_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "curation/curation.hpp"
#include "density/density.hpp"
#include "features/features.hpp"
#include "flow/flow.hpp"
#include "isosurface/isosurface.hpp"
#include "pipeline/pipeline.hpp"
#include "bench_support.hpp"

using namespace isocurate;
namespace fs = std::filesystem;

namespace {

const fs::path kData = ISOCURATE_DATA_DIR;


/// Times one step and records its peak memory above the resident size at its start.
class Steps {
 public:
  explicit Steps(benchmark::State& s) : state_(s) {}
  template <class F>
  auto run(const char* name, F&& f) {
    const bench::PeakMemory peak;
    const auto t0 = std::chrono::steady_clock::now();
    auto result = f();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double mb = peak.bytes() / 1e6;
    add(std::string(name) + "_s", s);
    add(std::string(name) + "_MB", mb);
    return result;
  }
  void add(const std::string& key, double v) { state_.counters[key] = state_.counters[key].value + v / iterations(); }

 private:
  double iterations() const { return double(state_.max_iterations); }
  benchmark::State& state_;
};

void BM_Pipeline(benchmark::State& state, const std::string& file) {
  const double spacing = double(state.range(0)) / 10.0;
  std::size_t samples = 0, features = 0, significant = 0;
  for (auto _ : state) {
    Steps steps(state);
    const auto t0 = std::chrono::steady_clock::now();
    DensityOptions d;
    d.blobbiness = 1.0;  // the CLI's analysis default for models
    d.spacing = spacing;
    Model model = steps.run("read", [&] { return readModel(kData / file); });
    const Volume padded = steps.run("density", [&] { return padVolume(synthesizeDensity(model, d)); });
    // analyzeSurface's steps for a model (the CLI regularizes molecular densities at once).
    Volume v = padded;
    regularizeNearIsovalue(v, defaultIsovalue(d), PipelineOptions::kAutoRegularize);
    const double iso = effectiveIsovalue(v, defaultIsovalue(d));
    const Mesh mesh = steps.run("isosurface", [&] { return extractIsosurface(v, iso); });
    const RestrictedDelaunay rd = steps.run("delaunay", [&] { return buildRestrictedDelaunay(v, iso, mesh); });
    const FlowComplex fc = steps.run("flow", [&] { return computeFlow(rd); });
    FeatureOptions fo;
    fo.gridSpacing = spacing;
    const FeatureSet fs = steps.run("features", [&] { return detectFeatures(rd, fc, fo); });
    const auto lining = steps.run("lining", [&] { return annotateFeatures(rd, fs, model); });
    const double toRanked = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Volume curated = steps.run("curation", [&] {
      const Curation cu = fillFeatures(rd, fs, noiseFeatureIds(fs));
      return curateMap(padded, defaultIsovalue(d), cu);
    });
    steps.add("to_ranked_s", toRanked);
    steps.add("total_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (!rd.report.ok()) state.SkipWithError(("restricted surface failed: " + rd.report.failure).c_str());
    samples = rd.del.points.size();
    features = fs.features.size();
    significant = 0;
    for (const Feature& f : fs.features) significant += !f.noise;
    benchmark::DoNotOptimize(lining.data());
    benchmark::DoNotOptimize(curated.values.data());
  }
  state.counters["features_over_delaunay"] = state.counters["features_s"].value / state.counters["delaunay_s"].value;
  state.counters["samples"] = double(samples);
  state.counters["features"] = double(features);
  state.counters["significant"] = double(significant);
}

}  // namespace

// Arg: spacing in tenths of an Å.
BENCHMARK_CAPTURE(BM_Pipeline, gramicidin_1GRM, std::string("1GRM_gramicidinA_model1.pdb"))
    ->Arg(10)->Arg(5)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Pipeline, acetylcholinesterase_1EVE, std::string("1EVE_TcAChE_donepezil_withH.pdb"))
    ->Arg(10)->Arg(5)->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
