// Semantic checks of a scenario beyond the types and ranges of single values.
#pragma once

#include "core/model/behaviour_model.h"
#include "core/scenario/scenario.h"

namespace gdch {

/// Checks cross references (unique ids; vehicles' paths, paths' lanes, the success
/// predicate's vehicles, box and lane; observed vehicles), geometry (degenerate lanes and
/// paths, initial positions on their paths, vehicles overlapping at the start), timing
/// (dt_p divides dt_h, the sample step divides dt_p, normal limits within the maximal ones)
/// and sweep fields. Throws InputError at the JSON pointer of the first problem found.
/// Each vehicle's model must be one of `registry`'s and its options ones that model takes.
void CheckScenario(const Scenario& scenario, const ModelRegistry& registry);
/// CheckScenario with the built-in models.
void CheckScenario(const Scenario& scenario);

}  // namespace gdch
