// The software rasterizer (render stage) on a real picture: the 1EVE acetylcholinesterase
// feature mesh (features in the paper's colors, analysis defaults of `isocurate render`) at
// 1024 × 1024 from the automatic view. No comparable library is installed (VTK in Debian has
// no off-screen OSMesa; see render.hpp), so this reports absolute rates: triangles/s and
// output pixels/s, for the supersampling factors 1 and 3 (default) and 1 thread vs all.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <memory>

#include "density/density.hpp"
#include "output/output.hpp"
#include "pipeline/pipeline.hpp"
#include "render/render.hpp"

namespace {

using namespace isocurate;

const ColoredMesh& eveMesh() {
  static const ColoredMesh m = [] {
    const Model model = readModel(std::string(ISOCURATE_DATA_DIR) + "/1EVE_TcAChE_donepezil_withH.pdb");
    DensityOptions d;
    d.blobbiness = 1.0;
    PipelineOptions po;
    po.regularize = PipelineOptions::kAutoRegularize;
    const SurfaceAnalysis a = analyzeSurface(padVolume(synthesizeDensity(model, d)), defaultIsovalue(d), po);
    return featureMesh(a.restricted, a.features);
  }();
  return m;
}

void BM_Render1EVE(benchmark::State& state) {
  const ColoredMesh& m = eveMesh();
  RenderOptions o;
  o.width = o.height = 1024;
  o.supersample = int(state.range(0));
  const bool single = state.range(1) == 1;
  std::unique_ptr<tbb::global_control> limit;
  if (single) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, 1);
  ViewOptions vo;
  vo.aspect = 1;
  const Camera cam = autoCamera(m.mesh, autoView(m.mesh, m.attributes), vo);
  for (auto _ : state) benchmark::DoNotOptimize(renderMesh(m.mesh, m.attributes, cam, o).rgb.data());
  state.counters["triangles"] = double(m.mesh.triangles.size());
  state.counters["triangles/s"] =
      benchmark::Counter(double(m.mesh.triangles.size()) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["pixels/s"] = benchmark::Counter(1024.0 * 1024 * state.iterations(), benchmark::Counter::kIsRate);
}
// Args: supersample, threads (1: one thread; 0: all)
BENCHMARK(BM_Render1EVE)->Args({1, 0})->Args({3, 0})->Args({3, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
