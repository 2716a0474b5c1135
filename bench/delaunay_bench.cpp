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
// Measured (2 shared cores, load ~3-5; seconds, ratio to cgal_s in brackets):
//   input          samples  cgal   del         refine       flow (core)          features     after  bytes/sample (cgal)
//   1GRM 1 Å         9.7k   0.043  0.059 [1.4] 0.015 [0.4]  0.119 [2.8] (0.037)  0.061 [1.4]  4.6    1885 (526)
//   1EVE 1 Å        87.6k   0.40   0.46 [1.1]  1.45 [3.6]   1.42 [3.5] (0.42)    0.57 [1.4]   8.6    2044 (535)
//   GroEL 256       2.80M   11.9   16.2 [1.4]  112 [9.4]    58.9 [4.9] (15.6)    27.7 [2.3]  16.7    1941 (539)
//   1GRM 0.5 Å      40.1k   0.154  0.156 [1.0] 0.070 [0.5]  0.66 [4.3] (0.21)    0.44 [2.8]   7.6    1846 (530)
//   1GRM 0.5 Å fs    7.9k   0.030  0.028 [0.9] 0.012 [0.4]  0.089 [3.0] (0.029)  0.044 [1.5]  4.8    2524 (538)
//   1EVE 0.5 Å       358k   1.51   1.51 [1.0]  5.17 [3.4]   8.48 [5.6] (1.79)    4.24 [2.8]  11.8    2064 (536)
//   1EVE 0.5 Å fs   94.2k   0.42   0.39 [0.9]  0.59 [1.4]   1.59 [3.8] (0.46)    0.58 [1.4]   6.5    2392 (552)
// After the flow filters (branch flowperf, same load; ratios to cgal_s of the same run):
//   1GRM 1 Å   flow 1.7 -> 1.2, after 2.7 -> 2.9 (noise: cgal_s 0.073 vs 0.043)
//   1EVE 1 Å   flow 3.3 -> 1.9 (1.21 s -> 0.64 s; core 0.36 -> 0.19), after 7.9 -> 6.6
//   GroEL 256  flow 2.6, refine 7.0, features 2.3, after 11.8 (cgal_s 18.6 under load)
// Incremental refinement rounds, local manifold check, bucketed cell-set homology (branch
// flowperf; main's build in the same session, alternating, min of 4 runs, load 1.1-1.6; GroEL
// one run each, main at load 2.3-3.7, flowperf at 1.1):
//   input      refine (export/surface/crossings)   flow         features     after
//   1GRM 1 Å   0.33 -> 0.17                        0.96 -> 0.97 1.05 -> 0.38 2.35 -> 1.52
//   1EVE 1 Å   2.06 -> 0.90 (0.074/0.077/0.145 s)  1.17 -> 1.12 0.96 -> 0.40 4.18 -> 2.42
//   GroEL 256  5.8 -> 2.9 (10.8/10.0/14.0 s)       1.6 -> 1.6   2.0 -> 1.3   9.4 -> 5.9
// Rounds in proportion to what changed (branch sampling): Del(P) kept in CGAL's cell slots, a
// batch rewriting only the cells it created and their neighbours; labels, Σ_P masks, vertex
// links and settled crossing searches (no point by the size criterion) carried over; one
// compaction at the end. main's build and sampling's in the same session, one run each, load
// 4.4 (two other jobs on the 2 cores: ratios are the comparable figures):
//   input      refine [ratio]            export/surface/crossings (s)   after
//   1EVE 1 Å   0.78 -> 0.27 [1.87 -> 0.70]  0.22/0.18/0.33 -> 0.06/0.07/0.09  4.3 -> 3.4
//   GroEL 256  52.6 -> 16.5 [3.86 -> 1.17]  16.1/13.1/21.2 -> 3.8/4.9/6.1    8.2 -> 5.0
// Of GroEL's refine_s the first round (every cell exported, labelled and its facets searched)
// is ~8 s; each later round ~0.3 s (a byte scan of the slots and of the facets' settled bits).
// The target (everything after the triangulation <= 1x) is still not met: flow (2.4x) and
// features (1.4x) dominate now; the stable-manifold patches and index-1 saddles (memory-bound
// ring walks) cost 2-3x the rest of computeFlow. fs = --decimate 3 --feature-sensitivity 0.3, whose
// feature-size estimate costs 0.16 s (1GRM) / 2.2 s (1EVE) in sampling_s.
// detectFeatures on GroEL (branch groel; one region of 6.5M cells, 628 mouths, 3.9M wall
// triangles dominates): widest path with cached balls and early-stopping sorted slices, wall
// components from a per-sample triangle table, the outside's topology overlapped with the
// features. main's build and groel's in the same session, one run each, load 2.7-2.8:
//   GroEL 256  features 19.4 s [1.27] -> 11.0 s [0.72] (7.8 s [0.53] at load 1.9-2.6)
//   1EVE 1 Å   features 0.17-0.20 s both (3 alternating runs; [0.45-0.55])
// Patches and index-1 saddles (branch flowperf): per-cell Gabriel bits of the six edges in one
// pass, each edge's ring walked about once (marked in its cells, walks stop at the first cell
// without the bit), 8 walks in flight per task with prefetch, results sorted by lowest ring cell;
// patches with parallel interface triangles/sort/vertices/blue edges, saddle triangles by a merge.
// main's build and flowperf's in the same session, alternating; extra = flow_s - flow_core_s:
//   input      load   flow_s (core)                     extra                 flow ratio    after
//   1EVE 1 Å   ~1     0.37 (0.11) -> 0.31 (0.11)        0.26-0.31 -> 0.20-0.23  1.11 -> 0.92  (min of 5)
//   GroEL 256  1.2    18.4 (4.9) -> 12.6 (5.1)          13.5 -> 7.6           1.58 -> 1.09  3.50 -> 3.02
//   GroEL 256  2.3-3  33.5/29.8 (8.8/8.5) ->            24.7/21.3 ->          2.67/2.44 ->  5.5/5.2 ->
//                     27.8/18.3 (11.1/8.6)              16.7/9.7              1.98/1.44     4.5/3.3
// perf on GroEL before the walks were interleaved (CPU s): Gabriel-bit pass 2.8, walks 6.4,
// patches ~5 (half serial: breadth-first growth, rows of saddles per sample).
// Still over the target (measured on each branch alone; both are merged): see the idle run below.
// All three merged (main, idle, load < 1, one run each; ratios to cgal_s of the same run):
//   input      cgal_s  refine  flow (core s)       features  after  bytes/sample
//   1GRM 1 Å   0.040   0.20    0.94 (0.013)        0.26      1.40   1560
//   1EVE 1 Å   0.353   0.79    1.03 (0.125)        0.26      2.08   1636
//   GroEL 256  12.3    0.64    1.20 (5.3)          0.41      2.25   1485
// The largest remaining items: the flow's patches and index-1 saddles (GroEL flow_s - core =
// 9.4 s), the first refinement round (every cell exported, labelled, facets searched) and, on
// 1EVE, the refinement's five rounds.
// Patches and index-1 saddles restructured (branch flowperf): interface adjacency from edge rows
// per lower vertex (no global sort of the edge uses; the pairs in parallel), blue partners
// deduplicated by a per-thread stamp, patch vertices through a scratch buffer, index-1 saddles
// recorded as a bit of their lowest ring cell (read back in cell order: no keyed vector or sort),
// Gabriel tests sharing each vertex's translations. Output identical. main's build (f817e0f)
// and flowperf's in the same session, alternating, one other agent on the 2 cores (load 4-5:
// about one core for us, times ~2x idle; compare within a row). extra = flow_s - flow_core_s
// (3 runs each) and, for GroEL, computePatches / findIndexOneSaddles timed alone (wall, after
// the same Del(P), min of 1-2 repetitions per run):
//   input      extra (s)                           extra / flow_core_s
//   1GRM 1 Å   0.054 0.073 0.068 -> 0.040 0.044 0.045   1.74 2.23 1.76 -> 1.06 1.19 1.03
//   1EVE 1 Å   0.54  0.75  0.78  -> 0.54  0.66  0.49    1.93 1.74 2.57 -> 1.16 1.59 1.20
//   GroEL 256  patches 7.6 5.9 -> 6.1 4.6 s, index-1 saddles 7.8 7.9 -> 4.0 6.5 s (load 2.5-5;
//              one more flowperf run at load 5: 10.9 / 11.5 s, the load dominates these)
// Of GroEL's remaining extra (CPU s, one run): ring walks 4.5, Gabriel bits 2.8, interface edge
// rows and adjacency 2.6, blue edges 2.0, patch vectors 1.0 (4.6M patches, two allocations
// each), breadth-first growth 0.4 (serial); the walks showed ~1 core of CPU per wall second in
// both GroEL runs (the Gabriel pass 2), which is not explained yet.
// Cheaper refinement loop (branch sampling): one circumcenter per cell (the labels use those the
// crossing searches keep), per-slot arrays grown with 1/8 headroom, the first round's slot
// numbers set by container position in parallel, a late round's Σ_P by merging the changed slots'
// facets into the last list (in the memory of the one before: page faults of a fresh list cost
// more than the copy), settled crossing searches away from non-manifold trouble skipped unread
// (the surface tracker lists the cells near trouble). f817e0f's build and sampling's in the same
// session, alternating (3-5 pairs each, ranges), other jobs on the 2 cores (load in brackets):
//   input      refine s [ratio]                               export/labels/surface/crossings ms
//   1GRM 1 Å   0.0108-0.0118 -> 0.0106-0.0142 [0.25-0.29 -> 0.27-0.35]   (3.1-3.8)  no refinement round:
//              the kept circumcenters cost ~1 ms there (labels 4.4-4.5 -> 4.5-5.8 ms)
//   1EVE 1 Å   0.183-0.217 -> 0.161-0.167 [0.51-0.53 -> 0.42-0.47]   (2.7)  49-60/21-25/52-65/59-68 ->
//              43-44/34-36/47-54/32-37
//   GroEL 256  12.3 -> 9.6 [0.89 -> 0.71]   one run each (3.2 / 2.4-3.2)  2.42/1.76/3.60/4.57 s ->
//              2.29/2.42/2.95/1.91; bytes/sample 1476 -> 1491 (the spare facet list)
// GroEL's rounds 3-9 (a driver running buildRestrictedDelaunay alone, load ~4.5): crossings
// 0.17-0.29 -> 0.012-0.017 s, surface 0.05-0.06 -> 0.008-0.025 s each. The first round (every
// cell exported, labelled, its facets searched: ~7 s at that load) and round 1's star walks
// (~0.8 s) are now nearly all of refine_s.
// Tried and dropped (no gain or slower here): rows, circumcenters and labels in one pass (fewer
// cache misses of the rows' neighbour lookups overlap: the first round's export+labels 2x
// slower), Σ_P's vertex numbering and vertex-triangle rows in parallel (slower with the cores
// shared), four crossing bisections in lockstep.
// Flow core and patches (branch flowperf2): the index-2 saddle scan reads a neighbour's beyond
// byte (infinite cells flagged there) instead of its vertex row and prefetches a few cells ahead
// (that row's miss was a third of the scan), the four diametral-sphere filters of a cell in one
// four-lane vector evaluation (same operations and bounds per lane: beyondFacets 1.5-1.9x fewer
// perf samples; two-lane vectors were slower), flow chains that end followed in parallel (memoized; long or cyclic ones
// sequentially as before), basins/saddle maxima/minima in parallel, patches in compressed rows
// (StableManifoldPatches: no per-patch vectors). Output identical (features/critical JSON, a
// hash of flowTo, basins, maxima, saddles, graph, patches, index-1 saddles). f3b69c7's build and
// flowperf2's in the same session, alternating (3 pairs, load ~1; ms for 1GRM, s otherwise):
//   input      flow_s                  core                    flow ratio          after
//   1GRM 1 Å   31.5 28.9 28.5 ->       13.5 12.8 13.8 ->       0.70 0.74 0.64 ->   1.17 1.24 1.09 ->
//              27.0 27.4 24.3          12.1 10.5 12.0          0.58 0.75 0.57      1.05 1.30 1.03
//   1EVE 1 Å   0.351 0.299 0.349 ->    0.144 0.128 0.167 ->    0.89 0.78 0.83 ->   1.63 1.41 1.51 ->
//              0.279 0.296 0.293       0.107 0.103 0.118       0.76 0.79 0.71      1.48 1.47 1.36
//   GroEL 256  two pairs, one run each: base first (load 2.2-2.4 then 1.6-2.2) flow 17.8 (core
//              6.7) -> 10.0 (4.2), ratio 1.37 -> 0.82, after 2.47 -> 1.64; new first (load
//              0.9-1.3) 12.5 (4.5) vs base 12.4 (5.5), ratio 1.00 vs 0.96, after 1.97 vs 1.83.
//              The core gains (0.43-0.52 -> 0.34-0.36 of cgal_s); the extra (patches + index-1
//              saddles, 5.9-11.1 s) swings with the load more than with the change. Timed alone
//              (computePatches / findIndexOneSaddles after the same Del(P), min of 2, load 0.5-1):
//              patches 3.95 -> 3.80 s (CPU 5.9 -> 5.7: the rows save little), index-1 3.29 ->
//              3.34 s (CPU 6.5 -> 6.6, unchanged code), counts identical.
// The index-1 ring walks are not serialized: on 1EVE (load ~1) they take 0.19 s of CPU in
// 0.095 s (both cores); 16 walks in flight instead of 8: no gain.
// All merged (main after flowperf, sampling, flowperf2; idle; 1GRM and 1EVE 4 runs, GroEL one;
// ratios to cgal_s of the same run; the small inputs swing with cgal_s, 0.036-0.049 s on 1GRM):
//   input      cgal_s       refine      flow        features    after       bytes/sample
//   1GRM 1 Å   0.036-0.044  0.23-0.28   0.58-0.80   0.25-0.35   1.05-1.43   1327
//   1EVE 1 Å   0.34-0.40    0.41-0.53   0.71-0.82   0.24-0.28   1.39-1.59   1393
//   GroEL 256  12.5         0.45        0.85 (core 4.6 s)  0.41  1.70       1334
// (last stop: 1.40 / 2.08 / 2.25). Still over the target: the flow's patches and index-1 saddles
// (GroEL ~7 s of the 10.6 s flow), the first refinement round, the features on GroEL (5.1 s).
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
    benchmark::DoNotOptimize(computeFlow(rd).patches.size());  // what `isocurate critical` computes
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
// Issue 4's sampling target at 0.5 Å: all marching-tetrahedra vertices against feature-sensitive
// decimation (--decimate 3 --feature-sensitivity 0.3 --keep-below 3: on 1EVE its features differ from
// the full sampling's no more than the full sampling's own on a sub-voxel-shifted grid do;
// bench/compare_sampling.py).
BENCHMARK_CAPTURE(BM_Delaunay, 1GRM_0.5_full, std::string("1GRM_0.5"), 0.0, 0.0)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Delaunay, 1GRM_0.5_fs, std::string("1GRM_0.5"), 3.0, 0.3, 3.0)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Delaunay, 1EVE_0.5_full, std::string("1EVE_0.5"), 0.0, 0.0)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Delaunay, 1EVE_0.5_fs, std::string("1EVE_0.5"), 3.0, 0.3, 3.0)->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
