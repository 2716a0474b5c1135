// Simplification of the contour tree by leaf pruning (Carr, Snoeyink & van de Panne 2004) and the
// persistence-ordered branch decomposition (Pascucci, Cole-McLaughlin & Scorzelli 2004).
//
// Work happens on superarcs: chains of arcs through degree-2 (Genus) nodes. A leaf superarc
// whose leaf is a maximum can be pruned when its other end has another up-arc (and mirror for a
// minimum): the saddle stays a saddle or becomes regular, never a new extremum, so pruning is a
// cancellation of the pair (leaf, saddle). A saddle left with one arc up and one down is
// spliced out, and the two superarcs join. Outside is never pruned. Pruning always goes
// smallest measure first, with the measures of merged superarcs updated.
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <vector>

#include "topology/topology.hpp"

namespace isocurate {
namespace {

struct Superarc {
  int upper = -1, lower = -1;
  std::vector<int> chain;      // original arcs, top to bottom
  std::int64_t weight = 0;     // samples swept (interior, interior nodes, pruned branches)
  bool alive = true;
  int version = 0;
  std::vector<int> children;   // branches whose saddle lies inside this superarc
};

struct NodeState {
  int up = 0, down = 0;
  std::vector<int> superarcs;  // alive ones incident to the node (pruned lazily)
  std::int64_t absorbed = 0;   // weight of branches pruned at this node
  std::vector<int> children;   // branches pruned at this node
};

class Pruner {
 public:
  explicit Pruner(const ContourTree& t) : t_(t), nodes_(t.nodes.size()) {
    // Superarcs from each node of degree != 2, walking down through degree-2 nodes.
    auto degree = [&](int n) { return t.nodes[n].upDegree + t.nodes[n].downDegree; };
    for (int x = 0; x < int(t.nodes.size()); ++x) {
      if (degree(x) == 2) continue;
      for (int a : t.arcsAt(x)) {
        if (t.arcs[a].upper != x) continue;
        Superarc s;
        s.upper = x;
        int arc = a;
        for (;;) {
          s.chain.push_back(arc);
          s.weight += t.arcs[arc].vertices;
          const int y = t.arcs[arc].lower;
          if (degree(y) != 2) {
            s.lower = y;
            break;
          }
          s.weight += 1;  // the Genus node inside the chain
          for (int b : t.arcsAt(y))
            if (t.arcs[b].upper == y) arc = b;
        }
        add(std::move(s));
      }
    }
    for (int x = 0; x < int(t.nodes.size()); ++x) {
      nodes_[x].up = t.nodes[x].upDegree;
      nodes_[x].down = t.nodes[x].downDegree;
    }
  }

  /// Prunes while the smallest measure of a prunable leaf is below `threshold`.
  /// measure: persistence (byVolume = false) or weight in samples (byVolume = true).
  void prune(double threshold, bool byVolume, std::vector<Branch>* branches) {
    using Entry = std::tuple<double, int, int, int>;  // measure, leaf node, superarc, version
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
    auto offer = [&](int s) {
      const Superarc& a = arcs_[s];
      if (!a.alive) return;
      const int leaf = prunableLeaf(s);
      if (leaf < 0) return;
      heap.push({measure(s, byVolume), leaf, s, a.version});
    };
    for (int s = 0; s < int(arcs_.size()); ++s) offer(s);
    while (!heap.empty()) {
      const auto [m, leaf, s, version] = heap.top();
      heap.pop();
      if (!(m < threshold)) break;
      if (!arcs_[s].alive || arcs_[s].version != version || prunableLeaf(s) != leaf) continue;
      const int merged = cut(s, leaf, branches);
      if (merged >= 0) offer(merged);
      // The saddle's other superarcs may have become prunable (their leaf's partner changed).
      const int saddle = arcs_[s].upper == leaf ? arcs_[s].lower : arcs_[s].upper;
      if (merged < 0)
        for (int o : nodes_[saddle].superarcs) offer(o);
    }
  }

  const ContourTree& tree() const { return t_; }
  std::vector<Superarc>& arcs() { return arcs_; }
  int pruned() const { return pruned_; }

 private:
  void add(Superarc s) {
    const int id = int(arcs_.size());
    nodes_[s.upper].superarcs.push_back(id);
    nodes_[s.lower].superarcs.push_back(id);
    arcs_.push_back(std::move(s));
  }

  // The leaf end of superarc s if it can be pruned, else -1.
  int prunableLeaf(int s) const {
    const Superarc& a = arcs_[s];
    const NodeState& hi = nodes_[a.upper];
    const NodeState& lo = nodes_[a.lower];
    if (hi.up == 0 && hi.down == 1 && lo.up >= 2) return a.upper;  // a maximum
    if (a.lower != t_.outside && lo.down == 0 && lo.up == 1 && hi.down >= 2) return a.lower;
    return -1;
  }

  double measure(int s, bool byVolume) const {
    const Superarc& a = arcs_[s];
    if (byVolume) return double(a.weight + 1);  // + the leaf itself
    return t_.nodes[a.upper].value - t_.nodes[a.lower].value;
  }

  // Prunes superarc s at its leaf; returns the merged superarc if the saddle was spliced out.
  int cut(int s, int leaf, std::vector<Branch>* branches) {
    Superarc& a = arcs_[s];
    const bool maxLeaf = leaf == a.upper;
    const int saddle = maxLeaf ? a.lower : a.upper;
    a.alive = false;
    ++pruned_;
    NodeState& y = nodes_[saddle];
    (maxLeaf ? y.up : y.down) -= 1;
    y.absorbed += a.weight + 1;
    std::erase(y.superarcs, s);
    nodes_[leaf].superarcs.clear();
    if (branches) {
      Branch b;
      b.extremum = leaf;
      b.saddle = saddle;
      b.persistence = t_.nodes[a.upper].value - t_.nodes[a.lower].value;
      b.vertices = a.weight + 1;
      b.arcs = a.chain;
      if (!maxLeaf) std::reverse(b.arcs.begin(), b.arcs.end());
      const int id = int(branches->size());
      for (int c : a.children) (*branches)[c].parent = id;
      branches->push_back(std::move(b));
      y.children.push_back(id);
    }
    if (y.up != 1 || y.down != 1 || saddle == t_.outside) return -1;
    // Splice the saddle out: join its superarc above and below.
    int above = -1, below = -1;
    for (int o : y.superarcs) (arcs_[o].lower == saddle ? above : below) = o;
    if (above < 0 || below < 0) throw std::logic_error("simplification: lost a superarc");
    Superarc m;
    m.upper = arcs_[above].upper;
    m.lower = arcs_[below].lower;
    m.chain = arcs_[above].chain;
    m.chain.insert(m.chain.end(), arcs_[below].chain.begin(), arcs_[below].chain.end());
    m.weight = arcs_[above].weight + arcs_[below].weight + 1 + y.absorbed;
    m.children = arcs_[above].children;
    m.children.insert(m.children.end(), arcs_[below].children.begin(), arcs_[below].children.end());
    m.children.insert(m.children.end(), y.children.begin(), y.children.end());
    for (int o : {above, below}) {
      arcs_[o].alive = false;
      std::erase(nodes_[arcs_[o].upper].superarcs, o);
      std::erase(nodes_[arcs_[o].lower].superarcs, o);
    }
    y.superarcs.clear();
    y.children.clear();
    add(std::move(m));
    return int(arcs_.size()) - 1;
  }

  const ContourTree& t_;
  std::vector<NodeState> nodes_;
  std::vector<Superarc> arcs_;
  int pruned_ = 0;
};

}  // namespace

SimplifiedTree simplifyContourTree(const ContourTree& tree, double voxelVolume,
                                   const SimplificationOptions& opt) {
  if (!(opt.minPersistence >= 0) || !(opt.minVolume >= 0) || !(voxelVolume > 0))
    throw std::invalid_argument("simplification: thresholds must be >= 0 and the voxel volume > 0");
  Pruner p(tree);
  if (opt.minPersistence > 0) p.prune(opt.minPersistence, false, nullptr);
  if (opt.minVolume > 0) p.prune(opt.minVolume / voxelVolume, true, nullptr);
  SimplifiedTree out;
  out.arcOf.assign(tree.arcs.size(), -1);
  out.prunedBranches = p.pruned();
  std::vector<int> alive;
  for (int s = 0; s < int(p.arcs().size()); ++s)
    if (p.arcs()[s].alive) alive.push_back(s);
  // Deterministic order: by (upper, lower) like the tree's arcs.
  std::sort(alive.begin(), alive.end(), [&](int a, int b) {
    const auto& x = p.arcs()[a];
    const auto& y = p.arcs()[b];
    return x.upper != y.upper ? x.upper < y.upper : x.lower < y.lower;
  });
  for (int s : alive) {
    Superarc& a = p.arcs()[s];
    SimplifiedArc arc;
    arc.upper = a.upper;
    arc.lower = a.lower;
    arc.chain = std::move(a.chain);
    arc.vertices = a.weight;
    for (int c : arc.chain) out.arcOf[c] = int(out.arcs.size());
    out.nodes.push_back(arc.upper);
    out.nodes.push_back(arc.lower);
    out.arcs.push_back(std::move(arc));
  }
  std::sort(out.nodes.begin(), out.nodes.end());
  out.nodes.erase(std::unique(out.nodes.begin(), out.nodes.end()), out.nodes.end());
  return out;
}

std::vector<int> SimplifiedTree::arcsCrossing(const ContourTree& tree, double iso) const {
  std::vector<int> out;
  for (int a = 0; a < int(arcs.size()); ++a) {
    const int lo = arcs[a].lower, hi = arcs[a].upper;
    const bool above = tree.nodes[hi].value >= iso;
    const bool below = lo == tree.outside || tree.nodes[lo].value < iso;
    if (above && below) out.push_back(a);
  }
  return out;
}

std::vector<Branch> branchDecomposition(const ContourTree& tree) {
  Pruner p(tree);
  std::vector<Branch> pruned;
  p.prune(std::numeric_limits<double>::infinity(), false, &pruned);
  // What is left: the root branch (global maximum down to Outside); more than one superarc
  // would mean pruning got stuck, and each is then reported as a root.
  std::vector<Branch> roots;
  for (auto& a : p.arcs()) {
    if (!a.alive) continue;
    Branch b;
    b.extremum = a.upper;
    b.saddle = a.lower;
    b.persistence = tree.maxValue - tree.minValue;
    b.vertices = a.weight + 1;
    b.arcs = a.chain;
    for (int c : a.children) pruned[c].parent = -2 - int(roots.size());  // resolved below
    roots.push_back(std::move(b));
  }
  // Order: roots first, then by decreasing persistence (ties: extremum id).
  const int R = int(roots.size()), P = int(pruned.size());
  std::vector<int> order(P);
  for (int q = 0; q < P; ++q) order[q] = q;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (pruned[a].persistence != pruned[b].persistence)
      return pruned[a].persistence > pruned[b].persistence;
    return pruned[a].extremum < pruned[b].extremum;
  });
  std::vector<int> newId(P);
  for (int q = 0; q < P; ++q) newId[order[q]] = R + q;
  std::vector<Branch> out;
  out.reserve(R + P);
  for (auto& r : roots) out.push_back(std::move(r));
  for (int q = 0; q < P; ++q) {
    Branch b = std::move(pruned[order[q]]);
    if (b.parent <= -2) b.parent = -2 - b.parent;
    else if (b.parent >= 0) b.parent = newId[b.parent];
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace isocurate
