// Beliefs from history: which (model, type) cells of another vehicle are consistent with
// everything it was observed to do on the way to a node.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/model/solve_session.h"

namespace gdch {

/// Consistent cells of one observed vehicle at one node: masks[m] has bit g set when cell
/// (model m, type_grid[g]) is consistent. `reset` marks a node where no cell stayed
/// consistent and the belief restarted from every cell.
struct CellMasks {
  std::vector<uint64_t> masks;
  bool reset = false;
};

/// Is cell (model m, type index g) consistent with `observed_local` played by `vehicle` at
/// joint node `node` of `level`?
using CellTest = std::function<bool(int level, int64_t node, int vehicle, int model, int type_index, int observed_local)>;

/// Lazily filled per-node beliefs about every vehicle, for one family of cells. A test sees
/// the parent node and the vehicle's action there only, so siblings reached with the same
/// action of the vehicle share one computation.
class ConsistentCellTracker {
 public:
  explicit ConsistentCellTracker(const GameTree& tree) : tree_(&tree), table_(tree) {}
  /// Beliefs about `vehicle` at a node; computed from the parent's beliefs and the action
  /// observed there (the root believes every cell).
  const CellMasks& At(int level, int64_t node, int vehicle, int models, const CellTest& test);

 private:
  const GameTree* tree_;
  NodeTable<std::vector<CellMasks>> table_;
};

/// Every bit of a type grid of `types` entries.
inline uint64_t AllTypes(int types) { return types >= 64 ? ~uint64_t{0} : (uint64_t{1} << types) - 1; }

}  // namespace gdch
