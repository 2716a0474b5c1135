// Delaunay stage and flow complex against CGAL's bare triangulation of the same points, in the
// same run (issue 4). Each benchmark runs the pipeline's stages on one input and reports, in
// seconds and as ratios to `cgal_s` (Delaunay_triangulation_3<Epick>, default data structure,
// range insertion of the final sample set):
//   sampling_s   welding/decimating the marching-tetrahedra vertices
//   del_s        our CGAL insertion (initial range + refinement batches)
//   refine_s     export to arrays, cell labels, Σ_P + manifold/topology check, refinement points
//                (all rounds) — the "sampling/refinement" loop without its insertions
//   labels_s     circumcenters and inside/outside labels of the cells (part of refine_s), as are
//   export_s     the triangulation copied to arrays, surface_s Σ_P with its manifold and
//                topology checks, crossings_s the refinement points
//   flow_s       computeFlow as the pipeline runs it: critical points, their classes, flow, basins,
//                red/green edges, index-1 saddles (no stable-manifold patches: the features never
//                read them); flow_core_s without the index-1 saddles; flow_full_s with the patches
//                and blue edges (what `isocurate critical` computes)
//   features_s   detectFeatures
//   after_ratio  (everything after the triangulation: refine_s + flow_s + features_s) / cgal_s
//                (target <= 1); after_full_ratio the same with flow_full_s
// and samples, MT vertices, rounds, and peak memory: the resident-set high-water mark above the
// level before the stage (bytes per final sample) for the whole analysis and for the bare CGAL
// triangulation alone.
//
// Inputs: gramicidin (1GRM) and acetylcholinesterase (1EVE) at the defaults of `isocurate
// features` for models (van der Waals density, blobbiness 1, 1 Å, regularized near the level),
// and at 0.5 Å with and without feature-sensitive sampling; GroEL (1OEL) as a 4 Å blurred
// density on a grid of 256 samples along its longest side, at its documented level.
//
// Figures: the latest idle run is in the table below; how each change moved them (every
// measurement since the first version, with its load) is in bench/HISTORY.md.
// Latest (stop 17, another VM: AMD EPYC Zen 5, paravirtualized, where page faults are dear; idle;
// main: stop 16's, one run; mid: with the executables' huge-page policy, two runs; final: with the
// flow's lane predicates inlined into the AVX2 clones, two runs; ratios to cgal_s of the same run;
// flow_s is the pipeline's flow, without the stable-manifold patches):
//   input        cgal_s main / final   refine_s main / final  flow_s main / final  features_s     after main / mid / final
//   1GRM 1 Å     0.046 / 0.048-0.050   0.014 / 0.016          0.017 / 0.018        0.007 / 0.008  0.83 / 0.70-0.84 / 0.87-0.88
//   1EVE 1 Å     0.43 / 0.44-0.50      0.16 / 0.20-0.23       0.15 / 0.15-0.17     0.08 / 0.08-0.09 0.90 / 0.81-1.00 / 0.92-1.06
//   GroEL 256    16.6-18.1 / 14.4-15.5 8.5-10.0 / 5.3-5.4     5.9-6.4 / 5.1-5.4    4.2-4.5 / 3.4-4.0 1.04-1.25 / 1.03-1.11 / 0.96
//   1EVE 0.5 Å   1.87 / 1.58-1.76      0.65 / 0.40-0.50       0.79 / 0.58-0.76     0.34 / 0.28-0.35 0.95 / 0.80-0.84 / 0.80-0.92
// bytes/sample 1171-1184 (0.5 Å: 1253-1315). Stop 16's table (other VM; GroEL after 0.985-1.023)
// is in bench/HISTORY.md.
// Stop 18 (same VM, slower this stop: cgal_s GroEL 18.2 s), one full run after the targeted
// topology refinement and with the 0.5 Å rows at the new default (fs = ε 0.2, keep below 2.5):
//   1GRM 1 Å after 0.74, 1EVE 1 Å 0.90, GroEL 256 1.00 (refine 6.9, flow 6.7, features 4.7 s);
//   1GRM 0.5 Å full 0.60 / fs 0.57 (samples 40.1k / 15.5k, cgal_s 0.25 / 0.10);
//   1EVE 0.5 Å full 0.73 / fs 0.72 (samples 358k / 167k, cgal_s 1.89 / 0.96).
// Stop 19, one full run with the per-component guard (votes by source vertex): 1GRM 0.80, 1EVE
//   0.83, GroEL 256 1.10 (cgal_s 14.0; refine 6.0, flow 5.5, features 3.9 s; 0.985 in a GroEL-only
//   run with cgal_s 17.3), 1GRM 0.5 Å full 0.78 / fs 0.68, 1EVE 0.5 Å full 0.73 / fs 0.89.
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "delaunay/delaunay.hpp"
#include "density/density.hpp"
#include "features/features.hpp"
#include "flow/flow.hpp"
#include "isosurface/isosurface.hpp"
#include "pipeline/pipeline.hpp"
#include "volume/volume.hpp"
#include "bench_support.hpp"

using namespace isocurate;

namespace {

const std::filesystem::path kData = ISOCURATE_DATA_DIR;

struct Input {
  Volume padded;  // regularized where the pipeline would
  double iso = 0;
  double spacing = 1;
};


/// The `isocurate features` defaults for a model: vdW, blobbiness 1, regularized (0.2).
Input modelInput(const char* file, double spacing) {
  DensityOptions d;
  d.blobbiness = 1.0;
  d.spacing = spacing;
  Input in{padVolume(synthesizeDensity(readModel(kData / file), d)), defaultIsovalue(d), spacing};
  regularizeNearIsovalue(in.padded, in.iso, 0.2);
  in.iso = effectiveIsovalue(in.padded, in.iso);
  return in;
}

const Input& input(const std::string& name) {
  static std::map<std::string, Input> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  Input in;
  if (name == "1GRM") in = modelInput("1GRM_gramicidinA_model1.pdb", 1.0);
  if (name == "1EVE") in = modelInput("1EVE_TcAChE_donepezil_withH.pdb", 1.0);
  if (name == "groel256") {
    // Synthesized directly on a grid of ~256 samples along the longest side (a PL resampling of
    // a coarser grid would add creases along its tetrahedra), regularized like a model.
    const Model model = readModel(kData / "1OEL_GroEL_heptamer.pdb");
    DensityOptions d;
    d.mode = DensityMode::Blurred;
    d.resolution = 4.0;
    d.spacing = 1.0;
    const Volume box = densityGrid(model, d);
    d.spacing = double(std::max({box.dims[0], box.dims[1], box.dims[2]}) - 1) / 255.0;
    in.padded = padVolume(synthesizeDensity(model, d));
    in.iso = defaultIsovalue(d);
    regularizeNearIsovalue(in.padded, in.iso, 0.2);
    in.iso = effectiveIsovalue(in.padded, in.iso);
    in.spacing = d.spacing;
  }
  if (name == "1GRM_0.5") in = modelInput("1GRM_gramicidinA_model1.pdb", 0.5);
  if (name == "1EVE_0.5") in = modelInput("1EVE_TcAChE_donepezil_withH.pdb", 0.5);
  return cache.emplace(name, std::move(in)).first->second;
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}


double bareCgalSeconds(const std::vector<Vec3>& points, double& peakBytes) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_3> pts;
  pts.reserve(points.size());
  for (const Vec3& p : points) pts.emplace_back(p.x, p.y, p.z);
  const bench::PeakMemory peak;
  const auto t0 = std::chrono::steady_clock::now();
  CGAL::Delaunay_triangulation_3<K> dt(pts.begin(), pts.end());
  const double s = seconds(t0);
  peakBytes = peak.bytes();
  benchmark::DoNotOptimize(dt.number_of_cells());
  return s;
}

void BM_Delaunay(benchmark::State& state, const std::string& name, double decimation, double sensitivity,
                 double keepBelow = 0.0) {
  const Input& in = input(name);
  std::map<std::string, double> c;
  for (auto _ : state) {
    const bench::PeakMemory peak;
    auto t0 = std::chrono::steady_clock::now();
    const Mesh mt = extractIsosurface(in.padded, in.iso);
    c["isosurface_s"] += seconds(t0);
    SamplingOptions so;
    so.decimation = decimation;
    so.featureSensitivity = sensitivity;
    so.keepBelow = keepBelow;
    const RestrictedDelaunay rd = buildRestrictedDelaunay(in.padded, in.iso, mt, so);
    if (!rd.report.ok()) state.SkipWithError(rd.report.failure.c_str());
    t0 = std::chrono::steady_clock::now();
    const FlowComplex fc = computeFlow(rd, PipelineOptions{}.flow);
    c["flow_s"] += seconds(t0);
    FeatureOptions fo;
    fo.gridSpacing = in.spacing;
    t0 = std::chrono::steady_clock::now();
    const FeatureSet fs = detectFeatures(rd, fc, fo);
    c["features_s"] += seconds(t0);
    c["peak_bytes_per_sample"] = std::max(c["peak_bytes_per_sample"], peak.bytes() / rd.del.points.size());
    FlowOptions core;
    core.computePatches = core.computeIndexOneSaddles = false;
    t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(computeFlow(rd, core).maxima.size());
    c["flow_core_s"] += seconds(t0);
    t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(computeFlow(rd).patches.size());  // what `isocurate critical -o` computes
    c["flow_full_s"] += seconds(t0);
    double cgalPeak = 0;
    c["cgal_s"] += bareCgalSeconds(rd.del.points, cgalPeak);
    c["cgal_peak_bytes_per_sample"] = std::max(c["cgal_peak_bytes_per_sample"], cgalPeak / rd.del.points.size());
    const SamplingTimes& t = rd.report.times;
    c["sampling_s"] += t.initialSamples;
    c["del_s"] += t.triangulation;
    c["labels_s"] += t.labels;
    c["export_s"] += t.exportCells;
    c["surface_s"] += t.surface;
    c["crossings_s"] += t.refinement;
    c["refine_s"] += t.exportCells + t.labels + t.surface + t.refinement;
    c["samples"] = double(rd.del.points.size());
    c["inserted"] = rd.report.insertedPoints;
    c["guard_ok"] = rd.report.ok();
    c["grid_voxels"] = double(in.padded.size());
    c["mt_vertices"] = double(mt.vertices.size());
    c["rounds"] = rd.report.rounds;
    c["features"] = double(fs.features.size());
    benchmark::DoNotOptimize(fs.features.data());
  }
  const double it = double(state.iterations());
  for (const char* k : {"isosurface_s", "flow_s", "features_s", "flow_core_s", "flow_full_s", "cgal_s", "sampling_s", "del_s",
                        "labels_s", "export_s", "surface_s", "crossings_s", "refine_s"})
    c[k] /= it;
  const double cgal = c["cgal_s"];
  c["del_ratio"] = c["del_s"] / cgal;
  c["refine_ratio"] = c["refine_s"] / cgal;
  c["flow_ratio"] = c["flow_s"] / cgal;
  c["features_ratio"] = c["features_s"] / cgal;
  c["after_ratio"] = (c["refine_s"] + c["flow_s"] + c["features_s"]) / cgal;
  c["after_full_ratio"] = (c["refine_s"] + c["flow_full_s"] + c["features_s"]) / cgal;
  for (const auto& [k, v] : c) state.counters[k] = v;
}

}  // namespace

BENCHMARK_CAPTURE(BM_Delaunay, 1GRM, std::string("1GRM"), 0.0, 0.0)->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_Delaunay, 1EVE, std::string("1EVE"), 0.0, 0.0)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Delaunay, groel256, std::string("groel256"), 0.0, 0.0)->Unit(benchmark::kSecond)->Iterations(1);
// Issue 4's sampling target at 0.5 Å: all marching-tetrahedra vertices against the default of
// such grids, featureSensitiveSampling() (--decimate 3 --feature-sensitivity 0.2 --keep-below 2.5:
// on 1EVE it matches every feature that three sub-voxel shifts of the grid agree on;
// bench/compare_sampling.py).
BENCHMARK_CAPTURE(BM_Delaunay, 1GRM_0.5_full, std::string("1GRM_0.5"), 0.0, 0.0)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Delaunay, 1GRM_0.5_fs, std::string("1GRM_0.5"), 3.0, 0.2, 2.5)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Delaunay, 1EVE_0.5_full, std::string("1EVE_0.5"), 0.0, 0.0)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Delaunay, 1EVE_0.5_fs, std::string("1EVE_0.5"), 3.0, 0.2, 2.5)->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
