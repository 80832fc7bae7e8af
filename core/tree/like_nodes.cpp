#include "core/tree/like_nodes.h"

namespace gdch {

std::vector<int64_t> NodesByKind(const GameTree& tree, int level) {
  const int64_t nodes = tree.node_count(level);
  // counting sort by the first node of each kind (which comes before every node like it)
  std::vector<int64_t> begin(size_t(nodes) + 1, 0);
  for (int64_t node = 0; node < nodes; ++node) ++begin[size_t(tree.LikeNode(level, node)) + 1];
  for (int64_t k = 0; k < nodes; ++k) begin[size_t(k) + 1] += begin[size_t(k)];
  std::vector<int64_t> order(static_cast<size_t>(nodes));
  for (int64_t node = 0; node < nodes; ++node)
    order[size_t(begin[size_t(tree.LikeNode(level, node))]++)] = node;
  return order;
}

}  // namespace gdch
