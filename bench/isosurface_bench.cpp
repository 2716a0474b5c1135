// Isosurface extraction on a 256³ volume: our marching tetrahedra against VTK's
// vtkFlyingEdges3D (when VTK is installed: scripts/setup --bench) on the same samples, in the
// same run, with all cores and with one thread. Flying edges is marching cubes: it makes about
// half as many triangles as marching tetrahedra on the Freudenthal split (which also cuts the
// cube diagonals), so triangles/s is reported besides the time ratio.
//
// The field: a gyroid-like sum sin x cos y + sin y cos z + sin z cos x with a 32-voxel period
// plus a slow modulation, so the level set is a multi-sheeted surface filling the whole box.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>

#include "isosurface/isosurface.hpp"
#include "volume/volume.hpp"

#ifdef ISOCURATE_HAVE_VTK
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#endif

namespace {

using namespace isocurate;

constexpr int kN = 256;
constexpr double kIso = 0.1;

const Volume& benchVolume() {
  static const Volume v = [] {
    Volume vol = makeVolume({kN, kN, kN}, {1, 1, 1});
    const double w = 2 * std::numbers::pi / 32.0;
    for (int k = 0; k < kN; ++k)
      for (int j = 0; j < kN; ++j)
        for (int i = 0; i < kN; ++i) {
          const double x = w * i, y = w * j, z = w * k;
          const double g = std::sin(x) * std::cos(y) + std::sin(y) * std::cos(z) + std::sin(z) * std::cos(x);
          vol.at(i, j, k) = float(g + 0.3 * std::sin(0.11 * i + 0.07 * j) * std::cos(0.05 * k));
        }
    return vol;
  }();
  return v;
}

void runOurs(benchmark::State& state, int threads) {
  const Volume& v = benchVolume();
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
  std::size_t triangles = 0, vertices = 0;
  for (auto _ : state) {
    Mesh m = extractIsosurface(v, kIso);
    triangles = m.triangles.size();
    vertices = m.vertices.size();
    benchmark::DoNotOptimize(m.triangles.data());
  }
  state.counters["triangles"] = double(triangles);
  state.counters["vertices"] = double(vertices);
  state.counters["tri/s"] = benchmark::Counter(double(triangles), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_MarchingTetrahedra(benchmark::State& state) { runOurs(state, 0); }
void BM_MarchingTetrahedra_1thread(benchmark::State& state) { runOurs(state, 1); }
BENCHMARK(BM_MarchingTetrahedra)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_MarchingTetrahedra_1thread)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_AnalyzeMesh(benchmark::State& state) {
  const Mesh m = extractIsosurface(benchVolume(), kIso);
  for (auto _ : state) {
    MeshTopology t = analyzeMesh(m);
    benchmark::DoNotOptimize(t.euler);
  }
  state.counters["triangles"] = double(m.triangles.size());
}
BENCHMARK(BM_AnalyzeMesh)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

#ifdef ISOCURATE_HAVE_VTK
void runFlyingEdges(benchmark::State& state, int threads) {
  const Volume& v = benchVolume();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(kN, kN, kN);
  image->SetSpacing(1, 1, 1);
  image->SetOrigin(0, 0, 0);
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  // Same sample order (x fastest); VTK only reads it (save = 1: it does not free our buffer).
  array->SetArray(const_cast<float*>(v.values.data()), vtkIdType(v.values.size()), 1);
  array->SetName("f");
  image->GetPointData()->SetScalars(array);
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
  std::size_t triangles = 0, vertices = 0;
  for (auto _ : state) {
    auto fe = vtkSmartPointer<vtkFlyingEdges3D>::New();
    fe->SetInputData(image);
    fe->SetValue(0, kIso);
    // Geometry only, like ours: no normals, gradients or scalars.
    fe->ComputeNormalsOff();
    fe->ComputeGradientsOff();
    fe->ComputeScalarsOff();
    fe->Update();
    triangles = std::size_t(fe->GetOutput()->GetNumberOfPolys());
    vertices = std::size_t(fe->GetOutput()->GetNumberOfPoints());
  }
  state.counters["triangles"] = double(triangles);
  state.counters["vertices"] = double(vertices);
  state.counters["tri/s"] = benchmark::Counter(double(triangles), benchmark::Counter::kIsIterationInvariantRate);
}
void BM_VtkFlyingEdges3D(benchmark::State& state) { runFlyingEdges(state, 0); }
void BM_VtkFlyingEdges3D_1thread(benchmark::State& state) { runFlyingEdges(state, 1); }
BENCHMARK(BM_VtkFlyingEdges3D)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_VtkFlyingEdges3D_1thread)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
#endif

/// Keeps each run's real time per iteration and triangle count for the ratios printed at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  struct Result {
    double seconds = 0, triangles = 0;
  };
  std::map<std::string, Result> results;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.iterations == 0) continue;
      Result res;
      res.seconds = r.real_accumulated_time / double(r.iterations);
      const auto it = r.counters.find("triangles");
      if (it != r.counters.end()) res.triangles = it->second.value;
      results[r.benchmark_name()] = res;
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  const auto& R = reporter.results;
  auto get = [&](const char* name) -> const RatioReporter::Result* {
    for (const auto& [k, v] : R)
      if (k.rfind(name, 0) == 0 && (k.size() == std::string(name).size() || k[std::string(name).size()] == '/'))
        return &v;
    return nullptr;
  };
  const auto* ours = get("BM_MarchingTetrahedra");
  const auto* ours1 = get("BM_MarchingTetrahedra_1thread");
  std::printf("\nisosurface 256^3, iso %.2f:\n", kIso);
  if (ours && ours1)
    std::printf("  TBB speedup of marching tetrahedra (all threads / 1 thread): %.2fx\n",
                ours1->seconds / ours->seconds);
#ifdef ISOCURATE_HAVE_VTK
  const auto* fe = get("BM_VtkFlyingEdges3D");
  const auto* fe1 = get("BM_VtkFlyingEdges3D_1thread");
  auto line = [](const char* what, const RatioReporter::Result* a, const RatioReporter::Result* b) {
    if (!a || !b) return;
    std::printf("  %s: time ratio ours/vtkFlyingEdges3D = %.2f; triangles %.0f vs %.0f (%.2fx); "
                "triangles/s ratio ours/FE = %.2f\n",
                what, a->seconds / b->seconds, a->triangles, b->triangles, a->triangles / b->triangles,
                (a->triangles / a->seconds) / (b->triangles / b->seconds));
  };
  line("all threads", ours, fe);
  line("1 thread", ours1, fe1);
#else
  std::printf("  (VTK not found at configure time: no vtkFlyingEdges3D comparison; scripts/setup --bench)\n");
#endif
  return 0;
}
