#include "core/sim/outcome_evaluations.h"

namespace gdch {

int64_t OutcomeEvaluations::PathKey(const RolloutOutcome& o) const {
  const int played = static_cast<int>(o.actions.size());
  if (played == 0) return 0;
  const int level = played - 1;
  const int64_t edge = tree_.edge_begin(level, o.nodes[size_t(level)]) + o.actions[size_t(level)];
  return edge * (tree_.levels() + 1) + played;
}

void OutcomeEvaluations::Evaluate(RolloutOutcome* outcome) {
  const int64_t key = PathKey(*outcome);
  const auto it = paths_.find(key);
  if (it == paths_.end()) {
    EvaluatePath(tree_, outcome);
    paths_.emplace(key, Evaluation{outcome->crash, outcome->success, outcome->crash_a,
                                   outcome->crash_b, outcome->crash_time_s, outcome->min_gap_m});
    return;
  }
  const Evaluation& e = it->second;
  outcome->crash = e.crash;
  outcome->crash_time_s = e.crash_time_s;
  outcome->crash_a = e.crash_a;
  outcome->crash_b = e.crash_b;
  outcome->min_gap_m = e.min_gap_m;
  outcome->success = e.success;
}

}  // namespace gdch
