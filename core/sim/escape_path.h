// The joint path of a game tree that keeps the vehicles farthest apart: whether any joint
// play from the root avoids every crash, whatever the vehicles' models.
#pragma once

#include <cstdint>
#include <vector>

#include "core/tree/game_tree.h"

namespace gdch {

/// The best joint path from the root: crash-free if any joint path is, and among those (or,
/// when none is, among all) the one whose smallest footprint gap between any two vehicles
/// over its steps is largest. A path runs to the horizon or to a node where a vehicle has
/// no trajectory left. Crashes are judged as rollouts judge them (FirstCrashInStep); ties
/// go to the first joint action in the tree's order.
struct EscapePath {
  /// Some joint path is crash-free: the state's crashes can be avoided.
  bool avoidable = true;
  /// The path's smallest gap [m] (infinity with a single vehicle).
  double min_gap_m = 0.0;
  /// The joint node and joint action at every level played.
  std::vector<int64_t> nodes, actions;
};

/// Searches the whole tree bottom-up (each edge's gap and crash read once).
EscapePath FindEscapePath(const GameTree& tree);

}  // namespace gdch
