// Mesh writers (and readPly) against CGAL's polygon-soup I/O on the same mesh, in the same run:
// binary PLY, OFF, OBJ, binary STL, and reading the binary PLY back. The ratios ours/CGAL are
// printed at the end. The mesh: the Y-channel block's isosurface at 0.3 Å (about a million
// triangles), made with the synth and isosurface stages. CGAL writes Epick points in double
// precision (binary PLY: 24 bytes per vertex against our 12); for OFF/OBJ it is given 9
// significant digits, what a float needs and about what we print. File sizes are reported.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "isosurface/isosurface.hpp"
#include "output/output.hpp"
#include "synth/synth.hpp"

namespace {

using namespace isocurate;
using Point = CGAL::Epick::Point_3;
using Soup = std::vector<std::array<std::size_t, 3>>;

const Mesh& benchMesh() {
  static const Mesh m = [] {
    ShapeOptions o;
    o.kind = ShapeKind::YChannelBlock;
    o.spacing = 0.3;
    const Shape s = makeShape(o);
    return extractIsosurface(padVolume(s.volume), s.isovalue);
  }();
  return m;
}

const std::vector<Point>& cgalPoints() {
  static const std::vector<Point> p = [] {
    std::vector<Point> pts;
    for (const Vec3& v : benchMesh().vertices) pts.emplace_back(v.x, v.y, v.z);
    return pts;
  }();
  return p;
}

const Soup& cgalPolygons() {
  static const Soup s = [] {
    Soup soup;
    for (const auto& t : benchMesh().triangles)
      soup.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
    return soup;
  }();
  return s;
}

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("isocurate_mesh_bench_" + std::to_string(::getpid()) + "_" + name);
}

void finish(benchmark::State& state, const std::filesystem::path& p) {
  state.counters["triangles"] = double(benchMesh().triangles.size());
  state.counters["MB"] = double(std::filesystem::file_size(p)) / 1e6;
  std::filesystem::remove(p);
}

void ours(benchmark::State& state, MeshFormat f, const char* ext) {
  const Mesh& m = benchMesh();
  const auto p = scratch(std::string("ours.") + ext);
  for (auto _ : state) writeMesh(m, p, f);
  finish(state, p);
}

template <class Write>
void cgal(benchmark::State& state, const char* ext, bool binary, Write write) {
  const auto& pts = cgalPoints();
  const auto& polys = cgalPolygons();
  const auto p = scratch(std::string("cgal.") + ext);
  for (auto _ : state) {
    std::ofstream out(p, binary ? std::ios::binary : std::ios::out);
    if (binary) CGAL::IO::set_mode(out, CGAL::IO::BINARY);
    if (!write(out, pts, polys)) state.SkipWithError("CGAL write failed");
  }
  finish(state, p);
}

void BM_Ours_PlyBinary(benchmark::State& s) {
  ours(s, MeshFormat::PlyBinary, "ply");
}
void BM_Cgal_PlyBinary(benchmark::State& s) {
  cgal(s, "ply", true, [](auto& o, auto& p, auto& q) { return CGAL::IO::write_PLY(o, p, q); });
}
void BM_Ours_Off(benchmark::State& s) {
  ours(s, MeshFormat::Off, "off");
}
void BM_Cgal_Off(benchmark::State& s) {
  cgal(s, "off", false, [](auto& o, auto& p, auto& q) {
    return CGAL::IO::write_OFF(o, p, q, CGAL::parameters::stream_precision(9));
  });
}
void BM_Ours_Obj(benchmark::State& s) {
  ours(s, MeshFormat::Obj, "obj");
}
void BM_Cgal_Obj(benchmark::State& s) {
  cgal(s, "obj", false, [](auto& o, auto& p, auto& q) {
    return CGAL::IO::write_OBJ(o, p, q, CGAL::parameters::stream_precision(9));
  });
}
void BM_Ours_Stl(benchmark::State& s) {
  ours(s, MeshFormat::Stl, "stl");
}
void BM_Cgal_Stl(benchmark::State& s) {
  cgal(s, "stl", true, [](auto& o, auto& p, auto& q) { return CGAL::IO::write_STL(o, p, q); });
}

void BM_Ours_ReadPly(benchmark::State& state) {
  const auto p = scratch("read_ours.ply");
  writeMesh(benchMesh(), p, MeshFormat::PlyBinary);
  for (auto _ : state) {
    Mesh m = readPly(p);
    benchmark::DoNotOptimize(m.triangles.data());
  }
  finish(state, p);
}
void BM_Cgal_ReadPly(benchmark::State& state) {
  // CGAL reads the same file (float coordinates, int indices).
  const auto p = scratch("read_cgal.ply");
  writeMesh(benchMesh(), p, MeshFormat::PlyBinary);
  for (auto _ : state) {
    std::vector<Point> pts;
    Soup polys;
    std::ifstream in(p, std::ios::binary);
    CGAL::IO::set_mode(in, CGAL::IO::BINARY);
    if (!CGAL::IO::read_PLY(in, pts, polys)) state.SkipWithError("CGAL read failed");
    benchmark::DoNotOptimize(polys.data());
  }
  finish(state, p);
}

#define IO_BENCH(name) BENCHMARK(name)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0)
IO_BENCH(BM_Ours_PlyBinary);
IO_BENCH(BM_Cgal_PlyBinary);
IO_BENCH(BM_Ours_Off);
IO_BENCH(BM_Cgal_Off);
IO_BENCH(BM_Ours_Obj);
IO_BENCH(BM_Cgal_Obj);
IO_BENCH(BM_Ours_Stl);
IO_BENCH(BM_Cgal_Stl);
IO_BENCH(BM_Ours_ReadPly);
IO_BENCH(BM_Cgal_ReadPly);

/// Keeps each run's real time per iteration for the ratios printed at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> seconds;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration && r.iterations > 0)
        seconds[r.benchmark_name().substr(0, r.benchmark_name().find('/'))] =
            r.real_accumulated_time / double(r.iterations);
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
  std::printf("\nmesh I/O, %zu vertices, %zu triangles: time ratio ours / CGAL (below 1: faster)\n",
              benchMesh().vertices.size(), benchMesh().triangles.size());
  for (const char* step : {"PlyBinary", "Off", "Obj", "Stl", "ReadPly"}) {
    const auto a = reporter.seconds.find(std::string("BM_Ours_") + step);
    const auto b = reporter.seconds.find(std::string("BM_Cgal_") + step);
    if (a != reporter.seconds.end() && b != reporter.seconds.end())
      std::printf("  %-10s %.3f  (%.1f ms vs %.1f ms)\n", step, a->second / b->second,
                  1e3 * a->second, 1e3 * b->second);
  }
  return 0;
}
