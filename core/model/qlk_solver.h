// Internal to the qlk model (qlk_*.cpp): QLk's level-1 distributions, the quantal response to
// the level-0 agents' mixtures looking ahead, solved profile by profile or in batches of
// profiles that share the vehicle's own type.
#pragma once

#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "core/model/edge_value.h"
#include "core/model/qlk_level0.h"

namespace gdch::qlk {

// One vehicle's QLk distributions above the last level for one type profile and precision
// (a last-level node's distribution needs no children, so it is recomputed when asked).
struct QlkResult {
  NodeSlices probability;  // over own local trajectories, per node; the last level left empty
  explicit QlkResult(std::shared_ptr<const SliceOffsets> offsets)
      : probability(std::move(offsets), true) {}
};

// reusable buffers of one node's computation
struct QlkNodeScratch {
  LocalIndexTable locals;
  std::vector<int64_t> action;  // [q] the joint action of nested index q (own, then others)
  int action_vehicle = -1;      // the vehicle and counts `action` was built for
  std::array<int, kMaxVehicles> action_count{};
  std::vector<PathValue> value;  // [e] the edge values the expectation averages
  std::vector<int64_t> child_slot;  // [e] above the last level: where the edge's child is kept
  // [r] partial sums of layer r: [prefix * entries + s], prefix over (own, b_0 .. b_{r-1})
  std::vector<std::vector<PathValue>> layer;
  std::vector<const double*> p;  // [s] the distributions of a layer's entries at the node
  // [r][s] the first entry of layer r whose partial sums equal entry s's at this node (its
  // distribution the same bits and its continuation the same): those sums are copied
  std::vector<std::vector<int>> same_as;
  std::vector<int> first_profile;  // [s] the first profile of layer 0's entry s, or -1
  // the expected safety, progress and score of each own action, profile-minor
  std::vector<double> eu_safety, eu_progress, eu_score, scores;
};

// the values of the level being solved and of the one below it, for every profile of a batch
// (session-owned and reused: fresh memory per batch costs more in page faults than the solve)
struct QlkLevelScratch {
  explicit QlkLevelScratch(const GameTree&) {}
  std::vector<PathValue> here, below;  // [k * nodes + node]
  std::vector<double> probability;     // [k * count + a], last-level distributions
  QlkNodeScratch node;
  // SolveQlkBatches' last level: each batch's values by kind of node
  // [b][k * kinds + GameTree::KindIndex], the edges' parts and the previous own type's leaf
  // values
  std::vector<std::vector<PathValue>> leaf;
  std::vector<LeafEdgeParts> parts;
  std::vector<PathValue> previous;
};

// One own type's batch of vehicle i: profiles that share i's own type (so the last level's
// edge values and the partial sums over the others are computed once for all of them) and
// differ in the others' types, given by their level-0 distributions (level0[k][j], vehicle
// j's in profile k).
struct QlkBatchInput {
  const std::vector<std::vector<double>>* profiles;
  const std::vector<std::vector<const QuantalMaxmax*>>* level0;
};

// Solves vehicle i's QLk for several batches (own types) at once, each profile as it would be
// solved alone. The last level node by node for every batch: the edges' type-free parts read
// once, and a batch whose leaf values at a node are the previous batch's bit for bit, with the
// same level-0 distributions, copies that batch's values there (the same operands); then the
// levels above, batch by batch. From vehicle i's slice offsets, with `scratch` for the levels'
// values: touches no session, so calls run at once on different scratches (SolveQlkAhead).
std::vector<std::vector<std::unique_ptr<QlkResult>>> SolveQlkBatches(
    const GameTree& tree, int i, double lambda, const std::vector<QlkBatchInput>& inputs,
    const std::shared_ptr<const SliceOffsets>& offsets, QlkLevelScratch& scratch);

// Solved profiles by (vehicle, lambda, types). The first profile of a (vehicle, own type,
// lambda) is solved alone; a second one means a multi-profile workload (a sweep, a match, all
// type combinations), and then every combination of the others' grid types is solved in one
// batch, when the others' types are all on the grid.
struct QlkCache {
  explicit QlkCache(const GameTree&) {}
  std::map<std::tuple<int, double, std::vector<double>>, std::unique_ptr<QlkResult>> results;
  std::map<std::tuple<int, double, double>, int> solved_alone;  // (vehicle, own type, lambda)
};

/// The session's QLk distributions of vehicle i for a profile, solved on first use (alone, or
/// with every combination of the others' grid types once the workload asks for a second).
const QlkResult& QlkFor(SolveSession& session, int i, double lambda,
                        const std::vector<double>& types);

// A last-level node's distribution for one profile, as SolveQlk computed it.
std::vector<double> LastLevelQlk(SolveSession& session, int i, double lambda,
                                 const std::vector<double>& types, const NodeView& view);

}  // namespace gdch::qlk
