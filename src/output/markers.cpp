// Marker files: mouths and critical points as PDB pseudo-atoms and ChimeraX .cmm markers, so the
// viewers show them as spheres with labels (issue 6).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "output/detail_markup.hpp"
#include "output/output.hpp"

namespace isocurate {
namespace {


void requireFinite(const Marker& m) {
  if (!std::isfinite(m.position.x) || !std::isfinite(m.position.y) || !std::isfinite(m.position.z) ||
      !std::isfinite(m.radius) || !std::isfinite(m.bfactor))
    throw std::invalid_argument("marker '" + m.note + "': non-finite position, radius or B-factor");
}

}  // namespace

std::string featureName(const Feature& f) { return std::string(featureTypeName(f.type)) + "_" + std::to_string(f.id); }

std::string featureSummary(const Feature& f) {
  std::string s = fmt::format("{}: {} mouth{}, volume {:.1f} A^3, wall area {:.1f} A^2, mouth area {:.1f} A^2, "
                              "opening radius {:.2f} A",
                              featureName(f), f.mouths.size(), f.mouths.size() == 1 ? "" : "s", f.volume, f.wallArea,
                              f.mouthArea, f.openingRadius);
  if (f.type == FeatureType::Tunnel) s += fmt::format(", bottleneck radius {:.2f} A", f.bottleneckRadius);
  s += fmt::format(", inscribed radius {:.2f} A, depth {:.1f} A, length {:.1f} A, importance {:.4g}", f.inscribedRadius,
                   f.depth, f.length, f.importance);
  if (f.bridging()) s += ", bridging";
  if (f.noise) s += ", noise";
  return s;
}

MarkerSet mouthMarkers(const FeatureSet& fs) {
  MarkerSet set{"mouths", {}};
  for (const Feature& f : fs.features) {
    if (f.noise) continue;
    const bool tunnel = f.type == FeatureType::Tunnel;
    for (std::size_t k = 0; k < f.mouths.size(); ++k) {
      const Mouth& m = f.mouths[k];
      set.markers.push_back({m.centroid, m.openingRadius, tunnel ? colors::kTunnelMouth : colors::kPocketMouth,
                             tunnel ? "MTN" : "MPK", m.openingRadius,
                             fmt::format("{} mouth {} opening {:.2f} A area {:.1f} A^2", featureName(f), k + 1,
                                         m.openingRadius, m.area)});
    }
  }
  return set;
}

MarkerSet criticalPointMarkers(const FlowComplex& fc, double radius) {
  // Colors of the flow-complex figures: maxima by side, saddles dark.
  constexpr Rgb kInterior{230, 120, 30}, kExterior{30, 140, 230}, kSaddle{90, 90, 90};
  MarkerSet set{"critical_points", {}};
  for (const Maximum& m : fc.maxima)
    if (!m.atInfinity) {
      const bool in = m.location == Location::Interior;
      set.markers.push_back({m.position, radius, in ? kInterior : kExterior, in ? "MXI" : "MXE", m.h,
                             fmt::format("{} maximum h {:.3f}", locationName(m.location), m.h)});
    }
  for (const IndexTwoSaddle& s : fc.saddles) {
    const char* res = s.location == Location::Interior ? "S2I" : s.location == Location::Exterior ? "S2E" : "S2S";
    set.markers.push_back({s.position, radius, kSaddle, res, s.h,
                           fmt::format("{} index-2 saddle h {:.3f}", locationName(s.location), s.h)});
  }
  return set;
}

void writeMarkersPdb(const std::vector<MarkerSet>& sets, const std::filesystem::path& path) {
  if (sets.size() > 26) throw std::invalid_argument("writeMarkersPdb: at most 26 marker sets (one chain each)");
  for (const MarkerSet& s : sets)
    for (const Marker& m : s.markers) requireFinite(m);
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "REMARK   1 isocurate markers: one chain per set, B-factor as each set says\n";
    for (std::size_t k = 0; k < sets.size(); ++k)
      out << fmt::format("REMARK   1 chain {} {} ({} markers)\n", char('A' + k), sets[k].name, sets[k].markers.size());
    int serial = 0;
    for (std::size_t k = 0; k < sets.size(); ++k) {
      const char chain = char('A' + k);
      for (std::size_t i = 0; i < sets[k].markers.size(); ++i) {
        const Marker& m = sets[k].markers[i];
        ++serial;
        char buf[96];
        // Fixed PDB columns: atom name "X" (col 14), residue 18-20, chain 22, resSeq 23-26,
        // coordinates 31-54, occupancy 55-60, B-factor 61-66, element 77-78.
        std::snprintf(buf, sizeof buf, "HETATM%5d  X   %3.3s %c%4d    %8.3f%8.3f%8.3f  1.00%6.2f           X\n",
                      serial % 100000, m.residue.c_str(), chain, int((i + 1) % 10000), m.position.x, m.position.y,
                      m.position.z, std::clamp(m.bfactor, -99.99, 999.99));
        out << buf;
      }
    }
    out << "END\n";
  }, false);
}

void writeMarkersCmm(const std::vector<MarkerSet>& sets, const std::filesystem::path& path) {
  for (const MarkerSet& s : sets)
    for (const Marker& m : s.markers) requireFinite(m);
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "<marker_sets>\n";
    for (const MarkerSet& s : sets) {
      out << "<marker_set name=\"" << detail::markupEscape(s.name) << "\">\n";
      for (std::size_t i = 0; i < s.markers.size(); ++i) {
        const Marker& m = s.markers[i];
        out << fmt::format(
            "<marker id=\"{}\" x=\"{:.3f}\" y=\"{:.3f}\" z=\"{:.3f}\" r=\"{:.4f}\" g=\"{:.4f}\" b=\"{:.4f}\" "
            "radius=\"{:.3f}\" note=\"{}\"/>\n",
            i + 1, m.position.x, m.position.y, m.position.z, m.color[0] / 255.0, m.color[1] / 255.0,
            m.color[2] / 255.0, m.radius, detail::markupEscape(m.note));
      }
      out << "</marker_set>\n";
    }
    out << "</marker_sets>\n";
  }, false);
}

}  // namespace isocurate
