#pragma once
// Results computed per block in parallel, joined in block order (so the output does not depend
// on the threads).
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace isocurate {

/// The blocks' vectors one after another, copied in parallel.
template <class T>
std::vector<T> concatenate(const std::vector<std::vector<T>>& blocks) {
  std::vector<std::size_t> at(blocks.size() + 1, 0);
  for (std::size_t b = 0; b < blocks.size(); ++b) at[b + 1] = at[b] + blocks[b].size();
  std::vector<T> out(at.back());
  tbb::parallel_for(std::size_t(0), blocks.size(),
                    [&](std::size_t b) { std::copy(blocks[b].begin(), blocks[b].end(), out.begin() + at[b]); });
  return out;
}

}  // namespace isocurate
