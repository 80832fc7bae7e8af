// What EvaluateOutcome finds on each played path of a tree, kept per session: the rollouts of
// a sweep, one per model and type combination on the same tree, play the same paths again
// and again, and a path's crash, gaps and success depend on the tree alone.
#pragma once

#include <cstdint>
#include <unordered_map>

#include "core/sim/rollout.h"
#include "core/tree/game_tree.h"

namespace gdch {

/// A session's cache slot (SolveSession::Cache) of evaluated paths, keyed by the last joint
/// action played (in a tree it fixes every node and action before it).
class OutcomeEvaluations {
 public:
  explicit OutcomeEvaluations(const GameTree& tree) : tree_(tree) {}
  /// Fills the outcome's crash, crash time and pair, smallest gap and success as
  /// EvaluatePath does, from the path's first evaluation when it was evaluated before.
  void Evaluate(RolloutOutcome* outcome);
  /// Distinct paths evaluated so far.
  size_t size() const { return paths_.size(); }

 private:
  // what EvaluatePath writes (the weight and the maneuvers are each outcome's own)
  struct Evaluation {
    bool crash = false;
    bool success = false;
    int crash_a = -1, crash_b = -1;
    double crash_time_s = 0.0;
    double min_gap_m = 0.0;
  };
  // the path's last level and joint action, as one number: (edge at that level) * (levels
  // + 1) + actions played; 0 for the path of no action (the root a dead end)
  int64_t PathKey(const RolloutOutcome& outcome) const;
  const GameTree& tree_;
  std::unordered_map<int64_t, Evaluation> paths_;
};

}  // namespace gdch
