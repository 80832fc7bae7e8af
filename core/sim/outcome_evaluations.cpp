#include "core/sim/outcome_evaluations.h"

namespace gdch {

size_t OutcomeEvaluations::ActionsHash::operator()(const std::vector<int64_t>& actions) const {
  uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a over the actions' values
  for (int64_t a : actions) {
    h ^= static_cast<uint64_t>(a);
    h *= 0x100000001b3ull;
  }
  return static_cast<size_t>(h);
}

void OutcomeEvaluations::Evaluate(RolloutOutcome* outcome) {
  auto it = paths_.find(outcome->actions);
  if (it == paths_.end()) {
    EvaluateOutcome(tree_, outcome);
    paths_.emplace(outcome->actions,
                   Evaluation{outcome->crash, outcome->crash_time_s, outcome->crash_a,
                              outcome->crash_b, outcome->min_gap_m, outcome->maneuvers,
                              outcome->success});
    return;
  }
  const Evaluation& e = it->second;
  outcome->crash = e.crash;
  outcome->crash_time_s = e.crash_time_s;
  outcome->crash_a = e.crash_a;
  outcome->crash_b = e.crash_b;
  outcome->min_gap_m = e.min_gap_m;
  outcome->maneuvers = e.maneuvers;
  outcome->success = e.success;
}

}  // namespace gdch
