#include "core/sim/escape_path.h"

#include <array>
#include <cmath>
#include <limits>

#include "core/sim/step_crash.h"

namespace gdch {
namespace {

// a subtree's best continuation: crash-free first, then the larger smallest gap
struct PathValue {
  bool crash_free = true;
  float min_gap_m = std::numeric_limits<float>::infinity();
  bool operator>(const PathValue& o) const {
    return crash_free != o.crash_free ? crash_free : min_gap_m > o.min_gap_m;
  }
};

// GameTree::EdgeMinGap with each pair's gap computed once: the tree leaves the gaps of pairs
// beyond the safety curve's saturation distance to be computed when asked, and the search
// asks for each pair of trajectories at every edge holding it
class EdgeGaps {
 public:
  explicit EdgeGaps(const GameTree& tree) : tree_(tree), n_(tree.vehicle_count()) {
    gaps_.resize(size_t(tree.levels()) * n_ * n_);
    for (int level = 0; level < tree.levels(); ++level)
      for (int i = 0; i < n_; ++i)
        for (int j = i + 1; j < n_; ++j)
          Table(level, i, j).assign(size_t(Count(i, level)) * Count(j, level),
                                    std::numeric_limits<float>::quiet_NaN());
  }
  float EdgeMinGap(int level, int64_t node, int64_t action) {
    std::array<int, kMaxVehicles> traj{};
    tree_.ActionMembers(level, node, action, traj.data());
    float best = std::numeric_limits<float>::infinity();
    for (int i = 0; i < n_; ++i)
      for (int j = i + 1; j < n_; ++j) {
        const int a = traj[i] - tree_.lattice(i).level_trajectory_begin(level),
                  b = traj[j] - tree_.lattice(j).level_trajectory_begin(level);
        float& gap = Table(level, i, j)[size_t(a) * Count(j, level) + b];
        if (std::isnan(gap)) gap = tree_.PairGap(level, i, j, traj[i], traj[j]);
        best = std::min(best, gap);
      }
    return best;
  }

 private:
  int Count(int vehicle, int level) const { return tree_.lattice(vehicle).level_trajectory_count(level); }
  std::vector<float>& Table(int level, int i, int j) { return gaps_[(size_t(level) * n_ + i) * n_ + j]; }
  const GameTree& tree_;
  int n_;
  std::vector<std::vector<float>> gaps_;  // [(level * n + i) * n + j][row * cols + col], NaN: not yet
};

// the value of one edge followed by its child's best continuation
PathValue EdgeThen(const GameTree& tree, EdgeGaps& gaps, int level, int64_t node, int64_t action,
                   const PathValue& child) {
  PathValue v = child;
  const float gap = gaps.EdgeMinGap(level, node, action);
  v.min_gap_m = std::min(v.min_gap_m, gap);
  if (v.crash_free && gap <= tree.scenario().game.crash_gap_m) {
    std::array<int, kMaxVehicles> traj{};
    tree.ActionMembers(level, node, action, traj.data());
    v.crash_free = !FirstCrashInStep(tree, level, traj.data()).crash;
  }
  return v;
}

// the best action of a node, given the best continuations of the next level's nodes
int64_t BestAction(const GameTree& tree, EdgeGaps& gaps, int level, int64_t node,
                   const std::vector<PathValue>& below, PathValue* best) {
  int64_t chosen = -1;
  const bool last = level + 1 == tree.levels();
  for (int64_t a = 0; a < tree.action_count(level, node); ++a) {
    const PathValue child = last ? PathValue{} : below[static_cast<size_t>(tree.Child(level, node, a))];
    const PathValue v = EdgeThen(tree, gaps, level, node, a, child);
    if (chosen < 0 || v > *best) {
      *best = v;
      chosen = a;
    }
  }
  return chosen;  // -1 at a node where a vehicle has no trajectory: the path ends there
}

}  // namespace

EscapePath FindEscapePath(const GameTree& tree) {
  // best continuation of every node, from the last level up
  EdgeGaps gaps(tree);
  std::vector<std::vector<PathValue>> value(tree.levels());
  const std::vector<PathValue> none;
  for (int level = tree.levels() - 1; level >= 0; --level) {
    value[level].resize(static_cast<size_t>(tree.node_count(level)));
    const std::vector<PathValue>& below = level + 1 < tree.levels() ? value[level + 1] : none;
    for (int64_t node = 0; node < tree.node_count(level); ++node)
      BestAction(tree, gaps, level, node, below, &value[level][static_cast<size_t>(node)]);
  }
  // follow the best actions down from the root
  EscapePath out;
  out.avoidable = value[0][0].crash_free;
  out.min_gap_m = value[0][0].min_gap_m;
  int64_t node = 0;
  for (int level = 0; level < tree.levels(); ++level) {
    PathValue v;
    const int64_t action =
        BestAction(tree, gaps, level, node, level + 1 < tree.levels() ? value[level + 1] : none, &v);
    if (action < 0) break;
    out.nodes.push_back(node);
    out.actions.push_back(action);
    if (level + 1 < tree.levels()) node = tree.Child(level, node, action);
  }
  return out;
}

}  // namespace gdch
