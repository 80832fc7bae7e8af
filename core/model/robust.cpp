#include "core/model/robust.h"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <memory>

#include "core/base/parallel_for.h"
#include "core/model/level_k.h"
#include "core/model/one_step_response.h"
#include "core/model/satisficing.h"
#include "core/model/solver_groups.h"
#include "core/model/subgame_perfect.h"
#include "core/tree/like_nodes.h"

namespace gdch {
namespace {

constexpr double kTie = 1e-9;

using RobustKey = std::tuple<int, double, decltype(RobustOptions{}.Tuple())>;
struct RobustCache {
  explicit RobustCache(const GameTree&) {}
  std::map<RobustKey, std::unique_ptr<RobustSolver>> solvers;
};

}  // namespace

RobustSolver::RobustSolver(const SolveSession& session, int vehicle, double gamma,
                           const RobustOptions& options, const RobustBeliefs& beliefs)
    : RobustSolver(session, vehicle, gamma, options, beliefs, /*solve=*/true) {}

RobustSolver::RobustSolver(const SolveSession& session, int vehicle, double gamma,
                           const RobustOptions& options, const RobustBeliefs& beliefs, bool solve)
    : session_(session),
      vehicle_(vehicle),
      options_(options),
      rule_(session.tree().scenario().game, gamma),
      nodes_(session.tree()),
      beliefs_(&beliefs) {
  if (!solve) return;
  SolveLevelsBottomUp(session.tree(), session.tree().levels(),
                      [&](int level, int64_t node) { SolveNode(level, node); });
}

std::vector<int> RobustSolver::Predict(int level, int64_t node, int j, int m, int g) const {
  std::vector<int> out;
  beliefs_->PredictInto(MakeNodeView(session_.tree(), level, node), j, m, g, &out);
  return out;
}

void RobustSolver::SolveNode(int level, int64_t node) {
  const GameTree& tree = session_.tree();
  const int i = vehicle_;
  const NodeView view = MakeNodeView(tree, level, node);
  RobustNode& out = nodes_.Fresh(level, node);
  if (view.actions == 0) {
    out.value = rule_.DeadEnd();
    return;
  }
  CollectSets(view);

  // every joint action's value for the robust agent, its own robust play continuing below
  const bool last = level + 1 == tree.levels();
  const ChildIndex children = last ? ChildIndex{} : MakeChildIndex(tree, view);
  // the thread's table, fitted here and read only in the loop below
  thread_local LocalIndexTable locals;
  locals.Fit(view);
  std::vector<PathValue>& value = values_;
  value.resize(view.actions);
  for (int64_t e = 0; e < view.actions; ++e) {
    const PathValue child =
        last ? PathValue{} : nodes_.at(level + 1, ChildAt(children, view, locals, e)).value;
    value[e] = EdgeValueAt(tree, rule_, view, locals, e, i, child);
  }
  Respond(view, out);
}

void RobustSolver::CollectSets(const NodeView& view, LeafPredictions* shared) {
  const GameTree& tree = session_.tree();
  const int n = tree.vehicle_count(), i = vehicle_, level = view.level;
  const int types = static_cast<int>(session_.type_grid().size());
  const int models = static_cast<int>(beliefs_->cell_models().size());
  // per other vehicle: the distinct predicted action sets of its consistent cells, and the
  // first cell with each (in buffers the solver reuses from node to node)
  std::vector<std::vector<std::vector<int>>>& sets = sets_;
  std::vector<std::vector<std::pair<int, int>>>& cells = cells_;
  sets.resize(n);
  cells.resize(n);
  for (int j = 0; j < n; ++j) {
    size_t distinct = 0;
    cells[j].clear();
    if (j != i) {
      const CellMasks& masks = beliefs_->Beliefs(level, view.node, j);
      for (int m = 0; m < models; ++m) {
        // the consistent types, increasing (one per set bit)
        for (uint64_t bits = masks.masks[m] & AllTypes(types); bits != 0; bits &= bits - 1) {
          const int g = __builtin_ctzll(bits);
          // kept above the last level (the beliefs at the children tested them), else computed
          IndexSpan p;
          if (level + 1 < tree.levels()) {
            p = beliefs_->Kept(level, view.node, j, m, g);
          } else if (shared) {
            // another family's prediction from the same input, or this one's, kept for the next
            const int64_t input = beliefs_->LeafPredictionInput(view, j, m, g);
            const int64_t at = RobustBeliefs::PredictsFromNodeAlone(m) ? -1 : view.node;
            const size_t cell = (size_t(j) * models + m) * types + g;
            auto& entries = shared->by_cell[cell];
            size_t& used = shared->used[cell];
            size_t e = 0;
            while (e < used && (entries[e].input != input || entries[e].node != at)) ++e;
            if (e == used) {
              if (used == 0) shared->touched.push_back(cell);
              if (e == entries.size()) entries.emplace_back();
              entries[e].input = input;
              entries[e].node = at;
              beliefs_->PredictInto(view, j, m, g, &entries[e].set);
              ++used;
            }
            p = IndexSpan(entries[e].set.data(), entries[e].set.size());
          } else {
            beliefs_->PredictInto(view, j, m, g, &scratch_);
            p = IndexSpan(scratch_.data(), scratch_.size());
          }
          if (std::any_of(sets[j].begin(), sets[j].begin() + distinct,
                          [&](const std::vector<int>& s) { return p == s; }))
            continue;
          if (distinct == sets[j].size()) sets[j].emplace_back();
          sets[j][distinct++].assign(p.begin(), p.end());
          // (the two fields stored one by one: a pair built whole went through the stack, and
          // its reload waited on the two narrower stores)
          std::pair<int, int>& cell = cells[j].emplace_back();
          cell.first = m;
          cell.second = g;
        }
      }
    }
    set_count_[j] = distinct;
  }
}

bool RobustSolver::SameSets(const std::array<size_t, kMaxVehicles>& set_count,
                            const std::vector<std::vector<std::pair<int, int>>>& cells,
                            const std::vector<std::vector<std::vector<int>>>& sets) const {
  if (set_count_ != set_count || sets.size() != sets_.size()) return false;
  for (size_t j = 0; j < sets_.size(); ++j) {
    if (cells_[j] != cells[j]) return false;
    for (size_t g = 0; g < set_count_[j]; ++g)
      if (sets_[j][g] != sets[j][g]) return false;
  }
  return true;
}

bool RobustSolver::SameInputs(const RobustSolver& other) const {
  // the values' safety and progress do not depend on the type (SolveMany writes them from
  // the same parts), their scores do
  return SameScores(values_, other.values_) &&
         SameSets(other.set_count_, other.cells_, other.sets_);
}

void RobustSolver::KeepSetsOfKind(const NodeView& view) {
  kind_set_count_ = set_count_;
  kind_cells_.resize(cells_.size());
  kind_sets_.resize(sets_.size());
  for (size_t j = 0; j < sets_.size(); ++j) {
    kind_cells_[j] = cells_[j];
    kind_sets_[j].resize(std::max(kind_sets_[j].size(), set_count_[j]));
    for (size_t g = 0; g < set_count_[j]; ++g) kind_sets_[j][g] = sets_[j][g];
  }
  // what SameBeliefsAsKind compares a like node's beliefs with
  const int n = view.vehicles, types = static_cast<int>(session_.type_grid().size());
  kind_masks_.resize(size_t(n));
  kind_l1_.resize(size_t(n));
  for (int j = 0; j < n; ++j) {
    if (j == vehicle_) continue;
    kind_masks_[size_t(j)] = beliefs_->Beliefs(view.level, view.node, j).masks;
    kind_l1_[size_t(j)].resize(size_t(types));
    for (uint64_t bits = kind_masks_[size_t(j)][RobustBeliefs::kLevel1Cell] & AllTypes(types);
         bits != 0; bits &= bits - 1) {
      const int g = __builtin_ctzll(bits);
      kind_l1_[size_t(j)][size_t(g)] = beliefs_->Level1Prediction(view.level, view.node, j, g);
    }
  }
}

bool RobustSolver::SameBeliefsAsKind(const NodeView& view) const {
  const int n = view.vehicles, types = static_cast<int>(session_.type_grid().size());
  for (int j = 0; j < n; ++j) {
    if (j == vehicle_) continue;
    const ModelMasks& masks = beliefs_->Beliefs(view.level, view.node, j).masks;
    if (masks != kind_masks_[size_t(j)]) return false;
    // the cells predicting from the node alone predict here as at the kind's first node
    // (RobustBeliefs::PredictsFromNodeAlone); l1's are compared; impatient's are not known
    for (size_t m = 0; m < masks.size(); ++m)
      if (m != size_t(RobustBeliefs::kLevel1Cell) &&
          !RobustBeliefs::PredictsFromNodeAlone(int(m)) && (masks[m] & AllTypes(types)) != 0)
        return false;
    for (uint64_t bits = masks[RobustBeliefs::kLevel1Cell] & AllTypes(types); bits != 0;
         bits &= bits - 1) {
      const int g = __builtin_ctzll(bits);
      if (beliefs_->Level1Prediction(view.level, view.node, j, g) != kind_l1_[size_t(j)][size_t(g)])
        return false;
    }
  }
  return true;
}

void RobustSolver::Respond(const NodeView& view, RobustNode& out) {
  const int n = view.vehicles, i = vehicle_;
  // equation (4), then ties: the value and the reported worst cell come from the first by
  // geometric rank
  RobustChoice& choice = choice_;
  RobustResponseInto(view, i, values_, sets_, set_count_, options_.robust_inner, &choice);
  out.solution = solutions_.Store(choice.solution);
  int first = out.solution.front();
  for (int a : out.solution)
    if (session_.TrajectoryRank(i, view.first[i] + a) <
        session_.TrajectoryRank(i, view.first[i] + first))
      first = a;
  out.value = choice.worst[first];
  out.worst_cell = NoCells();
  for (int j = 0; j < n; ++j)
    if (j != i) {
      const auto [m, g] = cells_[j][choice.worst_groups[first][j]];
      out.worst_cell[j] = {static_cast<int8_t>(m), static_cast<int8_t>(g)};
    }
}

std::vector<std::unique_ptr<RobustSolver>> RobustSolver::SolveMany(
    const SolveSession& session, int vehicle, const std::vector<double>& gammas,
    const RobustOptions& options, const std::vector<const RobustBeliefs*>& beliefs) {
  std::vector<std::unique_ptr<RobustSolver>> solvers;
  for (size_t k = 0; k < gammas.size(); ++k)
    solvers.push_back(std::unique_ptr<RobustSolver>(
        new RobustSolver(session, vehicle, gammas[k], options, *beliefs[k], /*solve=*/false)));
  if (solvers.empty()) return solvers;
  // the last level together: each joint action's edge read and its safety and progress backed
  // up once, the score per type; then each solver's sets and response
  const GameTree& tree = session.tree();
  const int i = vehicle, last = tree.levels() - 1;
  const ValueRule& shared = solvers.front()->rule_;
  auto dead_end = [&](int64_t node) {
    for (auto& s : solvers) s->nodes_.Fresh(last, node).value = s->rule_.DeadEnd();
  };
  // the other vehicles' predictions at nodes like each other, shared by the solvers whose
  // families predict from the same input
  LeafPredictions shared_predictions;
  {
    const size_t cells =
        size_t(tree.vehicle_count()) * beliefs.front()->cell_models().size() * session.type_grid().size();
    shared_predictions.by_cell.resize(cells);
    shared_predictions.used.assign(cells, 0);
  }
  // nodes like each other (GameTree::LikeNode) one after another: their edges have the same
  // values, computed at the first and kept in the solvers' buffers for the others (their
  // beliefs may differ: each has its own sets and response)
  int64_t values_of = -1;  // the first node of the kind whose values the buffers hold
  LocalIndexTable locals;
  std::vector<char> collected;
  // in kind order the nodes' beliefs are scattered reads: each solver's about every other
  // vehicle asked for ahead, their indices 2 * kAhead nodes and their records kAhead before
  constexpr size_t kAhead = 4;
  const ConstSpan<uint32_t> order = tree.nodes_by_kind(last);
  const int n = tree.vehicle_count();
  auto prefetch = [&](size_t position) {
    const bool index = position + 2 * kAhead < order.size();
    const bool record = position + kAhead < order.size();
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      for (const RobustBeliefs* b : beliefs) {
        if (index) b->PrefetchBeliefIndex(last, order[position + 2 * kAhead], j);
        if (record) b->PrefetchBeliefRecord(last, order[position + kAhead], j);
      }
    }
  };
  for (size_t position = 0; position < order.size(); ++position) {
    prefetch(position);
    const int64_t node = order[position];
    const int64_t kind = tree.LikeNode(last, node);
    const NodeView view = MakeNodeView(tree, last, node);
    if (view.actions == 0) {
      dead_end(node);
      continue;
    }
    locals.Fit(view);
    if (kind != values_of) {
      values_of = kind;
      shared_predictions.Clear();
      for (auto& s : solvers) s->values_.resize(view.actions);
      for (int64_t e = 0; e < view.actions; ++e) {
        // LeafEdgeValue's operations, its type-free parts once
        const LeafEdgeParts parts(tree, shared, view.utility_row + e, i,
                                  view.first[i] + locals.Local(e, i));
        for (auto& s : solvers) parts.WriteFor(s->rule_, &s->values_[e]);
      }
    }
    const bool first_of_kind = kind == node;
    // (whether each solver's sets and cells are this node's: SameInputs compares them)
    collected.assign(solvers.size(), 0);
    for (size_t k = 0; k < solvers.size(); ++k) {
      RobustSolver& s = *solvers[k];
      if (!first_of_kind && s.SameBeliefsAsKind(view)) {
        // the values and the beliefs of the kind's first node, so its sets: its response
        s.nodes_.Share(last, view.node, values_of);
        continue;
      }
      s.CollectSets(view, &shared_predictions);
      collected[k] = 1;
      if (!first_of_kind && s.SameSets(s.kind_set_count_, s.kind_cells_, s.kind_sets_)) {
        // the values and the sets of the kind's first node: its response, shared
        s.nodes_.Share(last, view.node, values_of);
        continue;
      }
      RobustNode& out = s.nodes_.Fresh(last, view.node);
      if (k > 0 && collected[k - 1] && s.SameInputs(*solvers[k - 1])) {
        // the previous type's scores and predicted sets, bit for bit: it responded as this
        // one would, so its response is copied
        const RobustNode& previous = solvers[k - 1]->nodes_.at(last, view.node);
        out.value = previous.value;
        out.solution = s.solutions_.Store(previous.solution.begin(), previous.solution.size());
        out.worst_cell = previous.worst_cell;
      } else {
        s.Respond(view, out);
      }
      if (first_of_kind) s.KeepSetsOfKind(view);
    }
  }
  // the levels above, one solver at a time
  for (auto& s : solvers)
    SolveLevelsBottomUp(tree, last, [&](int level, int64_t node) { s->SolveNode(level, node); });
  return solvers;
}

RobustChoice RobustResponse(const NodeView& view, int i, const std::vector<PathValue>& value,
                            const std::vector<std::vector<std::vector<int>>>& groups,
                            RobustInner inner_op) {
  std::array<size_t, kMaxVehicles> count{};
  for (size_t j = 0; j < groups.size() && j < count.size(); ++j) count[j] = groups[j].size();
  RobustChoice out;
  RobustResponseInto(view, i, value, groups, count, inner_op, &out);
  return out;
}

namespace {

// the inner operator over the values `each` visits, in its order (a template parameter, so
// the max and min paths carry no mean's sums and no operator tests in the innermost loop)
template <RobustInner kInner, typename Each>
PathValue InnerOver(Each&& each) {
  PathValue inner{0, 0,
                  kInner == RobustInner::kMin ? std::numeric_limits<double>::infinity()
                                              : -std::numeric_limits<double>::infinity()};
  PathValue sum{0, 0, 0};
  int count = 0;
  each([&](const PathValue& v) {
    if (kInner == RobustInner::kMean) {
      sum.safety += v.safety;
      sum.progress += v.progress;
      sum.score += v.score;
      ++count;
    } else if (kInner == RobustInner::kMax ? v.score > inner.score : v.score < inner.score) {
      inner = v;
    }
  });
  if (kInner == RobustInner::kMean)
    inner = PathValue{sum.safety / count, sum.progress / count, sum.score / count};
  return inner;
}

// The other vehicles' predicted sets at a node, walked cell combination by combination: for
// one own action, the inner operator over each combination's joint predicted actions.
class CellCombinations {
 public:
  CellCombinations(const NodeView& view, int i,
                   const std::vector<std::vector<std::vector<int>>>& groups,
                   const std::array<size_t, kMaxVehicles>& group_count)
      : groups_(groups), group_count_(group_count) {
    for (int j = 0; j < view.vehicles; ++j)
      if (j != i) others_[other_count_++] = j;
    for (int k = 0; k < other_count_; ++k) strides_[k] = view.stride[others_[k]];
  }
  int other_count() const { return other_count_; }
  int other(int k) const { return others_[k]; }

  // consider(inner, combination) for every combination of the others' sets, in order, the
  // inner operator taken over value[own + the combination's joint actions]
  template <RobustInner kInner, typename Consider>
  void ForEach(const std::vector<PathValue>& value, int64_t own, Consider&& consider) {
    std::array<size_t, kMaxVehicles> combo{};
    // one other vehicle (two-vehicle games): each of its sets in turn, without the odometers
    // of the general loop, which visits the same values in the same order
    if (other_count_ == 1 && group_count_[others_[0]] > 0) {
      const int j = others_[0];
      for (combo[0] = 0; combo[0] < group_count_[j]; ++combo[0]) {
        const std::vector<int>& set = groups_[j][combo[0]];
        consider(InnerOver<kInner>([&](auto&& visit) {
                   for (int b : set) visit(value[own + b * strides_[0]]);
                 }),
                 combo);
      }
      return;
    }
    for (int k = 0; k < other_count_; ++k) Point(k, 0);
    while (true) {
      // inner operator over the product of this combination's predicted actions
      consider(InnerOver<kInner>([&](auto&& visit) {
                 std::array<size_t, kMaxVehicles> pick{};
                 while (true) {
                   int64_t e = own;
                   for (int k = 0; k < other_count_; ++k) e += members_[k][pick[k]] * strides_[k];
                   visit(value[e]);
                   int k = 0;
                   for (; k < other_count_; ++k) {
                     if (++pick[k] < sizes_[k]) break;
                     pick[k] = 0;
                   }
                   if (k == other_count_) break;
                 }
               }),
               combo);
      int k = 0;
      for (; k < other_count_; ++k) {
        if (++combo[k] < group_count_[others_[k]]) {
          Point(k, combo[k]);
          break;
        }
        combo[k] = 0;
        Point(k, 0);
      }
      if (k == other_count_) break;
    }
  }

 private:
  // the current combination's predicted set of the k-th other vehicle
  void Point(int k, size_t group) {
    const std::vector<int>& set = groups_[others_[k]][group];
    members_[k] = set.data();
    sizes_[k] = set.size();
  }

  const std::vector<std::vector<std::vector<int>>>& groups_;
  const std::array<size_t, kMaxVehicles>& group_count_;
  std::array<int, kMaxVehicles> others_{};
  int other_count_ = 0;
  std::array<int64_t, kMaxVehicles> strides_{};
  // the current combination's predicted sets, one per other vehicle, as pointers and sizes
  // (re-pointed when the combination moves on)
  std::array<const int*, kMaxVehicles> members_{};
  std::array<size_t, kMaxVehicles> sizes_{};
};

// RobustResponseInto for one inner operator
template <RobustInner kInner>
void RobustResponseFor(const NodeView& view, int i, const std::vector<PathValue>& value,
                       const std::vector<std::vector<std::vector<int>>>& groups,
                       const std::array<size_t, kMaxVehicles>& group_count, RobustChoice* choice) {
  CellCombinations cells(view, i, groups, group_count);
  RobustChoice& out = *choice;
  out.solution.clear();
  out.worst.resize(view.count[i]);
  out.worst_groups.resize(view.count[i]);
  double best_score = -std::numeric_limits<double>::infinity();
  for (int a = 0; a < view.count[i]; ++a) {
    const int64_t own = int64_t(a) * view.stride[i];  // WithLocal(0, i, a)
    PathValue worst{0, 0, std::numeric_limits<double>::infinity()};
    bool have = false;
    // the inf over cells: keep the first combination that attains it
    cells.ForEach<kInner>(value, own, [&](const PathValue& inner, const std::array<size_t, kMaxVehicles>& combo) {
      if (have && !(inner.score < worst.score - kTie)) return;
      worst = inner;
      out.worst_groups[a].fill(-1);
      for (int k = 0; k < cells.other_count(); ++k)
        out.worst_groups[a][cells.other(k)] = static_cast<int>(combo[k]);
      have = true;
    });
    out.worst[a] = worst;
    best_score = std::max(best_score, worst.score);
  }
  for (int a = 0; a < view.count[i]; ++a)
    if (out.worst[a].score >= best_score - kTie) out.solution.push_back(a);
}

}  // namespace

void RobustResponseInto(const NodeView& view, int i, const std::vector<PathValue>& value,
                        const std::vector<std::vector<std::vector<int>>>& groups,
                        const std::array<size_t, kMaxVehicles>& group_count, RobustInner inner_op,
                        RobustChoice* choice) {
  switch (inner_op) {
    case RobustInner::kMax:
      return RobustResponseFor<RobustInner::kMax>(view, i, value, groups, group_count, choice);
    case RobustInner::kMin:
      return RobustResponseFor<RobustInner::kMin>(view, i, value, groups, group_count, choice);
    case RobustInner::kMean:
      return RobustResponseFor<RobustInner::kMean>(view, i, value, groups, group_count, choice);
  }
}

RobustSolver& RobustFor(SolveSession& session, int vehicle, double gamma,
                        const RobustOptions& options) {
  RobustCache& cache = session.Cache<RobustCache>();
  const RobustKey k{vehicle, gamma, options.Tuple()};
  auto it = cache.solvers.find(k);
  if (it == cache.solvers.end()) {
    session.RequireWritable("a robust solver");
    RobustBeliefs& beliefs = RobustBeliefsFor(session, gamma, options);
    for (int j = 0; j < session.tree().vehicle_count(); ++j) {
      if (j == vehicle) continue;
      beliefs.Prepare(j);
      beliefs.Fill(j);
    }
    auto solver = std::make_unique<RobustSolver>(session, vehicle, gamma, options, beliefs);
    it = cache.solvers.emplace(k, std::move(solver)).first;
  }
  return *it->second;
}

void SolveRobustAhead(SolveSession& session, const std::vector<RobustRequest>& requests,
                      int threads, const std::function<bool()>& stop) {
  RobustCache& cache = session.Cache<RobustCache>();
  const int n = session.tree().vehicle_count();
  const std::vector<double>& grid = session.type_grid();
  // the solvers not held yet, each once, and the (beliefs, vehicle) pairs they read
  std::vector<RobustRequest> todo;
  std::vector<RobustBeliefs*> todo_beliefs;
  std::vector<std::pair<RobustBeliefs*, int>> fills;
  std::vector<LevelKRequest> level1;
  std::vector<std::vector<double>> profiles;
  std::vector<std::pair<StepSafetyReference, int>> step_safety;
  for (const RobustRequest& r : requests) {
    const RobustKey key{r.vehicle, r.gamma, r.options.Tuple()};
    if (cache.solvers.count(key)) continue;
    bool listed = false;
    for (const RobustRequest& t : todo)
      listed |= RobustKey{t.vehicle, t.gamma, t.options.Tuple()} == key;
    if (listed) continue;
    todo.push_back(r);
    RobustBeliefs* beliefs = &RobustBeliefsFor(session, r.gamma, r.options);
    todo_beliefs.push_back(beliefs);
    for (int j = 0; j < n; ++j) {
      if (j == r.vehicle || beliefs->filled(j)) continue;
      const std::pair<RobustBeliefs*, int> fill{beliefs, j};
      if (std::find(fills.begin(), fills.end(), fill) != fills.end()) continue;
      fills.push_back(fill);
      for (double type : grid) {
        level1.push_back({j, type, RobustLevel1Options(r.options)});
        profiles.push_back(RobustCellProfile(n, r.gamma, j, type));
      }
      const std::pair<StepSafetyReference, int> safety{r.options.step_safety, j};
      if (std::find(step_safety.begin(), step_safety.end(), safety) == step_safety.end())
        step_safety.push_back(safety);
    }
  }
  if (todo.empty()) return;
  // what the cells predict from: the level-1 solvers, the equilibria, the step safety
  SolveLevelKAhead(session, level1, threads, stop);
  if (stop && stop()) return;
  SolveEquilibria(session, profiles, threads, stop);
  if (stop && stop()) return;
  if (!FillStepSafetyAhead(session, step_safety, threads, stop)) return;
  // the beliefs, one task per (family, vehicle), once what they read is in place (stopped
  // before the level-1 solvers or equilibria were all there, Prepare would solve the rest
  // here: return instead)
  if (stop && stop()) return;
  for (const auto& [beliefs, j] : fills) beliefs->Prepare(j);
  ParallelFor(fills.size(), threads,
              [&](size_t t, int) { fills[t].first->Fill(fills[t].second); }, stop);
  // stopped before every belief was filled: the solvers must not read a partial one
  for (const auto& [beliefs, j] : fills)
    if (!beliefs->filled(j)) return;
  // then the solvers: one task per vehicle and options with all its types (SolveMany shares
  // their last level's edge reads)
  const SolveSession& reader = session;
  BuildSolversInGroups<RobustSolver>(
      todo, threads, stop,
      [&](size_t, const std::vector<size_t>& group) {
        std::vector<double> gammas;
        std::vector<const RobustBeliefs*> beliefs;
        for (size_t r : group) {
          gammas.push_back(todo[r].gamma);
          beliefs.push_back(todo_beliefs[r]);
        }
        const RobustRequest& first = todo[group.front()];
        return RobustSolver::SolveMany(reader, first.vehicle, gammas, first.options, beliefs);
      },
      [&](const RobustRequest& r, std::unique_ptr<RobustSolver> solver) {
        cache.solvers.emplace(RobustKey{r.vehicle, r.gamma, r.options.Tuple()}, std::move(solver));
      });
}

}  // namespace gdch
