#pragma once
// Internal to the topology stage (and its benchmark): the building blocks of the contour tree.
#include <cstdint>
#include <algorithm>
#include <array>
#include <memory>
#include <type_traits>
#include <vector>

#include "common/pages.hpp"
#include "topology/detail_grid.hpp"
#include "topology/topology.hpp"

namespace isocurate::detail {

using isocurate::Buffer;  // the topology stage's arrays (common/pages.hpp)
using isocurate::makeBuffer;

/// The simulation-of-simplicity order of the padded grid's vertices: padding first (by index),
/// then the data by (value, index). order[r] = vertex of rank r (the sweeps need no inverse).
/// With masks: upper[r] = the 14-bit upper-neighbour mask of data vertex order[r] (bit q: its
/// Freudenthal neighbour q is above it; 0 for the padding ranks), computed in the sort's key pass.
struct VertexOrder {
  Buffer<std::uint32_t> order;
  Buffer<std::uint16_t> upper;
  std::size_t numPad = 0;
};
VertexOrder sortVertices(const PaddedGrid& grid, bool masks = false);

/// Per-vertex state of a sweep on C': 0 until the vertex is swept, then its head (kSwept below).
/// The union-find of the sweep runs over C' indices.
struct SweepSlot {
  std::uint32_t head;
};
inline constexpr std::uint32_t kRoot = 0x80000000u;
/// Largest padded grid the sweeps handle (31-bit vertex ids).
inline constexpr std::size_t kMaxSweepVertices = std::size_t(kRoot) - 2;

/// The union-find state of a vertex in the sweeps of the merge over every sample (rankSweep), in
/// 4 bytes: kUnswept before the vertex is swept (they visit the vertices in rank order, so
/// "swept" needs no rank), then kRoot | the extreme rank of its component at a root, else its
/// parent + 1.
using RankSlot = std::uint32_t;
inline constexpr RankSlot kUnswept = 0;

/// The benchmark's floor: the join sweep of the merge over every sample (the tree indexed by
/// rank: parent[r] = the rank below, upDegree[r]) without the upper links' χ. slots: n RankSlots,
/// kUnswept (a fresh Buffer).
/// With order's upper masks (sortVertices(grid, true), as the contour tree's own sweeps), a
/// sweep that visits only the swept neighbours; else the plain sweep testing all 14. The
/// benchmark takes the faster of the two as the floor.
void floorJoinSweep(const PaddedGrid& grid, const VertexOrder& order, RankSlot* slots, std::uint32_t* parent,
                    std::uint8_t* upDegree);

/// PL-regular vertices: the 14-bit mask of a data vertex's upper neighbours leaves both its upper
/// and its lower link connected. They are regular in the join, split and contour trees alike, and
/// their upper link has χ = 1 (Alexander duality on the link sphere), so the contour's genus does
/// not change there either. C' = the padding plus the other vertices: a vertex set on which the
/// join and split trees can be merged (every contour-tree node is in it).
const std::array<bool, 1 << 14>& plRegularTable();

// ---- Shared by the merge (contour_tree.cpp) and the labelling on C' (critical_labels.cpp) ----

/// Per-vertex state of the merge in one 16-byte record, so that every test and update on a vertex
/// touches one cache line (the merge is bound by the latency of scattered loads; four separate
/// arrays cost four misses per vertex). `id`: the node id of a node; for a regular vertex the arc
/// it continues, set when the arc reaches it and kept after its removal (the raw arc of its
/// label, renumbered by the arcs' final order).
struct alignas(16) MergeVertex {
  std::uint32_t jParent, sParent;  // augmented join / split tree parents (kNone at the roots)
  std::uint32_t id;
  std::uint8_t up, down;  // remaining join-tree children, split-tree children
  std::uint8_t flags;
  std::int8_t linkEuler;
};
static_assert(sizeof(MergeVertex) == 16);
inline constexpr std::uint8_t kGone = 1, kNode = 2, kPad = 4;

/// An arc of the minimal tree as the merge builds it; after resolveArcEnds, start/end are the
/// node ids of its upper/lower ends.
struct RawArc {
  std::uint32_t start = kNone, end = kNone;  // merge-record indices: where opened, where it ends
  std::uint32_t vertices = 0;                // regular vertices (< 2^31)
  int chi = 0;  // χ of the contour at the arc's frontier (it changes at regular vertices by δ)
  int top = 0;  // χ just below the upper end: the arc's Euler characteristic
  bool upward = false;          // opened at its lower end
  bool outsideAtStart = false;  // the part of the tree peeled before the start holds Outside
  bool dropped = false;         // joined into another arc at the last vertex
};

using RawArcs = PagedVector<RawArc>;
/// The padded vertices of the minimal tree's nodes, by node id.
using NodeVertices = PagedVector<std::uint32_t>;

/// When the merge's last vertex is regular, the two arcs that met there are one.
struct LastJoin {
  std::uint32_t dropped = kNone, kept = kNone;
};

/// A merge vertex of the minimal tree's node set: critical in the join tree (up-degree != 1) or
/// the split tree (down-degree != 1), or, with genus nodes, where the contour's genus changes.
inline bool isContourNode(std::uint8_t up, std::uint8_t down, std::int8_t linkEuler, bool genusNodes) {
  return up != 1 || down != 1 || (genusNodes && linkEuler != 1);
}

/// The label of a data vertex's merge record: kNodeLabel | node id for a node, else the raw arc
/// holding it (the dropped arc of the last vertex is the kept one).
inline std::uint32_t mergeLabel(const MergeVertex& m, const LastJoin& joined) {
  if (m.flags & kNode) return ContourTree::kNodeLabel | m.id;
  return m.id == joined.dropped ? joined.kept : m.id;
}

/// A label with its raw arc id replaced by the arc's final id (the arcs are ordered before the
/// labels are written, so that they are written once).
inline std::uint32_t renumbered(std::uint32_t label, const std::uint32_t* newId) {
  return (label & ContourTree::kNodeLabel) ? label : newId[label];
}

/// The sweeps on C' leave each vertex's head in its SweepSlot: kSwept | its own C' index (in that
/// sweep's numbering), or kSwept | kHead | the extreme C' vertex of the one component a
/// PL-regular vertex joins. C' indices must fit in kHeadIndex (the merge on C' needs n < 2^30).
inline constexpr std::uint32_t kSwept = 0x80000000u, kHead = 0x40000000u, kHeadIndex = 0x3FFFFFFFu;

/// What the labelling of the PL-regular samples reads: the heads of both sweeps (the join sweep
/// numbers C' from the top, the split sweep from the bottom) and the merge records of C' (in
/// join numbering) with the minimal tree's nodes flagged and the C' vertices' arcs set.
struct CriticalHeads {
  const SweepSlot* join = nullptr;
  const SweepSlot* split = nullptr;
  std::uint32_t numCritical = 0;
  const MergeVertex* merge = nullptr;
};

/// Labels every sample (kNodeLabel | node id, or the final id newId[a] of the raw arc a holding
/// it) and adds the PL-regular samples to their arcs' vertex counts. `raw`: arc ends resolved to
/// node ids; `nodeVertices`: the nodes' padded vertices (the Outside node's id comes after them).
void labelRegularSamples(const PaddedGrid& grid, const CriticalHeads& heads,
                         const NodeVertices& nodeVertices, const LastJoin& joined,
                         const std::uint32_t* newId, RawArcs& raw, std::uint32_t* label);

}  // namespace isocurate::detail
