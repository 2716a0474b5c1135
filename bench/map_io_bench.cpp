// Map reading and writing against gemmi (the library the project would otherwise use for this
// step), on the real maps. Compare the pairs as ratios: readMap vs gemmi::Ccp4::read_ccp4 +
// setup(ReorderOnly) (which gives the same x-fastest layout), writeMrc vs write_ccp4_map.
// readMap does more work than gemmi (file-size checks, NaN scan), so parity is the goal.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <cmath>

#include <gemmi/ccp4.hpp>
#include <gemmi/gz.hpp>

#include "volume/volume.hpp"

namespace {

const std::filesystem::path kData = ISOCURATE_DATA_DIR;

void BM_readMap(benchmark::State& state, const char* name) {
  const auto path = kData / name;
  for (auto _ : state) {
    isocurate::Volume v = isocurate::readMap(path);
    benchmark::DoNotOptimize(v.values.data());
  }
  state.SetBytesProcessed(std::int64_t(state.iterations()) *
                          std::int64_t(isocurate::readMap(path).size() * 4));
}

void BM_gemmiRead(benchmark::State& state, const char* name) {
  const std::string path = (kData / name).string();
  std::size_t n = 0;
  for (auto _ : state) {
    gemmi::Ccp4<float> map;
    map.read_ccp4(gemmi::MaybeGzipped(path));
    map.setup(NAN, gemmi::MapSetup::ReorderOnly);
    n = map.grid.data.size();
    benchmark::DoNotOptimize(map.grid.data.data());
  }
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(n * 4));
}

void BM_writeMrc(benchmark::State& state) {
  const isocurate::Volume v = isocurate::readMap(kData / "betaGal_cryoEM_3.54A_vox.mrc");
  const auto out = std::filesystem::temp_directory_path() / "isocurate_bench_write.mrc";
  for (auto _ : state) isocurate::writeMrc(v, out);
  std::filesystem::remove(out);
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(v.size() * 4));
}

void BM_gemmiWrite(benchmark::State& state) {
  gemmi::Ccp4<float> map;
  map.read_ccp4(gemmi::MaybeGzipped((kData / "betaGal_cryoEM_3.54A_vox.mrc").string()));
  map.setup(NAN, gemmi::MapSetup::ReorderOnly);
  const auto out = std::filesystem::temp_directory_path() / "isocurate_bench_gemmi.mrc";
  for (auto _ : state) {
    map.update_ccp4_header(2, true);
    map.write_ccp4_map(out.string());
  }
  std::filesystem::remove(out);
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(map.grid.data.size() * 4));
}

}  // namespace

BENCHMARK_CAPTURE(BM_readMap, betaGal_100cube, "betaGal_cryoEM_3.54A_vox.mrc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_gemmiRead, betaGal_100cube, "betaGal_cryoEM_3.54A_vox.mrc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_readMap, x3PQR_gz_axis213, "3PQR_xray_density.ccp4.gz")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_gemmiRead, x3PQR_gz_axis213, "3PQR_xray_density.ccp4.gz")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_readMap, emd1832_64cube, "emd_1832.map")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_gemmiRead, emd1832_64cube, "emd_1832.map")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_writeMrc)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_gemmiWrite)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
