// Contour tree time against the floor measured in the same run (issue 3): the floor is what any
// join/split-tree contour tree must do at least, sorting the values plus ONE union-find sweep
// over the Freudenthal 14-neighbourhood (the same sort and sweep code, single-threaded sweep).
// The contour tree does the sort, both sweeps (concurrently), the merge, the minimal tree with
// Genus nodes, Euler characteristics and the per-sample arc labels. Counters: floor_s, ct_s,
// ratio = ct / floor (target <= 1.5), nodes, and peak memory of computeContourTree per voxel
// (resident-set high-water mark above the level before the call; the input is not counted).
//
// Inputs, 128³ and 256³: GroEL (1OEL heptamer, shared/data) as a blurred density (4 Å) from the
// density stage, resampled onto the cube; the same with Gaussian noise of 3% of its maximum
// (a busy tree, like a noisy cryo-EM map); and the real betaGal cryo-EM map (100³) upsampled by
// the PL interpolant.
//
// Measured (idle; seconds; before = the merge over every sample, mean of 2; after = the merge on
// C' where C' is sparse, min of 3 alternating with the floor; two idle runs of the after build,
// ratio [run 1 / run 2]; the floor itself varies 1.18-1.40 s between runs at 256³):
//   input             before ct [ratio]  after ct (s)   ratio       ratio_lean  B/voxel before->after
//   GroEL 128³        0.267 [2.27]       0.146 / 0.138  1.02 / 1.14  - / 1.44   32.6 -> 29.5
//   GroEL 256³        2.86  [2.46]       1.27  / 1.32   0.91 / 1.11  - / 1.30   31.8 -> 24.6
//   betaGal 128³      0.329 [1.85]       0.231 / 0.231  1.15 / 1.29  - / 1.74   32.8 -> 34.4
//   betaGal 256³      3.69  [2.05]       1.87  / 2.16   0.94 / 1.00  - / 1.28   31.8 -> 24.6
//   noisy GroEL 128³  0.551 [2.70]       0.601 / 0.631  2.57 / 2.63  - / 2.83   38.9
//   noisy GroEL 256³  6.09  [2.42]       6.25  / 6.22   2.31 / 2.06  - / 2.24   38.5
// Phases of GroEL 256³ after: sort 0.41-0.45, sweeps 0.72-0.75, merge on C' 0.01, labels 0.24,
// output 0.01 s. C' is ~2% of the samples of the clean maps (the merge on it takes 0.01 s
// instead of 1.3 s); the noisy map (45%) is merged over every sample: merge 1.97 s, output 0.82.
// The C' sweeps take one find per PL-regular sample, which the plain floor does not: ratio_lean
// (run 2 only) was the ratio to a floor whose sweep did the same, 8-25% below floor_s. That lean
// sweep is gone again (it shared the plain sweep's template and made the floor itself ~10% slower,
// which flatters the ratio; run 2's floor had it, run 1's did not). Under load
// (another job on the 2 cores) the ratios rise to 1.4-1.9 on the clean maps: the floor's sweep is
// serial, the contour tree's sort, two sweeps and labelling want both cores. The noisy map stays
// over the 1.5x target: its two concurrent sweeps cost ~1.1x the floor's one and the merge over
// every sample ~0.7x.
// Merge over every sample with rank-indexed trees and records (parents mostly a few ranks away)
// and the node sums prefetched, measured only under load (2 cores, load 4-6, A/B alternating):
// noisy 128³ merge 0.26-0.36 -> 0.10-0.14 s, ratio 2.44 -> 1.71-1.78 at load 4.5; noisy 256³
// merge 2.3-3.8 -> 0.75-1.27 s, ratio 3.55-3.57 -> 1.68 at load 4 (2.87 at load 6);
// 39.0 / 38.7 bytes/voxel. Idle ratios not yet measured.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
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
    if (name == "groel_noisy") {
      const ValueStats s = computeStats(v);
      std::mt19937 rng(1);
      std::normal_distribution<float> noise(0.0f, float(0.03 * s.max));
      for (float& x : v.values) x += noise(rng);
    }
  }
  return cache.emplace(key, std::move(v)).first->second;
}

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }


// The floor: sort + one sweep, with the contour tree's own code.
double floorSeconds(const Volume& v) {
  const ValueStats s = computeStats(v);
  const auto t0 = std::chrono::steady_clock::now();
  const detail::PaddedGrid g(v, detail::defaultPadValue(s.min, s.max));
  detail::VertexOrder ord = detail::sortVertices(g);
  auto slots = detail::makeBuffer<detail::SweepSlot>(g.n);
  detail::initSweepSlots(ord, g.n, slots.get());
  ord.rank.reset();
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
  // Phase split from the stage's own progress marks: 0.2 sorted, 0.6 swept, 0.7 merged, 0.8
  // labelled (the PL-regular samples, when merged on C'), 1.0 done.
  std::map<double, double> phaseEnd;
  std::size_t nodes = 0;
  for (auto _ : state) {
    const double floor = floorSeconds(v);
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

}  // namespace

BENCHMARK_CAPTURE(BM_ContourTree, groel, std::string("groel"))->Arg(128)->Arg(256)->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_ContourTree, groel_noisy, std::string("groel_noisy"))->Arg(128)->Arg(256)->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_ContourTree, betaGal, std::string("betaGal"))->Arg(128)->Arg(256)->Unit(benchmark::kSecond)->Iterations(3);

BENCHMARK_MAIN();
