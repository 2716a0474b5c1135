#pragma once
// Transparent huge pages on request (the systems' usual THP mode is "madvise"): the one advice
// both the contour tree's mapped buffers and the executables' operator new give.
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>

namespace isocurate {

inline constexpr std::size_t kHugePageBytes = std::size_t(2) << 20;

/// Advises the whole 2 MiB pages inside [p, p + n) for transparent huge pages; a hint, errors
/// ignored. The partial pages at either end keep 4 KiB pages (no resident memory beyond what is
/// touched there).
inline void adviseHugePages(void* p, std::size_t n) {
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  const auto begin = (at + kHugePageBytes - 1) & ~std::uintptr_t(kHugePageBytes - 1);
  const auto end = (at + n) & ~std::uintptr_t(kHugePageBytes - 1);
  if (begin < end) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

}  // namespace isocurate
