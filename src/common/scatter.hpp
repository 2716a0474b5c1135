#pragma once
// Parallel compaction in order: count each block's outputs, prefix-sum the counts, then let each
// block write its outputs from its offset. The output order is the blocks' order, whatever the
// threads (deterministic); used wherever a pass keeps or expands a subset of an index range.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace isocurate {

/// Splits [0, n) into blocks of `block` indices. count(lo, hi) returns how many outputs the block
/// [lo, hi) writes; fill(lo, hi, first) writes them at first, first + 1, ... Both run in parallel
/// over the blocks. Returns the total, which the caller needs to size the output: `sized(total)`
/// is called between the two passes.
template <class Count, class Sized, class Fill>
std::size_t scatterInBlocks(std::size_t n, std::size_t block, Count&& count, Sized&& sized, Fill&& fill) {
  const std::size_t blocks = (n + block - 1) / block;
  std::vector<std::size_t> first(blocks + 1, 0);
  tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
    first[b + 1] = count(b * block, std::min(n, (b + 1) * block));
  });
  for (std::size_t b = 0; b < blocks; ++b) first[b + 1] += first[b];
  sized(first[blocks]);
  tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
    fill(b * block, std::min(n, (b + 1) * block), first[b]);
  });
  return first[blocks];
}

}  // namespace isocurate
