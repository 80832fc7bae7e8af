// What a level-k agent believes about the other vehicles: the consistent cells and the
// actions they are believed to play at every node. The same for every observer and own type,
// so the session keeps one per belief family and the level-k solvers share it.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "core/base/const_span.h"
#include "core/model/automaton.h"
#include "core/model/consistent_cells.h"
#include "core/model/level_k_options.h"
#include "core/model/solution.h"
#include "core/model/solve_session.h"

namespace gdch {

/// Flags by local index of a vehicle's actions at a node, nonzero where believed: a view of
/// its family's tables (LevelKBeliefs), valid as long as they are.
using BelievedFlags = ConstSpan<char>;

/// The beliefs of one family (level, belief rule, step-safety reference, and the response for
/// k > 1): about vehicle j at a node, the cells (ac, nac) for k = 1 or (l<k-1>) for k > 1
/// consistent with j's history, and the flags of j's actions some consistent cell plays.
class LevelKBeliefs {
 public:
  /// The family of a level-k agent with `options` (only the fields the beliefs depend on are read).
  LevelKBeliefs(SolveSession& session, const LevelKOptions& options);

  /// Computes the beliefs about j at every node, top down; once (later calls return at once).
  /// For level 1 it fills j's step safety first (SolveSession::FillStepSafety) and then writes
  /// only this family's tables of j: once that step safety is filled, different vehicles and
  /// families may be filled at once on different threads. Above level 1 it solves (or finds)
  /// the level-(k-1) solvers of j in the session, so it must run on the session's thread.
  void Fill(int j);
  /// True once Fill(j) has finished.
  bool filled(int j) const { return filled_[j] != 0; }

  /// Consistent cells about j at a node (after Fill(j)).
  const CellMasks& Beliefs(int level, int64_t node, int j) const {
    return tracker_.Computed(level, node, j);
  }
  /// Flags by local index of j's actions believed at a node (after Fill(j); empty at a node
  /// without joint actions, and before Fill(j)).
  BelievedFlags Believed(int level, int64_t node, int j) const {
    const FlagTable& t = believed_[j];
    if (t.begin.empty()) return {};
    const uint32_t from = t.begin[level][size_t(node)], to = t.begin[level][size_t(node) + 1];
    return {t.pool[level].data() + from, size_t(to - from)};
  }
  /// The number of cell models the masks are over: ac, nac (and the switching level-0
  /// cells, LevelKCellModels) for k = 1; l<k-1> for k > 1.
  int cell_models() const;

 private:
  bool Consistent(int level, int64_t node, int j, int m, int g, int observed);
  Automaton CellAutomaton(const NodeView& view, int j, int m) const;
  // (`scratch`: a buffer reused from node to node)
  void ComputeBelieved(int level, int64_t node, int j, std::vector<int>* scratch);

  SolveSession& session_;
  LevelKOptions options_;  // the family's fields; the rest default
  ConsistentCellTracker tracker_;
  // one vehicle's flags: a pool per level, each node's slice (its count of the vehicle's
  // trajectories, none without joint actions) from begin[level][node] to begin[level][node + 1]
  // (a small vector per node cost an allocation and 24 bytes each)
  struct FlagTable {
    std::vector<std::vector<uint32_t>> begin;
    std::vector<std::vector<char>> pool;
  };
  std::vector<FlagTable> believed_;                     // [vehicle]
  std::vector<char> filled_;                            // [vehicle]
  std::vector<int> patiences_;  // of the impatient cells m = 2, 3, ... (k = 1, switching)
};

/// The session's belief family of a level-k agent with `options`.
LevelKBeliefs& LevelKBeliefsFor(SolveSession& session, const LevelKOptions& options);

/// Fills the step safety of every (reference, vehicle) in `which` on `threads` threads (0: one
/// per core), one task each (SolveSession::FillStepSafety). True when all were filled (false
/// when `stop` cut it short).
bool FillStepSafetyAhead(SolveSession& session,
                         const std::vector<std::pair<StepSafetyReference, int>>& which, int threads,
                         const std::function<bool()>& stop);

/// The fields of `options` a level-k agent's beliefs depend on (the rest at their defaults).
LevelKOptions LevelKBeliefFamily(const LevelKOptions& options);

/// One level of what a level-k agent's belief rests on.
struct BeliefLevel {
  /// The reasoning level of the agent holding this belief (k down to 1).
  int level_k = 1;
  /// The vehicle index of that agent.
  int holder = 0;
  /// Its consistent cells about the other vehicle of the pair (models l<level_k - 1>, or ac
  /// and nac at level 1).
  VehicleBelief belief;
};

/// A level-k observer's belief about `about` at a node, level by level down to level 1 (k
/// entries): first the observer's own (which level-(k-1) types of `about` are consistent with
/// the history), then what a level-(k-1) `about` believes about the observer, then what a
/// level-(k-2) observer believes about `about`, alternating. Each is its family's beliefs,
/// the same for every type of the holder (LevelKBeliefs), filled when missing: call it on the
/// session's thread.
std::vector<BeliefLevel> LevelKBeliefChain(SolveSession& session, const LevelKOptions& options, int observer,
                                           int about, int level, int64_t node);

}  // namespace gdch
