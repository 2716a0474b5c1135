#pragma once
// Vectors whose elements a parallel loop writes: no serial fill first.
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "common/pages.hpp"

namespace isocurate {

/// An allocator whose construction without a value leaves the memory as it is, for per-slot
/// arrays that a parallel loop writes: resize then reserves without a serial fill, and the
/// pages are first touched (faulted in, which costs more than the writes) by the loop's threads.
/// Large blocks are mapped huge pages (PagedAllocator).
template <class T>
struct UninitializedAllocator : PagedAllocator<T> {
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
  template <class U>
  void construct(U*) noexcept {}
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
template <class T>
using UninitializedVector = std::vector<T, UninitializedAllocator<T>>;

/// Grows to n elements left unset, with the capped headroom of the delaunay stage's growTo.
template <class T>
void growUninitialized(UninitializedVector<T>& v, std::size_t n) {
  if (n > v.capacity()) v.reserve(n + n / 8);
  v.resize(n);
}

}  // namespace isocurate
