// Contour tree time against the floor measured in the same run (issue 3): the floor is what any
// join/split-tree contour tree must do at least, sorting the values plus ONE union-find sweep
// over the Freudenthal 14-neighbourhood (the same sort and sweep code, single-threaded sweep).
// Since stop 16 the contour tree's sweeps read a precomputed mask of each vertex's upper
// neighbours (one streaming pass) instead of testing 14 neighbour slots; the floor is measured
// both ways in each iteration, plain and with that mask pass counted (floor_plain_s,
// floor_masked_s), and floor_s is the faster: the ratio is against the strictest reference.
// The contour tree does the sort, both sweeps (concurrently), the merge, the minimal tree with
// Genus nodes, Euler characteristics and the per-sample arc labels. Counters: floor_s, ct_s,
// ratio = ct / floor (target <= 1.5), nodes, and peak memory of computeContourTree per voxel
// (resident-set high-water mark above the level before the call; the input is not counted).
//
// Inputs, 128³ and 256³: GroEL (1OEL heptamer, shared/data) as a blurred density (4 Å) from the
// density stage, resampled onto the cube; the same with Gaussian noise of 3% of its maximum,
// white (groel_noisy: ~45% of the samples critical, a stress case) and smoothed over 1.25 voxels
// like a real map's band-limited noise (groel_bandnoise: ~0.9M critical nodes at 256³, the
// issue's noisy map with ~10⁶ critical points); and the real betaGal cryo-EM map (100³)
// upsampled by the PL interpolant.
//
// Figures (earlier ones, with the old floor, in bench/HISTORY.md). Since f76329a the floor's
// sweep is the contour tree's own sweep of the merge over every sample (rank-indexed tree,
// without the links' χ): the old grid-indexed join sweep had become 10-25% slower than that
// (GroEL 256³ 0.90-1.10 vs 0.73-0.83 s, noisy 2.3-3.9 vs 2.1-2.6 s) and flattered the ratio.
// Since stop 14 the floor's sweep keeps its union-find state in 4 bytes per vertex (as the merge
// over every sample does) and every mapped array asks for transparent huge pages. Since stop 15
// the C' sweeps touch 4 bytes per vertex too (their heads; the union-find runs over C' indices).
// Since stop 16 both kinds of sweep read the upper-neighbour masks (see above).
// Stop 17, on a different VM (AMD EPYC Zen 5, paravirtualized: a page fault costs ~1-2 us, and
// run-to-run swings of 30% in the floor itself). Idle, minimum of 7 iterations at 128³, 3 at 256³.
// main: stop 16's (three full runs, eight more of band noise); mid: this stop's states before the
// aligned buffers (labels' tree numbered in peeling order, 4-way pair table, output beside the
// labels, the executables' huge pages for heap blocks; five runs); final: with the contour tree's
// buffers mapped in whole, aligned huge pages (two full runs; the floor gains from it as much):
//   input              ct_s main   ct_s final  ratio main  ratio mid   ratio final  B/voxel final
//   GroEL 128³         0.12-0.14   0.12-0.15   1.05-1.33   1.06-1.43   1.16-1.32    22.0
//   GroEL 256³         0.66-0.83   0.70-0.82   0.94-1.34   0.74-1.10   0.76-0.92    18.3
//   betaGal 128³       0.19-0.23   0.18-0.19   1.36-1.81   1.27-1.71   1.38-1.43    27.3
//   betaGal 256³       0.92-1.23   1.04-1.10   0.84-1.22   0.69-1.18   0.77-0.80    18.2
//   band-noise 128³    0.20-0.27   0.21-0.22   1.32-2.00   1.25-1.54   1.39-1.43    30.4
//   band-noise 256³    1.67-2.71   1.81-1.86   1.35-1.96   1.11-1.56   1.10-1.18    25.3
//   noisy GroEL 128³   0.51-0.64   0.46-0.47   3.37-4.16   2.19-3.00   2.87-2.90    39.3
//   noisy GroEL 256³   4.88-6.13   3.69-3.70   3.26-3.87   1.92-2.69   2.13-2.19    39.1
// Band noise 256³, phases of the final runs: sort 0.32-0.33, sweeps 0.84-0.87, merge 0.04-0.05,
// labels 0.61, output 0.03 (main: labels 0.75-1.03, merge 0.10, output 0.05-0.09): the labels'
// tree 0.21-0.28 -> 0.08-0.12 s, the pair table's searches 7.7M -> 6.0M. Stop 16's figures (other
// VM) are in bench/HISTORY.md.
// Clean maps: C' (padding and non-PL-regular samples) is ~2% of the samples, the trees are built
// and merged on it; band-noise (6.7%) too, where the labels' tree searches and the two C' sweeps
// are the cost. White noise (45% of the samples in C'): the merge over every sample on
// rank-indexed trees with parallel output; its two concurrent sweeps cost ~1.5x the floor, merge
// and output ~0.85x of it together. Under load the ratios rise (the floor's sweep is serial, the
// contour tree's sort, two sweeps and labelling want both cores).
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include "density/density.hpp"
#include "topology/detail_contour_tree.hpp"
#include "topology/topology.hpp"
#include "volume/volume.hpp"
#include "bench_support.hpp"

using namespace isocurate;

namespace {

const std::filesystem::path kData = ISOCURATE_DATA_DIR;


const Volume& input(const std::string& name, int n) {
  static std::map<std::pair<std::string, int>, Volume> cache;
  const auto key = std::pair{name, n};
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  Volume v;
  if (name == "betaGal") {
    v = bench::resampleCube(readMap(kData / "betaGal_cryoEM_3.54A_vox.mrc"), n);
  } else {
    const Model model = readModel(kData / "1OEL_GroEL_heptamer.pdb");
    DensityOptions opt;
    opt.mode = DensityMode::Blurred;
    opt.resolution = 4.0;
    opt.spacing = 1.5;
    v = bench::resampleCube(synthesizeDensity(model, opt), n);
    // White noise makes ~45% of the samples critical; noise smoothed over 1.25 voxels makes
    // 5-7% critical (~0.9M nodes at 256³), the "noisy map with ~10⁶ critical points".
    if (name == "groel_noisy") bench::addNoise(v, 0.03 * computeStats(v).max, 0.0, 1);
    if (name == "groel_bandnoise") bench::addNoise(v, 0.03 * computeStats(v).max, 1.25, 1);
  }
  return cache.emplace(key, std::move(v)).first->second;
}

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }


// The floor: sort + one sweep, with the contour tree's own code; masked: with the upper-neighbour
// masks the contour tree's sweeps use (computed in the sort's key pass, counted in the floor).
double floorSeconds(const Volume& v, bool masked) {
  const ValueStats s = computeStats(v);
  const auto t0 = std::chrono::steady_clock::now();
  const detail::PaddedGrid g(v, detail::defaultPadValue(s.min, s.max));
  const detail::VertexOrder ord = detail::sortVertices(g, masked);
  auto slots = detail::makeBuffer<detail::RankSlot>(g.n);  // kUnswept
  auto parent = detail::makeBuffer<std::uint32_t>(g.n);
  auto degree = detail::makeBuffer<std::uint8_t>(g.n);
  detail::floorJoinSweep(g, ord, slots.get(), parent.get(), degree.get());
  benchmark::DoNotOptimize(parent[g.n / 2]);
  return seconds(std::chrono::steady_clock::now() - t0);
}

void BM_ContourTree(benchmark::State& state, const std::string& name) {
  const int n = int(state.range(0));
  const Volume& v = input(name, n);
  double floorTotal = 0, ctTotal = 0, floorMin = 1e300, ctMin = 1e300, bytes = 0;
  double plainMin = 1e300, maskedMin = 1e300;
  // Phase split from the stage's own progress marks: 0.2 sorted, 0.6 swept, 0.7 merged, 0.8
  // arc ends resolved, arcs ordered and samples labelled (both merges: label_s includes the arc
  // ordering), 1.0 done.
  std::map<double, double> phaseEnd;
  std::size_t nodes = 0;
  for (auto _ : state) {
    // The floor is the faster of the two sweeps in this iteration (the strict reference).
    const double plain = floorSeconds(v, false), masked = floorSeconds(v, true);
    plainMin = std::min(plainMin, plain);
    maskedMin = std::min(maskedMin, masked);
    const double floor = std::min(plain, masked);
    floorTotal += floor;
    floorMin = std::min(floorMin, floor);
    const bench::PeakMemory peak;  // this call's peak, freed memory returned first
    const auto t0 = std::chrono::steady_clock::now();
    ContourTreeOptions opt;
    opt.progress = [&](std::string_view, double f) {
      phaseEnd[f] += seconds(std::chrono::steady_clock::now() - t0);
    };
    ContourTree t = computeContourTree(v, opt);
    const double ct = seconds(std::chrono::steady_clock::now() - t0);
    ctTotal += ct;
    ctMin = std::min(ctMin, ct);
    bytes = std::max(bytes, peak.bytes());
    nodes = t.nodes.size();
    benchmark::DoNotOptimize(t.arcs.data());
  }
  const double it = double(state.iterations());
  // Minima over the iterations (floor and contour tree alternate): single runs of these
  // memory-latency-bound sweeps swing by 30% on this VM; the ratio of the means is kept beside.
  state.counters["floor_s"] = floorMin;
  state.counters["floor_plain_s"] = plainMin;
  state.counters["floor_masked_s"] = maskedMin;
  state.counters["ct_s"] = ctMin;
  state.counters["ratio"] = ctMin / floorMin;
  state.counters["ratio_mean"] = ctTotal / floorTotal;
  state.counters["nodes"] = double(nodes);
  state.counters["sort_s"] = phaseEnd[0.2] / it;
  state.counters["sweeps_s"] = (phaseEnd[0.6] - phaseEnd[0.2]) / it;
  state.counters["merge_s"] = (phaseEnd[0.7] - phaseEnd[0.6]) / it;
  state.counters["label_s"] = (phaseEnd[0.8] - phaseEnd[0.7]) / it;
  state.counters["output_s"] = (phaseEnd[1.0] - phaseEnd[0.8]) / it;
  state.counters["bytes_per_voxel"] = bytes / double(v.size());
}

// 128³ runs last 0.1-0.3 s, where this VM's swings are widest: the minimum of seven
// iterations there (three at 256³).
const bool kRegistered = [] {
  for (const char* name : {"groel", "groel_noisy", "groel_bandnoise", "betaGal"})
    for (const auto [n, iterations] : {std::pair{128, 7}, std::pair{256, 3}})
      benchmark::RegisterBenchmark((std::string("BM_ContourTree/") + name).c_str(), BM_ContourTree, std::string(name))
          ->Arg(n)
          ->Unit(benchmark::kSecond)
          ->Iterations(iterations);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
