// Size and memory of a game tree, estimated before it is built.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/scenario/scenario.h"

namespace gdch {

/// Counts and bytes of a game tree. `exact` is false for the upper bound computed from the
/// trajectory counts alone (every candidate feasible), true once the lattices are built.
struct TreeSizeEstimate {
  bool exact = false;
  int levels = 0;
  std::vector<double> nodes_per_level;
  std::vector<double> edges_per_level;
  double total_edges = 0.0;
  double bytes = 0.0;

  double mib() const { return bytes / (1024.0 * 1024.0); }
  /// Human-readable refusal with the numbers and what to reduce.
  std::string RefusalMessage(double budget_mib) const;
};

/// Floats of safety per edge row for `vehicles` vehicles: one each, but one for both of two
/// (each one's safety is their pair's u_s).
int RowWidth(int vehicles);

/// Bytes the tree stores per edge row (at most one per edge: like nodes share rows) and per
/// pair-table entry (at most one per pair of trajectories: the tables are kept over distinct
/// sequences), and per trajectory with its samples and, at the last level, its continuation's
/// (see GameTree and VehicleLattice).
double TreeBytes(int vehicles, const std::vector<double>& rows_per_level,
                 const std::vector<std::vector<double>>& trajectories_per_level, const GameSettings& game);
/// Bytes of the tree's per-node index: each node's first edge, members, like node, row, kind
/// number and place in the by-kind order.
double NodeIndexBytes(int vehicles, const std::vector<double>& nodes_per_level);

/// Upper bound from the counts: vehicle i has at most (wait + proceed)^(k+1) trajectories at
/// level k, and level k has at most prod_i of those edges.
TreeSizeEstimate UpperBoundTreeSize(const Scenario& scenario);

}  // namespace gdch
