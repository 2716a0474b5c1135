// Replacement global operator new for isocurate's executables (the CLI, tests, benchmarks; not
// part of isocurate_lib, which must not impose an allocation policy on a host program): blocks
// of 16 MiB and more are malloc'ed as usual, then the 2 MiB-aligned interior is advised for
// transparent huge pages before first touch (the systems' usual THP mode is "madvise", under
// which anonymous memory gets 4 KiB pages unless asked). What it buys is page faults: the
// pipeline builds and drops arrays of tens to hundreds of MB per stage (the restricted-Delaunay
// tables, the flow's cell arrays, the contour tree's nodes and labels), and on the
// paravirtualized VMs we run on a fault cost ~1-2 us (10-12 us since stop 20). Same idea as glibc's
// `glibc.malloc.hugetlb=1` tunable, which can only be set from the environment before the
// process starts. delaunay_bench, GroEL 256: refine 8.5-10.0 -> 5.2-5.7 s, sampling 2.5-3.1 ->
// 1.1-1.5 s (CGAL's bare insertion in the same process 16.6-18.1 -> 13.1-13.8 s, so the ratios
// barely move); 1EVE at 0.5 A: refine 0.65 -> 0.29 s; the contour tree's merge and output over
// every sample (white-noise GroEL 256³) 2.7-3.4 -> 0.9-1.0 s.
//
// Deletes stay the library's (free): libstdc++'s operator delete frees what malloc and
// aligned_alloc returned, which is what these return.
//
// Since stop 20 the CLI also re-executes itself with glibc's tunable (reexecWithMallocHugePages):
// a 4 KiB fault now costs 10-12 us on this VM (0.23 us per 4 KiB inside a huge page), and the
// small and middle-sized blocks below this file's threshold (CGAL's cell and vertex blocks, the
// per-round tables) took ~30k faults in `isocurate critical` on 1EVE: 1.37-1.41 s -> 0.90-1.06
// s with the tunable, 30.6k -> 7.5-8k faults, peak RSS 130.5 -> 131.9 MB.
#include <unistd.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

#include "common/huge_pages.hpp"
#include "common/malloc_huge_pages.hpp"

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

void isocurate::reexecWithMallocHugePages(char** argv) {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if ((tunables != nullptr && std::strstr(tunables, "glibc.malloc.hugetlb") != nullptr) ||
      std::getenv("ISOCURATE_NO_REEXEC") != nullptr)
    return;
  const std::string old = tunables != nullptr ? tunables : "";
  const std::string value = old.empty() ? "glibc.malloc.hugetlb=1" : old + ":glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // The exec failed: run on as we are, with the environment as it was.
  if (tunables != nullptr) setenv("GLIBC_TUNABLES", old.c_str(), 1);
  else unsetenv("GLIBC_TUNABLES");
}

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
