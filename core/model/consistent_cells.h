// Beliefs from history: which (model, type) cells of another vehicle are consistent with
// everything it was observed to do on the way to a node.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <stdexcept>
#include <vector>

#include "core/model/solve_session.h"

namespace gdch {

/// One type mask per cell model, at most kCapacity of them, stored in place: a node's beliefs
/// about a vehicle cost no allocation (the trackers hold one per node, vehicle and family).
class ModelMasks {
 public:
  /// The most cell models a family has: robust's ac, nac, l1, sspe, mspe and, with
  /// switching cells, impatient at up to three patiences.
  static constexpr size_t kCapacity = 8;
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  uint64_t& operator[](size_t m) { return masks_[m]; }
  const uint64_t& operator[](size_t m) const { return masks_[m]; }
  const uint64_t* begin() const { return masks_.data(); }
  const uint64_t* end() const { return masks_.data() + size_; }
  /// `count` masks equal to `value`; throws std::length_error beyond kCapacity.
  void assign(size_t count, uint64_t value) {
    if (count > kCapacity) throw std::length_error("ModelMasks: more cell models than it holds");
    size_ = static_cast<uint8_t>(count);
    for (size_t m = 0; m < kCapacity; ++m) masks_[m] = m < count ? value : 0;
  }
  /// The masks as a vector (the reports' form).
  std::vector<uint64_t> ToVector() const { return std::vector<uint64_t>(begin(), end()); }
  bool operator==(const ModelMasks& o) const { return size_ == o.size_ && masks_ == o.masks_; }
  bool operator!=(const ModelMasks& o) const { return !(*this == o); }

 private:
  std::array<uint64_t, kCapacity> masks_{};
  uint8_t size_ = 0;
};

/// Consistent cells of one observed vehicle at one node: masks[m] has bit g set when cell
/// (model m, type_grid[g]) is consistent. `reset` marks a node where no cell stayed
/// consistent and the belief restarted from every cell.
struct CellMasks {
  ModelMasks masks;
  bool reset = false;
};

/// Is cell (model m, type index g) consistent with `observed_local` played by `vehicle` at
/// joint node `node` of `level`?
using CellTest = std::function<bool(int level, int64_t node, int vehicle, int model, int type_index, int observed_local)>;

/// Lazily filled per-node beliefs about every vehicle, for one family of cells. A test sees
/// the parent node and the vehicle's action there only, so siblings reached with the same
/// action of the vehicle share one computation, and one record: each node holds the index of
/// its record (4 bytes; a record is 80), so the tables of a deep tree are a fraction of a
/// record per node. Each vehicle has its own table: beliefs about different vehicles may be
/// filled at once on different threads.
class ConsistentCellTracker {
 public:
  explicit ConsistentCellTracker(const GameTree& tree);
  /// Beliefs about `vehicle` at a node; computed from the parent's beliefs and the action
  /// observed there (the root believes every cell). The reference stays valid as long as the
  /// tracker. The solvers fill whole levels (FillLevel); this node-by-node search is the plain
  /// path FillLevel is tested against, and a caller's way to ask for one node alone.
  const CellMasks& At(int level, int64_t node, int vehicle, int models, const CellTest& test);
  /// At for every node of `level`, the parent level filled before (in any order): each
  /// parent's beliefs about `vehicle` after each of its actions are computed once and named
  /// by the children reached with it. The same beliefs as At, by a walk over the parents
  /// instead of a search from each child.
  void FillLevel(int level, int vehicle, int models, const CellTest& test);
  /// Beliefs about `vehicle` at a node already computed by At or FillLevel (empty masks when
  /// not).
  const CellMasks& Computed(int level, int64_t node, int vehicle) const {
    const uint32_t record = by_vehicle_[vehicle].record.at(level, node);
    return record == kNone ? none_ : by_vehicle_[vehicle].records[record];
  }
  /// Asks the cache for what Computed(level, node, vehicle) reads first, its record's index
  /// (a walk over nodes in kind order reads them scattered: a miss each otherwise).
  void PrefetchIndex(int level, int64_t node, int vehicle) const {
    __builtin_prefetch(&by_vehicle_[vehicle].record.at(level, node));
  }
  /// Asks the cache for the record itself (its index read, best prefetched some nodes before).
  void PrefetchRecord(int level, int64_t node, int vehicle) const {
    const uint32_t record = by_vehicle_[vehicle].record.at(level, node);
    if (record != kNone) __builtin_prefetch(&by_vehicle_[vehicle].records[record]);
  }

 private:
  static constexpr uint32_t kNone = ~uint32_t{0};
  // the beliefs after `parent_masks` when `vehicle` was observed playing local action
  // `observed` at `parent` of `level` (the consistent cells, or every cell after a reset)
  CellMasks After(const CellMasks& parent_masks, int level, int64_t parent, int vehicle, int models,
                  int observed, const CellTest& test) const;
  struct VehicleTable {
    NodeTable<uint32_t> record;     // [level][node]: index into records, kNone before At
    std::deque<CellMasks> records;  // (a deque: references stay valid as it grows)
    explicit VehicleTable(const GameTree& tree) : record(tree, kNone) {}
  };
  const GameTree* tree_;
  std::vector<VehicleTable> by_vehicle_;  // [vehicle]
  CellMasks none_;                        // what Computed answers before At
};

/// Every bit of a type grid of `types` entries.
inline uint64_t AllTypes(int types) { return types >= 64 ? ~uint64_t{0} : (uint64_t{1} << types) - 1; }

}  // namespace gdch
