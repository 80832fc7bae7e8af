#include "core/model/robust.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>

#include "core/model/automaton.h"
#include "core/model/level_k.h"
#include "core/model/one_step_response.h"
#include "core/model/satisficing.h"
#include "core/model/subgame_perfect.h"

namespace gdch {
namespace {

constexpr double kTie = 1e-9;

using RobustKey = std::tuple<int, double, decltype(ModelOptions{}.Tuple())>;
struct RobustCache {
  explicit RobustCache(const GameTree&) {}
  std::map<RobustKey, std::unique_ptr<RobustSolver>> solvers;
};

std::string Key(double gamma, const ModelOptions& o) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g/", gamma);
  return buf + o.Key();
}

}  // namespace

const std::vector<std::string>& RobustSolver::CellModels() {
  static const std::vector<std::string> m = {"ac", "nac", "l1", "sspe", "mspe"};
  return m;
}

RobustSolver::RobustSolver(SolveSession& session, int vehicle, double gamma,
                           const ModelOptions& options)
    : session_(session),
      vehicle_(vehicle),
      gamma_(gamma),
      options_(options),
      rule_(session.tree().scenario().game, gamma),
      nodes_(session.tree()) {
  // beliefs about a vehicle do not depend on who holds them, only on gamma_R and the options
  beliefs_ = &session.Cache<ConsistentCellTracker>("robust_beliefs/" + Key(gamma, options));
  test_ = [this](int level, int64_t node, int j, int m, int g, int observed) {
    const std::vector<int>& p = PredictKept(level, node, nullptr, j, m, g);
    if (options_.belief_rule == BeliefRule::kTrajectory)
      return std::binary_search(p.begin(), p.end(), observed);
    const NodeView view = MakeNodeView(session_.tree(), level, node);
    const auto& maneuvers = NodeManeuvers(session_.tree(), view, j);
    for (int a : p)
      if (maneuvers[a] == maneuvers[observed]) return true;
    return false;
  };
  const GameTree& tree = session.tree();
  cell_spne_.assign(size_t(tree.vehicle_count()) * session.type_grid().size(), nullptr);
  int64_t offset = 0;
  for (int level = 0; level < tree.levels(); ++level) {
    level_offset_.push_back(offset);
    offset += tree.node_count(level);
  }
  for (int level = tree.levels() - 1; level >= 0; --level)
    for (int64_t node = 0; node < tree.node_count(level); ++node) SolveNode(level, node);
}

const std::vector<int>& RobustSolver::PredictKept(int level, int64_t node, const NodeView* view,
                                                  int j, int m, int g) {
  if (level + 1 == session_.tree().levels()) {
    if (view) {
      PredictInto(*view, j, m, g, &scratch_);
    } else {
      PredictInto(MakeNodeView(session_.tree(), level, node), j, m, g, &scratch_);
    }
    return scratch_;
  }
  const uint64_t cells = CellModels().size() * session_.type_grid().size();
  const uint64_t key =
      ((uint64_t(level_offset_[level] + node) * session_.tree().vehicle_count() + j) * cells) +
      uint64_t(m) * session_.type_grid().size() + g;
  auto it = kept_.find(key);
  if (it == kept_.end())
    it = kept_
             .emplace(key, view ? Predict(*view, j, m, g)
                                : Predict(MakeNodeView(session_.tree(), level, node), j, m, g))
             .first;
  return it->second;
}

std::vector<int> RobustSolver::Predict(int level, int64_t node, int j, int m, int g) {
  return Predict(MakeNodeView(session_.tree(), level, node), j, m, g);
}

std::vector<int> RobustSolver::Predict(const NodeView& view, int j, int m, int g) {
  std::vector<int> out;
  PredictInto(view, j, m, g, &out);
  return out;
}

void RobustSolver::PredictInto(const NodeView& view, int j, int m, int g, std::vector<int>* out) {
  const GameTree& tree = session_.tree();
  const double type = session_.type_grid()[g];
  switch (m) {
    case 0:
    case 1: {
      const auto& safety = session_.StepSafety(options_.step_safety, view.level, view.node, j);
      AutomatonActionsInto(m == 0 ? Automaton::kAccommodating : Automaton::kNonAccommodating,
                           safety, NodeManeuvers(tree, view, j), type, out);
      return;
    }
    case 2: {
      ModelOptions l1;
      l1.belief_rule = options_.belief_rule;
      l1.step_safety = options_.step_safety;
      const std::vector<int>& s =
          LevelKFor(session_, j, type, l1).At(view.level, view.node).solution;
      out->assign(s.begin(), s.end());
      return;
    }
    default: {
      // the equilibrium cells: j has the cell's type, everyone else the robust agent's own;
      // the solved profile is looked up once per cell
      const SubgamePerfect*& spne = cell_spne_[size_t(j) * session_.type_grid().size() + g];
      if (!spne) {
        std::vector<double> types(tree.vehicle_count(), gamma_);
        types[j] = type;
        spne = &SpneFor(session_, types);
      }
      if (m == 3)
        SafetySatisfiedInto(*spne, view, j, out);
      else
        ManeuverSatisfiedInto(*spne, view, j, out);
    }
  }
}

const CellMasks& RobustSolver::Beliefs(int level, int64_t node, int other) {
  return beliefs_->At(level, node, other, static_cast<int>(CellModels().size()), test_);
}

void RobustSolver::SolveNode(int level, int64_t node) {
  const GameTree& tree = session_.tree();
  const int n = tree.vehicle_count(), i = vehicle_;
  const NodeView view = MakeNodeView(tree, level, node);
  RobustNode& out = nodes_.at(level, node);
  if (view.actions == 0) {
    out.value = rule_.DeadEnd();
    return;
  }
  const int types = static_cast<int>(session_.type_grid().size());
  const int models = static_cast<int>(CellModels().size());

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
      const CellMasks& masks = Beliefs(level, node, j);
      for (int m = 0; m < models; ++m) {
        for (int g = 0; g < types; ++g) {
          if (!(masks.masks[m] >> g & 1)) continue;
          const std::vector<int>& p = PredictKept(level, node, &view, j, m, g);
          if (std::find(sets[j].begin(), sets[j].begin() + distinct, p) !=
              sets[j].begin() + distinct)
            continue;
          if (distinct == sets[j].size()) sets[j].emplace_back();
          sets[j][distinct++] = p;
          cells[j].push_back({m, g});
        }
      }
    }
    set_count_[j] = distinct;
  }

  // every joint action's value for the robust agent, its own robust play continuing below
  const bool last = level + 1 == tree.levels();
  const ChildIndex children = last ? ChildIndex{} : MakeChildIndex(tree, view);
  // fitted here and read only in the loop below, which solves nothing else, so the
  // thread's table is not refitted underneath it by a nested solver
  thread_local LocalIndexTable locals;
  locals.Fit(view);
  std::vector<PathValue>& value = values_;
  value.resize(view.actions);
  for (int64_t e = 0; e < view.actions; ++e) {
    const PathValue child =
        last ? PathValue{} : nodes_.at(level + 1, ChildAt(children, view, locals, e)).value;
    value[e] = EdgeValueAt(tree, rule_, view, locals, e, i, child);
  }

  // equation (6), then ties: the value and the reported worst cell come from the first by
  // geometric rank
  RobustChoice& choice = choice_;
  RobustResponseInto(view, i, value, sets, set_count_, options_.robust_inner, &choice);
  out.solution = choice.solution;
  int first = out.solution.front();
  for (int a : out.solution)
    if (session_.TrajectoryRank(i, view.first[i] + a) <
        session_.TrajectoryRank(i, view.first[i] + first))
      first = a;
  out.value = choice.worst[first];
  out.worst_cell.assign(n, {-1, -1});
  for (int j = 0; j < n; ++j)
    if (j != i) out.worst_cell[j] = cells[j][choice.worst_groups[first][j]];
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

void RobustResponseInto(const NodeView& view, int i, const std::vector<PathValue>& value,
                        const std::vector<std::vector<std::vector<int>>>& groups,
                        const std::array<size_t, kMaxVehicles>& group_count, RobustInner inner_op,
                        RobustChoice* choice) {
  const int n = view.vehicles;
  std::array<int, kMaxVehicles> others{};
  int other_count = 0;
  for (int j = 0; j < n; ++j)
    if (j != i) others[other_count++] = j;
  RobustChoice& out = *choice;
  out.solution.clear();
  out.worst.resize(view.count[i]);
  out.worst_groups.resize(view.count[i]);
  double best_score = -std::numeric_limits<double>::infinity();
  // the current combination's predicted sets, one per other vehicle, as pointers and sizes
  // (re-pointed when the combination moves on)
  std::array<const int*, kMaxVehicles> members{};
  std::array<size_t, kMaxVehicles> sizes{};
  std::array<int64_t, kMaxVehicles> strides{};
  for (int k = 0; k < other_count; ++k) strides[k] = view.stride[others[k]];
  auto point = [&](int k, size_t group) {
    const std::vector<int>& set = groups[others[k]][group];
    members[k] = set.data();
    sizes[k] = set.size();
  };
  for (int a = 0; a < view.count[i]; ++a) {
    const int64_t own = view.WithLocal(0, i, a);
    PathValue worst{0, 0, std::numeric_limits<double>::infinity()};
    std::array<size_t, kMaxVehicles> combo{};
    for (int k = 0; k < other_count; ++k) point(k, 0);
    bool have = false;
    while (true) {
      // inner operator over the product of this combination's predicted actions
      PathValue inner{0, 0,
                      inner_op == RobustInner::kMin ? std::numeric_limits<double>::infinity()
                                                    : -std::numeric_limits<double>::infinity()};
      PathValue sum{0, 0, 0};
      int count = 0;
      std::array<size_t, kMaxVehicles> pick{};
      while (true) {
        int64_t e = own;
        for (int k = 0; k < other_count; ++k) e += members[k][pick[k]] * strides[k];
        const PathValue& v = value[e];
        if (inner_op == RobustInner::kMax ? v.score > inner.score : v.score < inner.score)
          inner = v;
        sum.safety += v.safety;
        sum.progress += v.progress;
        sum.score += v.score;
        ++count;
        int k = 0;
        for (; k < other_count; ++k) {
          if (++pick[k] < sizes[k]) break;
          pick[k] = 0;
        }
        if (k == other_count) break;
      }
      if (inner_op == RobustInner::kMean)
        inner = PathValue{sum.safety / count, sum.progress / count, sum.score / count};
      // the inf over cells: keep the first combination that attains it
      if (!have || inner.score < worst.score - kTie) {
        worst = inner;
        out.worst_groups[a].fill(-1);
        for (int k = 0; k < other_count; ++k)
          out.worst_groups[a][others[k]] = static_cast<int>(combo[k]);
        have = true;
      }
      int k = 0;
      for (; k < other_count; ++k) {
        if (++combo[k] < group_count[others[k]]) {
          point(k, combo[k]);
          break;
        }
        combo[k] = 0;
        point(k, 0);
      }
      if (k == other_count) break;
    }
    out.worst[a] = worst;
    best_score = std::max(best_score, worst.score);
  }
  for (int a = 0; a < view.count[i]; ++a)
    if (out.worst[a].score >= best_score - kTie) out.solution.push_back(a);
}

RobustSolver& RobustFor(SolveSession& session, int vehicle, double gamma,
                        const ModelOptions& options) {
  RobustCache& cache = session.Cache<RobustCache>("robust");
  const RobustKey k{vehicle, gamma, options.Tuple()};
  auto it = cache.solvers.find(k);
  if (it == cache.solvers.end()) {
    auto solver = std::make_unique<RobustSolver>(session, vehicle, gamma, options);
    it = cache.solvers.emplace(k, std::move(solver)).first;
  }
  return *it->second;
}

}  // namespace gdch
