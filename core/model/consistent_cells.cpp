#include "core/model/consistent_cells.h"

namespace gdch {

const CellMasks& ConsistentCellTracker::At(int level, int64_t node, int vehicle, int models,
                                           const CellTest& test) {
  CellMasks& out = by_vehicle_[vehicle].at(level, node);
  if (!out.masks.empty()) return out;
  const int types = static_cast<int>(tree_->scenario().game.type_grid.size());
  const uint64_t all = AllTypes(types);
  if (level == 0) {
    out.masks.assign(size_t(models), all);
    return out;
  }
  int64_t parent = 0, action = 0;
  ParentOf(*tree_, level, node, &parent, &action);
  // the tables are sized up front, so references into them stay valid through the recursion
  const CellMasks& parent_masks = At(level - 1, parent, vehicle, models, test);
  const NodeView view = MakeNodeView(*tree_, level - 1, parent);
  const int observed = view.Local(vehicle, action);
  // the beliefs depend on the parent and the vehicle's own action there alone: siblings
  // reached with the same action of the vehicle share them, and the one where every other
  // vehicle played its first action holds them
  const int64_t representative = view.WithLocal(0, vehicle, observed);
  if (representative != action) {
    const CellMasks& shared =
        At(level, tree_->Child(level - 1, parent, representative), vehicle, models, test);
    out.masks = shared.masks;
    out.reset = shared.reset;
    return out;
  }
  ModelMasks masks;
  masks.assign(size_t(models), 0);
  bool any = false;
  for (int m = 0; m < models; ++m) {
    for (int g = 0; g < types; ++g) {
      if (!(parent_masks.masks[m] >> g & 1)) continue;
      if (test(level - 1, parent, vehicle, m, g, observed)) masks[m] |= uint64_t{1} << g;
    }
    any |= masks[m] != 0;
  }
  // no cell explains the history: start again from every cell, and say so
  if (!any) {
    masks.assign(size_t(models), all);
    out.reset = true;
  }
  out.masks = masks;
  return out;
}

}  // namespace gdch
