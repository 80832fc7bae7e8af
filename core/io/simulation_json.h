// JSON output of `gdch simulate`.
#pragma once

#include <string>

#include "core/sim/rollout.h"

namespace gdch {

/// The rollout's outcomes as JSON: the mode used, totals, and every outcome with its weight,
/// path, crash, minimum gap, maneuvers and success.
std::string SimulationToJson(const GameTree& tree, const std::vector<VehicleModel>& assignment,
                             const std::vector<double>& types, const SimulationResult& result, uint64_t seed);

}  // namespace gdch
