// The robust layer: beliefs over other vehicles' (model, type) cells, and the robust
// response of the paper's equation (4), looking ahead through the tree.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/base/index_arena.h"
#include "core/model/consistent_cells.h"
#include "core/model/edge_value.h"
#include "core/model/path_value.h"
#include "core/model/robust_beliefs.h"
#include "core/model/shared_node_table.h"
#include "core/model/solve_session.h"

namespace gdch {

/// A cell of another vehicle as (model index, type index), (-1, -1) when unset; in a byte
/// each (at most ModelMasks::kCapacity models, and a scenario has at most 32 types), since every
/// robust solver keeps one per vehicle at every node.
using CellIndex = std::pair<int8_t, int8_t>;

/// Every vehicle's cell unset: (-1, -1).
inline std::array<CellIndex, kMaxVehicles> NoCells() {
  std::array<CellIndex, kMaxVehicles> cells{};
  for (auto& c : cells) c = {int8_t{-1}, int8_t{-1}};
  return cells;
}

/// A robust agent's result at one node.
struct RobustNode {
  PathValue value;
  /// Local indices of its response, increasing (kept by the solver).
  IndexSpan solution;
  /// For the first action of the solution, the cell of each other vehicle (by vehicle index;
  /// (-1, -1) for the vehicle itself and beyond the vehicles) whose predictions set its worst
  /// case. (Fixed size: one allocation fewer per node.)
  std::array<CellIndex, kMaxVehicles> worst_cell = NoCells();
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
  /// Solves the tree from `beliefs` (of gamma_R and the options' family), which must be
  /// filled (RobustBeliefs::Fill) for every other vehicle. Reads the session and the beliefs
  /// through their const members only, so several solvers may be built at once on different
  /// threads (SolveRobustAhead).
  RobustSolver(const SolveSession& session, int vehicle, double gamma, const RobustOptions& options,
               const RobustBeliefs& beliefs);
  /// Solvers of one vehicle and options for several types (beliefs[k] of gammas[k] and the
  /// options' family, each filled for every other vehicle), as the constructor would build
  /// them one by one (bit for bit), the last level's edges read once for all.
  static std::vector<std::unique_ptr<RobustSolver>> SolveMany(
      const SolveSession& session, int vehicle, const std::vector<double>& gammas,
      const RobustOptions& options, const std::vector<const RobustBeliefs*>& beliefs);
  const RobustNode& At(int level, int64_t node) const { return nodes_.at(level, node); }
  /// Consistent cells of another vehicle at a node (masks by cell_models()).
  const CellMasks& Beliefs(int level, int64_t node, int other) const {
    return beliefs_->Beliefs(level, node, other);
  }
  /// The cell models of the type expansion (RobustBeliefs::cell_models).
  const std::vector<std::string>& cell_models() const { return beliefs_->cell_models(); }
  /// Predicted actions (local indices) of another vehicle j under cell (model m, type index g).
  std::vector<int> Predict(int level, int64_t node, int j, int m, int g) const;

 private:
  RobustSolver(const SolveSession& session, int vehicle, double gamma, const RobustOptions& options,
               const RobustBeliefs& beliefs, bool solve);
  void SolveNode(int level, int64_t node);
  // the predictions at last-level nodes like each other (GameTree::LikeNode), shared by
  // SolveMany's solvers there: by (j, m, g), each with the input it was computed from
  // (RobustBeliefs::LeafPredictionInput) and, for a cell whose prediction depends on more than
  // the node's edges (RobustBeliefs::PredictsFromNodeAlone), the node
  struct LeafPredictions {
    struct Entry {
      int64_t input = 0;
      int64_t node = -1;
      std::vector<int> set;
    };
    std::vector<std::vector<Entry>> by_cell;  // [(j * models + m) * types + g]
    std::vector<size_t> used;                 // entries of each cell at this node
    std::vector<size_t> touched;              // cells with entries at this node
    void Clear() {
      for (size_t c : touched) used[c] = 0;
      touched.clear();
    }
  };
  // the distinct predicted sets of the other vehicles' consistent cells at the node (sets_,
  // set_count_, cells_); at the last level through `shared` when given
  void CollectSets(const NodeView& view, LeafPredictions* shared = nullptr);
  // equation (4) from the sets and values_, into the node's result
  void Respond(const NodeView& view, RobustNode& out);
  // whether Respond would read the same (values_' scores, the sets and their cells, bit for
  // bit) as in `other`, a solver of SolveMany's at the same node
  bool SameInputs(const RobustSolver& other) const;
  // whether the sets and their cells are these (another solver's, or the kind's kept below)
  bool SameSets(const std::array<size_t, kMaxVehicles>& set_count,
                const std::vector<std::vector<std::pair<int, int>>>& cells,
                const std::vector<std::vector<std::vector<int>>>& sets) const;
  // SolveMany's last level visits like nodes (GameTree::LikeNode) one after another, their
  // values computed once: the sets and cells of the kind's first node are kept, and a node of
  // the kind with the same ones responds as it did
  void KeepSetsOfKind(const NodeView& view);
  // whether a node of the kind kept (KeepSetsOfKind) would collect the kind's sets and cells,
  // known without collecting them: the same consistent cells about every other vehicle and,
  // of the cells whose predictions differ between like nodes, the same predictions (l1's; a
  // consistent impatient cell, whose prediction reads the node's history, answers false)
  bool SameBeliefsAsKind(const NodeView& view) const;

  const SolveSession& session_;
  int vehicle_;
  RobustOptions options_;
  ValueRule rule_;
  SharedNodeTable<RobustNode> nodes_;
  IndexArena solutions_;  // where the nodes' solutions are kept
  const RobustBeliefs* beliefs_;  // session-owned
  // SolveNode's buffers, reused from node to node
  // (each vehicle's first set_count_[j] sets are this node's; the rest keep their capacity)
  std::vector<int> scratch_;
  std::vector<std::vector<std::vector<int>>> sets_;
  std::array<size_t, kMaxVehicles> set_count_{};
  std::vector<std::vector<std::pair<int, int>>> cells_;
  std::vector<PathValue> values_;
  RobustChoice choice_;
  // (KeepSetsOfKind's copy: each vehicle's first kind_set_count_[j] sets are the kind's)
  std::array<size_t, kMaxVehicles> kind_set_count_{};
  std::vector<std::vector<std::pair<int, int>>> kind_cells_;
  std::vector<std::vector<std::vector<int>>> kind_sets_;
  std::vector<ModelMasks> kind_masks_;           // [j] the kind's consistent cells
  std::vector<std::vector<IndexSpan>> kind_l1_;  // [j][g] its l1 cells' predictions
};

/// The session's solver for (vehicle, gamma, options), built on first use (with the beliefs
/// and the other models it reads).
RobustSolver& RobustFor(SolveSession& session, int vehicle, double gamma,
                        const RobustOptions& options);

/// One robust solver to solve ahead.
struct RobustRequest {
  int vehicle = 0;
  double gamma = 0.0;
  RobustOptions options;
};
/// Solves ahead, on `threads` threads (0: one per core), the robust solvers of every request
/// the session does not hold yet, with what they read: the level-1 solvers and equilibria of
/// their cells (SolveLevelKAhead, SolveEquilibria), the beliefs about every other vehicle (one
/// task per family and vehicle), then the solvers. The results are those RobustFor would
/// build one by one; the session's caches are looked up and filled on the calling thread
/// only. When `stop` returns true the remaining work is skipped (what was solved is kept).
void SolveRobustAhead(SolveSession& session, const std::vector<RobustRequest>& requests,
                      int threads = 0, const std::function<bool()>& stop = {});

/// The robust solvers of every vehicle playing robust solved ahead.
using RobustAheadJob = SolversAheadJob<RobustRequest, &SolveRobustAhead>;

}  // namespace gdch
