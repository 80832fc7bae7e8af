// Everything the models compute from one game tree, cached for reuse across models, type
// combinations and vehicles. One session per thread; the tree is shared read-only.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <utility>
#include <vector>

#include "core/base/const_span.h"
#include "core/base/huge_page_allocator.h"
#include "core/base/type_tag.h"
#include "core/model/behaviour_model.h"
#include "core/model/node_view.h"
#include "core/tree/game_tree.h"

namespace gdch {

/// Per-node storage over the whole tree: one T for every joint node of every level.
template <typename T>
struct NodeTable {
  // (a deep tree's tables are MiB per level, written once: on huge pages, 512 times fewer
  // first-touch faults)
  std::vector<std::vector<T, HugePageAllocator<T>>> levels;
  /// Every node's entry value-initialised (the allocator alone would leave them unwritten).
  explicit NodeTable(const GameTree& tree) : NodeTable(tree, T{}) {}
  /// Every node's entry equal to `value`.
  NodeTable(const GameTree& tree, const T& value) {
    for (int k = 0; k < tree.levels(); ++k)
      levels.emplace_back(static_cast<size_t>(tree.node_count(k)), value);
  }
  T& at(int level, int64_t node) { return levels[level][static_cast<size_t>(node)]; }
  const T& at(int level, int64_t node) const { return levels[level][static_cast<size_t>(node)]; }
};

/// Thrown by a frozen session (SolveSession::Freeze) where it would have to compute and keep
/// something it lacks.
class SessionFrozen : public std::logic_error {
 public:
  explicit SessionFrozen(const std::string& what)
      : std::logic_error("the session is frozen and lacks " + what) {}
};

class SolveSession {
 public:
  /// A session over `tree` solving with the caller's `registry`, which must outlive it.
  SolveSession(const GameTree& tree, const ModelRegistry& registry);
  /// A session over `tree` with a registry of its own holding the built-in models.
  explicit SolveSession(const GameTree& tree);
  ~SolveSession();

  const GameTree& tree() const { return tree_; }
  const ModelRegistry& registry() const { return registry_; }
  const std::vector<double>& type_grid() const { return tree_.scenario().game.type_grid; }

  /// The solution of a named model (convenience over registry().Find(name)->Solve); throws
  /// std::invalid_argument for a name the registry does not hold.
  Solution Solve(const std::string& model, const ModelQuery& query, int level, int64_t node);

  /// Step safety of each of `vehicle`'s trajectories at a node (by local index), as a
  /// non-strategic agent reads it: against the nearest other vehicle, taking the others'
  /// available trajectories in the best or worst case, or their constant-velocity motion.
  /// Kept once per kind of node (GameTree::KindIndex) in one pool per level, valid while the
  /// session lives.
  FloatSpan StepSafety(StepSafetyReference reference, int level, int64_t node, int vehicle);
  /// Computes StepSafety of `vehicle` at every node now (once; later calls return at once).
  /// It writes that vehicle's table alone, so different vehicles may be filled at once on
  /// different threads (PrepareRuns).
  void FillStepSafety(StepSafetyReference reference, int vehicle);
  /// True once FillStepSafety(reference, vehicle) has finished.
  bool step_safety_filled(StepSafetyReference reference, int vehicle) const {
    return step_safety_filled_[static_cast<int>(reference)][vehicle];
  }
  /// StepSafety after FillStepSafety(reference, vehicle): a read only, so several threads may
  /// call it at once. Throws std::logic_error when the vehicle was not filled.
  FloatSpan FilledStepSafety(StepSafetyReference reference, int level, int64_t node,
                            int vehicle) const;

  /// True when joint action a precedes b in the tie-break order: vehicles in increasing id,
  /// each compared by its trajectory's geometric key (maneuver, target speed, end of the
  /// transient), never by position in a list.
  bool KeyLess(const NodeView& view, int64_t a, int64_t b) const;
  /// Geometric rank of a trajectory among its node's trajectories (lattice-wide index).
  int TrajectoryRank(int vehicle, int trajectory) const { return ranks_[vehicle][trajectory]; }
  /// Vehicle indices by increasing id (the order KeyLess compares them in).
  const std::vector<int>& id_order() const { return id_order_; }

  /// The session's slot of type T, created empty (from the tree) on first use: one slot per
  /// type, the type itself the key, so a model's caches are types of its own.
  template <typename T>
  T& Cache() {
    // (a handful of slots, looked up on every solve: a short scan of addresses)
    const void* key = TypeTag<T>();
    for (const auto& [k, holder] : caches_)
      if (k == key) return static_cast<Holder<T>*>(holder.get())->value;
    RequireWritable(std::string("a cache slot (") + typeid(T).name() + ")");
    caches_.emplace_back(key, std::make_unique<Holder<T>>(tree_));
    return static_cast<Holder<T>*>(caches_.back().second.get())->value;
  }

  /// Frozen, the session only reads: every path that would compute and keep something it
  /// lacks (a cache slot, a solver, a row of step safety) throws SessionFrozen first, so
  /// several threads may solve runs on it at once (SolvePlays), each finding what PrepareRuns
  /// solved ahead. Set and cleared on the session's own thread, while no other uses it.
  void Freeze(bool frozen) { frozen_ = frozen; }
  bool frozen() const { return frozen_; }
  /// Throws SessionFrozen (naming `what`) when the session is frozen; every write calls it
  /// first.
  void RequireWritable(const std::string& what) const {
    if (frozen_) throw SessionFrozen(what);
  }

 private:
  struct HolderBase {
    virtual ~HolderBase() = default;
  };
  template <typename T>
  struct Holder : HolderBase {
    explicit Holder(const GameTree& tree) : value(tree) {}
    T value;
  };

  // the session owning `own` (the built-in models)
  SolveSession(const GameTree& tree, std::unique_ptr<const ModelRegistry> own);
  // writes StepSafety of `vehicle` at a node to out (view.count[vehicle] floats)
  void ComputeStepSafety(StepSafetyReference reference, const NodeView& view, int vehicle,
                         float* out) const;
  struct StepSafetyRows;  // one vehicle's rows for one reference, by kind

  const GameTree& tree_;
  std::unique_ptr<const ModelRegistry> own_registry_;  // the built-in models, when its own
  const ModelRegistry& registry_;
  std::vector<std::vector<int>> ranks_;  // [vehicle][trajectory]
  std::vector<int> id_order_;            // vehicle indices by increasing id
  std::array<std::array<std::unique_ptr<StepSafetyRows>, kMaxVehicles>, 3> step_safety_;
  std::array<std::array<bool, kMaxVehicles>, 3> step_safety_filled_{};
  std::vector<std::pair<const void*, std::unique_ptr<HolderBase>>> caches_;  // by TypeTag
  bool frozen_ = false;
};

/// The entry of `key` in one of the session's cache maps of (smart) pointers, built by make()
/// when missing or null (a slot an interrupted solve-ahead left empty): a write, refused while
/// the session is frozen. Looks up without inserting, so frozen readers only read.
template <typename Map, typename Key, typename Make>
typename Map::mapped_type& FindOrBuild(const SolveSession& session, Map& map, const Key& key,
                                       const char* what, Make make) {
  auto it = map.find(key);
  if (it != map.end() && it->second) return it->second;
  session.RequireWritable(what);
  // (a map's iterators survive the insertions make() may do elsewhere in it)
  if (it == map.end()) return map.emplace(key, make()).first->second;
  it->second = make();
  return it->second;
}

}  // namespace gdch
