// Density synthesis on acetylcholinesterase (1EVE, 4254 protein heavy atoms) at 1.0 and 0.5 Å:
// ours (1 and 2 threads) against gemmi's DensityCalculator splatting the same kernels with the
// same cut-off on the same grid, and against the brute-force atoms × grid sum (estimated from a
// subset of the grid). Before the timings, a table of how closely the VanDerWaals mode follows
// the union of van der Waals balls as a function of the blobbiness B (skip: --no-fidelity).
//
// Run: build/bench/density_bench [--no-fidelity] [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>
#include <string>

#include "../tests/density_support.hpp"
#include "density/density.hpp"

using namespace isocurate;
namespace fs = std::filesystem;

namespace {

const fs::path kData = ISOCURATE_DATA_DIR;

const Model& model1EVE() {
  static const Model m = readModel(kData / "1EVE_TcAChE_donepezil_withH.pdb");
  return m;
}

DensityOptions options(double spacing, DensityMode mode) {
  DensityOptions o;
  o.spacing = spacing;
  o.mode = mode;
  return o;
}

/// Grid samples inside the atoms' cut-off balls (the work of a splatting method).
double touchedSamples(const Model& m, const DensityOptions& o) {
  double n = 0;
  for (const Atom& a : m.atoms) {
    const double r = atomKernel(a, o).cutoffRadius / o.spacing;
    n += 4.0 / 3.0 * 3.14159265358979 * r * r * r;
  }
  return n;
}

/// Mean seconds per run, recorded by name for the ratio table printed at the end.
std::map<std::string, double>& timings() {
  static std::map<std::string, double> t;
  return t;
}

std::string key(const char* what, double spacing, DensityMode mode, int threads = 0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s %s %.1f A%s", what,
                mode == DensityMode::VanDerWaals ? "vdw" : "blurred", spacing,
                threads ? (threads == 1 ? " 1 thread" : " 2 threads") : "");
  return buf;
}

/// Counters of a run; `seconds` > 0 adds the cost per touched sample.
void setCounters(benchmark::State& state, const DensityOptions& o, double seconds) {
  const Model& m = model1EVE();
  const Volume g = densityGrid(m, o);
  const double touched = touchedSamples(m, o);
  state.counters["atoms"] = double(m.atoms.size());
  state.counters["grid_points"] = double(g.size());
  state.counters["nx"] = g.dims[0];
  state.counters["ny"] = g.dims[1];
  state.counters["nz"] = g.dims[2];
  state.counters["touched_points"] = touched;
  if (seconds > 0) state.counters["ns_per_touched"] = seconds * 1e9 / touched;
}

void BM_Ours(benchmark::State& state, double spacing, DensityMode mode, int threads) {
  const DensityOptions o = options(spacing, mode);
  tbb::task_arena arena(threads);
  double seconds = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    Volume v;
    arena.execute([&] { v = synthesizeDensity(model1EVE(), o); });
    benchmark::DoNotOptimize(v.values.data());
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  timings()[key("ours", spacing, mode, threads)] = seconds / double(state.iterations());
  setCounters(state, o, seconds / double(state.iterations()));
}

void BM_Gemmi(benchmark::State& state, double spacing, DensityMode mode) {
  const DensityOptions o = options(spacing, mode);
  double seconds = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    Volume v = testsupport::gemmiDensity(model1EVE(), o);
    benchmark::DoNotOptimize(v.values.data());
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  timings()[key("gemmi", spacing, mode)] = seconds / double(state.iterations());
  setCounters(state, o, seconds / double(state.iterations()));
}

/// Brute force: every atom at every sample, the cost a method without a cut-off pays. Timed on
/// every 64th grid plane and scaled to the whole grid (the full sum takes minutes at 0.5 Å).
void BM_BruteForceEstimate(benchmark::State& state, double spacing, DensityMode mode) {
  const DensityOptions o = options(spacing, mode);
  const Model& m = model1EVE();
  const Volume g = densityGrid(m, o);
  std::vector<AtomKernel> kernels;
  for (const Atom& a : m.atoms) kernels.push_back(atomKernel(a, o));
  double seconds = 0, planes = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    double sum = 0;
    planes = 0;
    for (int k = g.dims[2] / 128; k < g.dims[2]; k += 64, ++planes)
      for (int j = 0; j < g.dims[1]; ++j)
        for (int i = 0; i < g.dims[0]; ++i) {
          const Vec3 x = g.position(i, j, k);
          double f = 0;
          for (std::size_t q = 0; q < m.atoms.size(); ++q)
            f += kernels[q].weight * std::exp(-kernels[q].alpha * squaredNorm(x - m.atoms[q].position));
          sum += f;
        }
    benchmark::DoNotOptimize(sum);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const double full = seconds / double(state.iterations()) * g.dims[2] / planes;
  timings()[key("brute force (estimated)", spacing, mode)] = full;
  state.counters["estimated_full_s"] = full;
  state.counters["planes_timed"] = planes;
  setCounters(state, o, 0);
}

void registerAll() {
  for (const DensityMode mode : {DensityMode::VanDerWaals, DensityMode::Blurred})
    for (const double s : {1.0, 0.5}) {
      const std::string tag = std::string(mode == DensityMode::VanDerWaals ? "vdw" : "blurred") +
                              "/1EVE/spacing:" + (s == 1.0 ? "1.0" : "0.5");
      for (const int t : {1, 2})
        benchmark::RegisterBenchmark(("ours/" + tag + "/threads:" + std::to_string(t)).c_str(),
                                     BM_Ours, s, mode, t)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      benchmark::RegisterBenchmark(("gemmi/" + tag).c_str(), BM_Gemmi, s, mode)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
      benchmark::RegisterBenchmark(("bruteforce_estimate/" + tag).c_str(), BM_BruteForceEstimate, s,
                                   mode)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
    }
}

/// Speed-up of an embarrassingly parallel loop on 2 threads: what this machine gives right now
/// (on a shared, loaded machine it can be ~1, and the threads column below means nothing).
double parallelCalibration() {
  std::vector<double> out(64);
  double best[3] = {1e9, 1e9, 1e9};
  for (int rep = 0; rep < 2; ++rep)
    for (int th : {1, 2}) {
      tbb::task_arena arena(th);
      const auto t0 = std::chrono::steady_clock::now();
      arena.execute([&] {
        tbb::parallel_for(0, 64, [&](int i) {
          double sum = 0;
          for (int k = 0; k < 300000; ++k) sum += std::sqrt(double(k + i));
          out[i] = sum;
        });
      });
      best[th] = std::min(best[th], std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  benchmark::DoNotOptimize(out.data());
  return best[1] / best[2];
}

void printRatios() {
  const auto& t = timings();
  std::printf("\nDensity synthesis, 1EVE (%zu atoms): time and ratio to ours\n",
              model1EVE().atoms.size());
  std::printf("(a trivially parallel loop runs %.2fx faster on 2 threads on this machine now)\n",
              parallelCalibration());
  std::printf("%-34s %12s %14s %14s\n", "", "seconds", "/ ours 1 thr", "/ ours 2 thr");
  for (const DensityMode mode : {DensityMode::VanDerWaals, DensityMode::Blurred})
    for (const double s : {1.0, 0.5}) {
      const auto one = t.find(key("ours", s, mode, 1)), two = t.find(key("ours", s, mode, 2));
      if (one == t.end() || two == t.end()) continue;
      for (const char* what : {"ours", "gemmi", "brute force (estimated)"}) {
        for (int threads : std::string(what) == "ours" ? std::vector<int>{1, 2} : std::vector<int>{0}) {
          const auto it = t.find(key(what, s, mode, threads));
          if (it == t.end()) continue;
          std::printf("%-34s %12.4f %14.2f %14.2f\n", it->first.c_str(), it->second,
                      it->second / one->second, it->second / two->second);
        }
      }
    }
}

/// How closely {blobby >= 1} follows the union of van der Waals balls, and how smooth it is.
void printFidelity() {
  std::printf("VanDerWaals mode against the union of van der Waals balls (Bondi radii)\n");
  std::printf("MC: 200000 uniform samples in the atoms' box + 3 A (continuous field); grid: "
              "samples of the synthesized map (counts x voxel volume). {blobby >= 1} contains "
              "the union, so the symmetric difference is the excess.\n");
  std::printf("topology: components of {f>=1} / isosurface components / total genus of the PL "
              "level set, at 1.0 and 0.5 A spacing\n");
  std::printf("MC vol, MC sym: volume of {blobby >= 1} and symmetric difference over the union "
              "volume; mean d, max d: distance (A) of the excess from the union (max over the "
              "samples); grid1: voxel volume ratio at 1 A\n");
  std::printf("%-6s %4s %9s %8s %8s %7s %7s %8s | %-18s | %-18s\n", "model", "B", "union A3",
              "MC vol", "MC sym", "mean d", "max d", "grid1", "topology 1.0 A", "topology 0.5 A");
  for (const char* file : {"1GRM_gramicidinA_model1.pdb", "1EVE_TcAChE_donepezil_withH.pdb"}) {
    const Model m = readModel(kData / file);
    for (const double B : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 8.0}) {
      const auto mc = testsupport::compareBlobbyWithUnion(m.atoms, B, 200000);
      DensityOptions o;
      o.blobbiness = B;
      const Volume v1 = synthesizeDensity(m, o);
      const auto g1 = testsupport::compareGridWithUnion(m.atoms, v1, 1.0);
      const auto t1 = testsupport::superlevelTopology(v1, 1.0);
      o.spacing = 0.5;
      const auto t5 = testsupport::superlevelTopology(synthesizeDensity(m, o), 1.0);
      std::printf("%-6.4s %4.1f %9.0f %8.3f %8.3f %7.2f %7.2f %8.3f | %2d %4d %6lld     | %2d %4d %6lld\n",
                  m.name.c_str(), B, mc.unionVolume, mc.blobVolume / mc.unionVolume,
                  mc.symmetricDifference / mc.unionVolume, mc.meanExcessDistance,
                  mc.maxExcessDistance, g1.blobVolume / g1.unionVolume,
                  t1.components, t1.surfaceComponents(), t1.genus(), t5.components,
                  t5.surfaceComponents(), t5.genus());
    }
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  bool fidelity = true;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--no-fidelity") == 0) {
      fidelity = false;
      for (int j = i; j + 1 < argc; ++j) argv[j] = argv[j + 1];
      --argc;
      break;
    }
  benchmark::Initialize(&argc, argv);
  if (fidelity) printFidelity();
  registerAll();
  benchmark::RunSpecifiedBenchmarks();
  printRatios();
  benchmark::Shutdown();
  return 0;
}
