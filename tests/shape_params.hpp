#pragma once
// Parameterized tests over the generator's shapes: a GoogleTest-safe name per shape.
#include <string>

#include <gtest/gtest.h>

#include "synth/synth.hpp"

namespace isocurate::testing {

/// "through-hole-block" → "through_hole_block" (test names may not hold '-').
inline std::string shapeTestName(std::string name) {
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

/// Name generator for INSTANTIATE_TEST_SUITE_P over shape names or ShapeKind values.
struct ShapeParamName {
  std::string operator()(const ::testing::TestParamInfo<std::string>& info) const { return shapeTestName(info.param); }
  std::string operator()(const ::testing::TestParamInfo<ShapeKind>& info) const {
    return shapeTestName(shapeName(info.param));
  }
};

}  // namespace isocurate::testing
