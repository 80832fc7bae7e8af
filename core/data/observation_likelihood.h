// What each model cell makes of a game's observations: per vehicle and observed decision
// level, the probability the cell gives the maneuver the vehicle was seen to play. The input
// of the population estimate (population_estimate.h), computed on the tree and session the
// match rate uses.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/data/observed_play.h"
#include "core/model/model_spec.h"
#include "core/model/solve_session.h"
#include "core/scenario/scenario.h"

namespace gdch {

enum class AmbiguityRule;

/// The maneuvers (index 0 wait, 1 proceed) that match vehicle `play`'s observation at level k
/// under the ambiguity rule; false when the level is no observation (an ambiguous level
/// dropped).
bool AllowedManeuvers(const VehicleLattice& lattice, const ObservedPlay& play, int k,
                      AmbiguityRule rule, bool allowed[2]);

/// One vehicle's playing one model at one type (and, for a model of complete information,
/// with the other vehicle at one type).
struct LikelihoodCell {
  int model = 0;       // index into the models given
  int own_type = 0;    // index into the game's type grid
  int other_type = -1; // the other vehicle's type index (complete information), else -1
};

/// One vehicle's observed levels and, for every cell, the probability of each.
struct VehicleLikelihoods {
  int vehicle = 0;  // 0 the turner
  /// The observed decision levels (levels that are no observation left out).
  std::vector<int> levels;
  /// Per observed level, the share of the two maneuvers the observation allows: 1/2, or 1 at
  /// an ambiguous level counted leniently. A tremble picks a maneuver uniformly, so it
  /// explains the level with this probability.
  std::vector<double> chance;
  /// Per observed level, the maneuvers the observation allows (index 0 wait, 1 proceed).
  std::vector<std::array<bool, 2>> allowed;
  /// probability[c][l]: the probability cell c gives the observed maneuver at observed level
  /// l, without tremble: a set-valued model's share of its set's trajectories with that
  /// maneuver (uniform over the set), a mixed model's probability of it.
  std::vector<std::vector<double>> probability;
};

struct GameLikelihoods {
  std::string game;
  std::vector<VehicleLikelihoods> vehicles;  // both, turner first
};

/// The cells of the models on a grid of `types` types, in the order the probabilities are
/// listed: model by model; a model of incomplete information one cell per own type, one of
/// complete information one per (own, other) pair, own type major.
std::vector<LikelihoodCell> LikelihoodCells(const std::vector<ModelSpec>& models,
                                            const ModelRegistry& registry, int types);

/// The probability of each maneuver in one solution, and whether it was mixed (QLk).
struct ManeuverChance {
  double wait = 0.0, proceed = 0.0;
  bool mixed = false;
};
/// chances[c][v][l]: cell c's solution for vehicle v at its observed level l.
using CellChances = std::vector<std::vector<std::vector<ManeuverChance>>>;

/// Every cell's probabilities for both vehicles of a two-vehicle game, solved on `session`
/// (the match's, so the work solved ahead serves both); with `chances`, each solution's
/// maneuver probabilities too, from which the match rate's outcomes follow.
GameLikelihoods ObservationLikelihoods(SolveSession& session, const std::string& game,
                                       const ObservedJointPlay& joint,
                                       const std::vector<ModelSpec>& models,
                                       AmbiguityRule ambiguity, CellChances* chances = nullptr);

}  // namespace gdch
