// The options of the level-k model (l1), also those of the l1 cells robust agents believe over.
#pragma once

#include <tuple>

#include "core/model/model_options.h"

namespace gdch {

/// How a level-k agent responds to the believed actions (docs/paper-notes.md, "Level-k").
enum class LevelKResponse {
  kPairs,     // equation (3): argmax over (own, believed) pairs (default)
  kExpected,  // best response to the uniform mixture over the distinct believed actions
  kUnion,     // union of the best responses to each believed action
};

/// l1's options; each field is the option of the same name (docs/models.md).
struct LevelKOptions {
  int level = 1;  // k, 1 to 3
  LevelKResponse response = LevelKResponse::kPairs;
  BeliefRule belief_rule = BeliefRule::kTrajectory;
  StepSafetyReference step_safety = StepSafetyReference::kBestCase;
  /// Option level0: the level-0 cells a level-1 agent believes over, "automata" (ac and nac,
  /// the paper's; false) or "switching" (also impatient at each patience BelievedPatiences
  /// gives; true).
  bool switching_level0 = false;

  /// The fields as a comparable value (cache keys).
  auto Tuple() const {
    return std::make_tuple(level, static_cast<int>(response), static_cast<int>(belief_rule),
                           static_cast<int>(step_safety), switching_level0);
  }
};

}  // namespace gdch
