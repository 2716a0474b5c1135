// isocurate select: topology-guided choice of the isovalue (paper §1, §2.1). Constraints on the
// significant surface components (ignoring the branches of the contour tree pruned by
// persistence or volume, as noisy maps need), their genus and cavities, points that must be
// inside, an isovalue range; an objective: the widest admissible interval, or the closest to a
// value or to the map's recommended level. Prints the admissible intervals with the contour
// tree arcs of their contours, and the recommended isovalue.
//
// The recommended level: no map in shared/data states one (the EMDB header XML is not there), so
// it is --recommended when given, else for a model the density's documented level (density.hpp),
// else mean + 3 sigma of the map (defaultRecommendedLevel).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "common/error.hpp"
#include "topology/topology.hpp"
#include "topology_cli.hpp"

namespace isocurate::cli {
namespace {

struct SelectArgs {
  std::string input;
  std::optional<int> components, minComponents, maxComponents;
  std::optional<int> genus, minGenus, maxGenus;
  std::optional<int> voids, minVoids, maxVoids;
  std::string minPersistence, minVolume;
  std::vector<double> contains;  // X,Y,Z triples
  std::optional<double> isoMin, isoMax;
  std::string objective = "widest";
  std::optional<double> target, recommended;
  int maxIntervals = 20;
  ModelOptions model;
  CommonOptions common;
};

void exact(std::optional<int>& lo, std::optional<int>& hi, const std::optional<int>& both,
           const std::string& name) {
  if (!both) return;
  if (lo || hi)
    throw InputError("", "--" + name + " fixes the value: do not combine it with --min-" + name +
                             " or --max-" + name);
  lo = hi = both;
}

nlohmann::json intervalJson(const AdmissibleInterval& r) {
  return {{"lower", r.lower},
          {"upper", r.upper},
          {"components", r.components},
          {"genus", r.genus},
          {"voids", r.voids},
          {"all_components", r.allComponents},
          {"all_genus", r.allGenus},
          {"arcs", r.arcs},
          {"components_range", r.componentsRange},
          {"genus_range", r.genusRange},
          {"voids_range", r.voidsRange}};
}

void run(const SelectArgs& a) {
  SelectionConstraints c;
  c.minComponents = a.minComponents;
  c.maxComponents = a.maxComponents;
  c.minGenus = a.minGenus;
  c.maxGenus = a.maxGenus;
  c.minVoids = a.minVoids;
  c.maxVoids = a.maxVoids;
  exact(c.minComponents, c.maxComponents, a.components, "components");
  exact(c.minGenus, c.maxGenus, a.genus, "genus");
  exact(c.minVoids, c.maxVoids, a.voids, "voids");
  for (const auto& v : {c.minComponents, c.maxComponents, c.minGenus, c.maxGenus, c.minVoids, c.maxVoids})
    if (v && *v < 0) throw InputError("", "component, genus and void counts must be >= 0");
  if (a.contains.size() % 3 != 0)
    throw InputError("", "--contains takes X,Y,Z (three numbers per point)");
  for (std::size_t q = 0; q < a.contains.size(); q += 3)
    c.containsPoints.push_back({a.contains[q], a.contains[q + 1], a.contains[q + 2]});
  c.isoMin = a.isoMin;
  c.isoMax = a.isoMax;
  if ((a.isoMin && !std::isfinite(*a.isoMin)) || (a.isoMax && !std::isfinite(*a.isoMax)))
    throw InputError("", "--iso-min and --iso-max must be finite");
  if (a.maxIntervals < 0) throw InputError("", "--max-intervals must be >= 0");
  SelectionObjective objective;
  if (a.objective == "widest") {
    objective = SelectionObjective::WidestInterval;
    if (a.target) throw InputError("", "--target needs --objective closest");
  } else if (a.objective == "closest") {
    objective = SelectionObjective::ClosestToValue;
    if (!a.target) throw InputError("", "--objective closest needs --target VALUE");
  } else if (a.objective == "recommended") {
    objective = SelectionObjective::ClosestToValue;
  } else {
    throw InputError("", "--objective must be widest, closest or recommended (got '" + a.objective + "')");
  }

  const ProgressFn progress = terminalProgress(a.common);
  const Input in = loadTopologyInput(a.input, a.model, progress);
  const Volume& v = in.volume;
  const ValueStats stats = computeStats(v);
  SimplificationOptions so;
  so.minPersistence = parseThreshold(a.minPersistence, stats.rms, "--min-persistence");
  so.minVolume = parseThreshold(a.minVolume, 0.0, "--min-volume");
  if (c.isoMin && c.isoMax && *c.isoMin >= *c.isoMax)
    throw InputError("", "--iso-min must be below --iso-max");
  for (const auto& bound : {c.isoMin, c.isoMax})
    if (bound && (*bound < stats.min || *bound > stats.max)) {
      std::ostringstream msg;
      msg << "isovalue bound " << *bound << " is outside the data range [" << stats.min << ", "
          << stats.max << "]";
      throw InputError(a.input, msg.str());
    }
  double target = 0;
  std::string targetWhy;
  if (a.objective == "closest") {
    target = *a.target;
    targetWhy = "the target";
  } else if (a.objective == "recommended") {
    if (a.recommended) {
      target = *a.recommended;
      targetWhy = "the recommended level";
    } else if (in.defaultIsovalue) {
      target = *in.defaultIsovalue;
      targetWhy = "the density's documented level";
    } else {
      target = defaultRecommendedLevel(v);
      targetWhy = "the default level mean + 3 sigma";
    }
  }

  const ContourTree tree = topologyTree(v, progress);
  const SimplifiedTree simplified = simplifyContourTree(tree, v.voxelVolume(), so);
  Selection sel;
  try {
    sel = selectIsovalue(v, tree, simplified, c, objective, target);
  } catch (const std::invalid_argument& e) {
    throw InputError(a.input, e.what());
  }
  if (sel.chosen < 0)
    throw InputError(a.input, "no isovalue in the data range satisfies the constraints");
  const AdmissibleInterval& best = sel.intervals[sel.chosen];

  if (a.common.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& r : sel.intervals) list.push_back(intervalJson(r));
    nlohmann::json j = {{"input", a.input},
                        {"min", tree.minValue},
                        {"max", tree.maxValue},
                        {"tree_arcs", tree.arcs.size()},
                        {"simplified_arcs", simplified.arcs.size()},
                        {"pruned_branches", simplified.prunedBranches},
                        {"min_persistence", so.minPersistence},
                        {"min_volume", so.minVolume},
                        {"objective", a.objective},
                        {"target", a.objective == "widest" ? nlohmann::json(nullptr) : nlohmann::json(target)},
                        {"intervals", list},
                        {"chosen", sel.chosen},
                        {"isovalue", sel.isovalue}};
    printJson(j);
    return;
  }
  if (a.common.quiet) return;
  std::FILE* out = humanStream(a.common);
  std::fprintf(out, "%s: values %.5g .. %.5g; contour tree %zu arcs, %zu after pruning %d "
               "branches (persistence < %.4g, volume < %.4g A^3)\n",
               a.input.c_str(), tree.minValue, tree.maxValue, tree.arcs.size(),
               simplified.arcs.size(), simplified.prunedBranches, so.minPersistence, so.minVolume);
  std::fprintf(out, "%zu admissible interval%s (isovalue in (lower, upper]):\n",
               sel.intervals.size(), sel.intervals.size() == 1 ? "" : "s");
  std::fprintf(out, "  %12s %12s %11s %11s %9s %8s  %s\n", "lower", "upper", "components",
               "genus", "voids", "contours", "arcs (at the middle)");
  auto range = [](const std::array<int, 2>& r) {
    return r[0] == r[1] ? std::to_string(r[0]) : std::to_string(r[0]) + ".." + std::to_string(r[1]);
  };
  const std::size_t shown = std::min<std::size_t>(sel.intervals.size(), std::size_t(a.maxIntervals));
  auto arcsText = [](const std::vector<int>& arcs) {
    std::string s;
    for (std::size_t q = 0; q < arcs.size() && q < 8; ++q) s += (q ? " " : "") + std::to_string(arcs[q]);
    if (arcs.size() > 8) s += " ...";
    return s;
  };
  for (std::size_t q = 0; q < shown; ++q) {
    const auto& r = sel.intervals[q];
    std::fprintf(out, "%s %12.6g %12.6g %11s %11s %9s %8d  %s\n", int(q) == sel.chosen ? "*" : " ",
                 r.lower, r.upper, range(r.componentsRange).c_str(), range(r.genusRange).c_str(),
                 range(r.voidsRange).c_str(), r.allComponents, arcsText(r.arcs).c_str());
  }
  if (shown < sel.intervals.size())
    std::fprintf(out, "  ... %zu more (see --json)\n", sel.intervals.size() - shown);
  std::fprintf(out, "recommended isovalue %.6g (%s", sel.isovalue,
               a.objective == "widest" ? "middle of the widest interval" : ("closest to " + targetWhy).c_str());
  if (a.objective != "widest") std::fprintf(out, " %.6g", target);
  std::fprintf(out, "): %d significant component%s (arc%s %s), genus %d, %d cavit%s; %d contours "
               "in all\n",
               best.components, best.components == 1 ? "" : "s", best.arcs.size() == 1 ? "" : "s",
               arcsText(best.arcs).c_str(), best.genus, best.voids, best.voids == 1 ? "y" : "ies",
               best.allComponents);
}

}  // namespace

void addSelectCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "select",
      "Choose an isovalue by the topology of its level set (contour tree): constraints on the "
      "significant components, genus, cavities and points inside; prints the admissible "
      "intervals and the recommended isovalue");
  auto args = std::make_shared<SelectArgs>();
  addInputArgument(*cmd, args->input);
  cmd->add_option("--components", args->components, "Exactly this many significant surface components");
  cmd->add_option("--min-components", args->minComponents, "At least this many");
  cmd->add_option("--max-components", args->maxComponents, "At most this many");
  cmd->add_option("--genus", args->genus, "Total genus of the significant components");
  cmd->add_option("--min-genus", args->minGenus, "At least this genus");
  cmd->add_option("--max-genus", args->maxGenus, "At most this genus");
  cmd->add_option("--voids", args->voids, "Exactly this many significant cavities");
  cmd->add_option("--min-voids", args->minVoids, "At least this many cavities");
  cmd->add_option("--max-voids", args->maxVoids, "At most this many cavities");
  cmd->add_option("--min-persistence", args->minPersistence,
                  "Ignore components and cavities of lower persistence (map units, or e.g. 3sigma)");
  cmd->add_option("--min-volume", args->minVolume,
                  "Then ignore those sweeping less than this volume (A^3)");
  cmd->add_option("--contains", args->contains, "A point X,Y,Z (A) that must be inside (repeatable)")
      ->delimiter(',')
      ->allow_extra_args(false);
  cmd->add_option("--iso-min", args->isoMin, "Lowest isovalue allowed");
  cmd->add_option("--iso-max", args->isoMax, "Highest isovalue allowed");
  cmd->add_option("--objective", args->objective,
                  "widest (middle of the widest interval), closest (to --target), recommended "
                  "(closest to --recommended; default: a model's density level, a map's mean + "
                  "3 sigma)")
      ->capture_default_str();
  cmd->add_option("--target", args->target, "Isovalue to be close to (--objective closest)");
  cmd->add_option("--recommended", args->recommended,
                  "The map's recommended contour level (--objective recommended)");
  cmd->add_option("--max-intervals", args->maxIntervals, "Intervals listed (all with --json)")
      ->capture_default_str();
  addModelOptions(*cmd, args->model);
  addCommonOptions(*cmd, args->common);
  cmd->callback([args] { run(*args); });
}

}  // namespace isocurate::cli
