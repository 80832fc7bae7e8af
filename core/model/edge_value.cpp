#include "core/model/edge_value.h"

namespace gdch {

PathValue EdgeValue(const GameTree& tree, const ValueRule& rule, const NodeView& view,
                    int64_t action, int i, const PathValue& child) {
  return EdgeValueOf(tree, rule, view, action, i, view.Trajectory(i, action), child);
}

}  // namespace gdch
