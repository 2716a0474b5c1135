#include "common/pages.hpp"

#include <sys/mman.h>

#include "common/huge_pages.hpp"

namespace isocurate {
namespace {

// Whole 2 MiB units, which Linux aligns to 2 MiB (any other length starts anywhere, leaving a
// head of 4 KiB pages).
std::size_t mappedLength(std::size_t bytes) {
  return bytes >= kMapFrom ? (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes : bytes;
}

// Whether the last, partial huge page of a mapping is advised too (else it keeps 4 KiB pages).
// Rounding it up makes resident what the buffer does not use: at most 2 MiB for a buffer below
// 4 MiB (few of them are alive at once). Larger buffers keep their tails in 4 KiB pages: the
// per-sample arrays of 128³ grids (8.8 MB for 4 bytes a sample) would round 0.8 MB tails up.
// White-noise GroEL 128³, the contour tree's memory stress case: 39.3 bytes/voxel before stop
// 20 (buffers from 4 MiB mapped, heap vectors), 39.8 with this rule, 40.1-40.4 when tails
// wasting up to a sixteenth are rounded, 42.0 when every tail is.
bool roundTail(std::size_t bytes) { return bytes < kRoundTailBelow; }

}  // namespace

void* mapPages(std::size_t bytes) {
  const std::size_t length = mappedLength(bytes);
  void* p = mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  if (bytes >= kMapFrom) {
    // p is aligned: the whole huge pages of the buffer, and perhaps its tail's.
    adviseHugePages(p, roundTail(bytes) ? length : bytes);
  }
  return p;
}

void unmapPages(void* p, std::size_t bytes) {
  if (p) munmap(p, mappedLength(bytes));
}

void releasePages(void* p, std::size_t bytes) {
  const std::size_t page = 4096, end = bytes / page * page;  // whole pages of [p, p + bytes)
  if (end > 0) madvise(p, end, MADV_DONTNEED);
}

}  // namespace isocurate
