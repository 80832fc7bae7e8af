// Named options of the behaviour models, parsed from a vehicle's "options" object.
#pragma once

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "core/scenario/scenario.h"

namespace gdch {

/// Which step safety a non-strategic agent reads for a trajectory at a node.
enum class StepSafetyReference {
  kBestCase,          // the largest gap to the others' available trajectories (authors; default)
  kWorstCase,         // the smallest gap
  kConstantVelocity,  // the gap to the others continuing at their current speed
};

/// Trajectory-level consistency (Definition 1's trace; default) or maneuver level (Theorem 1).
enum class BeliefRule { kTrajectory, kManeuver };

/// How a level-k agent responds to the believed actions (docs/paper-notes.md, "Level-k").
enum class LevelKResponse {
  kPairs,     // equation (3): argmax over (own, believed) pairs (default)
  kExpected,  // best response to the uniform mixture over the distinct believed actions
  kUnion,     // union of the best responses to each believed action
};

/// Which of a vehicle's SPNE actions the `spne` model returns.
enum class SpneSet { kSelected, kAll };

/// The innermost operator of the robust response over a cell's predicted actions.
enum class RobustInner { kMax, kMin, kMean };

/// Every model option with its default (docs/models.md). A model reads only its own.
struct ModelOptions {
  StepSafetyReference step_safety = StepSafetyReference::kBestCase;
  BeliefRule belief_rule = BeliefRule::kTrajectory;
  LevelKResponse response = LevelKResponse::kPairs;
  int level = 1;
  double lambda = 1.0;
  SpneSet spne_set = SpneSet::kSelected;
  RobustInner robust_inner = RobustInner::kMax;

  /// A stable text form ("level=1,lambda=1,..."), used as a cache key.
  std::string Key() const;
  /// The options as a comparable value (cache keys without formatting).
  auto Tuple() const {
    return std::make_tuple(static_cast<int>(step_safety), static_cast<int>(belief_rule), static_cast<int>(response), level,
                           lambda, static_cast<int>(spne_set), static_cast<int>(robust_inner));
  }
};

/// The option names a model accepts.
const std::vector<std::string>& ModelOptionNames(const std::string& model);

/// Parses a vehicle's options for `model`. Throws InputError at `pointer`/NAME for an option
/// the model does not take or a bad value.
ModelOptions ParseModelOptions(const std::string& model, const std::map<std::string, OptionValue>& options,
                               const std::string& pointer);

}  // namespace gdch
