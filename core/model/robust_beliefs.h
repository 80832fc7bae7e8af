// What a robust agent believes about the other vehicles: the (model, type) cells consistent
// with each one's history at every node, and what each cell predicts it plays there. The
// same for every observer of one type gamma_R and options, so the session keeps one per
// family and the robust solvers share it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/base/index_arena.h"
#include "core/model/consistent_cells.h"
#include "core/model/level_k_options.h"
#include "core/model/robust_options.h"
#include "core/model/solve_session.h"

namespace gdch {

class LevelKSolver;
class SubgamePerfect;

/// The beliefs of robust agents of type gamma_R with one belief rule, step-safety reference
/// and type expansion, over the cells (ac, nac, l1, sspe, mspe, and with switching cells
/// impatient at each believed patience) x type grid of every other vehicle. A cell's
/// prediction: the automaton's actions (an impatient driver's mode from its own waits), the
/// level-1 solution, or the vehicle's satisficing set in the equilibrium of the profile where
/// it has the cell's type and every other vehicle gamma_R.
class RobustBeliefs {
 public:
  RobustBeliefs(SolveSession& session, double gamma, const RobustOptions& options);
  /// The cell models: ac, nac, l1, sspe, mspe, then with switching cells
  /// "impatient:patience=W" for each BelievedPatiences(levels).
  const std::vector<std::string>& cell_models() const { return cell_models_; }
  /// The cell models of `options` in a tree of `levels` decision levels.
  static std::vector<std::string> CellModelsOf(const RobustOptions& options, int levels);

  /// Makes ready what the predictions about j read, solving what the session lacks: j's step
  /// safety at every node, j's level-1 solvers at every grid type, and the equilibria of the
  /// profiles with j at a grid type and the others at gamma_R. Once; on the session's thread.
  void Prepare(int j);
  /// After Prepare(j): the beliefs about j at every node, top down, keeping the predictions of
  /// j's consistent cells at every node above the last level. Once. Writes only j's tables and
  /// reads the session through const members, so different vehicles and families may be
  /// filled at once on different threads.
  void Fill(int j);
  bool prepared(int j) const { return prepared_[j] != 0; }
  bool filled(int j) const { return filled_[j] != 0; }

  /// Consistent cells about j at a node (after Fill(j)), masks by CellModels().
  const CellMasks& Beliefs(int level, int64_t node, int j) const {
    return tracker_.Computed(level, node, j);
  }
  /// Asks the cache ahead of Beliefs(level, node, j): first the record's index, then (some
  /// nodes later) the record (ConsistentCellTracker::PrefetchIndex, PrefetchRecord).
  void PrefetchBeliefIndex(int level, int64_t node, int j) const {
    tracker_.PrefetchIndex(level, node, j);
  }
  void PrefetchBeliefRecord(int level, int64_t node, int j) const {
    tracker_.PrefetchRecord(level, node, j);
  }
  /// Predicted actions (local indices, increasing) of j under cell (model m, type index g) at
  /// the node of `view`, written into `out` (after Prepare(j)). A read only.
  void PredictInto(const NodeView& view, int j, int m, int g, std::vector<int>* out) const;
  /// At the last level, what PredictInto(view, j, m, g) reads besides the node, j and the
  /// cell: the step-safety reference (ac, nac), the level-1 solver (l1), or the selected joint
  /// action of the cell's equilibrium at the node (sspe, mspe: at the last level a satisficing
  /// set depends on that selection and j's type alone). Families whose keys are equal for a
  /// cell at a node predict the same there (RobustSolver::SolveMany shares the prediction).
  int64_t LeafPredictionInput(const NodeView& view, int j, int m, int g) const;
  /// The prediction of j's l1 cell at type index g (cell model 2): its level-1 solver's
  /// solution at the node (after Prepare(j); valid as long as the session).
  IndexSpan Level1Prediction(int level, int64_t node, int j, int g) const;
  /// Whether cell model m's prediction at a last-level node is computed from the node's edges
  /// alone (ac, nac: the step safety; sspe, mspe: the edges and the equilibrium's selection),
  /// so it is the same, for the same LeafPredictionInput, at every node like it
  /// (GameTree::LikeNode); l1's is its solver's solution there, which its beliefs on the way to
  /// the node decide.
  /// An impatient cell's prediction depends on its own waits on the way to the node too.
  static bool PredictsFromNodeAlone(int m) { return m != kLevel1Cell && m < 5; }
  /// The index of the l1 cell model among cell_models().
  static constexpr int kLevel1Cell = 2;
  /// The prediction kept by Fill(j) at a node above the last level, for a cell consistent
  /// with j's history there (valid as long as the beliefs). Throws std::logic_error for one
  /// not kept.
  IndexSpan Kept(int level, int64_t node, int j, int m, int g) const;

 private:
  // the prediction at a node above the last level, computed and kept on first use
  IndexSpan Keep(int level, int64_t node, int j, int m, int g);
  uint64_t KeptKey(int level, int64_t node, int m, int g) const;
  // the predictions about one vehicle kept above the last level: a span per KeptKey (every
  // cell of every node there, flagged once kept) into one arena (an allocation per cell and
  // node would be the most memory of a deep tree's robust solve)
  struct KeptPredictions {
    std::vector<IndexSpan> span;  // [KeptKey]
    std::vector<uint8_t> kept;    // [KeptKey]
    IndexArena arena;
    std::vector<int> scratch;     // a prediction before it is stored
  };

  SolveSession& session_;
  double gamma_;
  LevelKOptions options_;  // its l1 cells' options: its belief rule and step safety
  std::vector<std::string> cell_models_;
  std::vector<int> patiences_;  // of the impatient cells m = 5, 6, ...
  ConsistentCellTracker tracker_;
  std::vector<int64_t> level_offset_;  // first flat node index of each level
  std::vector<std::unique_ptr<KeptPredictions>> kept_;                 // [j], sized by Fill(j)
  std::vector<std::vector<const LevelKSolver*>> level1_;              // [j][g], session-owned
  std::vector<std::vector<const SubgamePerfect*>> equilibria_;        // [j][g], session-owned
  std::vector<char> prepared_, filled_;                               // [j]
};

/// The session's beliefs of robust agents of type gamma with `options`.
RobustBeliefs& RobustBeliefsFor(SolveSession& session, double gamma, const RobustOptions& options);

/// The level-1 options of robust's l1 cells (its belief rule and step safety).
LevelKOptions RobustLevel1Options(const RobustOptions& robust_options);

/// The profile of the equilibrium cells about j at type index g: j at the grid's g-th type,
/// every other vehicle at gamma.
std::vector<double> RobustCellProfile(int vehicles, double gamma, int j, double type);

}  // namespace gdch
