// Scene scripts for PyMOL (.pml) and ChimeraX (.cxc): the input, the surface in named pieces of
// the paper's colors (§4, DESIGN.md §10) and the mouths as labelled markers (issue 6).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "common/atomic_file.hpp"
#include "output/output.hpp"

namespace isocurate {
namespace {

namespace fs = std::filesystem;

/// The triangles `keep` of `m` with their vertices, compacted in order of first use.
Mesh subMesh(const Mesh& m, const std::vector<int>& keep) {
  Mesh out;
  std::unordered_map<int, int> index;
  for (int t : keep) {
    std::array<int, 3> tri;
    for (int j = 0; j < 3; ++j) {
      auto [it, fresh] = index.emplace(m.triangles[t][j], int(out.vertices.size()));
      if (fresh) out.vertices.push_back(m.vertices[m.triangles[t][j]]);
      tri[j] = it->second;
    }
    out.triangles.push_back(tri);
  }
  return out;
}

void addPiece(ViewerScene& s, std::string name, std::string group, const Mesh& m, const std::vector<int>& keep, Rgb c,
              bool shown = true, double transparency = 0) {
  if (keep.empty()) return;
  s.pieces.push_back({std::move(name), std::move(group), subMesh(m, keep), c, shown, transparency});
}

/// A group per feature with the indices of its mouth markers (mouthMarkers' order).
void addGroups(ViewerScene& s, const std::vector<const Feature*>& features, std::size_t firstMarker) {
  std::size_t marker = firstMarker;
  for (const Feature* f : features) {
    SceneGroup g{featureName(*f), featureSummary(*f), {}};
    for (std::size_t k = 0; k < f->mouths.size(); ++k) g.markers.push_back(int(marker++));
    s.groups.push_back(std::move(g));
  }
}

/// A Python string literal (double-quoted; backslash, quote and control characters escaped).
std::string pyString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\\' || c == '"') out += '\\', out += c;
    else if (u < 0x20 || u == 0x7f) out += fmt::format("\\x{:02x}", u);
    else out += c;
  }
  return out + "\"";
}

/// A ChimeraX quoted argument. ChimeraX has no escape inside quotes, so a path holding a double
/// quote cannot be written: refuse it rather than write a script that opens the wrong file.
std::string cxString(const std::string& s) {
  if (s.find('"') != std::string::npos || s.find('\n') != std::string::npos)
    throw std::invalid_argument("ChimeraX script: cannot quote '" + s + "'");
  return "\"" + s + "\"";
}

std::string hex(Rgb c) { return fmt::format("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]); }
std::string unit(Rgb c) { return fmt::format("({:.4f}, {:.4f}, {:.4f})", c[0] / 255.0, c[1] / 255.0, c[2] / 255.0); }

void writePieces(const ViewerScene& scene, const fs::path& script) {
  for (const ScenePiece& p : scene.pieces) {
    MeshAttributes attr;
    attr.vertexColors.assign(p.mesh.vertices.size(), p.color);
    writeMesh(p.mesh, scenePiecePath(script, p.name), MeshFormat::PlyAscii, attr);
  }
}

std::string legend() {
  return "# Colors (paper section 4): tunnel wall yellow, tunnel mouth red, pocket wall green, pocket mouth\n"
         "# purple, void wall teal, filled patches blue, the rest of the surface grey.\n";
}

// The PyMOL python block's reader of the PLY pieces. Open-source PyMOL's own `load x.ply`
// multiplies coordinates by 100 (pymol/cgo.py from_plystr) and it reads no OBJ or STL, so the
// script reads the ASCII PLY that writePieces wrote (x y z r g b / 3 i j k) and builds a CGO of
// lit triangles with area-weighted vertex normals.
constexpr const char* kPymolReader = R"(from pymol import cmd, cgo
def _isocurate_ply(path, name, rgb, shown):
    with open(path) as f:
        lines = f.read().splitlines()
    end = lines.index("end_header")
    nv = nf = 0
    for line in lines[:end]:
        w = line.split()
        if w[:2] == ["element", "vertex"]: nv = int(w[2])
        if w[:2] == ["element", "face"]: nf = int(w[2])
    vs = [tuple(map(float, l.split()[:3])) for l in lines[end + 1:end + 1 + nv]]
    fs = [tuple(map(int, l.split()[1:4])) for l in lines[end + 1 + nv:end + 1 + nv + nf]]
    ns = [[0.0, 0.0, 0.0] for _ in vs]
    for a, b, c in fs:
        u = [vs[b][k] - vs[a][k] for k in range(3)]
        w = [vs[c][k] - vs[a][k] for k in range(3)]
        n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
        for i in (a, b, c):
            for k in range(3): ns[i][k] += n[k]
    obj = [cgo.BEGIN, cgo.TRIANGLES, cgo.COLOR] + list(rgb)
    for tri in fs:
        for i in tri:
            n = ns[i]
            l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) ** 0.5 or 1.0
            obj += [cgo.NORMAL, n[0] / l, n[1] / l, n[2] / l, cgo.VERTEX] + list(vs[i])
    obj.append(cgo.END)
    cmd.load_cgo(obj, name, zoom=0)
    if not shown: cmd.disable(name)
)";

}  // namespace

fs::path scenePiecePath(const fs::path& script, const std::string& piece) {
  return fs::absolute(script).parent_path() / (script.stem().string() + "." + piece + ".ply");
}

ViewerScene featureScene(const SurfaceAnalysis& a, const fs::path& input, bool inputIsModel) {
  const FeatureSet& fs = a.features;
  ViewerScene s;
  s.input = input;
  s.inputIsModel = inputIsModel;
  s.isovalue = a.isovalue;
  s.title = fmt::format("features of {} at isovalue {:.6g}", input.filename().string(), a.isovalue);
  const LabelledSurface ls = labelledSurface(a.restricted, fs);
  std::vector<int> rest;
  std::vector<std::vector<int>> wall(fs.features.size()), mouths(fs.features.size());
  for (std::size_t t = 0; t < ls.mesh.triangles.size(); ++t) {
    const int k = ls.feature[t];
    if (k < 0 || fs.features[k].noise) rest.push_back(int(t));
    else (ls.mouth[t] < 0 ? wall : mouths)[k].push_back(int(t));
  }
  addPiece(s, "surface", "", ls.mesh, rest, colors::kRest, true, 0.5);
  std::vector<const Feature*> significant;
  for (std::size_t k = 0; k < fs.features.size(); ++k) {
    const Feature& f = fs.features[k];
    if (f.noise) continue;
    significant.push_back(&f);
    const std::string name = featureName(f);
    addPiece(s, name + "_wall", name, ls.mesh, wall[k], labelledColor(ls, fs, wall[k].empty() ? 0 : wall[k][0]));
    if (!mouths[k].empty()) addPiece(s, name + "_mouths", name, ls.mesh, mouths[k], labelledColor(ls, fs, mouths[k][0]));
  }
  s.mouths = mouthMarkers(fs);
  addGroups(s, significant, 0);
  return s;
}

ViewerScene curationScene(const SurfaceAnalysis& a, const Curation& cu, const fs::path& input, bool inputIsModel) {
  ViewerScene s;
  s.input = input;
  s.inputIsModel = inputIsModel;
  s.isovalue = a.isovalue;
  s.title = fmt::format("curation of {} at isovalue {:.6g}: {} features filled", input.filename().string(),
                        a.isovalue, cu.filledIds.size());
  std::vector<int> all(a.restricted.surface.triangles.size());
  for (std::size_t t = 0; t < all.size(); ++t) all[t] = int(t);
  addPiece(s, "original_surface", "", a.restricted.surface, all, colors::kRest, false);
  std::vector<int> kept, filled;
  for (std::size_t t = 0; t < cu.filledPatch.size(); ++t) (cu.filledPatch[t] ? filled : kept).push_back(int(t));
  addPiece(s, "curated_surface", "", cu.curated.surface, kept, colors::kRest);
  addPiece(s, "filled", "", cu.curated.surface, filled, colors::kFilled);
  // The significant features the curation kept, with their mouths.
  FeatureSet keptSet;
  for (const Feature& f : a.features.features)
    if (!f.noise && std::find(cu.filledIds.begin(), cu.filledIds.end(), f.id) == cu.filledIds.end())
      keptSet.features.push_back(f);
  s.mouths = mouthMarkers(keptSet);
  std::vector<const Feature*> keptPtr;
  for (const Feature& f : keptSet.features) keptPtr.push_back(&f);
  addGroups(s, keptPtr, 0);
  return s;
}

void writePymolScript(const ViewerScene& scene, const fs::path& pml) {
  const std::string input = fs::absolute(scene.input).string();
  writePieces(scene, pml);
  writeFileAtomically(pml, [&](std::ostream& out) {
    out << "# isocurate scene for PyMOL: " << scene.title << "\n"
        << "# Run: pymol " << pml.filename().string() << "  (reads the PLY pieces beside it, " << pml.stem().string()
        << ".<object>.ply)\n"
        << legend();
    for (const SceneGroup& g : scene.groups) out << "# " << g.summary << "\n";
    out << "python\n" << kPymolReader;
    if (scene.inputIsModel) {
      out << "cmd.load(" << pyString(input) << ", \"input\")\n";
    } else {
      out << "cmd.load(" << pyString(input) << ", \"input_map\")\n"
          << fmt::format("cmd.isomesh(\"input_mesh\", \"input_map\", {:.9g})\n", scene.isovalue)
          << "cmd.disable(\"input_mesh\")\n";
    }
    std::vector<Rgb> named;  // marker colors, as PyMOL named colors (pseudoatom takes a name)
    for (const Marker& m : scene.mouths.markers)
      if (std::find(named.begin(), named.end(), m.color) == named.end()) named.push_back(m.color);
    for (Rgb c : named)
      out << fmt::format("cmd.set_color(\"isocurate_{}\", [{}, {}, {}])\n", hex(c).substr(1), c[0], c[1], c[2]);
    for (const ScenePiece& p : scene.pieces)
      out << "_isocurate_ply(" << pyString(scenePiecePath(pml, p.name).string()) << ", " << pyString(p.name) << ", "
          << unit(p.color) << ", " << (p.shown ? "True" : "False") << ")\n";
    for (const ScenePiece& p : scene.pieces)
      if (p.transparency > 0) out << fmt::format("cmd.set(\"cgo_transparency\", {:.2f}, {})\n", p.transparency, pyString(p.name));
    for (const SceneGroup& g : scene.groups) {
      for (std::size_t k = 0; k < g.markers.size(); ++k) {
        const Marker& m = scene.mouths.markers[g.markers[k]];
        out << fmt::format("cmd.pseudoatom({}, pos=[{:.3f}, {:.3f}, {:.3f}], name=\"M{}\", resn={}, resi={}, "
                           "b={:.3f}, vdw={:.3f}, color=\"isocurate_{}\", label={})\n",
                           pyString(g.name + "_marks"), m.position.x, m.position.y, m.position.z, k + 1,
                           pyString(m.residue), k + 1, m.bfactor, std::max(m.radius, 0.1), hex(m.color).substr(1),
                           pyString(m.note));
      }
      out << "print(" << pyString(g.summary) << ")\n";
    }
    out << "python end\n";
    if (scene.inputIsModel) out << "hide everything, input\nshow sticks, input\ncolor grey60, input and elem C\n";
    else out << "color grey50, input_mesh\n";
    for (const SceneGroup& g : scene.groups) {
      std::string members;
      for (const ScenePiece& p : scene.pieces)
        if (p.group == g.name) members += " " + p.name;
      if (!g.markers.empty()) members += " " + g.name + "_marks";
      if (!members.empty()) out << "group " << g.name << "," << members << "\n";
      if (!g.markers.empty())
        out << "hide everything, " << g.name << "_marks\nshow spheres, " << g.name << "_marks\nset sphere_scale, 0.3, "
            << g.name << "_marks\nshow labels, " << g.name << "_marks\n";
    }
    out << "set two_sided_lighting, on\nbg_color white\nset label_color, black\n"
           "set ray_opaque_background, on\n";
    // orient looks at atoms only: on the mouths of the most important feature with two or more
    // (its mouth-to-mouth axis across the screen, so a tunnel is seen from the side through the
    // half-transparent surface), else on the model; zoom then frames the CGO pieces too.
    const auto through = std::find_if(scene.groups.begin(), scene.groups.end(),
                                      [](const SceneGroup& g) { return g.markers.size() >= 2; });
    if (through != scene.groups.end()) out << "orient " << through->name << "_marks\n";
    else if (scene.inputIsModel) out << "orient input\n";
    out << "zoom all, complete=1\n";
  }, false);
}

void writeChimeraxScript(const ViewerScene& scene, const fs::path& cxc) {
  const std::string input = fs::absolute(scene.input).string();
  const fs::path cmm = fs::absolute(cxc).parent_path() / (cxc.stem().string() + ".mouths.cmm");
  writePieces(scene, cxc);
  if (!scene.mouths.markers.empty()) writeMarkersCmm({scene.mouths}, cmm);
  writeFileAtomically(cxc, [&](std::ostream& out) {
    out << "# isocurate scene for ChimeraX: " << scene.title << "\n"
        << "# Run: open " << cxc.filename().string() << "  (starts a new session; model numbers below rely on it)\n"
        << legend();
    for (const SceneGroup& g : scene.groups) out << "# " << g.summary << "\n";
    out << "close session\n";
    int model = 1;
    out << "open " << cxString(input) << "\n";
    if (!scene.inputIsModel)
      out << fmt::format("volume #1 level {:.9g} style mesh color #808080\nhide #1 models\n", scene.isovalue);
    for (const ScenePiece& p : scene.pieces) {
      ++model;
      out << "open " << cxString(scenePiecePath(cxc, p.name).string()) << " name " << p.name << "\n"
          << "color #" << model << " " << hex(p.color) << "\n";
      if (!p.shown) out << "hide #" << model << " models\n";
      if (p.transparency > 0) out << "transparency #" << model << " " << std::lround(100 * p.transparency) << "\n";
    }
    if (!scene.mouths.markers.empty()) {
      ++model;
      out << "open " << cxString(cmm.string()) << "\n";
      for (std::size_t i = 0; i < scene.mouths.markers.size(); ++i)
        out << "label #" << model << ":" << i + 1 << " text " << cxString(scene.mouths.markers[i].note) << "\n";
    }
    out << "set bgColor white\nlighting soft\nview\n";
  }, false);
}

}  // namespace isocurate
