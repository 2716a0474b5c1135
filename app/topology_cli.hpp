#pragma once
// Plumbing shared by the topology commands (spectrum, select): loading the input (a map, or an
// atomic model made into a density, through cli::loadInput) and checking it has a topology to
// analyse, computing its contour tree, reading thresholds given either in map units or in units
// of the map's rms ("2sigma").
#include <cmath>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "input.hpp"
#include "topology/topology.hpp"
#include "volume/volume.hpp"

namespace isocurate::cli {

inline Input loadTopologyInput(const std::string& path, const ModelOptions& model,
                               const ProgressFn& progress) {
  Input in = loadInput(path, model, progress);
  const ValueStats s = computeStats(in.volume);
  if (!(s.max > s.min)) {
    std::ostringstream msg;
    msg << "the " << (in.model ? "density" : "map") << " is constant (every sample is " << s.min
        << "): it has no isosurface topology to analyse";
    throw InputError(path, msg.str());
  }
  return in;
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
