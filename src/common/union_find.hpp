#pragma once
// Union-find over 0..n-1 with path halving. The root of a set is its smallest member, so labels
// derived from roots are deterministic and ordered by first occurrence (mesh components, wall
// patches, cavities rely on it).
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <numeric>
#include <vector>

namespace isocurate {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  /// Joins the sets of a and b; false when they were already one.
  bool unite(int a, int b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    parent[std::max(a, b)] = std::min(a, b);
    return true;
  }
  /// find() and unite() for several threads at once. A parent is always an ancestor (halving
  /// stores one; racing halvings may store different ones) and a root changes only by a
  /// compare-and-swap that links it under a smaller root, so the partition, its roots (each set's
  /// smallest element) and the number of joins that return true do not depend on the threads'
  /// interleaving.
  int findConcurrent(int x) {
    for (;;) {
      const int p = std::atomic_ref<int>(parent[x]).load(std::memory_order_relaxed);
      if (p == x) return x;
      const int g = std::atomic_ref<int>(parent[p]).load(std::memory_order_relaxed);
      if (g != p) std::atomic_ref<int>(parent[x]).store(g, std::memory_order_relaxed);
      x = g;
    }
  }
  bool uniteConcurrent(int a, int b) {
    for (;;) {
      a = findConcurrent(a), b = findConcurrent(b);
      if (a == b) return false;
      if (a < b) std::swap(a, b);
      int root = a;  // still a root when the swap succeeds
      if (std::atomic_ref<int>(parent[a]).compare_exchange_weak(root, b, std::memory_order_acq_rel)) return true;
    }
  }
};

}  // namespace isocurate
