// Per-node results of a solver where many nodes hold the same one: each node names a record,
// and a node whose result is another's by construction (a node like an earlier one, with the
// same beliefs) names that one's instead of holding a copy.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/base/huge_page_allocator.h"
#include "core/model/solve_session.h"

namespace gdch {

/// One T per joint node of every level, stored once per distinct record: 4 bytes per node and
/// a T per record. References stay valid as long as the table (the records' storage is sized
/// for one record per node up front; pages never written cost no memory).
template <typename T>
class SharedNodeTable {
 public:
  /// Every node naming one default record until it is written.
  explicit SharedNodeTable(const GameTree& tree) : index_(tree, 0u) {
    size_t nodes = 0;
    for (int k = 0; k < tree.levels(); ++k) nodes += static_cast<size_t>(tree.node_count(k));
    records_.reserve(nodes + 1);
    records_.push_back(T{});
  }
  /// The node's record.
  const T& at(int level, int64_t node) const { return records_[index_.at(level, node)]; }
  /// A new default record for the node, to be written (at most once per node).
  T& Fresh(int level, int64_t node) {
    // (more records than nodes: some node was given two, and the storage would move)
    if (records_.size() == records_.capacity())
      throw std::logic_error("SharedNodeTable: more fresh records than nodes");
    index_.at(level, node) = static_cast<uint32_t>(records_.size());
    // (value-initialised: the allocator alone would leave a plain T unwritten)
    records_.push_back(T{});
    return records_.back();
  }
  /// The node names the record of `from`, a node of the same level.
  void Share(int level, int64_t node, int64_t from) {
    index_.at(level, node) = index_.at(level, from);
  }
  /// The number of records (the default one included).
  size_t record_count() const { return records_.size(); }

 private:
  NodeTable<uint32_t> index_;  // each node's record
  // (reserved for every node, written as records are made: on huge pages where large)
  std::vector<T, HugePageAllocator<T>> records_;
};

}  // namespace gdch
