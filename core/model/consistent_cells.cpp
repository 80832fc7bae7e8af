#include "core/model/consistent_cells.h"

namespace gdch {

ConsistentCellTracker::ConsistentCellTracker(const GameTree& tree)
    : tree_(&tree), by_vehicle_(size_t(tree.vehicle_count()), VehicleTable(tree)) {}

const CellMasks& ConsistentCellTracker::At(int level, int64_t node, int vehicle, int models,
                                           const CellTest& test) {
  VehicleTable& table = by_vehicle_[vehicle];
  uint32_t& record = table.record.at(level, node);
  if (record != kNone) return table.records[record];
  const int types = static_cast<int>(tree_->scenario().game.type_grid.size());
  const uint64_t all = AllTypes(types);
  auto add = [&](const CellMasks& masks) -> const CellMasks& {
    record = static_cast<uint32_t>(table.records.size());
    table.records.push_back(masks);
    return table.records.back();
  };
  if (level == 0) {
    CellMasks root;
    root.masks.assign(size_t(models), all);
    return add(root);
  }
  int64_t parent = 0, action = 0;
  ParentOf(*tree_, level, node, &parent, &action);
  // (a copy: the masks are read while the test may fill other nodes' beliefs)
  const CellMasks parent_masks = At(level - 1, parent, vehicle, models, test);
  const NodeView view = MakeNodeView(*tree_, level - 1, parent);
  const int observed = view.Local(vehicle, action);
  // the beliefs depend on the parent and the vehicle's own action there alone: siblings
  // reached with the same action of the vehicle share them, and the one where every other
  // vehicle played its first action holds them
  const int64_t representative = view.WithLocal(0, vehicle, observed);
  if (representative != action) {
    const int64_t holder = tree_->Child(level - 1, parent, representative);
    const CellMasks& shared = At(level, holder, vehicle, models, test);
    record = table.record.at(level, holder);
    return shared;
  }
  return add(After(parent_masks, level - 1, parent, vehicle, models, observed, test));
}

CellMasks ConsistentCellTracker::After(const CellMasks& parent_masks, int level, int64_t parent,
                                       int vehicle, int models, int observed,
                                       const CellTest& test) const {
  const int types = static_cast<int>(tree_->scenario().game.type_grid.size());
  CellMasks out;
  out.masks.assign(size_t(models), 0);
  bool any = false;
  for (int m = 0; m < models; ++m) {
    for (int g = 0; g < types; ++g) {
      if (!(parent_masks.masks[m] >> g & 1)) continue;
      if (test(level, parent, vehicle, m, g, observed)) out.masks[m] |= uint64_t{1} << g;
    }
    any |= out.masks[m] != 0;
  }
  // no cell explains the history: start again from every cell, and say so
  if (!any) {
    out.masks.assign(size_t(models), AllTypes(types));
    out.reset = true;
  }
  return out;
}

void ConsistentCellTracker::FillLevel(int level, int vehicle, int models, const CellTest& test) {
  VehicleTable& table = by_vehicle_[vehicle];
  if (level == 0) {
    At(0, 0, vehicle, models, test);
    return;
  }
  std::vector<uint32_t> after;  // [observed local action] its record
  for (int64_t parent = 0; parent < tree_->node_count(level - 1); ++parent) {
    const NodeView view = MakeNodeView(*tree_, level - 1, parent);
    if (view.actions == 0) continue;
    const uint32_t parent_record = table.record.at(level - 1, parent);
    if (parent_record == kNone)
      throw std::logic_error("ConsistentCellTracker::FillLevel before the level above");
    // (the records are a deque: the test may add some, and this reference stays valid)
    const CellMasks& parent_masks = table.records[parent_record];
    const int count = view.count[vehicle];
    after.assign(size_t(count), kNone);
    const ChildIndex children = MakeChildIndex(*tree_, view);
    for (int64_t e = 0; e < view.actions; ++e) {
      const int observed = view.Local(vehicle, e);
      uint32_t& record = after[size_t(observed)];
      if (record == kNone) {
        record = static_cast<uint32_t>(table.records.size());
        table.records.push_back(
            After(parent_masks, level - 1, parent, vehicle, models, observed, test));
      }
      table.record.at(level, children.Child(view, e)) = record;
    }
  }
}

}  // namespace gdch
