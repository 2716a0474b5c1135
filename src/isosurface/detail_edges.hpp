#pragma once
// Internal: the undirected edges of a triangle mesh with the triangles that use them, and the
// triangles around each vertex. Shared by the component labelling and the topology report.
#include <cstdint>
#include <vector>

#include "isosurface/isosurface.hpp"

namespace isocurate::detail {

/// One use of an undirected edge {lo, hi} (lo < hi) by a triangle.
struct EdgeUse {
  int hi = 0;
  std::uint32_t packed = 0;  // triangle << 1 | forward: 8 bytes a use (3 uses per triangle)
  EdgeUse() = default;
  EdgeUse(int hi_, int triangle, bool forward)
      : hi(hi_), packed(std::uint32_t(triangle) << 1 | std::uint32_t(forward)) {}
  int triangle() const { return int(packed >> 1); }
  bool forward() const { return packed & 1u; }  // the triangle runs lo -> hi
};

/// Edge uses bucketed by their lower vertex (CSR), each bucket sorted by (hi, triangle): the
/// uses of one edge are consecutive. Degenerate triangles (a repeated index) are left out.
struct EdgeTable {
  std::vector<int> start;  // size vertices + 1
  std::vector<EdgeUse> uses;
  std::vector<std::uint8_t> degenerate;  // per triangle

  /// Calls fn(lo, hi, first, count) for every edge with lo in [loBegin, loEnd): uses[first ..
  /// first+count) are its uses.
  template <class Fn>
  void forEachEdge(int loBegin, int loEnd, Fn&& fn) const {
    for (int lo = loBegin; lo < loEnd; ++lo) {
      int u = start[lo];
      const int end = start[lo + 1];
      while (u < end) {
        int w = u + 1;
        while (w < end && uses[w].hi == uses[u].hi) ++w;
        fn(lo, uses[u].hi, u, w - u);
        u = w;
      }
    }
  }
  template <class Fn>
  void forEachEdge(Fn&& fn) const {
    forEachEdge(0, int(start.size()) - 1, fn);
  }
};

/// Throws std::invalid_argument on an index outside [0, vertices).
EdgeTable buildEdgeTable(const Mesh& mesh);

}  // namespace isocurate::detail
