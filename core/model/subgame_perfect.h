// Subgame-perfect equilibria in pure strategies by backward induction, under complete
// information (every vehicle's type known), with combined utilities (docs/paper-notes.md, "Equilibria").
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <tuple>
#include <vector>

#include "core/model/edge_value.h"
#include "core/model/path_value.h"
#include "core/model/solve_session.h"

namespace gdch {

/// Which of a vehicle's SPNE actions the `spne` model returns.
enum class SpneSet { kSelected, kAll };

/// spne's options; the field is the option of the same name (docs/models.md).
struct SpneOptions {
  SpneSet spne_set = SpneSet::kSelected;

  /// The fields as a comparable value (cache keys).
  auto Tuple() const { return std::make_tuple(static_cast<int>(spne_set)); }
};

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

/// A vehicle's best responses at the last level for one own type (subgame_perfect.cpp).
struct LeafBestResponses;

/// At most this many equilibria are kept per node for reports.
inline constexpr int kListedEquilibria = 16;

/// The whole tree solved for one type profile. Selection at every node, documented in
/// docs/models.md: among the stage game's pure Nash equilibria the one with the largest sum
/// of the vehicles' scores; with none, the joint action of least maximal regret (then the
/// largest sum); remaining ties by the geometric key (vehicles by id), never by list position.
///
/// At the last level a vehicle's payoffs depend on its own type alone, so which joint actions
/// are its best responses is computed once per (vehicle, type) and kept in the session
/// (LeafBestResponses); a profile's last-level equilibria are then the intersection of its
/// vehicles' sets, and payoffs are evaluated only for those (or, at a node without a pure
/// equilibrium, for the regret fallback).
class SubgamePerfect {
 public:
  SubgamePerfect(SolveSession& session, const std::vector<double>& types);
  /// The last level's values while a profile is solved: a buffer reused from profile to
  /// profile (fresh memory per profile costs more in page faults than the solve). The
  /// session holds one; SolveEquilibria one per thread.
  struct LeafBuffer;
  /// What the levels above the last read of the tree, the same in every profile: built once
  /// for the profiles solved together (subgame_perfect.cpp).
  struct KindPlan;

  /// The node's analysis (a copy, with its listed equilibria).
  EquilibriumNode At(int level, int64_t node) const;
  /// The selected joint action at a node (-1 without joint actions).
  int64_t Selected(int level, int64_t node) const { return selected_[level][Slot(level, node)]; }
  /// Vehicle i's value under the selected equilibrium from a node on. Stored above the last
  /// level; at the last level recomputed from the selected action (a leaf's value is its
  /// edge's), which keeps a profile's memory to a few bytes per leaf node.
  PathValue Value(int level, int64_t node, int vehicle) const {
    if (level + 1 < tree_.levels())
      return values_[level][size_t(node) * tree_.vehicle_count() + vehicle];
    if (leaf_values_)
      return (
          *leaf_values_)[size_t(tree_.KindIndex(level, node)) * tree_.vehicle_count() + vehicle];
    return LeafValue(node, vehicle);
  }
  /// Value at the node of `view` (saves the view's construction at the last level).
  PathValue Value(const NodeView& view, int vehicle) const;
  /// Vehicle i's value of joint action `action` at a node, continuing with the selected
  /// equilibrium of the subgame it leads to.
  PathValue ActionValue(int level, int64_t node, int64_t action, int vehicle) const;
  /// ActionValue at the node of `view`.
  PathValue ActionValue(const NodeView& view, int64_t action, int vehicle) const;
  /// ActionValue(view, action, vehicle).safety, bit for bit; at the last level and the one
  /// above it without the rest (safety does not depend on the type: the child's is read from
  /// its selected edge, without building the child's view).
  double ActionSafety(const NodeView& view, int64_t action, int vehicle) const;
  const std::vector<double>& types() const { return types_; }
  const GameTree& tree() const { return tree_; }

 private:
  // reusable buffers of one node's analysis
  struct NodeScratch {
    LocalIndexTable locals;
    std::vector<int64_t> equilibria;
    std::vector<double> score, best, sums;
    std::vector<int> ranks;
    std::vector<size_t> order;
    std::vector<int64_t> sorted;
    size_t equilibria_count = 0;
  };
  // the node's stage game: its equilibria (all of them, in selection order when `order_all`)
  // in scratch.equilibria, their number, and the selected joint action
  int64_t Analyse(const NodeView& view, NodeScratch& scratch, bool order_all) const;
  // the selection among scratch.equilibria (increasing on entry; with `order_all`, in
  // selection order on return, the selected one first), or the fallback when there is none;
  // scratch.score is the full table or the equilibria's rows
  int64_t Select(const NodeView& view, NodeScratch& scratch, bool full_scores,
                 bool order_all) const;

  PathValue LeafValue(int64_t node, int vehicle) const;
  // the child node of joint action `action` at a node above the last level
  int64_t ChildOf(const NodeView& view, int64_t action) const;
  // the tables and buffers sized for the tree, nothing solved (the constructors, and the
  // profiles solved together)
  void Allocate();
  // the analysis of a last-level node: its selected action and number of equilibria stored
  void SolveLeafNode(const NodeView& view, NodeScratch& scratch);
  // where a node's selection is kept: by node, and at the last level by kind (like nodes have
  // the same tables and scores in every profile, so the same selection; GameTree::KindIndex)
  size_t Slot(int level, int64_t node) const {
    return size_t(level + 1 == tree_.levels() ? tree_.KindIndex(level, node) : node);
  }
  // backward induction over the whole tree (both constructors): every last-level node, then
  // the rest
  void Solve(LeafBuffer& buffer, const KindPlan& plan);
  // with the last level's selections stored: its values, then the levels above
  void SolveAbove(LeafBuffer& buffer, const KindPlan& plan);
  // the level above the last's joint-action payoffs from the last level's values by kind
  // (SolveAbove's: the children's kinds read from `plan`) into `score`
  void ScoresAboveLeaves(const NodeView& view, const LocalIndexTable& locals,
                         std::vector<double>& score) const;
  // the last level of several profiles node by node, a profile copying the selection of an
  // earlier one wherever its vehicles' best-response tables hold the same bits and scores;
  // false when `stop` cut it short (subgame_perfect.cpp, "profiles solved together")
  static bool SolveLeavesTogether(const std::vector<SubgamePerfect*>& profiles, int threads,
                                  const std::function<bool()>& stop);
  friend void SolveEquilibria(SolveSession&, const std::vector<std::vector<double>>&, int,
                              const std::function<bool()>&);
  // a profile with its tables allocated and nothing solved (SolveLeavesTogether)
  struct Unsolved {};
  SubgamePerfect(SolveSession& session, const std::vector<double>& types,
                 std::vector<const LeafBestResponses*> responses, Unsolved);

  SolveSession& session_;
  const GameTree& tree_;
  std::vector<double> types_;
  std::vector<ValueRule> rules_;
  std::vector<const LeafBestResponses*> responses_;  // by vehicle, for its type (session-owned)
  // (32 bits: a node's joint actions are fewer than 2^31, GameTree::Index)
  std::vector<std::vector<int32_t>> selected_;       // [level][Slot]
  std::vector<std::vector<int32_t>> equilibria_;     // [level][Slot] number of pure equilibria
  std::vector<std::vector<PathValue>> values_;       // [level][node * N + i], levels above the last
  // while the constructor runs: the last level's values by kind, in the LeafBuffer, and the
  // plan they were computed with
  const std::vector<PathValue>* leaf_values_ = nullptr;
  const KindPlan* plan_ = nullptr;
};

/// The session's SubgamePerfect for a type profile (computed once, then reused).
const SubgamePerfect& SpneFor(SolveSession& session, const std::vector<double>& types);

/// Solves ahead, on `threads` threads (0: one per core), the equilibria of every profile in
/// `profiles` that the session does not hold yet: first the last level's best-response tables
/// they need (one task per vehicle for all its types), then the last level of all the profiles
/// together, node by node (a thread taking the next range of nodes; at a node where a
/// profile's vehicles' tables hold what an earlier profile's hold, and the node has an
/// equilibrium, the earlier profile's selection is copied), then the levels above, a thread
/// taking the next profile as it finishes. The results are the same bit for bit as SpneFor
/// solving each profile alone; SpneFor then finds them. The session's caches are looked up and
/// filled on the calling thread only, and the threads write nothing they share. When `stop`
/// returns true the remaining work is skipped; the profiles already solved are kept (none
/// while the last level is still in hand).
void SolveEquilibria(SolveSession& session, const std::vector<std::vector<double>>& profiles,
                     int threads = 0, const std::function<bool()>& stop = {});

/// The equilibria of every combination solved ahead (SolveEquilibria), for the models that
/// read them (spne, sspe, mspe).
class EquilibriaAhead : public AheadJob {
 public:
  void Run(SolveSession& session, const std::vector<std::vector<double>>& combinations,
           int threads, const std::function<bool()>& stop) override {
    SolveEquilibria(session, combinations, threads, stop);
  }
};

inline PathValue SubgamePerfect::Value(const NodeView& view, int vehicle) const {
  if (view.level + 1 < tree_.levels()) return Value(view.level, view.node, vehicle);
  const int64_t selected = Selected(view.level, view.node);
  if (selected < 0) return rules_[vehicle].DeadEnd();
  return EdgeValueOf(tree_, rules_[vehicle], view, selected, vehicle,
                     view.Trajectory(vehicle, selected), PathValue{});
}

}  // namespace gdch
