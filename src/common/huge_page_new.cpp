// Replacement global operator new for isocurate's executables (the CLI, tests, benchmarks; not
// part of isocurate_lib, which must not impose an allocation policy on a host program): blocks
// of 16 MiB and more are malloc'ed as usual, then the 2 MiB-aligned interior is advised for
// transparent huge pages before first touch (the systems' usual THP mode is "madvise", under
// which anonymous memory gets 4 KiB pages unless asked). What it buys is page faults: the
// pipeline builds and drops arrays of tens to hundreds of MB per stage (the restricted-Delaunay
// tables, the flow's cell arrays, the contour tree's nodes and labels), and on the
// paravirtualized VMs we run on a fault costs ~1-2 us. Same idea as glibc's
// `glibc.malloc.hugetlb=1` tunable, which can only be set from the environment before the
// process starts. delaunay_bench, GroEL 256: refine 8.5-10.0 -> 5.2-5.7 s, sampling 2.5-3.1 ->
// 1.1-1.5 s (CGAL's bare insertion in the same process 16.6-18.1 -> 13.1-13.8 s, so the ratios
// barely move); 1EVE at 0.5 A: refine 0.65 -> 0.29 s; the contour tree's merge and output over
// every sample (white-noise GroEL 256³) 2.7-3.4 -> 0.9-1.0 s.
//
// Deletes stay the library's (free): libstdc++'s operator delete frees what malloc and
// aligned_alloc returned, which is what these return.
#include <cstddef>
#include <cstdlib>
#include <new>

#include "common/huge_pages.hpp"

namespace {

// From 16 MiB: smaller blocks gain little, and each advised block may round its last huge page
// up (white-noise GroEL 128³ contour tree: 39.3 -> 40.2-40.4 B/voxel in some runs from 4 MiB).
constexpr std::size_t kHugeFrom = std::size_t(16) << 20;

void* allocate(std::size_t n, std::size_t align) {
  if (n == 0) n = 1;
  void* p = align <= alignof(std::max_align_t) ? std::malloc(n) : std::aligned_alloc(align, (n + align - 1) / align * align);
  if (p != nullptr && n >= kHugeFrom) isocurate::adviseHugePages(p, n);
  return p;
}

void* allocateOrThrow(std::size_t n, std::size_t align) {
  for (;;) {
    if (void* p = allocate(n, align)) return p;
    std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

void* operator new(std::size_t n) { return allocateOrThrow(n, 0); }
void* operator new[](std::size_t n) { return allocateOrThrow(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) { return allocateOrThrow(n, std::size_t(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return allocateOrThrow(n, std::size_t(a)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, 0); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, 0); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate(n, std::size_t(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate(n, std::size_t(a));
}
