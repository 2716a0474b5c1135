// Files for the viewers people use (issue 6): composition of the output stage's writers.
#include "viewers.hpp"

#include <filesystem>

#include "common/error.hpp"

namespace isocurate::cli {
namespace {

namespace fs = std::filesystem;

void checkPath(const std::string& path, const std::string& ext, const char* option) {
  if (path.empty()) return;
  const fs::path p(path);
  if (p.extension() != ext) throw InputError(path, std::string(option) + " wants a " + ext + " file");
  const fs::path dir = fs::absolute(p).parent_path();
  if (!fs::is_directory(dir)) throw InputError(path, "directory " + dir.string() + " does not exist");
}

}  // namespace

void addViewerOptions(CLI::App& cmd, ViewerOptions& opt) {
  cmd.add_option("--pymol", opt.pymol,
                 "PyMOL script (.pml): input, surface and features in the paper's colors; PLY pieces beside it");
  cmd.add_option("--chimerax", opt.chimerax,
                 "ChimeraX command script (.cxc): the same scene; PLY pieces and mouth markers (.cmm) beside it");
  cmd.add_option("--vtp", opt.vtp, "VTK PolyData (.vtp) for ParaView: feature ids, types, mouths, attributes per cell");
  cmd.add_option("--markers", opt.markers,
                 "PDB pseudo-atoms (.pdb): chain A mouths (B-factor opening radius), chain B critical points (h)");
  cmd.add_option("--cmm", opt.cmm, "ChimeraX markers (.cmm): marker sets 'mouths' and 'critical_points'");
}

void checkViewerOptions(const ViewerOptions& opt) {
  checkPath(opt.pymol, ".pml", "--pymol");
  checkPath(opt.chimerax, ".cxc", "--chimerax");
  checkPath(opt.vtp, ".vtp", "--vtp");
  checkPath(opt.markers, ".pdb", "--markers");
  checkPath(opt.cmm, ".cmm", "--cmm");
}

std::vector<std::string> writeViewerFiles(const ViewerOptions& opt, const Analysis& a, const ViewerScene& scene,
                                          const PolyData* polyData) {
  std::vector<std::string> wrote;
  if (!opt.pymol.empty()) {
    writePymolScript(scene, opt.pymol);
    wrote.push_back(opt.pymol + " (PyMOL: pymol " + opt.pymol + ")");
  }
  if (!opt.chimerax.empty()) {
    writeChimeraxScript(scene, opt.chimerax);
    wrote.push_back(opt.chimerax + " (ChimeraX: open " + opt.chimerax + ")");
  }
  if (!opt.vtp.empty() && polyData) {
    writeVtp(*polyData, opt.vtp);
    wrote.push_back(opt.vtp + " (ParaView)");
  }
  if (!opt.markers.empty() || !opt.cmm.empty()) {
    const std::vector<MarkerSet> sets{scene.mouths, criticalPointMarkers(a.result.flow)};
    if (!opt.markers.empty()) writeMarkersPdb(sets, opt.markers), wrote.push_back(opt.markers + " (markers)");
    if (!opt.cmm.empty()) writeMarkersCmm(sets, opt.cmm), wrote.push_back(opt.cmm + " (markers)");
  }
  return wrote;
}

}  // namespace isocurate::cli
