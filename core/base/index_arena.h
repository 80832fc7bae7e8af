// Short runs of ints kept in a few large blocks, for tables that hold a small set per node.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/base/const_span.h"

namespace gdch {

/// Append-only storage of many short runs of ints: each run is copied into the current
/// block, blocks grow from 256 to 16,384 ints (a larger run gets a block of its own), and
/// nothing is freed before the arena. A solver's table of per-node solutions then costs a
/// few allocations in all instead of one per node (allocating and freeing those was a fifth
/// of tearing a session down). Not copyable: the spans point into it.
class IndexArena {
 public:
  IndexArena() = default;
  IndexArena(const IndexArena&) = delete;
  IndexArena& operator=(const IndexArena&) = delete;

  /// A copy of [data, data + size) that lives as long as the arena.
  IndexSpan Store(const int* data, size_t size) {
    if (size == 0) return {};
    if (used_ + size > capacity_) {
      next_block_ = std::min<size_t>(next_block_ * 2, kLargestBlock);
      capacity_ = std::max(next_block_, size);
      blocks_.push_back(std::make_unique<int[]>(capacity_));
      used_ = 0;
    }
    int* out = blocks_.back().get() + used_;
    std::copy(data, data + size, out);
    used_ += size;
    return IndexSpan(out, size);
  }
  IndexSpan Store(const std::vector<int>& v) { return Store(v.data(), v.size()); }

 private:
  static constexpr size_t kLargestBlock = 16384;
  std::vector<std::unique_ptr<int[]>> blocks_;
  size_t used_ = 0, capacity_ = 0;
  size_t next_block_ = 128;  // doubled before the first block: 256
};

}  // namespace gdch
