// The robust layer: beliefs over other vehicles' (model, type) cells, and the robust
// response of the paper's equation (6), looking ahead through the tree.
#pragma once

#include <array>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/model/consistent_cells.h"
#include "core/model/path_value.h"
#include "core/model/solve_session.h"
#include "core/model/subgame_perfect.h"

namespace gdch {

/// A robust agent's result at one node.
struct RobustNode {
  PathValue value;
  /// Local indices of its response, increasing.
  std::vector<int> solution;
  /// For the first action of the solution, the cell of each other vehicle (by vehicle index;
  /// (model, type index), or (-1, -1) for the vehicle itself) whose predictions set its worst case.
  std::vector<std::pair<int, int>> worst_cell;
};

/// Equation (6) at one node, for the robust vehicle `vehicle`: `value[e]` is its value of
/// joint action e of `view`; `groups[j]` are the distinct predicted action sets (local
/// indices) of each other vehicle j's consistent cells (ignored for `vehicle`). For every own
/// action: the inf over group combinations of the inner operator (max, min or mean) over the
/// combination's predicted joint actions. `solution` holds the maximising own actions.
struct RobustChoice {
  std::vector<int> solution;
  std::vector<PathValue> worst;  // by own local action
  // by own local action: the group index per vehicle (-1 for itself and beyond the vehicles)
  std::vector<std::array<int, kMaxVehicles>> worst_groups;
};
RobustChoice RobustResponse(const NodeView& view, int vehicle, const std::vector<PathValue>& value,
                            const std::vector<std::vector<std::vector<int>>>& groups,
                            RobustInner inner);
/// RobustResponse written into `out`, whose buffers keep their capacity, over the first
/// `group_count[j]` groups of each other vehicle j (so the caller's group buffers need not
/// shrink).
void RobustResponseInto(const NodeView& view, int vehicle, const std::vector<PathValue>& value,
                        const std::vector<std::vector<std::vector<int>>>& groups,
                        const std::array<size_t, kMaxVehicles>& group_count, RobustInner inner,
                        RobustChoice* out);

/// The whole tree for one robust vehicle, type gamma_R and options, solved bottom-up once.
class RobustSolver {
 public:
  RobustSolver(SolveSession& session, int vehicle, double gamma, const ModelOptions& options);
  const RobustNode& At(int level, int64_t node) const { return nodes_.at(level, node); }
  /// Consistent cells of another vehicle at a node (masks by CellModels()).
  const CellMasks& Beliefs(int level, int64_t node, int other);
  /// The cell models of the type expansion: ac, nac, l1, sspe, mspe.
  static const std::vector<std::string>& CellModels();
  /// Predicted actions (local indices) of vehicle j under cell (model m, type index g).
  std::vector<int> Predict(int level, int64_t node, int j, int m, int g);
  /// Predict at the node of `view`.
  std::vector<int> Predict(const NodeView& view, int j, int m, int g);
  /// Predict written into `out`, which keeps its capacity.
  void PredictInto(const NodeView& view, int j, int m, int g, std::vector<int>* out);

 private:
  void SolveNode(int level, int64_t node);
  // Predict, kept for the levels above the last: the beliefs at every child of a node test
  // the same predictions at that node
  // (`view`, when not null, is the node's view)
  const std::vector<int>& PredictKept(int level, int64_t node, const NodeView* view, int j, int m,
                                      int g);

  SolveSession& session_;
  int vehicle_;
  double gamma_;
  ModelOptions options_;
  ValueRule rule_;
  NodeTable<RobustNode> nodes_;
  ConsistentCellTracker* beliefs_;
  CellTest test_;
  std::unordered_map<uint64_t, std::vector<int>> kept_;  // by (level, node, j, m, g)
  std::vector<int> scratch_;
  // SolveNode's buffers, reused from node to node (SolveNode is never re-entered: what it
  // calls solves other models, not this solver)
  // (each vehicle's first set_count_[j] sets are this node's; the rest keep their capacity)
  std::vector<std::vector<std::vector<int>>> sets_;
  std::array<size_t, kMaxVehicles> set_count_{};
  std::vector<std::vector<std::pair<int, int>>> cells_;
  std::vector<PathValue> values_;
  RobustChoice choice_;
  std::vector<int64_t> level_offset_;             // first flat node index of each level
  std::vector<const SubgamePerfect*> cell_spne_;  // [j * types + g], session-owned, lazily
};

RobustSolver& RobustFor(SolveSession& session, int vehicle, double gamma,
                        const ModelOptions& options);

}  // namespace gdch
