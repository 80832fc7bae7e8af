// `gdch solve --dump-tree`: the game tree as JSON, streamed node by node
// (docs/tree-format.md, "dump").
#pragma once

#include <string>
#include <vector>

#include "core/io/solve_json.h"

namespace gdch {

/// Options of a dump.
struct TreeDumpOptions {
  /// Levels to include (0 .. depth-1); 0 means every level.
  int depth = 0;
  /// The dump stops with ResourceError (and leaves no file) past this size [bytes].
  size_t max_bytes = size_t{512} << 20;
  /// JSON Lines instead of one document: the head (everything but the nodes) on the first
  /// line, then one node per line, for readers that stream.
  bool json_lines = false;
};

/// Writes the tree to `path` (atomically: a temporary file renamed at the end). Each node
/// carries the state, the trajectories with samples, every joint action's raw utilities and
/// child, and the solution sets of the runs that reached it. Throws ResourceError past the
/// size limit, std::runtime_error when the file cannot be written.
void DumpTree(const GameTree& tree, const std::vector<SolveRun>& runs, const TreeDumpOptions& options, const std::string& path);

}  // namespace gdch
