// The game tree of N vehicles with its raw (type-independent) utilities.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/base/const_span.h"
#include "core/base/huge_page_allocator.h"
#include "core/scenario/scenario.h"
#include "core/scenario/world.h"
#include "core/tree/tree_budget.h"
#include "core/tree/vehicle_lattice.h"
#include "core/utility/safety_curve.h"

namespace gdch {

/// A game given by its raw utilities instead of geometry: for hand-built examples and for
/// property tests on random games. Every node of vehicle i offers one trajectory per entry of
/// maneuvers[i]. Trajectories are lattice-wide indices, as in GameTree.
struct SyntheticGame {
  std::vector<std::vector<Maneuver>> maneuvers;
  /// Vehicle ids (the tie-break key); default 1, 2, ...
  std::vector<int> ids;
  int levels = 1;
  /// Settings the models read: type grid, aggregation, discount, value mode (dt_p_s and
  /// dt_h_s are set from `levels`).
  GameSettings game;
  /// u_s of the pair (i < j) playing (ti, tj) at a level, and over the continuation.
  std::function<double(int level, int i, int j, int ti, int tj)> pair_safety;
  std::function<double(int i, int j, int ti, int tj)> continuation_safety;
  /// Step progress of trajectory t of vehicle i, and its continuation's (last level).
  std::function<double(int i, int t)> progress;
  std::function<double(int i, int t)> continuation_progress;
};

/// The game tree. Decision levels k = 0..levels()-1 at t = k dt_p. A joint node of level k
/// is one lattice node per vehicle; its joint actions are the product of the vehicles'
/// trajectory sets there (vehicle 0 most significant). Raw utilities are computed once:
/// pairwise footprint gaps per level (tables over the vehicles' level-k trajectories), and from
/// them each edge's safety u_s per vehicle (against the nearest other vehicle); progress per
/// trajectory; for the last level, the continuation's safety and progress. Solving for any
/// type combination reads these arrays and never recomputes geometry. The pair tables are
/// kept over each vehicle's distinct sample sequences (trajectories many histories reach are
/// the same bit for bit), each trajectory naming its sequence.
///
/// Joint nodes of level k are numbered in mixed radix over the vehicles' level-k lattice
/// nodes; edges of level k are numbered consecutively, node by node.
class GameTree {
 public:
  /// Builds the tree for a checked scenario (CheckScenario). Throws ResourceError when the
  /// estimate (EstimateTreeSize) exceeds game.memory_budget_mib, and InputError at
  /// /vehicles/K when a vehicle has no feasible trajectory at the root. The pair tables are
  /// filled on `threads` threads (0: one per core); callers that already run trees in
  /// parallel (sweeps, match rates) pass 1 so the cores are not oversubscribed.
  /// `like`: kNone makes every node its own kind (LikeNode), so every model computes at every
  /// node, as a check that sharing the work of like nodes changes nothing.
  /// `progress`, when given, is called with the fraction built so far, in [0, 1], as the
  /// pair tables and edges fill (by count of cells and edges done; from the building threads,
  /// one call at a time, so it must not touch the tree). An exception it throws abandons the
  /// build: the constructor rethrows it once the building threads have stopped.
  enum class LikeNodes { kFind, kNone };
  explicit GameTree(const Scenario& scenario, int threads = 0, LikeNodes like = LikeNodes::kFind,
                    const std::function<void(double)>& progress = {});
  /// A tree with the given utilities and no geometry (gaps are reported as 0 where u_s is -1
  /// and 10 m elsewhere).
  explicit GameTree(const SyntheticGame& game);

  const Scenario& scenario() const { return scenario_; }
  const World& world() const { return world_; }
  int vehicle_count() const { return static_cast<int>(lattices_.size()); }
  int levels() const { return levels_; }
  const VehicleLattice& lattice(int vehicle_index) const { return lattices_[vehicle_index]; }
  const SafetyCurve& safety_curve() const { return safety_; }

  /// Number of joint nodes and joint actions (edges) at a level.
  int64_t node_count(int level) const { return node_count_[level]; }
  int64_t edge_count(int level) const { return edge_count_[level]; }
  /// First edge of a joint node and its number of joint actions.
  int64_t edge_begin(int level, int64_t node) const { return edge_begin_[level][node]; }
  int64_t action_count(int level, int64_t node) const {
    return edge_begin_[level][node + 1] - edge_begin_[level][node];
  }
  /// The vehicles' lattice nodes of a joint node (lattice-wide indices).
  void NodeMembers(int level, int64_t node, int* lattice_nodes) const {
    const size_t n = lattices_.size();
    const int* members = &node_members_[level][size_t(node) * n];
    for (size_t i = 0; i < n; ++i) lattice_nodes[i] = members[i];
  }
  /// The vehicles' trajectories (lattice-wide indices) of joint action `action` at a node.
  void ActionMembers(int level, int64_t node, int64_t action, int* trajectories) const;
  /// The joint node of level+1 reached by a joint action (level < levels() - 1).
  int64_t Child(int level, int64_t node, int64_t action) const;
  /// Joint node of level k holding these lattice nodes.
  int64_t NodeOf(int level, const int* lattice_nodes) const;

  /// The first lattice node of vehicle i at the same level whose trajectories are this one's
  /// in every number: the state they start from, every trajectory's samples, continuation,
  /// progress and the keys that rank them (many histories reach the same state, and a
  /// vehicle's trajectories depend on its state alone). Itself when it is the first of its
  /// kind, and always in a synthetic game.
  int LikeLatticeNode(int vehicle, int lattice_node) const {
    return like_lattice_node_[vehicle][lattice_node];
  }
  /// The joint node of `level` whose members are the LikeLatticeNode of `node`'s: at most
  /// `node`, itself when every member is the first of its kind. Its joint actions, in the same
  /// order, have the same trajectories' numbers, so the same step and continuation safety and
  /// progress for every vehicle, bit for bit: what a model computes at a node from these alone
  /// (and from beliefs, where they are the same too) it computes alike at both.
  int64_t LikeNode(int level, int64_t node) const { return like_node_[level][size_t(node)]; }
  /// The number of a node's kind among the kinds of its level (LikeNode), counted in the
  /// order of their first nodes: a table kept once per kind is indexed by it.
  int64_t KindIndex(int level, int64_t node) const { return kind_index_[level][size_t(node)]; }
  /// The number of kinds of joint nodes at `level` (KindIndex is below it).
  int64_t kind_count(int level) const { return kind_count_[level]; }
  /// The joint nodes of `level` grouped by kind: each kind's first node, followed at once by
  /// the nodes like it, in increasing order within each kind and the kinds in the order of
  /// their first nodes (node_count(level) of them). Kept with the tree: a solver that visits
  /// a level kind by kind reads it instead of sorting the level again.
  ConstSpan<uint32_t> nodes_by_kind(int level) const { return nodes_by_kind_[level]; }

  /// The row of a node's first joint action in the level's edge safeties: action a of the
  /// node is row utility_row + a. Like nodes (LikeNode) share their rows, so the tables hold
  /// each kind's edges once.
  int64_t utility_row(int level, int64_t node) const { return utility_row_[level][size_t(node)]; }
  /// Step safety of vehicle i in a row of a level, in [-1, 1].
  float row_safety(int level, int64_t row, int vehicle) const {
    return safety_edges_[level][RowSlot(row, vehicle)];
  }
  /// Safety of vehicle i over the continuation in a row of the last level, in [-1, 1].
  float row_continuation_safety(int64_t row, int vehicle) const {
    return continuation_safety_[RowSlot(row, vehicle)];
  }
  /// Where a row's step safeties and, at the last level, its continuation safeties are
  /// stored: for prefetching ahead of scattered reads.
  const float* row_safeties(int level, int64_t row) const {
    return &safety_edges_[level][RowSlot(row, 0)];
  }
  const float* row_continuation_safeties(int64_t row) const {
    return &continuation_safety_[RowSlot(row, 0)];
  }
  /// Floats per row of the edge safeties: one per vehicle, but one for both of two vehicles,
  /// whose safeties are the same number (each is its pair's u_s, the only other vehicle).
  int row_width() const { return row_width_; }
  /// The row of an edge (tree-wide index of a level): finds its node, in time logarithmic
  /// in the level's nodes. For tools and checks that walk edges; the solvers read rows.
  int64_t EdgeRow(int level, int64_t edge) const;
  /// Step safety of vehicle i on an edge of a level (by tree-wide index), in [-1, 1].
  float safety(int level, int64_t edge, int vehicle) const {
    return row_safety(level, EdgeRow(level, edge), vehicle);
  }
  /// Safety of vehicle i over the continuation of a last-level edge, in [-1, 1].
  float continuation_safety(int64_t edge, int vehicle) const {
    return row_continuation_safety(EdgeRow(levels_ - 1, edge), vehicle);
  }
  /// Step progress of a trajectory of vehicle i, and (last level) its continuation's, in [0, 1].
  float progress(int vehicle, int trajectory) const { return progress_[vehicle][trajectory]; }
  float continuation_progress(int vehicle, int trajectory) const {
    return continuation_progress_[vehicle][trajectory -
                                           lattices_[vehicle].level_trajectory_begin(levels_ - 1)];
  }
  /// Smallest footprint gap between vehicles i and j over an edge's step [m] (i != j).
  float PairGap(int level, int i, int j, int trajectory_i, int trajectory_j) const;
  /// Smallest footprint gap over the continuation of a last-level pair [m].
  float PairContinuationGap(int i, int j, int trajectory_i, int trajectory_j) const;
  /// Step safety u_s of the pair (i, j) playing trajectories ti, tj at a level, in [-1, 1].
  float PairSafety(int level, int i, int j, int trajectory_i, int trajectory_j) const;
  /// Smallest footprint gap over all pairs of an edge [m] (infinity for one vehicle).
  float EdgeMinGap(int level, int64_t node, int64_t action) const;

  /// The size estimate the builder checked against the budget, and measured build figures.
  const TreeSizeEstimate& estimate() const { return estimate_; }
  double build_seconds() const { return build_seconds_; }
  /// Bytes held by the tree's arrays.
  size_t memory_bytes() const;

 private:
  // the large arrays, written once and read by every solve (huge pages where available)
  using FloatArray = std::vector<float, HugePageAllocator<float>>;
  // a table over two vehicles' distinct sample sequences of a level (many histories reach
  // the same trajectory: each distinct sequence is one row or column), rows by the lower
  // vehicle index, stored in pair_store_ from `begin`: the footprint gaps [m] (NaN beyond the
  // saturation distance: PairGap computes them), then u_s of each pair
  struct PairTable {
    int rows = 0, cols = 0;
    size_t begin = 0;
    size_t cells() const { return size_t(rows) * cols; }
  };
  const PairTable& Table(int level, int i, int j) const;
  // the cell of trajectories ti of i and tj of j (lattice-wide) in the level's step table,
  // or in the continuation table, and that table
  size_t StepCell(int level, int i, int j, int ti, int tj, const PairTable** table) const;
  size_t ContinuationCell(int i, int j, int ti, int tj, const PairTable** table) const;
  float* Gaps(const PairTable& t) { return pair_store_.data() + t.begin; }
  float* Values(const PairTable& t) { return pair_store_.data() + t.begin + t.cells(); }
  const float* Gaps(const PairTable& t) const { return pair_store_.data() + t.begin; }
  const float* Values(const PairTable& t) const { return pair_store_.data() + t.begin + t.cells(); }
  // the construction's steps, in order: each vehicle's lattice (InputError for a vehicle
  // without a feasible trajectory at the root), the exact size against the budget
  // (ResourceError), the numbering, the progress of every trajectory
  void BuildLattices();
  void CheckSizeAgainstBudget();
  // the exact edge rows against the budget (ResourceError), once the like nodes are known
  void CheckRowsAgainstBudget();
  void Index();
  void ComputeProgress();
  // LikeLatticeNode and LikeNode: from the trajectories (or each node itself, `identity`);
  // then each node's utility row (a kind's rows follow the kinds before it)
  void IndexLikeNodes(bool identity);
  void IndexUtilityRows();
  void IndexNodesByKind();
  // sizes every pair table over the distinct sequences and allocates their common store
  void LayOutPairTables();
  // every trajectory its own sequence (a synthetic game's utilities are arbitrary per
  // trajectory)
  void IndexSequencesIdentity();
  void BuildPairTables();
  void BuildEdges();
  // the edges of nodes [node_begin, node_end) of level k (BuildEdges runs blocks in parallel)
  // (the number of rows written)
  int64_t BuildEdgeBlock(int k, int64_t node_begin, int64_t node_end);
  // with two vehicles, a node's rows from its trajectories (`first`, `count` by vehicle) and
  // their distinct sequences' rows in the pair tables
  void WritePairRows(int k, int64_t row_begin, const std::array<int, kMaxVehicles>& first,
                     const std::array<int, kMaxVehicles>& count,
                     const std::array<const int*, kMaxVehicles>& step_row,
                     const std::array<const int*, kMaxVehicles>& continuation_row);

  Scenario scenario_;
  World world_;
  GameSettings game_;
  SafetyCurve safety_;
  int levels_ = 0;
  int threads_ = 0;
  // the build's progress observer (set during construction only)
  const std::function<void(double)>* build_progress_ = nullptr;
  std::vector<VehicleLattice> lattices_;
  std::vector<int64_t> node_count_, edge_count_;
  std::vector<std::vector<int64_t>> edge_begin_;           // per level, node_count + 1 entries
  std::vector<std::vector<int>> node_members_;             // per level, [node * n + i]
  std::vector<std::vector<int>> like_lattice_node_;        // [vehicle][lattice node]
  std::vector<std::vector<int64_t>> like_node_;            // [level][node]
  std::vector<std::vector<uint32_t>> kind_index_;          // [level][node]
  std::vector<int64_t> kind_count_;                        // [level]
  std::vector<std::vector<uint32_t>> nodes_by_kind_;       // [level][position]
  std::vector<std::vector<int64_t>> utility_row_;          // [level][node]
  std::vector<int64_t> row_count_;                         // [level] rows of the edge tables
  std::vector<std::vector<PairTable>> pair_tables_;        // [level][pair]
  std::vector<PairTable> continuation_tables_;             // [pair], last level
  // the distinct sequence of each trajectory: steps [vehicle][level][trajectory - the
  // level's first], continuations [vehicle][last-level trajectory - the level's first]; the
  // number of distinct sequences, [vehicle][level] and [vehicle]
  std::vector<std::vector<std::vector<int>>> step_sequence_;
  std::vector<std::vector<int>> continuation_sequence_;
  std::vector<std::vector<int>> step_sequence_count_;
  std::vector<int> continuation_sequence_count_;
  FloatArray pair_store_;                                  // every pair table, one block
  std::vector<FloatArray> safety_edges_;                   // [level][RowSlot(row, i)]
  FloatArray continuation_safety_;                         // [RowSlot(row, i)], last level
  // a vehicle's safety in a row: row * row_width_ + i, or the row's one float with two
  // vehicles (vehicle_in_row_ masks i to 0 then)
  int row_width_ = 1;
  int vehicle_in_row_ = 0;
  size_t RowSlot(int64_t row, int vehicle) const {
    return size_t(row) * size_t(row_width_) + size_t(vehicle & vehicle_in_row_);
  }
  std::vector<std::vector<float>> progress_;               // [vehicle][trajectory]
  std::vector<std::vector<float>> continuation_progress_;  // [vehicle][last-level trajectory]
  TreeSizeEstimate estimate_;
  double build_seconds_ = 0.0;
};

}  // namespace gdch
