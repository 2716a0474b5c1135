// The shared building blocks of src/common/ against plain serial versions of the same thing:
// the parallel compaction and prefix sums, compressed rows and the concurrent union-find are
// used by several stages, so a fault here would show up far away.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <numeric>
#include <random>
#include <vector>

#include "common/bit_count.hpp"
#include "common/pages.hpp"
#include "common/rows.hpp"
#include "common/scatter.hpp"
#include "common/uninitialized.hpp"
#include "common/union_find.hpp"

namespace isocurate {
namespace {

std::vector<unsigned> randomValues(std::size_t n, unsigned below, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<unsigned> any(0, below - 1);
  std::vector<unsigned> v(n);
  for (unsigned& x : v) x = any(rng);
  return v;
}

// Sizes around the block size (empty, one short block, exact multiples, a ragged last block).
constexpr std::size_t kSizes[] = {0, 1, 63, 64, 65, 1000, 4096, 100003};

TEST(ScatterInBlocks, KeepsTheSubsetInIndexOrder) {
  for (std::size_t n : kSizes) {
    const std::vector<unsigned> v = randomValues(n, 10, unsigned(n));
    std::vector<std::size_t> expected;
    for (std::size_t i = 0; i < n; ++i)
      if (v[i] % 3 == 0) expected.push_back(i);
    std::vector<std::size_t> kept;
    const std::size_t total = scatterInBlocks(
        n, 64,
        [&](std::size_t lo, std::size_t hi) {
          return std::size_t(std::count_if(v.begin() + lo, v.begin() + hi, [](unsigned x) { return x % 3 == 0; }));
        },
        [&](std::size_t t) { kept.assign(t, ~std::size_t(0)); },
        [&](std::size_t lo, std::size_t hi, std::size_t k) {
          for (std::size_t i = lo; i < hi; ++i)
            if (v[i] % 3 == 0) kept[k++] = i;
        });
    EXPECT_EQ(total, expected.size()) << n;
    EXPECT_EQ(kept, expected) << n;
  }
}

// PagedAllocator maps blocks from kMapFrom and takes smaller ones from operator new: a vector
// growing across that size, and shrinking back, must keep its elements and hand each block back
// the way it came (a mismatch crashes or corrupts the heap).
TEST(PagedVector, KeepsItsElementsAcrossTheMappingThreshold) {
  const std::size_t large = 3 * kMapFrom / sizeof(std::uint32_t) + 12345;  // not a whole huge page
  PagedVector<std::uint32_t> v;
  for (std::uint32_t i = 0; i < large; ++i) v.push_back(i * 2654435761u);
  for (std::uint32_t i = 0; i < large; ++i) ASSERT_EQ(v[i], i * 2654435761u) << i;
  v.resize(100);
  v.shrink_to_fit();  // back below the threshold: a heap block
  for (std::uint32_t i = 0; i < 100; ++i) ASSERT_EQ(v[i], i * 2654435761u);
  PagedVector<int> zeros(large, 7);
  zeros.clear();
  zeros.resize(large);  // the same mapped block, dirty: value-initialization must write the zeros
  EXPECT_TRUE(std::all_of(zeros.begin(), zeros.end(), [](int x) { return x == 0; }));
  UninitializedVector<double> u(100);  // a heap block, left unset: written by its users
  std::iota(u.begin(), u.end(), 0.0);
  u.resize(large);  // moved into a mapped block by the derived allocator, the heap one freed
  std::iota(u.begin() + 100, u.end(), 100.0);
  for (std::size_t i = 0; i < 100; ++i) ASSERT_EQ(u[i], double(i));
  EXPECT_EQ(u.back(), double(large - 1));
}

TEST(Buffer, IsZeroAndReleasedPagesReadAsZeroAgain) {
  for (std::size_t n : {std::size_t(1000), kMapFrom + 1, 5 * (std::size_t(2) << 20) + 777}) {
    auto b = makeBuffer<std::uint8_t>(n);
    EXPECT_TRUE(std::all_of(b.get(), b.get() + n, [](std::uint8_t x) { return x == 0; })) << n;
    std::fill_n(b.get(), n, std::uint8_t(7));
    releasePages(b.get(), n);  // the whole 4 KiB pages only
    const std::size_t whole = n / 4096 * 4096;
    EXPECT_TRUE(std::all_of(b.get(), b.get() + whole, [](std::uint8_t x) { return x == 0; })) << n;
    EXPECT_TRUE(std::all_of(b.get() + whole, b.get() + n, [](std::uint8_t x) { return x == 7; })) << n;
  }
}

TEST(BitCount, MatchesStdPopcount) {
  // Every 16-bit value, then random 32-bit words and the extremes (the SWAR byte sums carry).
  for (std::uint32_t x = 0; x < (1u << 16); ++x) ASSERT_EQ(bitCount(x), std::popcount(x)) << x;
  std::mt19937 rng(7);
  for (int k = 0; k < 100000; ++k) {
    const std::uint32_t x = rng();
    ASSERT_EQ(bitCount(x), std::popcount(x)) << x;
  }
  for (std::uint32_t x : {0xffffffffu, 0x80000000u, 0xff00ff00u, 0x7fffffffu}) EXPECT_EQ(bitCount(x), std::popcount(x));
}

TEST(ScatterSetBits, OneOutputPerBitInIndexThenBitOrder) {
  for (std::size_t n : kSizes) {
    const std::vector<unsigned> mask = randomValues(n, 64, unsigned(n) + 1);
    std::vector<std::array<std::size_t, 2>> expected;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t b = 0; b < 6; ++b)
        if (mask[i] >> b & 1) expected.push_back({i, b});
    std::vector<std::array<std::size_t, 2>> out;
    scatterSetBits(
        n, 64, [&](std::size_t i) { return mask[i]; }, [&](std::size_t t) { out.resize(t); },
        [&](std::size_t i, int bit, std::size_t k) { out[k] = {i, std::size_t(bit)}; });
    EXPECT_EQ(out, expected) << n;
  }
}

TEST(ExclusiveScan, MatchesTheSerialPrefixSums) {
  // Below 2^16 the scan is one chunk; above, 64 chunks with their own offsets.
  for (std::size_t n : {std::size_t(0), std::size_t(5), std::size_t(65535), std::size_t(65536), std::size_t(300007)}) {
    std::vector<unsigned> a = randomValues(n, 100, unsigned(n) + 2);
    std::vector<unsigned> expected(n);
    std::exclusive_scan(a.begin(), a.end(), expected.begin(), 0u);
    const unsigned total = std::accumulate(a.begin(), a.end(), 0u);
    EXPECT_EQ(exclusiveScan(a), total) << n;
    EXPECT_EQ(a, expected) << n;
  }
}

TEST(FetchAdd, CountsEveryIncrementFromSeveralThreads) {
  std::vector<int> bucket(7, 0);
  tbb::parallel_for(0, 70000, [&](int i) { fetchAdd(bucket[i % 7]); });
  for (int b : bucket) EXPECT_EQ(b, 10000);
}

TEST(BuildRows, GroupsByRowInItemOrderOrSorted) {
  // Item i emits (i mod 97, v[i]) and, when v[i] is even, (v[i] mod 97, i): rows in item order,
  // then the same rows sorted.
  const int n = 20000;
  const std::vector<unsigned> v = randomValues(n, 1000, 3);
  auto emit = [&](int i, auto&& put) {
    put(i % 97, int(v[i]));
    if (v[i] % 2 == 0) put(int(v[i] % 97), i);
  };
  std::vector<std::vector<int>> expected(97);
  for (int i = 0; i < n; ++i) emit(i, [&](int r, int e) { expected[r].push_back(e); });
  for (int sorted = 0; sorted < 2; ++sorted) {
    const Rows<int> rows = sorted ? buildRows<int>(97, n, emit, std::less<>{}) : buildRows<int>(97, n, emit);
    ASSERT_EQ(rows.start.size(), 98u);
    for (int r = 0; r < 97; ++r) {
      std::vector<int> row(rows.entries.begin() + rows.start[r], rows.entries.begin() + rows.start[r + 1]);
      std::vector<int> want = expected[r];
      if (sorted) std::sort(want.begin(), want.end());
      EXPECT_EQ(row, want) << r << (sorted ? " sorted" : " in item order");
    }
  }
}

TEST(UnionFind, ConcurrentJoinsGiveTheSerialPartition) {
  // Random joins, serial and from several threads: same roots (each set's smallest member) and
  // the same number of joins that merged two sets.
  const int n = 200000;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> any(0, n - 1);
  std::vector<std::array<int, 2>> joins(150000);
  for (auto& j : joins) j = {any(rng), any(rng)};
  UnionFind serial(n), concurrent(n);
  int serialMerges = 0;
  for (const auto& [a, b] : joins) serialMerges += serial.unite(a, b);
  std::atomic<int> merges{0};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, joins.size(), 256), [&](const auto& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k)
      if (concurrent.uniteConcurrent(joins[k][0], joins[k][1])) ++merges;
  });
  EXPECT_EQ(merges.load(), serialMerges);
  for (int x = 0; x < n; ++x) ASSERT_EQ(concurrent.find(x), serial.find(x)) << x;
}

}  // namespace
}  // namespace isocurate
