// Rollouts: the game played forward from the root, each vehicle following its model.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/model/solve_play.h"

namespace gdch {

/// How set-valued (and mixed) choices are resolved.
enum class ChoiceMode {
  kEnumerate,  // every outcome, weighted by the product of the choice probabilities
  kSample,     // `samples` outcomes drawn with the seeded generator, each of weight 1/samples
};

/// What a vehicle plays from its model's solution at a node.
enum class PlayRule {
  kUniform,   // every member with its probability: uniform over a set, QLk's distribution
  kSelected,  // the model's one representative choice (BehaviourModel::Selected)
};

struct RolloutOptions {
  PlayRule play = PlayRule::kUniform;
  ChoiceMode mode = ChoiceMode::kEnumerate;
  uint64_t seed = 1;
  /// Enumeration stops and falls back to sampling past this many outcomes.
  int64_t max_outcomes = 20000;
  /// Outcomes drawn in sample mode (and in the fallback).
  int samples = 200;
};

/// One played path through the tree and what happened on it.
struct RolloutOutcome {
  /// The joint node and joint action at every level.
  std::vector<int64_t> nodes, actions;
  /// Probability of this outcome (enumerate) or 1/samples (sample).
  double weight = 0.0;
  bool crash = false;
  /// First crash: time since the start [s] and the two vehicles (indices).
  double crash_time_s = 0.0;
  int crash_a = -1, crash_b = -1;
  /// Smallest footprint gap between any two vehicles over the played steps [m].
  double min_gap_m = 0.0;
  /// maneuvers[i][k]: vehicle i's maneuver at level k.
  std::vector<std::vector<Maneuver>> maneuvers;
  bool success = false;
};

/// What a rollout's outcomes add up to (one assignment and type combination).
struct RolloutTotals {
  /// The mode actually used ("sampled" when enumeration exceeded max_outcomes).
  ChoiceMode mode = ChoiceMode::kEnumerate;
  bool fell_back = false;
  double success_probability = 0.0;
  double crash_probability = 0.0;
  /// Expected and smallest minimum gap over the outcomes [m].
  double expected_min_gap_m = 0.0;
  double min_gap_m = 0.0;
  /// The index of the most probable outcome (first in canonical order on ties).
  size_t most_probable = 0;
};

/// All outcomes of one rollout, with their totals.
struct SimulationResult : RolloutTotals {
  std::vector<RolloutOutcome> outcomes;
};

/// Plays the game: at every level each vehicle picks from its model's solution at the node
/// (beliefs follow the history); the state advances along the chosen joint action.
SimulationResult Simulate(SolveSession& session, const std::vector<VehicleModel>& assignment,
                          const std::vector<double>& types, const RolloutOptions& options);

/// A rollout's totals without its outcomes: Simulate's, bit for bit, their number and the
/// most probable outcome.
struct SimulationSummary : RolloutTotals {
  /// The number of outcomes (SimulationResult::outcomes.size()).
  int64_t outcome_count = 0;
  /// Outcome `most_probable`, evaluated (empty when there is no outcome).
  RolloutOutcome most_probable_outcome;
};

/// Simulate's play with only the summary kept: for callers that read nothing else (the rows of
/// a sweep), a rollout of many outcomes costs no memory per outcome and less time.
SimulationSummary SimulateSummary(SolveSession& session,
                                  const std::vector<VehicleModel>& assignment,
                                  const std::vector<double>& types, const RolloutOptions& options);

/// Crash, minimum gap, maneuvers and success of a path of joint actions (exposed for tests).
void EvaluateOutcome(const GameTree& tree, RolloutOutcome* outcome);
/// EvaluateOutcome without the maneuvers (left as they are).
void EvaluatePath(const GameTree& tree, RolloutOutcome* outcome);
/// The outcome's maneuvers from its path (EvaluateOutcome's).
void FillManeuvers(const GameTree& tree, RolloutOutcome* outcome);

/// Vehicle i's motion on an outcome: its initial state (t = 0), then the samples of every
/// played step, t from the start [s] (level k's samples at k dt_p + their own time).
std::vector<TrackSample> OutcomeMotion(const GameTree& tree, const RolloutOutcome& outcome, int vehicle);

/// Maneuvers as text, "1:WWP 2:PPP" (vehicle id, one letter per level).
std::string ManeuverText(const Scenario& scenario, const RolloutOutcome& outcome);

}  // namespace gdch
