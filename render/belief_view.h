// Belief views along a history: consistent AC / NAC types over time (l1), or the robust
// agent's model x type grid with the consistent cells marked.
#pragma once

#include <string>
#include <vector>

#include "core/model/solution.h"
#include "render/scene.h"

namespace gdch::render {

/// One observer's beliefs about one other vehicle at each decision level of a history.
struct BeliefHistory {
  std::string observer;  // "V1 (l1)"
  std::string about;     // "V2"
  std::vector<double> type_grid;
  std::vector<std::string> models;          // the cells' models (same at every level)
  std::vector<std::vector<uint64_t>> masks;  // [level][model]
  std::vector<bool> resets;                  // [level]
  double dt_p_s = 2.0;
};

/// Two cell models or fewer (l1): the consistent types of each model as markers on a type
/// axis over time, with the consistent interval as a bar. More (robust): per level, a grid of
/// models (rows) x types (columns), consistent cells filled. Type sizes follow the figure's
/// height. Tags: "belief:LEVEL:MODEL:TYPE" for every consistent cell, "reset:LEVEL",
/// "axis:type" and "axis:time" (the axis titles), and with two models or fewer a legend
/// above the plot: "legend:swatch:MODEL" (in the model's colour) and "legend:MODEL".
Scene BuildBeliefView(const BeliefHistory& history, int width_px, int height_px);

}  // namespace gdch::render
