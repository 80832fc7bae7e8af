#include "core/model/solve_session.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include "core/traj/trajectory_generator.h"
#include "core/tree/sample_gap.h"

namespace gdch {

SolveSession::SolveSession(const GameTree& tree)
    : SolveSession(tree, std::make_unique<const ModelRegistry>(BuiltinModels())) {}

SolveSession::SolveSession(const GameTree& tree, std::unique_ptr<const ModelRegistry> own)
    : SolveSession(tree, *own) {
  own_registry_ = std::move(own);
}

SolveSession::SolveSession(const GameTree& tree, const ModelRegistry& registry) : tree_(tree), registry_(registry) {
  const int n = tree_.vehicle_count();
  // geometric ranks within each lattice node: maneuver, target speed, where the transient ends
  ranks_.resize(n);
  for (int i = 0; i < n; ++i) {
    const VehicleLattice& lat = tree_.lattice(i);
    ranks_[i].assign(lat.trajectories().size(), 0);
    for (const LatticeNode& node : lat.nodes()) {
      std::vector<int> order(node.trajectory_count);
      std::iota(order.begin(), order.end(), node.first_trajectory);
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const Trajectory& ta = lat.trajectories()[a];
        const Trajectory& tb = lat.trajectories()[b];
        return std::make_tuple(static_cast<int>(ta.maneuver), ta.target_speed_mps, ta.s_transient_end_m, ta.aggressive) <
               std::make_tuple(static_cast<int>(tb.maneuver), tb.target_speed_mps, tb.s_transient_end_m, tb.aggressive);
      });
      for (int r = 0; r < node.trajectory_count; ++r) ranks_[i][order[r]] = r;
    }
  }
  id_order_.resize(n);
  std::iota(id_order_.begin(), id_order_.end(), 0);
  std::sort(id_order_.begin(), id_order_.end(),
            [&](int a, int b) { return tree_.scenario().vehicles[a].id < tree_.scenario().vehicles[b].id; });
}

Solution SolveSession::Solve(const std::string& model, const ModelQuery& query, int level, int64_t node) {
  const BehaviourModel* m = registry_.Find(model);
  if (!m) throw std::invalid_argument("unknown behaviour model \"" + model + "\"");
  return m->Solve(*this, query, level, node);
}

bool SolveSession::KeyLess(const NodeView& view, int64_t a, int64_t b) const {
  for (int i : id_order_) {
    const int ra = ranks_[i][view.Trajectory(i, a)], rb = ranks_[i][view.Trajectory(i, b)];
    if (ra != rb) return ra < rb;
  }
  return false;
}

// the rows of one vehicle and reference: a pool per level with each kind's slice of the
// vehicle's trajectories there (like nodes have the same trajectories' numbers, so the same
// row), and whether it is computed yet
struct SolveSession::StepSafetyRows {
  std::vector<std::vector<size_t>> begin;      // [level][kind]; back(): the pool's size
  std::vector<std::vector<float>> pool;        // [level]
  std::vector<std::vector<uint8_t>> computed;  // [level][kind]
  StepSafetyRows(const GameTree& tree, int vehicle) {
    for (int level = 0; level < tree.levels(); ++level) {
      std::vector<size_t> b(size_t(tree.kind_count(level)) + 1, 0);
      size_t next = 0;
      for (int64_t node = 0; node < tree.node_count(level); ++node) {
        if (tree.LikeNode(level, node) != node) continue;
        b[size_t(tree.KindIndex(level, node))] = next;
        next += size_t(MakeNodeView(tree, level, node).count[vehicle]);
      }
      b.back() = next;
      begin.push_back(std::move(b));
      pool.emplace_back(next, 0.0f);
      computed.emplace_back(size_t(tree.kind_count(level)), uint8_t{0});
    }
  }
  FloatSpan Row(int level, size_t kind) const {
    const size_t b = begin[size_t(level)][kind];
    return FloatSpan(pool[size_t(level)].data() + b, begin[size_t(level)][kind + 1] - b);
  }
};

SolveSession::~SolveSession() = default;

FloatSpan SolveSession::StepSafety(StepSafetyReference reference, int level, int64_t node, int vehicle) {
  auto& rows = step_safety_[static_cast<int>(reference)][vehicle];
  const size_t kind = size_t(tree_.KindIndex(level, node));
  // filled: every kind's row is there (an empty one where the vehicle has no trajectory)
  if (step_safety_filled_[static_cast<int>(reference)][vehicle]) return rows->Row(level, kind);
  if (!rows) {
    RequireWritable("step safety");
    rows = std::make_unique<StepSafetyRows>(tree_, vehicle);
  }
  if (!rows->computed[size_t(level)][kind]) {
    RequireWritable("step safety");
    // computed at the kind's first node: a node like it has its trajectories and states in
    // every number, so its row
    const NodeView view = MakeNodeView(tree_, level, tree_.LikeNode(level, node));
    ComputeStepSafety(reference, view, vehicle,
                      &rows->pool[size_t(level)][rows->begin[size_t(level)][kind]]);
    rows->computed[size_t(level)][kind] = 1;
  }
  return rows->Row(level, kind);
}

void SolveSession::FillStepSafety(StepSafetyReference reference, int vehicle) {
  bool& filled = step_safety_filled_[static_cast<int>(reference)][vehicle];
  if (filled) return;
  RequireWritable("step safety");
  for (int level = 0; level < tree_.levels(); ++level)
    for (int64_t node = 0; node < tree_.node_count(level); ++node)
      if (tree_.LikeNode(level, node) == node) StepSafety(reference, level, node, vehicle);
  filled = true;
}

FloatSpan SolveSession::FilledStepSafety(StepSafetyReference reference, int level, int64_t node,
                                         int vehicle) const {
  if (!step_safety_filled_[static_cast<int>(reference)][vehicle])
    throw std::logic_error("step safety read before FillStepSafety");
  return step_safety_[static_cast<int>(reference)][vehicle]->Row(level, size_t(tree_.KindIndex(level, node)));
}

void SolveSession::ComputeStepSafety(StepSafetyReference reference, const NodeView& view, int j,
                                     float* out) const {
  const int n = tree_.vehicle_count();
  const int level = view.level;
  const GameSettings& game = tree_.scenario().game;

  // the others' constant-velocity motion over the step, when that is the reference
  std::vector<std::vector<TrajectorySample>> cv(n);
  if (reference == StepSafetyReference::kConstantVelocity) {
    const int steps = static_cast<int>(std::lround(game.dt_p_s / game.sample_dt_s));
    for (int k = 0; k < n; ++k) {
      if (k == j) continue;
      const LatticeNode& ln = tree_.lattice(k).nodes()[view.member[k]];
      const Path& path = tree_.world().path(tree_.lattice(k).path_index());
      cv[k] = SampleTrajectory(path, SpeedProfile(ln.state.v_mps, 0.0, {}), ln.state.s_m, 0.0, game.sample_dt_s, steps);
    }
  }
  const bool centre = tree_.safety_curve().distance_kind() == SafetyDistance::kCentreDistance;
  for (int a = 0; a < view.count[j]; ++a) {
    const int ta = view.first[j] + a;
    double s = 1.0;
    for (int k = 0; k < n; ++k) {
      if (k == j) continue;
      double against;
      if (reference == StepSafetyReference::kConstantVelocity) {
        const SampleGap g = MinGapOverSamples(tree_.lattice(j).trajectories()[ta].step, tree_.scenario().vehicles[j], cv[k],
                                              tree_.scenario().vehicles[k]);
        against = tree_.safety_curve()(centre ? g.centre : g.gap);
      } else {
        if (view.count[k] == 0) continue;
        const bool best = reference == StepSafetyReference::kBestCase;
        against = best ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
        for (int b = 0; b < view.count[k]; ++b) {
          const double v = tree_.PairSafety(level, j, k, ta, view.first[k] + b);
          against = best ? std::max(against, v) : std::min(against, v);
        }
      }
      s = std::min(s, against);
    }
    out[a] = static_cast<float>(s);
  }
}

}  // namespace gdch
