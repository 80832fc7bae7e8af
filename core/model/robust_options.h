// The options of the robust model.
#pragma once

#include <tuple>

#include "core/model/model_options.h"

namespace gdch {

/// The innermost operator of the robust response over a cell's predicted actions.
enum class RobustInner { kMax, kMin, kMean };

/// robust's options; each field is the option of the same name (docs/models.md). The belief
/// rule and step safety are also those of the ac, nac and l1 cells it believes over.
struct RobustOptions {
  RobustInner robust_inner = RobustInner::kMax;
  BeliefRule belief_rule = BeliefRule::kTrajectory;
  StepSafetyReference step_safety = StepSafetyReference::kBestCase;
  /// Option cells: the type expansion "paper" (ac, nac, l1, sspe, mspe; false) or
  /// "switching" (also impatient at each patience BelievedPatiences gives; true).
  bool switching_cells = false;

  /// The fields as a comparable value (cache keys).
  auto Tuple() const {
    return std::make_tuple(static_cast<int>(robust_inner), static_cast<int>(belief_rule),
                           static_cast<int>(step_safety), switching_cells);
  }
};

}  // namespace gdch
