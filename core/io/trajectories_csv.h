// The motion of simulated outcomes as a tidy table: one row per sample of every vehicle.
#pragma once

#include <string>
#include <vector>

#include "core/sim/rollout.h"
#include "core/tree/game_tree.h"

namespace gdch {

/// Which outcomes of a simulation the table holds.
enum class OutcomeSelection {
  kMostProbable,  // the most probable outcome (its weight in the weight column)
  kAll,           // every outcome, in the simulation's order, each with its weight
};

/// Columns: scenario, outcome (its index in the simulation), weight, vehicle (id), t_s,
/// x_m, y_m, heading_rad, speed_mps; one row per vehicle per sample, from the initial state
/// (t = 0) through every played step at the game's sample_dt. `scenario` labels the rows.
std::string TrajectoriesCsv(const GameTree& tree, const SimulationResult& result, OutcomeSelection selection,
                            const std::string& scenario);

}  // namespace gdch
