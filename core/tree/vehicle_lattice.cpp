#include "core/tree/vehicle_lattice.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>

#include "core/base/input_error.h"

namespace gdch {

// the levels from `root` on: at each node of a level its trajectories (set_of(node)), then
// one child node per trajectory at the state where its step ends
template <typename SetOf>
void VehicleLattice::Expand(const VehicleState& root, int levels, SetOf set_of) {
  nodes_.push_back(LatticeNode{0, root, -1, 0, 0});
  level_node_begin_ = {0};
  level_traj_begin_ = {0};
  for (int level = 0; level < levels; ++level) {
    const int node_end = static_cast<int>(nodes_.size());
    for (int n = level_node_begin_[level]; n < node_end; ++n) {
      std::vector<Trajectory> set = set_of(n);
      nodes_[n].first_trajectory = static_cast<int>(trajectories_.size());
      nodes_[n].trajectory_count = static_cast<int>(set.size());
      for (Trajectory& t : set) {
        trajectories_.push_back(std::move(t));
        traj_node_.push_back(n);
        traj_child_.push_back(-1);
      }
    }
    level_traj_begin_.push_back(static_cast<int>(trajectories_.size()));
    level_node_begin_.push_back(node_end);
    if (level + 1 == levels) break;
    for (int t = level_traj_begin_[level]; t < level_traj_begin_[level + 1]; ++t) {
      const TrajectorySample& e = trajectories_[t].end();
      traj_child_[t] = static_cast<int>(nodes_.size());
      nodes_.push_back(LatticeNode{level + 1, VehicleState{e.s_m, e.v_mps, e.a_mps2}, t, 0, 0});
    }
  }
}

VehicleLattice::VehicleLattice(const World& world, const VehicleDef& v, const GameSettings& game, int levels,
                               long max_trajectories) {
  path_index_ = world.PathIndex(v.path);
  const Path& path = world.path(path_index_);
  // a state reached again (a vehicle that waits, paths that merge) gives the same trajectories
  // (from node to node the request differs only in the state and the stop point ahead of it):
  // generated at its first node and copied at the others, each counting that generation's
  // candidates again (so the report is the same); generated_as names each trajectory's
  // generated original
  struct Generated {
    int first_trajectory = 0;
    int count = 0;
    GenerationReport report;
  };
  std::map<std::array<uint64_t, 3>, Generated> by_state;  // by the state's bits
  std::vector<int> generated_as;                          // [trajectory]
  Expand(VehicleState{v.s0_m, v.speed_mps, v.accel_mps2}, levels, [&](int n) {
    std::array<uint64_t, 3> key{};
    const double bits[3] = {nodes_[n].state.s_m, nodes_[n].state.v_mps, nodes_[n].state.a_mps2};
    std::memcpy(key.data(), bits, sizeof(bits));
    std::vector<Trajectory> set;
    const auto seen = by_state.find(key);
    if (seen != by_state.end()) {
      const Generated& g = seen->second;
      set.assign(trajectories_.begin() + g.first_trajectory,
                 trajectories_.begin() + g.first_trajectory + g.count);
      for (int k = 0; k < g.count; ++k) {
        const int original = generated_as[g.first_trajectory + k];
        generated_as.push_back(original);
      }
      report_ += g.report;
    } else {
      GenerationReport report;
      set = GenerateTrajectories(TrajectoryRequestFor(world, v, game, nodes_[n].state), &report);
      report_ += report;
      by_state.emplace(key, Generated{static_cast<int>(trajectories_.size()), static_cast<int>(set.size()), report});
      for (size_t k = 0; k < set.size(); ++k) generated_as.push_back(static_cast<int>(trajectories_.size() + k));
    }
    if (static_cast<long>(trajectories_.size() + set.size()) > max_trajectories)
      throw ResourceError("vehicle " + std::to_string(v.id) + "'s lattice exceeds " + std::to_string(max_trajectories) +
                          " trajectories; reduce game.trajectories or the number of levels (dt_h_s / dt_p_s)");
    return set;
  });
  // continuation of the last level: the same profile for another dt_h (once per generated
  // trajectory: its copies name the same samples)
  const int last = levels - 1;
  const int count = static_cast<int>(std::lround(game.dt_h_s / game.sample_dt_s));
  std::map<int, int> continued;  // generated trajectory -> its continuation
  for (int t = level_traj_begin_[last]; t < level_traj_begin_[last + 1]; ++t) {
    const auto first = continued.emplace(generated_as[t], static_cast<int>(continuation_.size()));
    continuation_of_.push_back(first.first->second);
    if (!first.second) continue;
    const Trajectory& tr = trajectories_[t];
    continuation_.push_back(
        SampleTrajectory(path, tr.profile, tr.s_start_m, game.dt_p_s, game.sample_dt_s, count));
  }
  IndexManeuvers();
}

void VehicleLattice::IndexManeuvers() {
  node_maneuvers_.resize(nodes_.size());
  for (size_t n = 0; n < nodes_.size(); ++n)
    for (int t = 0; t < nodes_[n].trajectory_count; ++t)
      node_maneuvers_[n].push_back(trajectories_[nodes_[n].first_trajectory + t].maneuver);
}

const std::vector<TrajectorySample>& VehicleLattice::continuation(int trajectory) const {
  return continuation_[size_t(continuation_of_[size_t(trajectory - level_traj_begin_[levels() - 1])])];
}

size_t VehicleLattice::memory_bytes() const {
  size_t bytes = nodes_.size() * sizeof(LatticeNode);
  for (const Trajectory& t : trajectories_)
    bytes += sizeof(Trajectory) + t.step.size() * sizeof(TrajectorySample) +
             t.profile.segments().size() * 64;
  for (const auto& c : continuation_) bytes += sizeof(c) + c.size() * sizeof(TrajectorySample);
  bytes += continuation_of_.size() * sizeof(int);
  return bytes;
}

}  // namespace gdch

namespace gdch {

VehicleLattice::VehicleLattice(const std::vector<Maneuver>& maneuvers, int levels) {
  Expand(VehicleState{}, levels, [&](int) {
    std::vector<Trajectory> set;
    for (size_t k = 0; k < maneuvers.size(); ++k) {
      Trajectory t;
      t.maneuver = maneuvers[k];
      t.target_speed_mps = static_cast<double>(k);
      t.step = {TrajectorySample{}};
      set.push_back(t);
    }
    return set;
  });
  continuation_.assign(1, {TrajectorySample{}});
  continuation_of_.assign(size_t(level_traj_begin_[levels] - level_traj_begin_[levels - 1]), 0);
  IndexManeuvers();
}

}  // namespace gdch
