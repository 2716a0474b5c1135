// Isosurface extraction on a 256³ volume: our marching tetrahedra against VTK's
// vtkFlyingEdges3D (when VTK is installed: scripts/setup --bench) on the same samples, in the
// same run, with all cores and with one thread; and the topology report against CGAL. Flying edges is marching cubes: it makes about
// half as many triangles as marching tetrahedra on the Freudenthal split (which also cuts the
// cube diagonals), so triangles/s is reported besides the time ratio.
//
// The field: a gyroid-like sum sin x cos y + sin y cos z + sin z cos x with a 32-voxel period
// plus a slow modulation, so the level set is a multi-sheeted surface filling the whole box.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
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

Volume gyroid(int n) {
  Volume vol = makeVolume({n, n, n}, {1, 1, 1});
  const double w = 2 * std::numbers::pi / 32.0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = w * i, y = w * j, z = w * k;
        const double g = std::sin(x) * std::cos(y) + std::sin(y) * std::cos(z) + std::sin(z) * std::cos(x);
        vol.at(i, j, k) = float(g + 0.3 * std::sin(0.11 * i + 0.07 * j) * std::cos(0.05 * k));
      }
  return vol;
}

const Volume& benchVolume() {
  static const Volume v = gyroid(kN);
  return v;
}

/// The topology-report comparison runs on 128³ (about 1.8 M triangles): CGAL takes minutes
/// on the 14 M triangles of the 256³ surface.
const Mesh& reportMesh() {
  static const Mesh m = extractIsosurface(gyroid(128), kIso);
  return m;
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
  const Mesh& m = reportMesh();
  for (auto _ : state) {
    MeshTopology t = analyzeMesh(m);
    benchmark::DoNotOptimize(t.euler);
  }
  state.counters["triangles"] = double(m.triangles.size());
}
BENCHMARK(BM_AnalyzeMesh)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

/// The same report with CGAL: check the soup is an oriented manifold, build a Surface_mesh,
/// label connected components, closedness, area and volume. The Euler characteristic per
/// component would need more on top; this is the lower bound of what CGAL takes for it.
void BM_CgalTopologyReport(benchmark::State& state) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SM = CGAL::Surface_mesh<K::Point_3>;
  namespace PMP = CGAL::Polygon_mesh_processing;
  const Mesh& m = reportMesh();
  std::vector<K::Point_3> points;
  points.reserve(m.vertices.size());
  for (const Vec3& p : m.vertices) points.emplace_back(p.x, p.y, p.z);
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(m.triangles.size());
  for (const auto& t : m.triangles) polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  for (auto _ : state) {
    if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) state.SkipWithError("not a polygon mesh");
    SM sm;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
    auto fcc = sm.add_property_map<SM::Face_index, std::size_t>("f:cc", 0).first;
    const std::size_t components = PMP::connected_components(sm, fcc);
    const bool closed = CGAL::is_closed(sm);
    const double area = PMP::area(sm);
    const double volume = closed ? PMP::volume(sm) : 0.0;
    benchmark::DoNotOptimize(components + area + volume);
  }
  state.counters["triangles"] = double(m.triangles.size());
}
BENCHMARK(BM_CgalTopologyReport)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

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
  const auto* an = get("BM_AnalyzeMesh");
  const auto* cg = get("BM_CgalTopologyReport");
  if (an && cg)
    std::printf("  topology report on %.0f triangles: analyzeMesh %.3f s, CGAL soup check + "
                "Surface_mesh + components + area/volume %.3f s: ratio ours/CGAL = %.2f\n",
                an->triangles, an->seconds, cg->seconds, an->seconds / cg->seconds);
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
