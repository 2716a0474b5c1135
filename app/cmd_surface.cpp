// isocurate surface: extract the isosurface of a map or of the density of an atomic model
// (marching tetrahedra after padVolume, so it is closed), optionally keep one component, write
// it as a mesh and print its topology report.
//
// Input: maps through readVolume; models (readModel) through synthesizeDensity with the default
// DensityOptions (van der Waals mode) and --spacing, at defaultIsovalue unless --iso is given.
// When the shared cli::loadInput (map or model → volume + default isovalue) lands it replaces
// loadInput below. The default isovalue of a map is mean + 1.5σ (no map in shared/data states
// a recommended contour; 1.5σ is NGL's X-ray default, see data/PROVENANCE.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "common/error.hpp"
#include "density/density.hpp"
#include "isosurface/isosurface.hpp"
#include "output/output.hpp"
#include "topology/topology.hpp"
#include "volume/volume.hpp"

namespace isocurate::cli {
namespace {

struct SurfaceArgs {
  std::string input;
  std::string output;
  std::optional<double> iso;
  double sigma = 1.5;
  bool largest = false;
  std::vector<double> at;  // X,Y,Z
  std::optional<int> arc;  // contour tree arc whose contour to keep
  bool ascii = false;
  double spacing = 1.0;  // models only
  CommonOptions common;
};

nlohmann::json componentJson(int index, const ComponentTopology& c) {
  return {{"index", index},     {"vertices", c.vertices}, {"triangles", c.triangles},
          {"edges", c.edges},   {"euler", c.euler},       {"genus", c.genus},
          {"boundary_loops", c.boundaryLoops},            {"closed", c.closed},
          {"area", c.area},     {"volume", c.volume}};
}

nlohmann::json reportJson(const MeshTopology& t) {
  nlohmann::json comps = nlohmann::json::array();
  std::vector<int> genus;
  for (std::size_t c = 0; c < t.components.size(); ++c) {
    comps.push_back(componentJson(int(c), t.components[c]));
    genus.push_back(t.components[c].genus);
  }
  return {{"vertices", t.vertices},
          {"triangles", t.triangles},
          {"edges", t.edges},
          {"components", int(t.components.size())},
          {"euler", t.euler},
          {"genus", t.totalGenus()},
          {"genus_per_component", genus},
          {"boundary_edges", t.boundaryEdges},
          {"non_manifold_edges", t.nonManifoldEdges},
          {"non_manifold_vertices", t.nonManifoldVertices},
          {"inconsistent_edges", t.inconsistentEdges},
          {"degenerate_triangles", t.degenerateTriangles},
          {"closed_manifold", t.closedManifold()},
          {"area", t.area},
          {"volume", t.volume},
          {"component_list", comps}};
}

void printReport(std::FILE* out, const MeshTopology& t) {
  std::fprintf(out, "  mesh        %d vertices, %d triangles, %d edges\n", t.vertices, t.triangles,
               t.edges);
  std::fprintf(out, "  topology    %zu component%s, Euler characteristic %d, genus %d\n",
               t.components.size(), t.components.size() == 1 ? "" : "s", t.euler, t.totalGenus());
  std::fprintf(out, "  manifold    %s: %d boundary, %d non-manifold, %d inconsistently oriented "
               "edges; %d non-manifold vertices\n",
               t.closedManifold() ? "closed 2-manifold" : "NOT a closed 2-manifold", t.boundaryEdges,
               t.nonManifoldEdges, t.inconsistentEdges, t.nonManifoldVertices);
  std::fprintf(out, "  geometry    area %.6g A^2, enclosed volume %.6g A^3\n", t.area, t.volume);
  const std::size_t shown = std::min<std::size_t>(t.components.size(), 10);
  if (t.components.size() > 1) {
    std::fprintf(out, "  components  #     triangles  genus        area A^2      volume A^3\n");
    for (std::size_t c = 0; c < shown; ++c) {
      const ComponentTopology& k = t.components[c];
      std::fprintf(out, "              %-5zu %9d  %5d  %14.6g  %14.6g\n", c, k.triangles, k.genus,
                   k.area, k.volume);
    }
    if (shown < t.components.size())
      std::fprintf(out, "              ... %zu more (see --json)\n", t.components.size() - shown);
  }
}

struct Input {
  Volume volume;
  std::optional<double> defaultIso;  // set for models: the density's documented level
  std::string kind;                  // "map" or "model"
};

Input loadInput(const SurfaceArgs& a, const ProgressFn& progress) {
  if (isVolumeFile(a.input)) return {readVolume(a.input), std::nullopt, "map"};
  if (isModelFile(a.input)) {
    DensityOptions opt;
    opt.spacing = a.spacing;
    opt.progress = progress;
    const Model model = readModel(a.input);
    return {synthesizeDensity(model, opt), defaultIsovalue(opt), "model"};
  }
  throw InputError(a.input, "neither a map (.mrc .map .ccp4 [.gz], .vti) nor a model (.pdb .ent "
                            ".cif .mmcif [.gz])");
}

void run(const SurfaceArgs& a) {
  // Check everything that can be checked before the expensive steps.
  std::optional<MeshFormat> format;
  if (!a.output.empty()) {
    format = meshFormatFromPath(a.output, a.ascii);
    if (!format)
      throw InputError(a.output, "unknown mesh format (use .ply, .obj, .off or .stl)");
  }
  if (a.iso && !std::isfinite(*a.iso)) throw InputError("", "--iso must be a finite number");
  if (!std::isfinite(a.sigma)) throw InputError("", "--sigma must be a finite number");

  if (!(a.spacing > 0) || !std::isfinite(a.spacing))
    throw InputError("", "--spacing must be a positive number");

  const ProgressFn progress = terminalProgress(a.common);
  const Input input = loadInput(a, progress);
  const Volume& map = input.volume;
  const ValueStats stats = computeStats(map);
  const double iso = a.iso ? *a.iso : input.defaultIso ? *input.defaultIso : stats.mean + a.sigma * stats.rms;
  if (!(iso > stats.min && iso <= stats.max)) {
    std::ostringstream msg;
    msg << "no surface at isovalue " << iso << ": the values span [" << stats.min << ", "
        << stats.max << "]";
    throw InputError(a.input, msg.str());
  }
  const Volume padded = padVolume(map);
  IsosurfaceOptions opt;
  opt.progress = progress;
  const double effective = effectiveIsovalue(padded, iso);
  Mesh mesh = extractIsosurface(padded, iso, opt);
  if (mesh.triangles.empty()) throw InputError(a.input, "the isosurface is empty");

  const std::vector<int> labels = triangleComponents(mesh);
  const int surfaceComponents = labels.empty() ? 0 : 1 + *std::max_element(labels.begin(), labels.end());
  nlohmann::json selection = {{"mode", "all"}};
  if (a.arc) {
    // The component of one contour tree arc: its seed edge (a monotone walk from the arc's
    // vertices, van Kreveld et al.) is crossed by exactly that component.
    const ContourTree tree = computeContourTree(map, {.progress = progress});
    const int arcs = int(tree.arcs.size());
    if (*a.arc < 0 || *a.arc >= arcs)
      throw InputError(a.input, "no contour tree arc " + std::to_string(*a.arc) + " (the tree has " +
                                    std::to_string(arcs) + "; see 'isocurate select')");
    if (!tree.crosses(*a.arc, iso)) {
      std::ostringstream msg;
      msg << "contour tree arc " << *a.arc << " spans isovalues (" << tree.lowerValue(*a.arc)
          << ", " << tree.upperValue(*a.arc) << "], not " << iso;
      throw InputError(a.input, msg.str());
    }
    ArcSeed seed;
    try {
      seed = arcSeed(map, tree, *a.arc, iso);
    } catch (const std::invalid_argument& e) {
      throw InputError(a.input, e.what());
    }
    std::size_t nearest = 0;
    double best = INFINITY;
    for (std::size_t x = 0; x < mesh.vertices.size(); ++x) {
      const double d = squaredNorm(mesh.vertices[x] - seed.point);
      if (d < best) best = d, nearest = x;
    }
    int component = -1;
    for (std::size_t f = 0; f < mesh.triangles.size() && component < 0; ++f)
      for (int x : mesh.triangles[f])
        if (std::size_t(x) == nearest) component = labels[f];
    if (component < 0 || !(std::sqrt(best) < 1e-6 * (1 + norm(seed.point))))
      throw std::logic_error("surface --arc: the arc's seed is not on the extracted surface");
    selection = {{"mode", "arc"},
                 {"arc", *a.arc},
                 {"arc_genus", tree.arcs[*a.arc].genus()},
                 {"component", component}};
    mesh = extractComponent(mesh, labels, component);
  } else if (a.largest || !a.at.empty()) {
    int component = 0;  // labels are by decreasing size: 0 is the largest
    if (!a.at.empty()) {
      const Vec3 p{a.at[0], a.at[1], a.at[2]};
      component = componentNearPoint(mesh, labels, p);
      selection = {{"mode", "at"}, {"point", a.at}};
    } else {
      selection = {{"mode", "largest"}};
    }
    selection["component"] = component;
    mesh = extractComponent(mesh, labels, component);
  }
  const MeshTopology topology = analyzeMesh(mesh);
  if (format) writeMesh(mesh, a.output, *format);

  nlohmann::json j = {{"input", a.input},
                      {"input_kind", input.kind},
                      {"isovalue", iso},
                      {"effective_isovalue", effective},
                      {"surface_components", surfaceComponents},
                      {"selection", selection},
                      {"output", a.output.empty() ? nlohmann::json(nullptr) : nlohmann::json(a.output)}};
  j.update(reportJson(topology));
  if (a.common.json) {
    printJson(j);
    return;
  }
  if (a.common.quiet) return;
  std::FILE* out = humanStream(a.common);
  std::fprintf(out, "%s\n", a.input.c_str());
  const char* how = a.iso ? "" : input.defaultIso ? " (the density's default level)" : " (mean + sigma x rms)";
  std::fprintf(out, "  isovalue    %.6g%s (values %.5g .. %.5g, mean %.5g, rms %.5g)\n", iso, how,
               stats.min, stats.max, stats.mean, stats.rms);
  if (selection["mode"] == "arc")
    std::fprintf(out, "  selection   component %d of %d (the contour of contour tree arc %d)\n",
                 selection["component"].get<int>(), surfaceComponents, *a.arc);
  else if (selection["mode"] != "all")
    std::fprintf(out, "  selection   component %d of %d (%s)\n", selection["component"].get<int>(),
                 surfaceComponents, selection["mode"] == "largest" ? "largest" : "at the point");
  printReport(out, topology);
  if (format) std::fprintf(out, "  written     %s\n", a.output.c_str());
}

}  // namespace

void addSurfaceCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "surface",
      "Extract the isosurface of a map or of an atomic model's density (closed: the volume is "
      "padded), report its topology and write it as a mesh");
  auto args = std::make_shared<SurfaceArgs>();
  addInputArgument(*cmd, args->input);
  cmd->add_option("-o,--output", args->output,
                  "Mesh to write: .ply (binary; --ascii for text), .obj, .off or .stl. Without "
                  "it only the report is printed");
  cmd->add_option("--iso", args->iso,
                  "Isovalue (default: mean + SIGMA x rms for a map, the density's documented "
                  "level for a model)");
  cmd->add_option("--sigma", args->sigma, "Default isovalue of a map, in rms above the mean")
      ->capture_default_str();
  cmd->add_option("--spacing", args->spacing, "Grid spacing of a model's density (A)")
      ->capture_default_str();
  auto* largest = cmd->add_flag("--largest", args->largest, "Keep only the largest component");
  auto* at = cmd->add_option("--component-at", args->at,
                             "Keep the component enclosing (or nearest) the point X,Y,Z (A)")
                 ->delimiter(',')
                 ->expected(3);
  largest->excludes(at);
  auto* arc = cmd->add_option("--arc", args->arc,
                              "Keep the contour of this contour tree arc (as listed by 'isocurate "
                              "select'); the arc must cross the isovalue");
  arc->excludes(largest);
  arc->excludes(at);
  cmd->add_flag("--ascii", args->ascii, "Write PLY as ASCII text");
  addCommonOptions(*cmd, args->common);
  cmd->callback([args] { run(*args); });
}

}  // namespace isocurate::cli
