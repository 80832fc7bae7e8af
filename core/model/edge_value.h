// The kernels every model that looks ahead shares: an edge's value for one vehicle (its step
// followed by the child's value, or at the last level its step and continuation), the parts
// of a last-level value that do not depend on the type, a joint action's child, and the
// groups of joint actions that differ in one vehicle's part only.
#pragma once

#include <cstdint>

#include "core/model/node_view.h"
#include "core/model/path_value.h"
#include "core/tree/game_tree.h"

namespace gdch {

/// Value of a last-level edge (its utility row, GameTree::utility_row) for vehicle i playing
/// `trajectory` in it: its step followed by the continuation.
inline PathValue LeafEdgeValue(const GameTree& tree, const ValueRule& rule, int64_t row, int i,
                               int trajectory) {
  return rule.Leaf(tree.row_safety(tree.levels() - 1, row, i), tree.progress(i, trajectory),
                   tree.row_continuation_safety(row, i), tree.continuation_progress(i, trajectory));
}

/// A last-level edge's utilities for vehicle i and the parts of its value that do not depend
/// on the type, for solving several types at once: WriteFor(rule) writes LeafEdgeValue(...,
/// rule, ...) bit for bit (the same operations), with only the score computed per rule.
struct LeafEdgeParts {
  double step_safety, step_progress, cont_safety, cont_progress;
  double safety, progress;  // the backed-up means (ValueRule::LeafSafety, LeafProgress)
  LeafEdgeParts(const GameTree& tree, const ValueRule& any_rule, int64_t row, int i,
                int trajectory)
      : step_safety(tree.row_safety(tree.levels() - 1, row, i)),
        step_progress(tree.progress(i, trajectory)),
        cont_safety(tree.row_continuation_safety(row, i)),
        cont_progress(tree.continuation_progress(i, trajectory)),
        safety(any_rule.LeafSafety(step_safety, cont_safety)),
        progress(any_rule.LeafProgress(step_progress, cont_progress)) {}
  /// Writes the edge's value under `rule` into `out` field by field (a PathValue built aside
  /// and copied whole makes the copy's wide load wait on the narrow store of the fresh score).
  void WriteFor(const ValueRule& rule, PathValue* out) const {
    out->safety = safety;
    out->progress = progress;
    out->score = rule.LeafScore(step_safety, step_progress, cont_safety, cont_progress);
  }
};

/// EdgeValue for vehicle i playing trajectory `trajectory` (lattice-wide) in `action`.
inline PathValue EdgeValueOf(const GameTree& tree, const ValueRule& rule, const NodeView& view,
                             int64_t action, int i, int trajectory, const PathValue& child) {
  const int64_t row = view.utility_row + action;
  if (view.level + 1 == tree.levels()) return LeafEdgeValue(tree, rule, row, i, trajectory);
  return rule.Step(tree.row_safety(view.level, row, i), tree.progress(i, trajectory), child,
                   view.level);
}

/// Value of `action` for vehicle i at a node given the children's values (shared by the
/// backward inductions of every model).
inline PathValue EdgeValue(const GameTree& tree, const ValueRule& rule, const NodeView& view,
                           int64_t action, int i, const PathValue& child) {
  return EdgeValueOf(tree, rule, view, action, i, view.Trajectory(i, action), child);
}

/// EdgeValue with the action's local indices read from a table fitted to `view`.
inline PathValue EdgeValueAt(const GameTree& tree, const ValueRule& rule, const NodeView& view,
                             const LocalIndexTable& locals, int64_t action, int i,
                             const PathValue& child) {
  return EdgeValueOf(tree, rule, view, action, i, view.first[i] + locals.Local(action, i), child);
}

/// The child node of `action` from a ChildIndex and a table fitted to `view`.
inline int64_t ChildAt(const ChildIndex& children, const NodeView& view,
                       const LocalIndexTable& locals, int64_t action) {
  int64_t c = 0;
  for (int i = 0; i < view.vehicles; ++i) c += children.term[i][locals.Local(action, i)];
  return c;
}

/// Calls f(base) for every group of joint actions that differ only in vehicle i's part: the
/// group is base + k * view.stride[i] for k < view.count[i].
template <typename F>
void ForEachOwnGroup(const NodeView& view, int i, F f) {
  const int64_t stride = view.stride[i], block = stride * view.count[i];
  for (int64_t hi = 0; hi < view.actions; hi += block)
    for (int64_t lo = 0; lo < stride; ++lo) f(hi + lo);
}

}  // namespace gdch
