// The utility matrix of a node's joint actions as a heat map with a colour bar.
#pragma once

#include <vector>

#include "core/tree/game_tree.h"
#include "render/scene.h"

namespace gdch::render {

struct UtilityViewOptions {
  const GameTree* tree = nullptr;
  int level = 0;
  int64_t node = 0;
  /// Rows are this vehicle's trajectories at the node, columns the other one's; the value is
  /// the row vehicle's step safety u_s (raw, type-independent).
  int row_vehicle = 0;
  int column_vehicle = 1;
  /// With three or more vehicles: the local trajectory index every other vehicle plays in the
  /// slice (by vehicle index; default 0).
  std::vector<int> fixed;
};

/// A diverging colour for a value in [-1, 1]: red (-1), light grey (0), blue (1).
Color UtilityColor(double value);

/// The heat map in figure pixels (y up) of width x height. Tags: "cell:ROW:COLUMN" (local
/// indices), "rowlabel:R", "columnlabel:C", "colorbar".
Scene BuildUtilityMatrix(const UtilityViewOptions& options, int width_px, int height_px);

}  // namespace gdch::render
