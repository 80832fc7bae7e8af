// A joint node's joint actions seen through its vehicles' trajectory sets.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/tree/game_tree.h"

namespace gdch {

/// The joint actions of one joint node. Action a decodes as local index (a / stride[i]) %
/// count[i] for vehicle i; the lattice-wide trajectory is first[i] + local.
struct NodeView {
  int level = 0;
  int64_t node = 0;
  int vehicles = 0;
  std::array<int, kMaxVehicles> member{};  // lattice node of each vehicle
  std::array<int, kMaxVehicles> first{};   // its first trajectory (lattice-wide)
  std::array<int, kMaxVehicles> count{};   // its number of trajectories
  std::array<int64_t, kMaxVehicles> stride{};
  int64_t edge_begin = 0;
  int64_t utility_row = 0;  // the row of action 0 in the edge safeties (GameTree::utility_row)
  int64_t actions = 0;

  int Local(int vehicle, int64_t action) const {
    return static_cast<int>((action / stride[vehicle]) % count[vehicle]);
  }
  int Trajectory(int vehicle, int64_t action) const {
    return first[vehicle] + Local(vehicle, action);
  }
  /// The action with vehicle `vehicle`'s local index replaced by `local`.
  int64_t WithLocal(int64_t action, int vehicle, int local) const {
    return action + (local - Local(vehicle, action)) * stride[vehicle];
  }
  /// The action with vehicle `vehicle`'s local index set to 0: adding `local * stride[vehicle]`
  /// gives WithLocal(action, vehicle, local), with the divisions once for every `local`.
  int64_t OthersPart(int64_t action, int vehicle) const {
    return action - Local(vehicle, action) * stride[vehicle];
  }
};

/// Every joint action's local indices for views of the same trajectory counts, so hot loops
/// read them instead of dividing. Fit() rebuilds the table only when the counts change, which
/// along a level is rare (counts differ only where a vehicle has infeasible trajectories).
class LocalIndexTable {
 public:
  /// Makes the table describe `view`'s actions.
  void Fit(const NodeView& view);
  /// Local index of vehicle i in joint action a (as NodeView::Local).
  int Local(int64_t action, int vehicle) const {
    return locals_[size_t(action) * vehicles_ + vehicle];
  }

 private:
  int vehicles_ = -1;
  std::array<int, kMaxVehicles> count_{};
  std::vector<uint16_t> locals_;  // [action * vehicles + i]
};

/// The view of joint node `node` of `level` (inline: the solvers make one at every visit).
inline NodeView MakeNodeView(const GameTree& tree, int level, int64_t node) {
  NodeView v;
  v.level = level;
  v.node = node;
  v.vehicles = tree.vehicle_count();
  tree.NodeMembers(level, node, v.member.data());
  int64_t stride = 1;
  for (int i = v.vehicles - 1; i >= 0; --i) {
    const LatticeNode& ln = tree.lattice(i).nodes()[v.member[i]];
    v.first[i] = ln.first_trajectory;
    v.count[i] = ln.trajectory_count;
    v.stride[i] = stride;
    stride *= ln.trajectory_count;
  }
  v.edge_begin = tree.edge_begin(level, node);
  v.utility_row = tree.utility_row(level, node);
  v.actions = tree.action_count(level, node);
  return v;
}


/// The joint node of the level above that leads to `node` (level > 0), and the joint action
/// taken there.
void ParentOf(const GameTree& tree, int level, int64_t node, int64_t* parent, int64_t* action);

}  // namespace gdch

namespace gdch {

/// Child node numbering of a node's joint actions: child(a) = sum_i term[i][local_i(a)].
struct ChildIndex {
  std::array<std::vector<int64_t>, kMaxVehicles> term;
  int64_t Child(const NodeView& view, int64_t action) const {
    int64_t c = 0;
    for (int i = 0; i < view.vehicles; ++i) c += term[i][view.Local(i, action)];
    return c;
  }
};

/// The child numbering of `view`'s joint actions (view.level < levels - 1).
ChildIndex MakeChildIndex(const GameTree& tree, const NodeView& view);

}  // namespace gdch
