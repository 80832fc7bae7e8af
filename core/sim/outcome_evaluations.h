// What EvaluateOutcome finds on each played path of a tree, kept per session: the rollouts of
// a sweep, one per model and type combination on the same tree, play the same paths again
// and again, and a path's crash, gaps and success depend on the tree alone.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/sim/rollout.h"
#include "core/tree/game_tree.h"

namespace gdch {

/// A session's cache slot (SolveSession::Cache) of evaluated paths, keyed by their joint
/// actions from the root (which fix the nodes).
class OutcomeEvaluations {
 public:
  explicit OutcomeEvaluations(const GameTree& tree) : tree_(tree) {}
  /// Fills the outcome's crash, crash time and pair, smallest gap, maneuvers and success as
  /// EvaluateOutcome does, from the path's first evaluation when it was evaluated before.
  void Evaluate(RolloutOutcome* outcome);
  /// Distinct paths evaluated so far.
  size_t size() const { return paths_.size(); }

 private:
  struct ActionsHash {
    size_t operator()(const std::vector<int64_t>& actions) const;
  };
  // what EvaluateOutcome writes (the path is the key; the weight is each outcome's own)
  struct Evaluation {
    bool crash = false;
    double crash_time_s = 0.0;
    int crash_a = -1, crash_b = -1;
    double min_gap_m = 0.0;
    std::vector<std::vector<Maneuver>> maneuvers;
    bool success = false;
  };
  const GameTree& tree_;
  std::unordered_map<std::vector<int64_t>, Evaluation, ActionsHash> paths_;
};

}  // namespace gdch
