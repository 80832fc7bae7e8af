// What a behaviour model returns for one vehicle at one node, and what it believes there.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/scenario/scenario.h"
#include "core/tree/vehicle_lattice.h"

namespace gdch {

/// A vehicle's solution at a node: a set of its trajectories (lattice-wide indices,
/// increasing) with a probability each. Set-valued models give every member the same
/// probability (uniform choice); QLk gives a distribution over all trajectories.
struct Solution {
  std::vector<int> trajectories;
  std::vector<double> probabilities;
  /// True for a mixed strategy (QLk): every trajectory is listed with its probability.
  bool mixed = false;

  bool Contains(int trajectory) const;
  /// Total probability of a maneuver's trajectories.
  double ManeuverProbability(const VehicleLattice& lattice, Maneuver m) const;
  /// A uniform set over `trajectories` (sorted, deduplicated).
  static Solution Uniform(std::vector<int> trajectories);
};

/// What an agent believes about one other vehicle at a node: for each behaviour model it
/// considers, the consistent types as a bit mask over the type grid (bit k: type_grid[k]).
struct VehicleBelief {
  int vehicle = 0;  // index of the other vehicle
  std::vector<std::string> models;
  std::vector<uint64_t> masks;
  /// True when no cell stayed consistent at this node and the belief was reset to all cells.
  bool reset = false;
};

/// A belief-forming model's beliefs at a node; empty for the other models.
struct BeliefReport {
  std::vector<VehicleBelief> about;
};

}  // namespace gdch
