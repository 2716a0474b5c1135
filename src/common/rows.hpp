#pragma once
// Compressed rows (CSR) built from what a range of items emits: the per-vertex and per-saddle
// lists of the flow and homology passes.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace isocurate {

/// Compressed rows: row r is entries[start[r] .. start[r + 1]).
template <class Entry>
struct Rows {
  std::vector<int> start;
  std::vector<Entry> entries;
};

struct ItemOrder {};

/// The rows of what items [0, n) emit, in item order, then each row sorted by `less` if given;
/// emit(i, put) calls put(row, entry). Counted and filled in one thread: the writes scatter over
/// the rows, and plain increments overlap their cache misses where atomic ones in parallel
/// serialize on them.
template <class Entry, class Emit, class Less = ItemOrder>
Rows<Entry> buildRows(std::size_t rowCount, int n, const Emit& emit, const Less& less = {}) {
  Rows<Entry> rows;
  rows.start.assign(rowCount + 1, 0);
  for (int i = 0; i < n; ++i) emit(i, [&](int r, const Entry&) { ++rows.start[r + 1]; });
  for (std::size_t r = 0; r < rowCount; ++r) rows.start[r + 1] += rows.start[r];
  rows.entries.resize(rows.start.back());
  std::vector<int> fill(rows.start.begin(), rows.start.end() - 1);
  for (int i = 0; i < n; ++i) emit(i, [&](int r, const Entry& e) { rows.entries[fill[r]++] = e; });
  if constexpr (!std::is_same_v<Less, ItemOrder>)
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rowCount, 1024), [&](const auto& range) {
      for (std::size_t r = range.begin(); r != range.end(); ++r)
        std::sort(rows.entries.begin() + rows.start[r], rows.entries.begin() + rows.start[r + 1], less);
    });
  return rows;
}

}  // namespace isocurate
