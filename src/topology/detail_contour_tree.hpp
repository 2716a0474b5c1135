#pragma once
// Internal to the topology stage (and its benchmark): the building blocks of the contour tree.
#include <cstdint>
#include <algorithm>
#include <deque>
#include <memory>
#include <type_traits>
#include <vector>

#include "topology/detail_grid.hpp"

namespace isocurate::detail {

/// Per-vertex arrays straight from the kernel (mmap), without an initializing pass: freeing one
/// returns its pages at once. Through malloc, arrays of a 128³ grid (8-17 MB) land on the heap
/// once glibc's dynamic mmap threshold has risen, and freed ones then stay resident: the peak
/// was 100 bytes/sample there against 64 on 256³ (measured with the contour tree benchmark).
void* mapPages(std::size_t bytes);  // throws std::bad_alloc
void unmapPages(void* p, std::size_t bytes);
void releasePages(void* p, std::size_t bytes);  // drops the whole pages of [p, p + bytes); they read as 0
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

/// The simulation-of-simplicity order of the padded grid's vertices: padding first (by index),
/// then the data by (value, index). order[r] = vertex of rank r; rank[order[r]] = r.
struct VertexOrder {
  Buffer<std::uint32_t> order, rank;
  std::size_t numPad = 0;
};
VertexOrder sortVertices(const PaddedGrid& grid);

/// Per-vertex state of a sweep, interleaved so that the rank test and the union-find step on a
/// neighbour touch one cache line. `uf` holds the parent of a non-root, or kRoot | (the lowest
/// vertex of the component, for the join sweep; the highest for the split sweep) at a root.
struct SweepSlot {
  std::uint32_t rank, uf;
};
inline constexpr std::uint32_t kRoot = 0x80000000u;
/// Largest padded grid the sweeps handle (31-bit vertex ids).
inline constexpr std::size_t kMaxSweepVertices = std::size_t(kRoot) - 2;

/// Vertices listed by a sweep. On noisy maps half the vertices are listed: a deque grows in
/// blocks, without a vector's doubling slack and reallocation copy (~8 bytes/sample at the peak).
using CandidateList = std::deque<std::uint32_t>;
inline constexpr std::uint32_t kJoinCritical = 0x80000000u;  // flag on a join candidate's rank

/// Fills slots[v].rank from the order (the union-find part is set by the sweep).
void initSweepSlots(const VertexOrder& order, std::size_t n, SweepSlot* slots);

/// Join tree by a sweep from the top: for each vertex, the union-find roots of its upper
/// neighbours name the superlevel components it joins, each of which records its lowest vertex.
/// parent[v] = the vertex below v in the augmented join tree (kNone for the global minimum);
/// upDegree[v] = number of components joined at v. linkEuler (optional) receives χ of each
/// vertex's upper link (its 14-bit upper-neighbour mask is known here at no extra cost).
/// `candidates` (optional, needs linkEuler) receives, in sweep order, the RANKS of the data
/// vertices with up-degree != 1 (flagged kJoinCritical) or upper-link χ != 1: those that may be
/// contour-tree nodes. Ranks, not vertices: two rank-sorted lists merge without lookups.
void joinSweep(const PaddedGrid& grid, const VertexOrder& order, SweepSlot* slots,
               std::uint32_t* parent, std::uint8_t* upDegree, std::int8_t* linkEuler,
               CandidateList* candidates = nullptr);

/// Split tree by the mirror sweep from the bottom: parent[v] = the vertex above v in the
/// augmented split tree (kNone for the global maximum), downDegree[v] = components merged.
/// `candidates` (optional) receives the ranks of the data vertices with down-degree != 1, in
/// sweep order (ascending).
void splitSweep(const PaddedGrid& grid, const VertexOrder& order, SweepSlot* slots,
                std::uint32_t* parent, std::uint8_t* downDegree,
                CandidateList* candidates = nullptr);

}  // namespace isocurate::detail
