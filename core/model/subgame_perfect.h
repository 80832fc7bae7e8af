// Subgame-perfect equilibria in pure strategies by backward induction, under complete
// information (every vehicle's type known), with combined utilities (SPEC section 3).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/model/path_value.h"
#include "core/model/solve_session.h"

namespace gdch {

/// The equilibrium analysis of one joint node's stage game, whose payoffs are each edge's
/// step value backed up with the selected equilibrium of the subgame it leads to.
struct EquilibriumNode {
  /// The selected joint action (-1 at a node without joint actions).
  int64_t selected = -1;
  /// Each vehicle's value under the selected equilibrium from this node on.
  std::array<PathValue, kMaxVehicles> value{};
  /// Number of pure Nash equilibria of the stage game (0: the selection is the fallback).
  int64_t equilibria = 0;
  /// The equilibria in selection order, at most kListedEquilibria of them.
  std::vector<int64_t> listed;
};

/// At most this many equilibria are kept per node for reports.
inline constexpr int kListedEquilibria = 16;

/// The whole tree solved for one type profile. Selection at every node, documented in
/// docs/models.md: among the stage game's pure Nash equilibria the one with the largest sum
/// of the vehicles' scores; with none, the joint action of least maximal regret (then the
/// largest sum); remaining ties by the geometric key (vehicles by id), never by list position.
class SubgamePerfect {
 public:
  SubgamePerfect(SolveSession& session, const std::vector<double>& types);

  const EquilibriumNode& At(int level, int64_t node) const { return nodes_.at(level, node); }
  /// Vehicle i's value of joint action `action` at a node, continuing with the selected
  /// equilibrium of the subgame it leads to.
  PathValue ActionValue(int level, int64_t node, int64_t action, int vehicle) const;
  const std::vector<double>& types() const { return types_; }

 private:
  const GameTree& tree_;
  std::vector<double> types_;
  std::vector<ValueRule> rules_;
  NodeTable<EquilibriumNode> nodes_;
};

/// The session's SubgamePerfect for a type profile (computed once, then reused).
const SubgamePerfect& SpneFor(SolveSession& session, const std::vector<double>& types);

/// Value of `action` for vehicle i at a node given the children's values (shared by the
/// backward inductions of every model).
PathValue EdgeValue(const GameTree& tree, const ValueRule& rule, const NodeView& view, int64_t action, int vehicle,
                    const PathValue& child);

}  // namespace gdch
