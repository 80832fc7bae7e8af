#include "core/model/node_view.h"

#include <stdexcept>

namespace gdch {

void LocalIndexTable::Fit(const NodeView& view) {
  bool same = vehicles_ == view.vehicles;
  for (int i = 0; same && i < view.vehicles; ++i) same = count_[i] == view.count[i];
  if (same) return;
  for (int i = 0; i < view.vehicles; ++i)
    if (view.count[i] > 65535)
      throw std::length_error("LocalIndexTable: more than 65535 trajectories at a node");
  vehicles_ = view.vehicles;
  for (int i = 0; i < vehicles_; ++i) count_[i] = view.count[i];
  locals_.assign(size_t(view.actions) * vehicles_, 0);
  // an odometer over the actions, vehicle n-1 fastest (the action numbering)
  std::array<int, kMaxVehicles> local{};
  for (int64_t a = 0; a < view.actions; ++a) {
    for (int i = 0; i < vehicles_; ++i)
      locals_[size_t(a) * vehicles_ + i] = static_cast<uint16_t>(local[i]);
    for (int i = vehicles_ - 1; i >= 0; --i) {
      if (++local[i] < count_[i]) break;
      local[i] = 0;
    }
  }
}

void ParentOf(const GameTree& tree, int level, int64_t node, int64_t* parent, int64_t* action) {
  const int n = tree.vehicle_count();
  std::array<int, kMaxVehicles> members{}, parents{}, locals{};
  tree.NodeMembers(level, node, members.data());
  for (int i = 0; i < n; ++i) {
    const VehicleLattice& lat = tree.lattice(i);
    const int t = lat.nodes()[members[i]].parent_trajectory;
    parents[i] = lat.node_of(t);
    locals[i] = t - lat.nodes()[parents[i]].first_trajectory;
  }
  *parent = tree.NodeOf(level - 1, parents.data());
  int64_t a = 0;
  for (int i = 0; i < n; ++i)
    a = a * tree.lattice(i).nodes()[parents[i]].trajectory_count + locals[i];
  *action = a;
}

}  // namespace gdch

namespace gdch {

ChildIndex MakeChildIndex(const GameTree& tree, const NodeView& view) {
  ChildIndex index;
  const int next = view.level + 1;
  int64_t stride = 1;
  for (int i = view.vehicles - 1; i >= 0; --i) {
    const VehicleLattice& lat = tree.lattice(i);
    index.term[i].resize(view.count[i]);
    for (int a = 0; a < view.count[i]; ++a)
      index.term[i][a] = (lat.child_of(view.first[i] + a) - lat.level_node_begin(next)) * stride;
    stride *= lat.level_node_count(next);
  }
  return index;
}

}  // namespace gdch
