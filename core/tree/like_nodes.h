// Like nodes: many histories reach the same joint state, and a joint node's trajectories
// depend on its state alone, so the tree partitions each level's joint nodes into kinds
// (GameTree::LikeNode: every node like an earlier one names that kind's first node). What a
// model computes from a node's numbers alone it computes at each kind's first node and copies
// to the others; what also depends on the history (beliefs) it computes anew where those
// differ. These are the two ways the models visit a level by kind.
#pragma once

#include <cstdint>
#include <vector>

#include "core/tree/game_tree.h"

namespace gdch {

/// Over the joint nodes [begin, end) of `level`, in increasing order: first(node) at a node
/// that is the first of its kind, like(kind, node) at a node like the earlier node `kind`.
/// A caller that computes from the node's numbers alone copies the kind's results in `like`;
/// one whose inputs may differ decides there whether to copy or compute.
template <typename First, typename Like>
void ForEachNodeByKind(const GameTree& tree, int level, int64_t begin, int64_t end, First first,
                       Like like) {
  for (int64_t node = begin; node < end; ++node) {
    const int64_t kind = tree.LikeNode(level, node);
    if (kind == node)
      first(node);
    else
      like(kind, node);
  }
}

/// ForEachNodeByKind over every joint node of `level`.
template <typename First, typename Like>
void ForEachNodeByKind(const GameTree& tree, int level, First first, Like like) {
  ForEachNodeByKind(tree, level, 0, tree.node_count(level), first, like);
}

/// visit(kind, node) for every joint node of `level` in GameTree::nodes_by_kind order
/// (`kind` == `node` at a kind's first node): a solver keeps what it computed at a kind's
/// first node for the nodes that follow.
template <typename Visit>
void VisitByKind(const GameTree& tree, int level, Visit visit) {
  for (const uint32_t node : tree.nodes_by_kind(level)) visit(tree.LikeNode(level, node), int64_t(node));
}

/// True when `node` of `level` is the first of its kind.
inline bool FirstOfKind(const GameTree& tree, int level, int64_t node) {
  return tree.LikeNode(level, node) == node;
}

}  // namespace gdch
