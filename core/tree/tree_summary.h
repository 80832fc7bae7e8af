// Counts and figures of a built game tree, for `gdch tree` and the studio.
#pragma once

#include <string>
#include <vector>

#include "core/tree/game_tree.h"

namespace gdch {

/// Trajectory counts of one vehicle at one level (summed over its lattice nodes).
struct LevelTrajectoryCounts {
  int wait = 0;
  int proceed = 0;
  int aggressive = 0;
  /// Lattice nodes of the vehicle at this level, and how many have no trajectory of a maneuver.
  int nodes = 0;
  int nodes_without_wait = 0;
  int nodes_without_proceed = 0;
};

struct VehicleTreeSummary {
  int id = 0;
  std::string name;
  std::vector<LevelTrajectoryCounts> levels;
  int candidates = 0;
  int dropped_infeasible = 0;
  int dropped_merged = 0;
  /// Proceed targets lowered to the curve speed of the path ahead.
  int capped_for_curve = 0;
};

struct TreeSummary {
  int levels = 0;
  double dt_p_s = 0.0;
  std::vector<double> nodes_per_level;
  std::vector<double> edges_per_level;
  double total_edges = 0.0;
  std::vector<VehicleTreeSummary> vehicles;
  double build_seconds = 0.0;
  double memory_mib = 0.0;
  double estimated_mib = 0.0;
  double budget_mib = 0.0;
};

/// Summarises a built tree.
TreeSummary SummarizeTree(const GameTree& tree);

/// Plain-text table of the summary (what `gdch tree` prints).
std::string TreeSummaryText(const TreeSummary& summary);

}  // namespace gdch
