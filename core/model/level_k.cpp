#include "core/model/level_k.h"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <memory>

#include "core/model/automaton.h"
#include "core/model/one_step_response.h"
#include "core/model/subgame_perfect.h"

namespace gdch {
namespace {

constexpr double kTie = 1e-9;

using LevelKKey = std::tuple<int, double, decltype(ModelOptions{}.Tuple())>;
struct LevelKCache {
  explicit LevelKCache(const GameTree&) {}
  std::map<LevelKKey, std::unique_ptr<LevelKSolver>> solvers;
};

// the beliefs about level-0 (or level-(k-1)) agents depend on the rule, not on the observer
ModelOptions BeliefKey(const ModelOptions& o) {
  ModelOptions k;
  k.level = o.level;
  k.belief_rule = o.belief_rule;
  k.step_safety = o.step_safety;
  k.response = o.level > 1 ? o.response : LevelKResponse::kPairs;
  return k;
}

PathValue Mean(const std::vector<PathValue>& values) {
  PathValue m{0, 0, 0};
  for (const PathValue& v : values) {
    m.safety += v.safety;
    m.progress += v.progress;
    m.score += v.score;
  }
  const double n = values.empty() ? 1.0 : static_cast<double>(values.size());
  return PathValue{m.safety / n, m.progress / n, m.score / n};
}

}  // namespace

std::vector<std::string> LevelKCellModels(int level_k) {
  if (level_k <= 1) return {"ac", "nac"};
  return {"l" + std::to_string(level_k - 1)};
}

LevelKSolver::LevelKSolver(SolveSession& session, int vehicle, double gamma,
                           const ModelOptions& options)
    : session_(session),
      vehicle_(vehicle),
      options_(options),
      rule_(session.tree().scenario().game, gamma),
      nodes_(session.tree()) {
  beliefs_ = &session.Cache<ConsistentCellTracker>("levelk_beliefs/" + BeliefKey(options).Key());
  believed_ =
      &session.Cache<BelievedActions>("levelk_believed/" + BeliefKey(options).Key()).by_vehicle;
  const std::vector<double>& grid = session.type_grid();
  const ModelOptions opts = options_;
  SolveSession* s = &session;
  // is cell (model m, type g) consistent with `observed` played by j at the node?
  test_ = [s, opts, &grid](int level, int64_t node, int j, int m, int g, int observed) {
    if (opts.level <= 1) {
      const NodeView view = MakeNodeView(s->tree(), level, node);
      const std::vector<float>& safety = s->StepSafety(opts.step_safety, level, node, j);
      const Automaton a = m == 0 ? Automaton::kAccommodating : Automaton::kNonAccommodating;
      return AutomatonConsistent(a, safety, NodeManeuvers(s->tree(), view, j), grid[g], observed,
                                 opts.belief_rule);
    }
    ModelOptions lower = opts;
    lower.level = opts.level - 1;
    const LevelKNode& r = LevelKFor(*s, j, grid[g], lower).At(level, node);
    if (opts.belief_rule == BeliefRule::kTrajectory)
      return std::binary_search(r.solution.begin(), r.solution.end(), observed);
    const NodeView view = MakeNodeView(s->tree(), level, node);
    const auto& maneuvers = NodeManeuvers(s->tree(), view, j);
    for (int a : r.solution)
      if (maneuvers[a] == maneuvers[observed]) return true;
    return false;
  };
  // bottom-up: every node's value needs its children's
  const GameTree& tree = session.tree();
  for (int level = tree.levels() - 1; level >= 0; --level)
    for (int64_t node = 0; node < tree.node_count(level); ++node) SolveNode(level, node);
}

const CellMasks& LevelKSolver::Beliefs(int level, int64_t node, int other) {
  return beliefs_->At(level, node, other, options_.level <= 1 ? 2 : 1, test_);
}

const std::vector<char>& LevelKSolver::Believed(int level, int64_t node, int j) {
  // the same for every observer and type: kept in the session (empty until computed; a node
  // that is asked about has actions, so its flags are never empty)
  std::vector<char>& flags = (*believed_)[j].at(level, node);
  if (!flags.empty()) return flags;
  const GameTree& tree = session_.tree();
  const NodeView view = MakeNodeView(tree, level, node);
  flags.assign(view.count[j], 0);
  const CellMasks& masks = Beliefs(level, node, j);
  const std::vector<double>& grid = session_.type_grid();
  // the automata's inputs are the same for every type
  const std::vector<Maneuver>* maneuvers = nullptr;
  const std::vector<float>* safety = nullptr;
  if (options_.level <= 1) {
    maneuvers = &NodeManeuvers(tree, view, j);
    safety = &session_.StepSafety(options_.step_safety, level, node, j);
  }
  std::vector<int> actions;
  for (size_t g = 0; g < grid.size(); ++g) {
    if (options_.level <= 1) {
      for (int m = 0; m < 2; ++m) {
        if (!(masks.masks[m] >> g & 1)) continue;
        const Automaton a = m == 0 ? Automaton::kAccommodating : Automaton::kNonAccommodating;
        AutomatonActionsInto(a, *safety, *maneuvers, grid[g], &actions);
        for (int x : actions) flags[x] = 1;
      }
    } else if (masks.masks[0] >> g & 1) {
      ModelOptions lower = options_;
      lower.level = options_.level - 1;
      for (int x : LevelKFor(session_, j, grid[g], lower).At(level, node).solution) flags[x] = 1;
    }
  }
  return flags;
}

void LevelKSolver::SolveNode(int level, int64_t node) {
  const GameTree& tree = session_.tree();
  const int n = tree.vehicle_count(), i = vehicle_;
  const NodeView view = MakeNodeView(tree, level, node);
  LevelKNode& out = nodes_.at(level, node);
  if (view.actions == 0) {
    out.value = rule_.DeadEnd();
    return;
  }
  std::array<const std::vector<char>*, kMaxVehicles> believed{};
  for (int j = 0; j < n; ++j)
    if (j != i) believed[j] = &Believed(level, node, j);
  const bool last = level + 1 == tree.levels();
  const ChildIndex children = last ? ChildIndex{} : MakeChildIndex(tree, view);

  // value of every joint action whose others' parts are believed
  // (a buffer of the solver's, reused: SolveNode is never re-entered, what it calls solves
  // other solvers)
  std::vector<Pair>& pairs = pairs_;
  pairs.clear();
  // fitted here and read only in the loop below, which solves nothing else, so the
  // thread's table is not refitted underneath it by a nested solver
  thread_local LocalIndexTable locals;
  locals.Fit(view);
  for (int64_t e = 0; e < view.actions; ++e) {
    bool ok = true;
    for (int j = 0; j < n && ok; ++j)
      if (j != i) ok = (*believed[j])[locals.Local(e, j)] != 0;
    if (!ok) continue;
    const PathValue child =
        last ? PathValue{} : nodes_.at(level + 1, ChildAt(children, view, locals, e)).value;
    pairs.push_back({e, EdgeValueAt(tree, rule_, view, locals, e, i, child)});
  }

  // the pair (or action) that sets the value when several tie: the geometric key decides
  auto earlier = [&](int64_t a, int64_t b) { return session_.KeyLess(view, a, b); };
  std::vector<int>& solution = solution_;
  solution.clear();
  switch (options_.response) {
    case LevelKResponse::kPairs: {
      // equation (3): the best (own, believed) pairs
      const Pair* best = nullptr;
      for (const Pair& p : pairs)
        if (!best || p.value.score > best->value.score + kTie ||
            (p.value.score >= best->value.score - kTie && earlier(p.action, best->action)))
          best = &p;
      for (const Pair& p : pairs)
        if (p.value.score >= best->value.score - kTie) solution.push_back(view.Local(i, p.action));
      out.value = best->value;
      break;
    }
    case LevelKResponse::kExpected: {
      // best response to the uniform mixture over the believed joint actions of the others
      std::vector<std::vector<PathValue>> by_own(view.count[i]);
      for (const Pair& p : pairs) by_own[view.Local(i, p.action)].push_back(p.value);
      double top = -std::numeric_limits<double>::infinity();
      for (const auto& v : by_own)
        if (!v.empty()) top = std::max(top, Mean(v).score);
      bool first = true;
      for (int a = 0; a < view.count[i]; ++a) {
        if (by_own[a].empty() || Mean(by_own[a]).score < top - kTie) continue;
        solution.push_back(a);
        if (first) out.value = Mean(by_own[a]);
        first = false;
      }
      break;
    }
    case LevelKResponse::kUnion: {
      // the best responses to each believed joint action of the others, united
      std::map<int64_t, std::vector<const Pair*>> by_others;
      for (const Pair& p : pairs) by_others[view.WithLocal(p.action, i, 0)].push_back(&p);
      std::vector<PathValue> bests;
      for (const auto& [others, list] : by_others) {
        double top = -std::numeric_limits<double>::infinity();
        for (const Pair* p : list) top = std::max(top, p->value.score);
        bool first = true;
        for (const Pair* p : list) {
          if (p->value.score < top - kTie) continue;
          solution.push_back(view.Local(i, p->action));
          if (first) bests.push_back(p->value);
          first = false;
        }
      }
      out.value = Mean(bests);
      break;
    }
  }
  std::sort(solution.begin(), solution.end());
  solution.erase(std::unique(solution.begin(), solution.end()), solution.end());
  // an exact-size copy: the nodes' solutions live as long as the solver
  out.solution.assign(solution.begin(), solution.end());
}

LevelKSolver& LevelKFor(SolveSession& session, int vehicle, double gamma,
                        const ModelOptions& options) {
  LevelKCache& cache = session.Cache<LevelKCache>("levelk");
  const LevelKKey k{vehicle, gamma, options.Tuple()};
  auto it = cache.solvers.find(k);
  if (it == cache.solvers.end()) {
    // construct first, then insert: the constructor may build lower-level solvers recursively
    auto solver = std::make_unique<LevelKSolver>(session, vehicle, gamma, options);
    it = cache.solvers.emplace(k, std::move(solver)).first;
  }
  return *it->second;
}

}  // namespace gdch
