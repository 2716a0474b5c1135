#pragma once
// Parallel compaction in order: count each block's outputs, prefix-sum the counts, then let each
// block write its outputs from its offset. The output order is the blocks' order, whatever the
// threads (deterministic); used wherever a pass keeps or expands a subset of an index range.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstddef>
#include <vector>

#include "common/bit_count.hpp"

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

/// scatterInBlocks with one output per set bit of mask(i), in (index, bit) order: emit(i, bit, k)
/// writes output k. The masks are read twice (count, then fill), so mask(i) should be cheap.
template <class Mask, class Sized, class Emit>
std::size_t scatterSetBits(std::size_t n, std::size_t block, Mask&& mask, Sized&& sized, Emit&& emit) {
  return scatterInBlocks(
      n, block,
      [&](std::size_t lo, std::size_t hi) {
        std::size_t count = 0;
        for (std::size_t i = lo; i < hi; ++i) count += std::size_t(bitCount(unsigned(mask(i))));
        return count;
      },
      sized,
      [&](std::size_t lo, std::size_t hi, std::size_t k) {
        for (std::size_t i = lo; i < hi; ++i)
          for (unsigned bits = unsigned(mask(i)); bits != 0; bits &= bits - 1) emit(i, std::countr_zero(bits), k++);
      });
}

/// In-place exclusive prefix sum of a (a[i] = Σ a[0..i)), in parallel chunks; returns the total.
template <class T>
T exclusiveScan(T* a, std::size_t n) {
  const std::size_t chunks = n < (std::size_t(1) << 16) ? 1 : 64, size = (n + chunks - 1) / chunks;
  std::vector<T> sum(chunks + 1, 0);
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
    for (std::size_t i = c * size, e = std::min(n, i + size); i < e; ++i) sum[c + 1] += a[i];
  });
  for (std::size_t c = 0; c < chunks; ++c) sum[c + 1] += sum[c];
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
    T at = sum[c];
    for (std::size_t i = c * size, e = std::min(n, i + size); i < e; ++i) {
      const T k = a[i];
      a[i] = at;
      at += k;
    }
  });
  return sum[chunks];
}
template <class T, class Allocator>
T exclusiveScan(std::vector<T, Allocator>& a) {
  return exclusiveScan(a.data(), a.size());
}

/// Atomic post-increment of a counter (counting or filling buckets from several threads).
template <class T>
T fetchAdd(T& x) {
  return std::atomic_ref<T>(x).fetch_add(1, std::memory_order_relaxed);
}

}  // namespace isocurate
