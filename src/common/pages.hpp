#pragma once
// Large arrays straight from the kernel (anonymous mappings) backed by transparent huge pages:
// the library's own allocation policy for its per-sample and per-node arrays, independent of
// the host program's malloc (the executables' operator new, huge_page_new.cpp, is a separate,
// executable-only policy).
//
// Why: the contour tree's sweeps, merge and labels access their arrays at random, and with 4 KiB
// pages nearly every access also missed the TLB (noisy GroEL 256³ under load: the two sweeps
// 8.5-8.8 -> 4.9-5.0 CPU s, the merge 0.90 -> 0.62-0.72, when arrays from 4 MiB got huge pages).
// And a 4 KiB page fault is expensive on the paravirtualized VMs we measure on; a huge page is
// not. Stop 20, one process faulting 64 MiB: 11.1-12.1 us per 4 KiB page (9.6 for 1 MiB; 4.4-6.2
// even when populated in the kernel by MAP_POPULATE / MADV_POPULATE_WRITE) against 0.23-0.34 us
// per 4 KiB of a huge page (zeroing at ~18 GB/s). Earlier stops measured 1-2 us a fault; by now
// ~9000 faults of the arrays below 4 MiB (merge records, node sums, arcs, the labels' tree,
// output nodes and arcs, the label array) cost band-noise GroEL 128³ about a third of its
// contour tree time; mapped as below, ~600 faults remain.
#include <algorithm>
#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

namespace isocurate {

/// Arrays from this size are mapped (smaller ones: operator new). Mappings are whole 2 MiB units
/// (Linux aligns them) advised for huge pages; the last, partial huge page too when the buffer
/// is below kRoundTailBelow.
inline constexpr std::size_t kMapFrom = std::size_t(256) << 10;
inline constexpr std::size_t kRoundTailBelow = std::size_t(4) << 20;

void* mapPages(std::size_t bytes);  // throws std::bad_alloc
void unmapPages(void* p, std::size_t bytes);
void releasePages(void* p, std::size_t bytes);  // drops the whole pages of [p, p + bytes); they read as 0

/// A mapped array without an initializing pass: fresh pages read as zero, and freeing it returns
/// its pages at once (through malloc, arrays of a 128³ grid landed on the heap once glibc's
/// dynamic mmap threshold had risen, and freed ones stayed resident: the contour tree's peak was
/// 100 bytes/sample there against 64 at 256³).
template <class T>
struct PageDeleter {
  std::size_t bytes = 0;
  void operator()(T* p) const { unmapPages(p, bytes); }
};
template <class T>
using Buffer = std::unique_ptr<T[], PageDeleter<T>>;
template <class T>
Buffer<T> makeBuffer(std::size_t n) {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);
  const std::size_t bytes = std::max<std::size_t>(1, n) * sizeof(T);
  return Buffer<T>(static_cast<T*>(mapPages(bytes)), PageDeleter<T>{bytes});
}

/// std::allocator that maps blocks of kMapFrom and more (see above): for the vectors of large
/// arrays (the contour tree's nodes, arcs and labels, the pipeline's per-slot arrays).
template <class T>
struct PagedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = PagedAllocator<U>;
  };
  PagedAllocator() = default;
  template <class U>
  PagedAllocator(const PagedAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    return mapped(n) ? static_cast<T*>(mapPages(n * sizeof(T))) : std::allocator<T>::allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (mapped(n)) unmapPages(p, n * sizeof(T));
    else std::allocator<T>::deallocate(p, n);
  }
  static bool mapped(std::size_t n) { return n * sizeof(T) >= kMapFrom; }
  friend bool operator==(const PagedAllocator&, const PagedAllocator&) noexcept { return true; }
};
template <class T>
using PagedVector = std::vector<T, PagedAllocator<T>>;

}  // namespace isocurate
