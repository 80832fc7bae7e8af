// [SECTION] index
// - construction and budget
// - like nodes: lattice nodes whose trajectories are the same in every number
// - pair tables: footprint gaps computed once per pair of trajectories
// - edges: per-edge safety from the pair tables
// - accessors
#include "core/tree/game_tree.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>

#include "core/base/input_error.h"
#include "core/base/parallel_for.h"
#include "core/geom/footprint.h"
#include "core/tree/packed_samples.h"
#include "core/tree/sample_gap.h"
#include "core/utility/combined_utility.h"

namespace gdch {
namespace {

// a pair table's gap for pairs the builder proved beyond the saturation distance
const float kGapNotComputed = std::numeric_limits<float>::quiet_NaN();

int PairIndex(int i, int j, int n) {
  if (i > j) std::swap(i, j);
  // pairs (0,1), (0,2), ..., (0,n-1), (1,2), ...
  return i * n - i * (i + 1) / 2 + (j - i - 1);
}

}  // namespace

// [SECTION] construction and budget

GameTree::GameTree(const Scenario& scenario, int threads, LikeNodes like,
                   const std::function<void(double)>& progress)
    : scenario_(scenario),
      world_(scenario.road),
      game_(scenario.game),
      safety_(scenario.game.safety, scenario.game.crash_gap_m) {
  const auto t0 = std::chrono::steady_clock::now();
  threads_ = ThreadCount(threads);
  if (progress) build_progress_ = &progress;
  levels_ = static_cast<int>(std::lround(game_.dt_h_s / game_.dt_p_s));
  BuildLattices();
  CheckSizeAgainstBudget();
  Index();
  ComputeProgress();
  IndexLikeNodes(like == LikeNodes::kNone);
  CheckRowsAgainstBudget();
  BuildPairTables();
  BuildEdges();
  if (build_progress_) (*build_progress_)(1.0);
  build_progress_ = nullptr;
  build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void GameTree::BuildLattices() {
  const int n = static_cast<int>(scenario_.vehicles.size());
  const double budget_bytes = game_.memory_budget_mib * 1024.0 * 1024.0;
  // the vehicles' own lattices are small (sum over levels of per-node counts to the level);
  // they give the exact size of the joint tree before it is expanded
  const long max_traj = static_cast<long>(std::min(budget_bytes / 1200.0, 5e7));
  // one vehicle per thread; a failure is reported for the first failing vehicle, as it
  // would be one after another
  std::vector<std::optional<VehicleLattice>> built(n);
  std::vector<std::exception_ptr> failed(n);
  ParallelFor(size_t(n), threads_, [&](size_t i, int) {
    try {
      built[i].emplace(world_, scenario_.vehicles[i], game_, levels_, max_traj);
    } catch (...) {
      failed[i] = std::current_exception();
    }
  });
  for (int i = 0; i < n; ++i) {
    if (failed[i]) std::rethrow_exception(failed[i]);
    lattices_.push_back(std::move(*built[i]));
  }
  for (int i = 0; i < n; ++i) {
    if (lattices_[i].nodes()[0].trajectory_count == 0) {
      const GenerationReport& r = lattices_[i].report();
      throw InputError("/vehicles/" + std::to_string(i),
                       "vehicle " + std::to_string(scenario_.vehicles[i].id) +
                           " has no feasible trajectory at the start (" +
                           std::to_string(r.dropped_infeasible) +
                           " candidates all violate the kinematic limits); lower its speed or "
                           "acceleration, or relax game.limits");
    }
  }
}

namespace {

// [vehicle][level] the lattice's trajectories (the budget's counts)
std::vector<std::vector<double>> LevelTrajectoryCounts(const std::vector<VehicleLattice>& lattices,
                                                       int levels) {
  std::vector<std::vector<double>> counts(lattices.size(), std::vector<double>(size_t(levels)));
  for (size_t i = 0; i < lattices.size(); ++i)
    for (int k = 0; k < levels; ++k) counts[i][size_t(k)] = lattices[i].level_trajectory_count(k);
  return counts;
}

}  // namespace

void GameTree::CheckSizeAgainstBudget() {
  // exact counts from the lattices
  const int n = vehicle_count();
  const std::vector<std::vector<double>> traj = LevelTrajectoryCounts(lattices_, levels_);
  TreeSizeEstimate exact;
  exact.exact = true;
  exact.levels = levels_;
  for (int k = 0; k < levels_; ++k) {
    double nodes = 1.0, edges = 1.0;
    for (int i = 0; i < n; ++i) {
      nodes *= lattices_[i].level_node_count(k);
      edges *= traj[i][k];
    }
    exact.nodes_per_level.push_back(nodes);
    exact.edges_per_level.push_back(edges);
    exact.total_edges += edges;
  }
  // all but the edge rows, which are known once the kinds of nodes are (CheckRowsAgainstBudget):
  // a tree refused here is refused before its nodes are numbered
  exact.bytes = NodeIndexBytes(n, exact.nodes_per_level) +
                TreeBytes(n, std::vector<double>(size_t(levels_), 0.0), traj, game_);
  estimate_ = exact;
  if (estimate_.bytes > game_.memory_budget_mib * 1024.0 * 1024.0)
    throw ResourceError(estimate_.RefusalMessage(game_.memory_budget_mib));
}

void GameTree::CheckRowsAgainstBudget() {
  // the edge safeties are stored once per kind of node: the rows, not the edges, count
  const std::vector<double> rows(row_count_.begin(), row_count_.end());
  estimate_.bytes = NodeIndexBytes(vehicle_count(), estimate_.nodes_per_level) +
                    TreeBytes(vehicle_count(), rows, LevelTrajectoryCounts(lattices_, levels_), game_);
  if (estimate_.bytes > game_.memory_budget_mib * 1024.0 * 1024.0)
    throw ResourceError(estimate_.RefusalMessage(game_.memory_budget_mib));
}

void GameTree::ComputeProgress() {
  // progress per trajectory, normalised by the path's length share of one step
  const int n = vehicle_count();
  progress_.resize(n);
  continuation_progress_.resize(n);
  const double step_share = game_.dt_p_s / game_.dt_h_s;
  for (int i = 0; i < n; ++i) {
    const VehicleLattice& lat = lattices_[i];
    const double length = ProgressLength(world_.road().paths[lat.path_index()], game_.progress);
    for (const Trajectory& t : lat.trajectories())
      progress_[i].push_back(
          static_cast<float>(ProgressUtility(t.step_length_m(), length * step_share)));
    const int last = levels_ - 1;
    for (int t = lat.level_trajectory_begin(last);
         t < lat.level_trajectory_begin(last) + lat.level_trajectory_count(last); ++t) {
      const auto& c = lat.continuation(t);
      const double covered = c.empty() ? 0.0 : c.back().s_m - lat.trajectories()[t].end().s_m;
      continuation_progress_[i].push_back(static_cast<float>(ProgressUtility(covered, length)));
    }
  }
}

void GameTree::Index() {
  // node numbering and edge offsets
  const int n = vehicle_count();
  node_count_.resize(levels_);
  edge_count_.resize(levels_);
  edge_begin_.resize(levels_);
  node_members_.resize(levels_);
  for (int k = 0; k < levels_; ++k) {
    int64_t nodes = 1;
    for (int i = 0; i < n; ++i) nodes *= lattices_[i].level_node_count(k);
    // a level's nodes and kinds are numbered in 32 bits (KindIndex, nodes_by_kind)
    if (nodes > int64_t(std::numeric_limits<uint32_t>::max()))
      throw ResourceError("level " + std::to_string(k) + " of the game tree has " + std::to_string(nodes) +
                          " joint nodes, more than a level can number (2^32 - 1)");
    node_count_[k] = nodes;
    edge_begin_[k].resize(node_count_[k] + 1);
    node_members_[k].resize(size_t(nodes) * n);
    int64_t offset = 0;
    for (int64_t node = 0; node < node_count_[k]; ++node) {
      edge_begin_[k][node] = offset;
      // the node's lattice nodes, decoded once (the solvers ask for them at every visit)
      int* members = &node_members_[k][size_t(node) * n];
      int64_t rest = node;
      for (int i = n - 1; i >= 0; --i) {
        const int c = lattices_[i].level_node_count(k);
        members[i] = lattices_[i].level_node_begin(k) + static_cast<int>(rest % c);
        rest /= c;
      }
      int64_t actions = 1;
      for (int i = 0; i < n; ++i) actions *= lattices_[i].nodes()[members[i]].trajectory_count;
      // a node's joint actions are numbered in 31 bits (the models' selections)
      if (actions > int64_t(std::numeric_limits<int32_t>::max()))
        throw ResourceError("a joint node at level " + std::to_string(k) + " of the game tree has " +
                            std::to_string(actions) + " joint actions, more than a node can number (2^31 - 1)");
      offset += actions;
    }
    edge_begin_[k][node_count_[k]] = offset;
    edge_count_[k] = offset;
  }
}

GameTree::GameTree(const SyntheticGame& g)
    : scenario_([&] {
        Scenario s;
        s.name = "synthetic";
        PathDef p;
        p.id = "p";
        p.points = {{0.0, 0.0}, {1.0, 0.0}};
        s.road.paths.push_back(p);
        for (size_t i = 0; i < g.maneuvers.size(); ++i) {
          VehicleDef v;
          v.id = g.ids.empty() ? static_cast<int>(i) + 1 : g.ids[i];
          v.path = "p";
          s.vehicles.push_back(v);
        }
        s.game = g.game;
        s.game.dt_p_s = 1.0;
        s.game.dt_h_s = g.levels;
        return s;
      }()),
      world_(scenario_.road),
      game_(scenario_.game),
      safety_(scenario_.game.safety, scenario_.game.crash_gap_m),
      levels_(g.levels) {
  const int n = static_cast<int>(g.maneuvers.size());
  for (int i = 0; i < n; ++i) lattices_.emplace_back(g.maneuvers[i], levels_);
  Index();
  progress_.resize(n);
  continuation_progress_.resize(n);
  for (int i = 0; i < n; ++i) {
    const VehicleLattice& lat = lattices_[i];
    for (int t = 0; t < static_cast<int>(lat.trajectories().size()); ++t)
      progress_[i].push_back(static_cast<float>(g.progress(i, t)));
    const int last = levels_ - 1;
    for (int t = lat.level_trajectory_begin(last);
         t < lat.level_trajectory_begin(last) + lat.level_trajectory_count(last); ++t)
      continuation_progress_[i].push_back(static_cast<float>(g.continuation_progress(i, t)));
  }
  // (the given utilities are arbitrary per trajectory: no two nodes are alike)
  IndexLikeNodes(true);
  // pair tables straight from the given utilities
  IndexSequencesIdentity();
  LayOutPairTables();
  for (int k = 0; k < levels_; ++k) {
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        const int bi = lattices_[i].level_trajectory_begin(k),
                  bj = lattices_[j].level_trajectory_begin(k);
        const bool last = k + 1 == levels_;
        const PairTable& t = pair_tables_[k][PairIndex(i, j, n)];
        const PairTable& c = continuation_tables_[PairIndex(i, j, n)];
        for (int a = 0; a < t.rows; ++a) {
          for (int b = 0; b < t.cols; ++b) {
            const size_t cell = size_t(a) * t.cols + b;
            const double v = g.pair_safety(k, i, j, bi + a, bj + b);
            Values(t)[cell] = static_cast<float>(v);
            Gaps(t)[cell] = v <= -1.0 ? 0.0f : 10.0f;
            if (last) {
              const double cv = g.continuation_safety(i, j, bi + a, bj + b);
              Values(c)[cell] = static_cast<float>(cv);
              Gaps(c)[cell] = cv <= -1.0 ? 0.0f : 10.0f;
            }
          }
        }
      }
    }
  }
  BuildEdges();
}

// [SECTION] like nodes: lattice nodes whose trajectories are the same in every number

namespace {

// the same bits (a double's -0 and +0, or two NaNs, compare as what they are)
template <typename T>
bool SameBitsOf(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

bool SameSamples(const std::vector<TrajectorySample>& a, const std::vector<TrajectorySample>& b) {
  static_assert(sizeof(TrajectorySample) == 9 * sizeof(double), "TrajectorySample is unpadded");
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(TrajectorySample)) == 0);
}

}  // namespace

void GameTree::IndexLikeNodes(bool identity) {
  const int n = vehicle_count();
  like_lattice_node_.assign(n, {});
  for (int i = 0; i < n; ++i) {
    const VehicleLattice& lat = lattices_[i];
    std::vector<int>& like = like_lattice_node_[i];
    like.resize(lat.nodes().size());
    for (size_t m = 0; m < like.size(); ++m) like[m] = static_cast<int>(m);
    if (identity) continue;
    const int last = levels_ - 1;
    // every number of a node's trajectories that the tree or a model reads
    auto same_node = [&](const LatticeNode& a, const LatticeNode& b) {
      if (a.level != b.level || a.trajectory_count != b.trajectory_count ||
          !SameBitsOf(a.state.s_m, b.state.s_m) || !SameBitsOf(a.state.v_mps, b.state.v_mps) ||
          !SameBitsOf(a.state.a_mps2, b.state.a_mps2))
        return false;
      for (int k = 0; k < a.trajectory_count; ++k) {
        const int ta = a.first_trajectory + k, tb = b.first_trajectory + k;
        const Trajectory& x = lat.trajectories()[ta];
        const Trajectory& y = lat.trajectories()[tb];
        if (x.maneuver != y.maneuver || x.aggressive != y.aggressive ||
            !SameBitsOf(x.target_speed_mps, y.target_speed_mps) ||
            !SameBitsOf(x.s_start_m, y.s_start_m) ||
            !SameBitsOf(x.s_transient_end_m, y.s_transient_end_m) ||
            !SameBitsOf(x.peak_lat_accel_mps2, y.peak_lat_accel_mps2) ||
            !SameSamples(x.step, y.step) || !SameBitsOf(progress_[i][ta], progress_[i][tb]))
          return false;
        if (a.level == last &&
            (!SameSamples(lat.continuation(ta), lat.continuation(tb)) ||
             !SameBitsOf(continuation_progress(i, ta), continuation_progress(i, tb))))
          return false;
      }
      return true;
    };
    // candidates by level and state, compared in full
    std::multimap<std::tuple<int, double, double, double>, int> by_state;
    for (size_t m = 0; m < like.size(); ++m) {
      const LatticeNode& node = lat.nodes()[m];
      const auto key =
          std::make_tuple(node.level, node.state.s_m, node.state.v_mps, node.state.a_mps2);
      const auto range = by_state.equal_range(key);
      for (auto it = range.first; it != range.second; ++it)
        if (same_node(lat.nodes()[size_t(it->second)], node)) {
          like[m] = it->second;
          break;
        }
      if (like[m] == static_cast<int>(m)) by_state.emplace(key, static_cast<int>(m));
    }
  }
  // a joint node's: its members' like nodes
  like_node_.assign(levels_, {});
  std::array<int, kMaxVehicles> members{};
  for (int k = 0; k < levels_; ++k) {
    like_node_[k].resize(size_t(node_count_[k]));
    for (int64_t node = 0; node < node_count_[k]; ++node) {
      NodeMembers(k, node, members.data());
      for (int i = 0; i < n; ++i) members[i] = like_lattice_node_[i][members[i]];
      like_node_[k][size_t(node)] = NodeOf(k, members.data());
    }
  }
  IndexUtilityRows();
}

void GameTree::IndexUtilityRows() {
  utility_row_.assign(levels_, {});
  row_count_.assign(levels_, 0);
  kind_index_.assign(levels_, {});
  kind_count_.assign(levels_, 0);
  for (int k = 0; k < levels_; ++k) {
    utility_row_[k].resize(size_t(node_count_[k]));
    kind_index_[k].resize(size_t(node_count_[k]));
    int64_t rows = 0, kinds = 0;
    for (int64_t node = 0; node < node_count_[k]; ++node) {
      const int64_t like = like_node_[k][size_t(node)];
      if (like != node) {
        utility_row_[k][size_t(node)] = utility_row_[k][size_t(like)];  // (like < node)
        kind_index_[k][size_t(node)] = kind_index_[k][size_t(like)];
        continue;
      }
      utility_row_[k][size_t(node)] = rows;
      kind_index_[k][size_t(node)] = static_cast<uint32_t>(kinds++);
      rows += action_count(k, node);
    }
    row_count_[k] = rows;
    kind_count_[k] = kinds;
  }
  IndexNodesByKind();
}

void GameTree::IndexNodesByKind() {
  nodes_by_kind_.assign(levels_, {});
  for (int k = 0; k < levels_; ++k) {
    // counting sort by kind index (kinds are numbered in the order of their first nodes)
    const std::vector<uint32_t>& kind = kind_index_[k];
    std::vector<uint32_t> begin(size_t(kind_count_[k]) + 1, 0);
    for (const uint32_t c : kind) ++begin[size_t(c) + 1];
    for (size_t c = 1; c < begin.size(); ++c) begin[c] += begin[c - 1];
    std::vector<uint32_t>& order = nodes_by_kind_[k];
    order.resize(kind.size());
    for (size_t node = 0; node < kind.size(); ++node)
      order[begin[kind[node]]++] = static_cast<uint32_t>(node);
  }
}

// [SECTION] pair tables: footprint gaps computed once per pair of distinct sequences

void GameTree::IndexSequencesIdentity() {
  const int n = vehicle_count();
  step_sequence_.assign(n, std::vector<std::vector<int>>(levels_));
  step_sequence_count_.assign(n, std::vector<int>(levels_));
  continuation_sequence_.assign(n, {});
  continuation_sequence_count_.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < levels_; ++k) {
      const int count = lattices_[i].level_trajectory_count(k);
      step_sequence_[i][k].resize(size_t(count));
      std::iota(step_sequence_[i][k].begin(), step_sequence_[i][k].end(), 0);
      step_sequence_count_[i][k] = count;
    }
    continuation_sequence_[i] = step_sequence_[i][levels_ - 1];
    continuation_sequence_count_[i] = step_sequence_count_[i][levels_ - 1];
  }
}

void GameTree::LayOutPairTables() {
  const int n = vehicle_count();
  pair_tables_.assign(levels_, std::vector<PairTable>(n * (n - 1) / 2));
  continuation_tables_.assign(n * (n - 1) / 2, PairTable{});
  size_t floats = 0;
  auto lay_out = [&](PairTable& t, int rows, int cols) {
    t.rows = rows;
    t.cols = cols;
    t.begin = floats;
    floats += 2 * t.cells();
  };
  for (int k = 0; k < levels_; ++k)
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        lay_out(pair_tables_[k][PairIndex(i, j, n)], step_sequence_count_[i][k],
                step_sequence_count_[j][k]);
        if (k + 1 == levels_)
          lay_out(continuation_tables_[PairIndex(i, j, n)], continuation_sequence_count_[i],
                  continuation_sequence_count_[j]);
      }
  pair_store_.resize(floats);
}

namespace {

// every vehicle's steps at each level and its last-level continuations, packed, each
// distinct sequence once (many histories reach the same trajectory: of LT's last-level steps
// and continuations a quarter to three quarters per vehicle are distinct)
struct DistinctSequences {
  std::vector<std::vector<DistinctPackedSamples>> steps;  // [vehicle][level]
  std::vector<DistinctPackedSamples> continuations;       // [vehicle]
};

DistinctSequences PackDistinctSequences(const std::vector<VehicleLattice>& lattices, int levels,
                                        int threads) {
  const size_t n = lattices.size();
  DistinctSequences out;
  out.steps.assign(n, std::vector<DistinctPackedSamples>(levels));
  out.continuations.resize(n);
  ParallelFor(n, std::max(1, threads), [&](size_t i, int) {
    const VehicleLattice& lat = lattices[i];
    std::vector<const std::vector<TrajectorySample>*> sequences;
    for (int k = 0; k < levels; ++k) {
      const int begin = lat.level_trajectory_begin(k), end = begin + lat.level_trajectory_count(k);
      sequences.clear();
      for (int t = begin; t < end; ++t) sequences.push_back(&lat.trajectories()[t].step);
      out.steps[i][k] = PackDistinct(sequences);
    }
    const int begin = lat.level_trajectory_begin(levels - 1),
              end = begin + lat.level_trajectory_count(levels - 1);
    sequences.clear();
    for (int t = begin; t < end; ++t) sequences.push_back(&lat.continuation(t));
    out.continuations[i] = PackDistinct(sequences);
  });
  return out;
}

// a table's cells over the distinct sequences: gap, then u_s (in the tree's store)
struct DistinctTable {
  const DistinctPackedSamples *a = nullptr, *b = nullptr;
  float *gap = nullptr, *value = nullptr;  // [row * cols + col]
  int rows() const { return a->packed.size(); }
  int cols() const { return b->packed.size(); }
};

// what a pair's cells are computed with: the two vehicles, the safety curve, and the
// distance beyond which u_s = 1 exactly
struct PairCellRule {
  const VehicleDef& vi;
  const VehicleDef& vj;
  const SafetyCurve& safety;
  double far_m;
  bool centre;
  double radii_m;
};

void FillRows(const PairCellRule& rule, DistinctTable& d, int row_begin, int row_end) {
  const PackedSamples &pa = d.a->packed, &pb = d.b->packed;
  for (int a = row_begin; a < row_end; ++a) {
    for (int b = 0; b < d.cols(); ++b) {
      const size_t cell = size_t(a) * d.cols() + b;
      const BoundedGap g =
          MinGapPacked(pa, a, rule.vi, pb, b, rule.vj, rule.far_m, rule.centre, rule.radii_m);
      d.gap[cell] = g.far ? kGapNotComputed : static_cast<float>(g.exact.gap);
      d.value[cell] = g.far ? 1.0f
                            : static_cast<float>(
                                  rule.safety(rule.centre ? g.exact.centre : g.exact.gap));
    }
  }
}

// the share of a build done, reported to its observer one call at a time: the pair tables'
// cells take the build from kTablesFrom to kEdgesFrom, the edges the rest
constexpr double kTablesFrom = 0.02, kEdgesFrom = 0.9;
class BuildProgress {
 public:
  BuildProgress(const std::function<void(double)>* observer, double from, double to, int64_t total)
      : observer_(observer), from_(from), to_(to), total_(std::max<int64_t>(1, total)) {}
  void Add(int64_t work) {
    if (!observer_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    done_ += work;
    (*observer_)(from_ + (to_ - from_) * std::min(1.0, double(done_) / double(total_)));
  }

 private:
  const std::function<void(double)>* observer_;
  double from_, to_;
  int64_t total_, done_ = 0;
  std::mutex mutex_;
};

// the distinct tables' cells. Rows are independent: split over the cores (the result does
// not depend on how), in blocks taken as the threads come free: near pairs, which cost the
// exact distances, cluster in some rows, so equal shares would not take equal time
void FillDistinctTables(const PairCellRule& rule, std::vector<DistinctTable>& distinct,
                        int threads, BuildProgress& progress) {
  std::vector<std::pair<DistinctTable*, std::pair<int, int>>> blocks;
  for (DistinctTable& d : distinct) {
    const int used = std::max(1, std::min<int>(threads, d.rows() / 8));
    const int count = used == 1 ? 1 : std::min(d.rows(), 8 * used);
    for (int b = 0; b < count; ++b)
      blocks.push_back({&d, {d.rows() * b / count, d.rows() * (b + 1) / count}});
  }
  ParallelFor(blocks.size(), std::max(1, threads), [&](size_t b, int) {
    FillRows(rule, *blocks[b].first, blocks[b].second.first, blocks[b].second.second);
    progress.Add(int64_t(blocks[b].second.second - blocks[b].second.first) * blocks[b].first->cols());
  });
}

}  // namespace

void GameTree::BuildPairTables() {
  const int n = vehicle_count();
  const bool centre = safety_.distance_kind() == SafetyDistance::kCentreDistance;
  // pairs provably beyond this distance score u_s = 1 exactly; their gaps are left to
  // PairGap, which computes them when asked
  const double far = safety_.SaturationDistance();
  const DistinctSequences sequences = PackDistinctSequences(lattices_, levels_, threads_);
  // sized as the identity, then each trajectory's distinct sequence
  IndexSequencesIdentity();
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < levels_; ++k) {
      step_sequence_[i][k] = sequences.steps[i][k].index;
      step_sequence_count_[i][k] = sequences.steps[i][k].packed.size();
    }
    continuation_sequence_[i] = sequences.continuations[i].index;
    continuation_sequence_count_[i] = sequences.continuations[i].packed.size();
  }
  LayOutPairTables();
  int64_t cells = 0;
  for (int k = 0; k < levels_; ++k)
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        cells += int64_t(sequences.steps[i][k].packed.size()) * sequences.steps[j][k].packed.size();
        if (k + 1 == levels_)
          cells += int64_t(sequences.continuations[i].packed.size()) * sequences.continuations[j].packed.size();
      }
  BuildProgress progress(build_progress_, kTablesFrom, kEdgesFrom, cells);
  if (build_progress_) (*build_progress_)(kTablesFrom);
  for (int k = 0; k < levels_; ++k) {
    const bool last = k + 1 == levels_;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        const VehicleDef& vi = scenario_.vehicles[i];
        const VehicleDef& vj = scenario_.vehicles[j];
        const PairCellRule rule{vi, vj, safety_, far, centre, CircumRadii(vi, vj)};
        std::vector<DistinctTable> distinct(last ? 2 : 1);
        const PairTable& step = pair_tables_[k][PairIndex(i, j, n)];
        distinct[0] = {&sequences.steps[i][k], &sequences.steps[j][k], Gaps(step), Values(step)};
        if (last) {
          const PairTable& continuation = continuation_tables_[PairIndex(i, j, n)];
          distinct[1] = {&sequences.continuations[i], &sequences.continuations[j],
                         Gaps(continuation), Values(continuation)};
        }
        FillDistinctTables(rule, distinct, threads_, progress);
      }
    }
  }
}

// [SECTION] edges: per-edge safety from the pair tables

void GameTree::BuildEdges() {
  const int n = vehicle_count();
  safety_edges_.resize(levels_);
  row_width_ = RowWidth(n);
  vehicle_in_row_ = row_width_ == n ? ~0 : 0;
  int64_t rows = 0;
  for (int k = 0; k < levels_; ++k) rows += row_count_[k];
  BuildProgress progress(build_progress_, kEdgesFrom, 1.0, rows);
  for (int k = 0; k < levels_; ++k) {
    const bool last = k + 1 == levels_;
    // unwritten until the blocks below write every row (each thread touches its own pages)
    safety_edges_[k].resize(size_t(row_count_[k]) * row_width_);
    if (last) continuation_safety_.resize(size_t(row_count_[k]) * row_width_);
    // nodes are independent: blocks of them over the cores (the result does not depend on how)
    // (a synthetic game, with no thread count, builds on the calling thread)
    const int64_t nodes = node_count_[k];
    const int workers = std::max(1, threads_);
    const int blocks = nodes < 64 ? 1 : 4 * workers;
    ParallelFor(size_t(blocks), workers, [&](size_t b, int) {
      const int64_t begin = nodes * int64_t(b) / blocks, end = nodes * int64_t(b + 1) / blocks;
      progress.Add(BuildEdgeBlock(k, begin, end));
    });
  }
}

int64_t GameTree::BuildEdgeBlock(int k, int64_t node_begin, int64_t node_end) {
  const int n = vehicle_count();
  const bool last = k + 1 == levels_;
  std::array<int, kMaxVehicles> members{}, traj{}, local{}, first{}, count{};
  // each vehicle's distinct step and continuation sequence of its level-k trajectories
  std::array<const int*, kMaxVehicles> step_row{}, continuation_row{};
  for (int i = 0; i < n; ++i) {
    step_row[i] = step_sequence_[i][k].data();
    if (last) continuation_row[i] = continuation_sequence_[i].data();
  }
  int64_t rows = 0;
  for (int64_t node = node_begin; node < node_end; ++node) {
    // a node like an earlier one reads that one's rows
    if (like_node_[k][size_t(node)] != node) continue;
    NodeMembers(k, node, members.data());
    bool empty = false;
    for (int i = 0; i < n; ++i) {
      const LatticeNode& ln = lattices_[i].nodes()[members[i]];
      first[i] = ln.first_trajectory - lattices_[i].level_trajectory_begin(k);
      count[i] = ln.trajectory_count;
      local[i] = 0;
      empty |= count[i] == 0;
    }
    if (empty) continue;
    // odometer over the joint actions, vehicle n-1 fastest
    const int64_t row_begin = utility_row_[k][size_t(node)], actions = action_count(k, node);
    rows += actions;
    if (n == 2) {
      WritePairRows(k, row_begin, first, count, step_row, continuation_row);
      continue;
    }
    for (int64_t row = row_begin; row < row_begin + actions; ++row) {
      for (int i = 0; i < n; ++i) traj[i] = first[i] + local[i];
      // each vehicle's safety against the nearest other: the least u_s of its pairs, written
      // in place (a row holds every vehicle's with more than two, RowWidth)
      float* out = &safety_edges_[k][RowSlot(row, 0)];
      float* cont = last ? &continuation_safety_[RowSlot(row, 0)] : nullptr;
      std::fill(out, out + n, 1.0f);
      if (cont) std::fill(cont, cont + n, 1.0f);
      for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) {
          const PairTable& t = pair_tables_[k][PairIndex(i, j, n)];
          const float v = Values(t)[size_t(step_row[i][traj[i]]) * t.cols + step_row[j][traj[j]]];
          out[i] = std::min(out[i], v);
          out[j] = std::min(out[j], v);
          if (cont) {
            const PairTable& c = continuation_tables_[PairIndex(i, j, n)];
            const float cv =
                Values(c)[size_t(continuation_row[i][traj[i]]) * c.cols + continuation_row[j][traj[j]]];
            cont[i] = std::min(cont[i], cv);
            cont[j] = std::min(cont[j], cv);
          }
        }
      }
      for (int i = n - 1; i >= 0; --i) {
        if (++local[i] < count[i]) break;
        local[i] = 0;
      }
    }
  }
  return rows;
}

void GameTree::WritePairRows(int k, int64_t row_begin, const std::array<int, kMaxVehicles>& first,
                             const std::array<int, kMaxVehicles>& count,
                             const std::array<const int*, kMaxVehicles>& step_row,
                             const std::array<const int*, kMaxVehicles>& continuation_row) {
  // two vehicles: a row is one float of each safety, the pair's u_s, as the general loop
  // writes it (the least of 1 and the pair's), vehicle 1 fastest
  const bool last = k + 1 == levels_;
  const PairTable& step = pair_tables_[k][PairIndex(0, 1, 2)];
  const PairTable* continuation = last ? &continuation_tables_[PairIndex(0, 1, 2)] : nullptr;
  const float* step_values = Values(step);
  const float* continuation_values = last ? Values(*continuation) : nullptr;
  const int64_t continuation_cols = last ? continuation->cols : 0;
  float* out = &safety_edges_[k][RowSlot(row_begin, 0)];
  float* cont = last ? &continuation_safety_[RowSlot(row_begin, 0)] : nullptr;
  for (int a = 0; a < count[0]; ++a) {
    const float* step_of_a = step_values + size_t(step_row[0][first[0] + a]) * step.cols;
    for (int b = 0; b < count[1]; ++b) *out++ = std::min(1.0f, step_of_a[step_row[1][first[1] + b]]);
    if (!last) continue;
    const float* continuation_of_a =
        continuation_values + size_t(continuation_row[0][first[0] + a]) * continuation_cols;
    for (int b = 0; b < count[1]; ++b)
      *cont++ = std::min(1.0f, continuation_of_a[continuation_row[1][first[1] + b]]);
  }
}

// [SECTION] accessors

int64_t GameTree::EdgeRow(int level, int64_t edge) const {
  // the last node whose first edge is at most `edge` (nodes without actions share their
  // first edge with the next: upper_bound skips past them)
  const std::vector<int64_t>& begin = edge_begin_[level];
  const int64_t node = std::upper_bound(begin.begin(), begin.end() - 1, edge) - begin.begin() - 1;
  return utility_row_[level][size_t(node)] + (edge - begin[size_t(node)]);
}

int64_t GameTree::NodeOf(int level, const int* lattice_nodes) const {
  int64_t node = 0;
  for (int i = 0; i < vehicle_count(); ++i)
    node = node * lattices_[i].level_node_count(level) +
           (lattice_nodes[i] - lattices_[i].level_node_begin(level));
  return node;
}

void GameTree::ActionMembers(int level, int64_t node, int64_t action, int* out) const {
  std::array<int, kMaxVehicles> members{};
  NodeMembers(level, node, members.data());
  for (int i = vehicle_count() - 1; i >= 0; --i) {
    const LatticeNode& ln = lattices_[i].nodes()[members[i]];
    out[i] = ln.first_trajectory + static_cast<int>(action % ln.trajectory_count);
    action /= ln.trajectory_count;
  }
}

int64_t GameTree::Child(int level, int64_t node, int64_t action) const {
  std::array<int, kMaxVehicles> traj{}, child{};
  ActionMembers(level, node, action, traj.data());
  for (int i = 0; i < vehicle_count(); ++i) child[i] = lattices_[i].child_of(traj[i]);
  return NodeOf(level + 1, child.data());
}

const GameTree::PairTable& GameTree::Table(int level, int i, int j) const {
  return pair_tables_[level][PairIndex(i, j, vehicle_count())];
}

size_t GameTree::StepCell(int level, int i, int j, int ti, int tj, const PairTable** table) const {
  *table = &Table(level, i, j);
  int a = step_sequence_[i][level][ti - lattices_[i].level_trajectory_begin(level)];
  int b = step_sequence_[j][level][tj - lattices_[j].level_trajectory_begin(level)];
  if (i > j) std::swap(a, b);
  return size_t(a) * (*table)->cols + b;
}

size_t GameTree::ContinuationCell(int i, int j, int ti, int tj, const PairTable** table) const {
  *table = &continuation_tables_[PairIndex(i, j, vehicle_count())];
  const int last = levels_ - 1;
  int a = continuation_sequence_[i][ti - lattices_[i].level_trajectory_begin(last)];
  int b = continuation_sequence_[j][tj - lattices_[j].level_trajectory_begin(last)];
  if (i > j) std::swap(a, b);
  return size_t(a) * (*table)->cols + b;
}

float GameTree::PairGap(int level, int i, int j, int ti, int tj) const {
  const PairTable* t = nullptr;
  const size_t cell = StepCell(level, i, j, ti, tj, &t);
  const float gap = Gaps(*t)[cell];
  if (!std::isnan(gap)) return gap;
  return static_cast<float>(
      MinGapOverSamples(lattices_[i].trajectories()[ti].step, scenario_.vehicles[i],
                        lattices_[j].trajectories()[tj].step, scenario_.vehicles[j])
          .gap);
}

float GameTree::PairSafety(int level, int i, int j, int ti, int tj) const {
  const PairTable* t = nullptr;
  const size_t cell = StepCell(level, i, j, ti, tj, &t);
  return Values(*t)[cell];
}

float GameTree::PairContinuationGap(int i, int j, int ti, int tj) const {
  const PairTable* t = nullptr;
  const size_t cell = ContinuationCell(i, j, ti, tj, &t);
  const float gap = Gaps(*t)[cell];
  if (!std::isnan(gap)) return gap;
  return static_cast<float>(MinGapOverSamples(lattices_[i].continuation(ti), scenario_.vehicles[i],
                                              lattices_[j].continuation(tj), scenario_.vehicles[j])
                                .gap);
}

float GameTree::EdgeMinGap(int level, int64_t node, int64_t action) const {
  std::array<int, kMaxVehicles> traj{};
  ActionMembers(level, node, action, traj.data());
  float best = std::numeric_limits<float>::infinity();
  for (int i = 0; i < vehicle_count(); ++i)
    for (int j = i + 1; j < vehicle_count(); ++j)
      best = std::min(best, PairGap(level, i, j, traj[i], traj[j]));
  return best;
}

size_t GameTree::memory_bytes() const {
  size_t bytes = 0;
  for (const auto& v : safety_edges_) bytes += v.size() * sizeof(float);
  bytes += continuation_safety_.size() * sizeof(float);
  bytes += pair_store_.size() * sizeof(float);
  for (const auto& levels : step_sequence_)
    for (const auto& rows : levels) bytes += rows.size() * sizeof(int);
  for (const auto& rows : continuation_sequence_) bytes += rows.size() * sizeof(int);
  for (const auto& e : edge_begin_) bytes += e.size() * sizeof(int64_t);
  for (const auto& r : utility_row_) bytes += r.size() * sizeof(int64_t);
  for (const auto& r : kind_index_) bytes += r.size() * sizeof(uint32_t);
  for (const auto& r : nodes_by_kind_) bytes += r.size() * sizeof(uint32_t);
  for (const VehicleLattice& l : lattices_) bytes += l.memory_bytes();
  return bytes;
}

}  // namespace gdch
