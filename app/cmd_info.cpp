// isocurate info: what a map file says (header facts, readMapHeader) and what it holds (the
// converted volume's geometry and statistics, readVolume).
#include <gemmi/symmetry.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "cli.hpp"
#include "commands.hpp"
#include "volume/volume.hpp"

namespace isocurate::cli {
namespace {

bool isMrcFamily(const std::string& path) {
  // isVolumeFile accepts .vti too; only MRC/CCP4 files have a header to show.
  std::string p = path;
  for (char& c : p) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (p.size() > 3 && p.ends_with(".gz")) p.resize(p.size() - 3);
  return p.ends_with(".mrc") || p.ends_with(".map") || p.ends_with(".ccp4");
}

std::string spaceGroupName(int number) {
  const gemmi::SpaceGroup* sg = gemmi::find_spacegroup_by_number(number);
  return sg ? sg->hm : "";
}

const char* modeName(int mode) {
  switch (mode) {
    case 0: return "int8";
    case 1: return "int16";
    case 2: return "float32";
    case 6: return "uint16";
    case 12: return "float16";
    default: return "unsupported";
  }
}

double angleDeg(Vec3 a, Vec3 b) {
  return std::acos(std::clamp(dot(a, b) / (norm(a) * norm(b)), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

nlohmann::json headerJson(const MapHeader& h) {
  return {{"dims_crs", h.dims},
          {"mode", h.mode},
          {"mode_name", modeName(h.mode)},
          {"axis_order", h.axisOrder},
          {"start_crs", h.start},
          {"sampling", h.sampling},
          {"cell", h.cell},
          {"space_group", h.spaceGroup},
          {"space_group_name", spaceGroupName(h.spaceGroup)},
          {"origin_field", {h.originField.x, h.originField.y, h.originField.z}},
          {"extended_header_bytes", h.extendedHeaderBytes},
          {"byte_order", h.bigEndian ? "big-endian" : "little-endian"},
          {"map_stamp", h.hasMapStamp},
          {"stored_stats", {{"min", h.dmin}, {"max", h.dmax}, {"mean", h.dmean}, {"rms", h.rms}}},
          {"labels", h.labels}};
}

void printHeader(std::FILE* out, const MapHeader& h) {
  std::fprintf(out, "  header    NC x NR x NS %d x %d x %d, mode %d (%s), axis order %d,%d,%d\n",
               h.dims[0], h.dims[1], h.dims[2], h.mode, modeName(h.mode), h.axisOrder[0],
               h.axisOrder[1], h.axisOrder[2]);
  std::fprintf(out, "            start %d %d %d, sampling %d %d %d\n", h.start[0], h.start[1],
               h.start[2], h.sampling[0], h.sampling[1], h.sampling[2]);
  const std::string sg = spaceGroupName(h.spaceGroup);
  std::fprintf(out, "            cell %.6g %.6g %.6g A, %.6g %.6g %.6g deg, space group %d%s%s%s\n",
               h.cell[0], h.cell[1], h.cell[2], h.cell[3], h.cell[4], h.cell[5], h.spaceGroup,
               sg.empty() ? "" : " (", sg.c_str(), sg.empty() ? "" : ")");
  std::fprintf(out, "            ORIGIN %.6g %.6g %.6g A, extended header %u bytes, %s%s\n",
               h.originField.x, h.originField.y, h.originField.z, h.extendedHeaderBytes,
               h.bigEndian ? "big-endian" : "little-endian",
               h.hasMapStamp ? "" : ", no 'MAP ' stamp (old-style MRC)");
  std::fprintf(out, "            stored min %.5g  max %.5g  mean %.5g  rms %.5g\n", h.dmin, h.dmax,
               h.dmean, h.rms);
  for (const std::string& l : h.labels) std::fprintf(out, "            label \"%s\"\n", l.c_str());
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Print a map's header and statistics");
  auto opt = std::make_shared<CommonOptions>();
  auto path = std::make_shared<std::string>();
  cmd->add_option("input", *path, "Map file (.mrc .map .ccp4 [.gz], .vti)")->required();
  addCommonOptions(*cmd, *opt);
  cmd->callback([opt, path] {
    // Read everything before printing anything: a bad file yields only the error line.
    std::optional<MapHeader> header;
    if (isMrcFamily(*path)) header = readMapHeader(*path);
    const Volume v = readVolume(*path);
    const ValueStats s = computeStats(v);
    const Vec3 sp = v.spacing();
    const Mat3& a = v.axes;
    const std::array<double, 3> angles{angleDeg(a.col[1], a.col[2]), angleDeg(a.col[0], a.col[2]),
                                       angleDeg(a.col[0], a.col[1])};
    nlohmann::json axes = nlohmann::json::array();
    for (int c = 0; c < 3; ++c) axes.push_back({a.col[c].x, a.col[c].y, a.col[c].z});
    nlohmann::json j = {{"file", *path},
                        {"dims", v.dims},
                        {"origin", {v.origin.x, v.origin.y, v.origin.z}},
                        {"spacing", {sp.x, sp.y, sp.z}},
                        {"axes", axes},
                        {"axis_angles", angles},
                        {"min", s.min},
                        {"max", s.max},
                        {"mean", s.mean},
                        {"rms", s.rms},
                        {"header", header ? headerJson(*header) : nlohmann::json(nullptr)}};
    if (opt->json) {
      printJson(j);
      return;
    }
    if (opt->quiet) return;
    std::FILE* out = humanStream(*opt);
    std::fprintf(out, "%s\n", path->c_str());
    if (header) printHeader(out, *header);
    std::fprintf(out, "  grid      %d x %d x %d (x, y, z)\n", v.dims[0], v.dims[1], v.dims[2]);
    std::fprintf(out, "  spacing   %.6g %.6g %.6g A\n", sp.x, sp.y, sp.z);
    if (std::abs(angles[0] - 90) + std::abs(angles[1] - 90) + std::abs(angles[2] - 90) > 1e-9)
      std::fprintf(out, "  axes      oblique: angles %.6g %.6g %.6g deg\n", angles[0], angles[1],
                   angles[2]);
    std::fprintf(out, "  origin    %.6g %.6g %.6g A (first sample)\n", v.origin.x, v.origin.y,
                 v.origin.z);
    std::fprintf(out, "  values    min %.5g  max %.5g  mean %.5g  rms %.5g\n", s.min, s.max,
                 s.mean, s.rms);
  });
}

}  // namespace isocurate::cli
