#pragma once
// Files for the viewers people use (issue 6), shared by `features` and `curate`: PyMOL and
// ChimeraX scene scripts, VTK PolyData for ParaView, and mouth / critical-point marker files.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis.hpp"
#include "output/output.hpp"

namespace isocurate::cli {

struct ViewerOptions {
  std::string pymol, chimerax, vtp, markers, cmm;
  bool any() const { return !pymol.empty() || !chimerax.empty() || !vtp.empty() || !markers.empty() || !cmm.empty(); }
};

/// --pymol --chimerax --vtp --markers --cmm.
void addViewerOptions(CLI::App& cmd, ViewerOptions& opt);

/// Refuses (InputError naming the file) a wrong extension or a missing directory before the
/// analysis runs, so a long run never ends in an unwritable output.
void checkViewerOptions(const ViewerOptions& opt);

/// Writes the requested files of `scene` and `polyData`; markers are the scene's mouths and the
/// critical points. Returns the lines "wrote ..." for the summary.
std::vector<std::string> writeViewerFiles(const ViewerOptions& opt, const Analysis& a, const ViewerScene& scene,
                                          const PolyData* polyData);

}  // namespace isocurate::cli
