#pragma once
// Plumbing shared by the topology commands (spectrum, select, surface --arc): loading a map and
// checking it has a topology to analyse, computing its contour tree, reading thresholds given
// either in map units or in units of the map's rms ("2sigma").
//
// Input: maps through readVolume, as `surface` does; atomic models are refused with a clear
// message until the shared cli::loadInput (map or model) lands on main and replaces loadTopologyMap.
#include <cmath>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "topology/topology.hpp"
#include "volume/volume.hpp"

namespace isocurate::cli {

inline Volume loadTopologyMap(const std::string& path) {
  if (!isVolumeFile(path))
    throw InputError(path, "not a volume file (.mrc .map .ccp4 [.gz], .vti); atomic models are "
                           "not read by the topology commands yet");
  Volume v = readVolume(path);
  const ValueStats s = computeStats(v);
  if (!(s.max > s.min)) {
    std::ostringstream msg;
    msg << "the map is constant (every sample is " << s.min
        << "): it has no isosurface topology to analyse";
    throw InputError(path, msg.str());
  }
  return v;
}

/// "0.05" (map units) or "2sigma" / "2s" (times the rms about the mean). Empty: 0.
inline double parseThreshold(const std::string& text, double rms, const std::string& option) {
  if (text.empty()) return 0.0;
  std::string number = text;
  double scale = 1.0;
  for (const char* suffix : {"sigma", "s"}) {
    const std::string sfx = suffix;
    if (number.size() > sfx.size() && number.compare(number.size() - sfx.size(), sfx.size(), sfx) == 0) {
      number.resize(number.size() - sfx.size());
      scale = rms;
      break;
    }
  }
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != number.size() || !std::isfinite(value) || value < 0)
    throw InputError("", option + " expects a non-negative number, optionally followed by "
                              "'sigma' (times the map's rms): got '" + text + "'");
  return value * scale;
}

inline ContourTree topologyTree(const Volume& v, const ProgressFn& progress) {
  ContourTreeOptions opt;
  opt.progress = progress;
  return computeContourTree(v, opt);
}

}  // namespace isocurate::cli
