#pragma once
// Progress reporting is a callback handed to long-running stages: the algorithms never write to
// a terminal themselves (TTK style). The CLI supplies a terminal reporter; tests pass nothing.
#include <functional>
#include <string_view>

namespace isocurate {

/// Called with a stage name and the fraction done in [0, 1]. May be empty.
using ProgressFn = std::function<void(std::string_view stage, double fraction)>;

inline void report(const ProgressFn& fn, std::string_view stage, double fraction) {
  if (fn) fn(stage, fraction);
}

}  // namespace isocurate
