// One vehicle's own trajectory lattice: its states and trajectories at every decision level.
#pragma once

#include <vector>

#include "core/scenario/world.h"
#include "core/traj/trajectory_generator.h"

namespace gdch {

/// A node of a vehicle's own lattice: its state at decision level `level`.
struct LatticeNode {
  int level = 0;
  VehicleState state;
  /// The trajectory (lattice-wide index) that led here; -1 at the root.
  int parent_trajectory = -1;
  /// This node's trajectories are [first_trajectory, first_trajectory + trajectory_count).
  int first_trajectory = 0;
  int trajectory_count = 0;
};

/// A vehicle's own lattice. Because a vehicle's trajectory set depends only on its own path
/// and state, and its state only on its own past trajectories, the joint game tree is the
/// product of the vehicles' lattices (GameTree). Nodes and trajectories are stored level by
/// level, so the trajectories of level k are a contiguous range.
class VehicleLattice {
 public:
  /// Builds levels 0..levels-1 from the vehicle's initial state. Throws ResourceError if
  /// the lattice would hold more than `max_trajectories` trajectories.
  VehicleLattice(const World& world, const VehicleDef& vehicle, const GameSettings& game, int levels,
                 long max_trajectories);
  /// A synthetic lattice (SyntheticGame): every node has one trajectory per entry of
  /// `maneuvers`, without geometry; trajectory k of a node has target speed k, so the
  /// geometric tie-break order is the order of `maneuvers` within each maneuver.
  VehicleLattice(const std::vector<Maneuver>& maneuvers, int levels);

  int levels() const { return static_cast<int>(level_node_begin_.size()) - 1; }
  const std::vector<LatticeNode>& nodes() const { return nodes_; }
  const std::vector<Trajectory>& trajectories() const { return trajectories_; }
  /// Node and trajectory ranges of a level.
  int level_node_begin(int level) const { return level_node_begin_[level]; }
  int level_node_count(int level) const { return level_node_begin_[level + 1] - level_node_begin_[level]; }
  int level_trajectory_begin(int level) const { return level_traj_begin_[level]; }
  int level_trajectory_count(int level) const { return level_traj_begin_[level + 1] - level_traj_begin_[level]; }
  /// Lattice node reached by a trajectory (-1 for trajectories of the last level).
  int child_of(int trajectory) const { return traj_child_[trajectory]; }
  /// Node a trajectory leaves from.
  int node_of(int trajectory) const { return traj_node_[trajectory]; }
  /// The maneuvers of a node's trajectories, in order (one entry per trajectory).
  const std::vector<Maneuver>& node_maneuvers(int node) const { return node_maneuvers_[node]; }
  /// Samples of the continuation: the trajectory extended for dt_h after its step (last level).
  /// Copies of a trajectory (a state reached again) share their original's.
  const std::vector<TrajectorySample>& continuation(int trajectory) const;
  /// Bytes held: nodes, trajectories with their samples and profiles, the distinct
  /// continuations.
  size_t memory_bytes() const;
  /// Generation diagnostics summed over all nodes.
  const GenerationReport& report() const { return report_; }
  int path_index() const { return path_index_; }

 private:
  std::vector<LatticeNode> nodes_;
  std::vector<Trajectory> trajectories_;
  std::vector<int> traj_child_, traj_node_;
  std::vector<std::vector<Maneuver>> node_maneuvers_;  // by node
  std::vector<int> level_node_begin_, level_traj_begin_;
  std::vector<std::vector<TrajectorySample>> continuation_;  // the distinct continuations
  std::vector<int> continuation_of_;  // [trajectory - last level begin] -> continuation_
  GenerationReport report_;
  int path_index_ = -1;
  // fills node_maneuvers_ once the nodes and trajectories are in place
  void IndexManeuvers();
  // the levels from the root: each node's trajectories from set_of(node), then its children
  template <typename SetOf>
  void Expand(const VehicleState& root, int levels, SetOf set_of);
};

}  // namespace gdch
