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
// Stop 20, same VM, whose 4 KiB page faults now cost 10-12 us (0.23 us per 4 KiB inside a huge
// page): the arrays below 4 MiB (merge records, node sums, arcs, the labels' tree, the output's
// nodes and arcs, the label array from the heap) took ~9000 faults per band-noise 128³ tree, a
// third of its time. Since then every array from 256 KiB is mapped in huge pages (common/pages).
// Idle, minimum of 7 iterations at 128³, 3 at 256³; stop 19: one run of its main alongside;
// stop 20: three full runs (ranges). The floor gains a little from it too (its degree array).
//   input              ct_s stop 19  ct_s stop 20  ratio stop 19  ratio stop 20  B/voxel 19 -> 20
//   GroEL 128³         0.121         0.075-0.099   1.37           0.84-1.15      22.0 -> 27.8
//   GroEL 256³         0.715         0.51-0.71     0.92           0.66-0.81      18.3 -> 18.2
//   betaGal 128³       0.213         0.108-0.128   1.60           0.95-1.16      27.3 -> 34.7
//   betaGal 256³       1.27          0.73-0.84     0.88           0.80-0.86      18.2 -> 18.2
//   band-noise 128³    0.248         0.122-0.147   1.59           0.98-1.31      30.4 -> 35.9
//   band-noise 256³    1.82          1.26-1.48     1.16           1.00-1.20      25.3 -> 24.4
//   noisy GroEL 128³   0.447         0.285-0.304   3.02           2.41-2.50      39.3 -> 39.8
//   noisy GroEL 256³   3.57          3.10-3.78     1.99           1.91-2.61      39.1 -> 39.1
// The 128³ peaks rose: the small arrays' last huge pages are rounded up, and mapped arrays no
// longer reuse heap pages left resident by the previous iteration (which the peak above the
// level before the call did not count). Stop 17's table and earlier ones: bench/HISTORY.md.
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
