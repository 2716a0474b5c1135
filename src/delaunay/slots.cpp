// Del(P) numbered by CGAL's cell slots, updated per insertion batch (detail_cgal.hpp).
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "common/scatter.hpp"
#include "common/uninitialized.hpp"
#include "delaunay/detail_cgal.hpp"

namespace isocurate::detail {
namespace {

using Cell = Delaunay::Cell;
using Cells = Tds::Cell_range;
// Tds::Cell_range is a Compact_container with the default block sizes 14, 30, 46, … (the
// slots of block b follow those of block b − 1 in iteration order).
constexpr std::size_t kFirstBlock = CGAL_INIT_COMPACT_CONTAINER_BLOCK_SIZE;
constexpr std::size_t kBlockIncrement = CGAL_INCREMENT_COMPACT_CONTAINER_BLOCK_SIZE;

/// Cell address -> slot, from the container's blocks: each block's address is read through one
/// of its live cells (a block without any holds no cell to look up).
class SlotOf {
 public:
  explicit SlotOf(const Cells& cells) {
    for (std::size_t first = 0, size = kFirstBlock; first < cells.capacity(); first += size, size += kBlockIncrement)
      for (std::size_t i = first; i < first + size; ++i)
        if (cells.is_used(i)) {
          blocks_.push_back({address(&cells[i]) - (i - first) * sizeof(Cell), first, size});
          break;
        }
    std::sort(blocks_.begin(), blocks_.end(), [](const Block& a, const Block& b) { return a.start < b.start; });
  }
  int operator()(const Cell& c) const {
    const std::uintptr_t a = address(&c);
    auto it = std::upper_bound(blocks_.begin(), blocks_.end(), a, [](std::uintptr_t x, const Block& b) { return x < b.start; });
    if (it == blocks_.begin()) throw std::logic_error("cell outside CGAL's container blocks");
    --it;
    const std::size_t offset = (a - it->start) / sizeof(Cell);
    if (offset >= it->size) throw std::logic_error("cell outside CGAL's container blocks");
    return int(it->first + offset);
  }

 private:
  struct Block {
    std::uintptr_t start;  // address of the block's first slot
    std::size_t first, size;
  };
  static std::uintptr_t address(const Cell* c) { return reinterpret_cast<std::uintptr_t>(c); }
  std::vector<Block> blocks_;
};

void writeRow(const Delaunay& dt, const Cell& c, Tetrahedralization& t, int s) {
  for (int i = 0; i < 4; ++i) {
    const auto v = c.vertex(i);
    t.cells[s][i] = dt.is_infinite(v) ? Tetrahedralization::kInfinite : v->info();
    t.neighbors[s][i] = c.neighbor(i)->info().index;
  }
}

constexpr std::array<int, 4> kFree{-1, -1, -1, -1};

/// How many slots ahead buildSlots prefetches what a row reads: the infos of the cell's vertices
/// and neighbours, scattered over CGAL's containers (the misses of one row would otherwise
/// serialize with its writes).
constexpr std::size_t kAhead = 8;
void prefetchRow(const Cell& c) {
  for (int i = 0; i < 4; ++i) {
    __builtin_prefetch(&c.vertex(i)->info());
    __builtin_prefetch(&c.neighbor(i)->info());
  }
}

void resizeSlots(const Delaunay& dt, Tetrahedralization& t, SlotChanges& changes) {
  const std::size_t n = dt.tds().cells().capacity();
  growTo(t.cells, n, kFree);
  growTo(t.neighbors, n, kFree);
  growTo(changes.alive, n, std::uint8_t(0));
}

/// Slot -> index among the live slots (−1 for free ones): the numbering of exportTriangulation.
UninitializedVector<int> denseIndex(const SlotChanges& changes) {
  // The live slots numbered in order, the dead ones -1.
  UninitializedVector<int> dense;
  scatterInBlocks(
      changes.alive.size(), std::size_t(1) << 16,
      [&](std::size_t lo, std::size_t hi) {
        return std::size_t(std::count(changes.alive.begin() + lo, changes.alive.begin() + hi, 1));
      },
      [&](std::size_t) { dense.resize(changes.alive.size()); },
      [&](std::size_t lo, std::size_t hi, std::size_t k) {
        for (std::size_t s = lo; s < hi; ++s) dense[s] = changes.alive[s] ? int(k++) : -1;
      });
  return dense;
}

}  // namespace

void buildSlots(Delaunay& dt, Tetrahedralization& t, SlotChanges& changes) {
  Cells& cells = dt.tds().cells();
  changes = SlotChanges{};
  const std::size_t n = cells.capacity();
  // Every row and flag is written below, in parallel: the arrays grow unset (a fill first would
  // page them in serially).
  t.cells.clear();
  t.neighbors.clear();
  growUninitialized(t.cells, n);
  growUninitialized(t.neighbors, n);
  changes.alive.resize(n);
  // Two passes over the slots in blocks (scatterInBlocks): the first sets the infos by position
  // (a slot is its position in the container: no serial walk, no address lookups) and counts
  // the live cells; the second, every info set, lists them in order and writes every row (free
  // slots: kInfinite vertices, −1 neighbours).
  scatterInBlocks(
      n, std::size_t(1) << 14,
      [&](std::size_t lo, std::size_t hi) {
        std::size_t live = 0;
        for (std::size_t s = lo; s < hi; ++s) {
          const bool used = cells.is_used(s);
          changes.alive[s] = used;
          if (used) cells[s].info().index = int(s), ++live;
        }
        return live;
      },
      [&](std::size_t total) { changes.created.resize(total); },
      [&](std::size_t lo, std::size_t hi, std::size_t k) {
        for (std::size_t s = lo; s < hi; ++s) {
          if (s + kAhead < hi && changes.alive[s + kAhead]) prefetchRow(cells[s + kAhead]);
          if (changes.alive[s]) changes.created[k++] = int(s), writeRow(dt, cells[s], t, int(s));
          else t.cells[s] = t.neighbors[s] = kFree;
        }
      });
}

void updateSlots(Delaunay& dt, const std::vector<InsertedVertex>& inserted, Tetrahedralization& t,
                 SlotChanges& changes) {
  Cells& cells = dt.tds().cells();
  changes.created.clear();
  changes.freed.clear();
  changes.rewired.clear();
  // Every cell the batch created and that still lives has an inserted vertex: the stars of
  // the new vertices are the new cells (info −1, marked −2 once collected). A duplicate's
  // vertex took a new index, so the rows of its star change too.
  constexpr int kCollected = -2;
  std::vector<Delaunay::Cell_handle> fresh, star;
  std::vector<int> renamed;
  for (const InsertedVertex& iv : inserted) {
    star.clear();
    dt.incident_cells(iv.vertex, std::back_inserter(star));
    for (const auto& c : star) {
      int& info = c->info().index;
      if (info == -1) info = kCollected, fresh.push_back(c);
      if (info >= 0 && !iv.isNew) renamed.push_back(info);
    }
  }
  // The destroyed cells: across a survivor's facet that now faces a new cell lay one, and the
  // rest of each destroyed region is reached through the old rows (a slot that is free now or
  // holds a new cell).
  auto gone = [&](int s) { return !cells.is_used(std::size_t(s)) || cells[s].info().index != s; };
  std::vector<std::uint8_t>& seen = changes.seen;
  growTo(seen, changes.alive.size(), std::uint8_t(0));
  std::vector<std::pair<Delaunay::Cell_handle, int>> faces;  // (survivor's new neighbour, facet)
  for (const auto& c : fresh)
    for (int i = 0; i < 4; ++i) {
      const auto n = c->neighbor(i);
      const int s = n->info().index;
      if (s < 0) continue;
      const int j = n->index(c);
      changes.rewired.emplace_back(s, j);
      faces.emplace_back(c, j);
      const int d = t.neighbors[s][j];
      if (!seen[d]) seen[d] = 1, changes.freed.push_back(d);
    }
  for (std::size_t k = 0; k < changes.freed.size(); ++k)
    for (int e : t.neighbors[changes.freed[k]])
      if (e >= 0 && !seen[e] && gone(e)) seen[e] = 1, changes.freed.push_back(e);
  for (int d : changes.freed) {
    seen[d] = 0;
    changes.alive[d] = 0;
    t.cells[d] = t.neighbors[d] = {-1, -1, -1, -1};
  }
  resizeSlots(dt, t, changes);
  const SlotOf slotOf(cells);
  for (const auto& c : fresh) changes.created.push_back(c->info().index = slotOf(*c));
  std::sort(renamed.begin(), renamed.end());
  renamed.erase(std::unique(renamed.begin(), renamed.end()), renamed.end());
  const std::size_t nFresh = fresh.size();
  changes.created.insert(changes.created.end(), renamed.begin(), renamed.end());
  tbb::parallel_for(std::size_t(0), changes.created.size(), [&](std::size_t k) {
    const int s = changes.created[k];
    writeRow(dt, k < nFresh ? *fresh[k] : cells[s], t, s);
    changes.alive[s] = 1;
  });
  for (std::size_t k = 0; k < faces.size(); ++k)
    t.neighbors[changes.rewired[k].first][changes.rewired[k].second] = faces[k].first->info().index;
}

void compactSlots(RestrictedDelaunay& rd, const SlotChanges& changes) {
  const UninitializedVector<int> dense = denseIndex(changes);
  Tetrahedralization& t = rd.del;
  // The rows move down in order (serial, sequential); their neighbours are renumbered after, in
  // parallel (the random reads of `dense` are the cost).
  int n = 0;
  for (std::size_t s = 0; s < dense.size(); ++s) {
    if (dense[s] < 0) continue;
    t.cells[n] = t.cells[s];
    t.neighbors[n] = t.neighbors[s];
    rd.inside[n++] = rd.inside[s];
  }
  t.cells.resize(n);
  t.neighbors.resize(n);
  rd.inside.resize(n);
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 1 << 14), [&](const tbb::blocked_range<int>& r) {
    for (int c = r.begin(); c != r.end(); ++c)
      for (int& e : t.neighbors[c]) e = dense[e];
  });
  for (RestrictedFacet& f : rd.facets) f.cell = dense[f.cell];
}

}  // namespace isocurate::detail
