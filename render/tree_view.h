// The explored game tree as a diagram: decision levels left to right, the nodes reached
// under the vehicles' solutions, edges from each node to its reached children.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "core/tree/game_tree.h"
#include "render/scene.h"

namespace gdch::render {

struct TreeViewOptions {
  const GameTree* tree = nullptr;
  /// The reached nodes (level, node), as SolvePlay returns them (breadth first).
  std::vector<std::pair<int, int64_t>> nodes;
  /// A path to emphasise, one node per level from the root (may be shorter or empty).
  std::vector<int64_t> highlight;
};

/// Tags: "node:LEVEL:NODE", "edge:LEVEL:NODE:CHILD".
Scene BuildTreeView(const TreeViewOptions& options, int width_px, int height_px);

}  // namespace gdch::render
