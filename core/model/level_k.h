// dLk(A): level-k responses with beliefs over level-0 automata (k = 1) or level-(k-1)
// responders (k > 1), updated along the history, looking ahead through the tree.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "core/base/index_arena.h"
#include "core/model/consistent_cells.h"
#include "core/model/level_k_beliefs.h"
#include "core/model/path_value.h"
#include "core/model/shared_node_table.h"
#include "core/model/solve_session.h"

namespace gdch {

/// A level-k agent's result at one node.
struct LevelKNode {
  /// Its value from the node on (it keeps responding; the others keep their believed models).
  PathValue value;
  /// Its solution (local indices of its trajectories at the node, increasing; kept by the
  /// solver).
  IndexSpan solution;
};

/// The whole tree for one vehicle, type and options, solved bottom-up once.
class LevelKSolver {
 public:
  /// Solves the tree from `beliefs`, which must be filled (LevelKBeliefs::Fill) for every
  /// other vehicle. Reads the session through its const members only, so several solvers may
  /// be built at once on different threads (SolveLevelKAhead).
  LevelKSolver(const SolveSession& session, int vehicle, double gamma, const LevelKOptions& options,
               const LevelKBeliefs& beliefs);
  /// Solvers of one vehicle and options for several types, as the constructor would build
  /// them one by one (bit for bit), the last level's believed pairs read once for all.
  static std::vector<std::unique_ptr<LevelKSolver>> SolveMany(const SolveSession& session,
                                                              int vehicle,
                                                              const std::vector<double>& gammas,
                                                              const LevelKOptions& options,
                                                              const LevelKBeliefs& beliefs);
  const LevelKNode& At(int level, int64_t node) const { return nodes_.at(level, node); }
  /// The believed actions of another vehicle at a node (flags by local index). They depend on
  /// the beliefs alone, not on who holds them, so the session keeps them for every observer.
  BelievedFlags Believed(int level, int64_t node, int other) const {
    return beliefs_->Believed(level, node, other);
  }
  /// Beliefs about another vehicle at a node: cells (ac, nac) for k = 1, (l<k-1>) for k > 1.
  const CellMasks& Beliefs(int level, int64_t node, int other) const {
    return beliefs_->Beliefs(level, node, other);
  }

 private:
  LevelKSolver(const SolveSession& session, int vehicle, double gamma, const LevelKOptions& options,
               const LevelKBeliefs& beliefs, bool solve);
  void SolveNode(int level, int64_t node);
  // the node's solution and value from pairs_ (the believed pairs with their values)
  void Choose(const NodeView& view, const LocalIndexTable& locals, LevelKNode& out);

  const SolveSession& session_;
  int vehicle_;
  LevelKOptions options_;
  ValueRule rule_;
  SharedNodeTable<LevelKNode> nodes_;
  IndexArena solutions_;  // where the nodes' solutions are kept
  const LevelKBeliefs* beliefs_;  // session-owned
  // SolveNode's joint actions with their values, reused from node to node
  struct Pair {
    int64_t action;
    PathValue value;
  };
  std::vector<Pair> pairs_;
  std::vector<int> solution_;
};

/// The session's solver for (vehicle, gamma, options), built on first use (with the beliefs
/// it needs).
LevelKSolver& LevelKFor(SolveSession& session, int vehicle, double gamma,
                        const LevelKOptions& options);

/// One level-k solver to solve ahead.
struct LevelKRequest {
  int vehicle = 0;
  double gamma = 0.0;
  LevelKOptions options;
};
/// Solves ahead, on `threads` threads (0: one per core), the level-k solvers of every
/// request the session does not hold yet, and the lower levels' solvers they believe over,
/// level by level: first each belief family's beliefs about every vehicle (on the threads for
/// level 1), then the solvers. The results are those LevelKFor would build one by one; the
/// session's caches are looked up and filled on the calling thread only. When `stop` returns
/// true the remaining work is skipped (what was solved is kept).
void SolveLevelKAhead(SolveSession& session, const std::vector<LevelKRequest>& requests,
                      int threads = 0, const std::function<bool()>& stop = {});

/// The level-k solvers of every vehicle playing l1 solved ahead.
using LevelKAheadJob = SolversAheadJob<LevelKRequest, &SolveLevelKAhead>;

/// The level-k-1 (k > 1) or level-0 (k = 1: ac, nac, and with switching level-0 beliefs
/// "impatient:patience=W" for each BelievedPatiences(levels)) cell names a level-k agent
/// with `options` believes over, in a tree of `levels` decision levels.
std::vector<std::string> LevelKCellModels(const LevelKOptions& options, int levels);

}  // namespace gdch
