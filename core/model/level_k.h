// dLk(A): level-k responses with beliefs over level-0 automata (k = 1) or level-(k-1)
// responders (k > 1), updated along the history, looking ahead through the tree.
#pragma once

#include <vector>

#include "core/model/consistent_cells.h"
#include "core/model/path_value.h"
#include "core/model/solve_session.h"

namespace gdch {

/// A level-k agent's result at one node.
struct LevelKNode {
  /// Its value from the node on (it keeps responding; the others keep their believed models).
  PathValue value;
  /// Its solution (local indices of its trajectories at the node, increasing).
  std::vector<int> solution;
};

/// The whole tree for one vehicle, type and options, solved bottom-up once.
class LevelKSolver {
 public:
  LevelKSolver(SolveSession& session, int vehicle, double gamma, const ModelOptions& options);
  const LevelKNode& At(int level, int64_t node) const { return nodes_.at(level, node); }
  /// The believed actions of another vehicle at a node (flags by local index). They depend on
  /// the beliefs alone, not on who holds them, so the session keeps them for every observer.
  const std::vector<char>& Believed(int level, int64_t node, int other);
  /// Beliefs about another vehicle at a node: cells (ac, nac) for k = 1, (l<k-1>) for k > 1.
  const CellMasks& Beliefs(int level, int64_t node, int other);

 private:
  void SolveNode(int level, int64_t node);

  SolveSession& session_;
  int vehicle_;
  ModelOptions options_;
  ValueRule rule_;
  NodeTable<LevelKNode> nodes_;
  ConsistentCellTracker* beliefs_;
  std::vector<NodeTable<std::vector<char>>>* believed_;  // [vehicle], session-owned
  CellTest test_;
  // SolveNode's joint actions with their values, reused from node to node
  struct Pair {
    int64_t action;
    PathValue value;
  };
  std::vector<Pair> pairs_;
  std::vector<int> solution_;
};

/// Believed actions per vehicle and node, shared by the level-k solvers of one belief family.
struct BelievedActions {
  explicit BelievedActions(const GameTree& tree)
      : by_vehicle(size_t(tree.vehicle_count()), NodeTable<std::vector<char>>(tree)) {}
  std::vector<NodeTable<std::vector<char>>> by_vehicle;
};

/// The session's solver for (vehicle, gamma, options), built on first use.
LevelKSolver& LevelKFor(SolveSession& session, int vehicle, double gamma,
                        const ModelOptions& options);

/// The level-k-1 (k > 1) or automaton (k = 1) cell names a level-k agent believes over.
std::vector<std::string> LevelKCellModels(int level_k);

}  // namespace gdch
