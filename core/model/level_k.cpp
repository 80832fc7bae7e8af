#include "core/model/level_k.h"

#include "core/model/impatient.h"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <memory>

#include "core/base/parallel_for.h"
#include "core/model/one_step_response.h"
#include "core/model/solver_groups.h"
#include "core/model/edge_value.h"
#include "core/tree/like_nodes.h"

namespace gdch {
namespace {

constexpr double kTie = 1e-9;

using LevelKKey = std::tuple<int, double, decltype(LevelKOptions{}.Tuple())>;
struct LevelKCache {
  explicit LevelKCache(const GameTree&) {}
  std::map<LevelKKey, std::unique_ptr<LevelKSolver>> solvers;
};

// SolveSession::KeyLess as one integer per joint action of a node: each vehicle's geometric
// rank in as many bits as its count at the node needs, vehicles by id, the first most
// significant, so Key(a) < Key(b) exactly when KeyLess(view, a, b). packed() is false when
// the ranks do not fit in 64 bits.
class TieKeys {
 public:
  TieKeys(const SolveSession& session, const NodeView& view) : session_(session), view_(view) {
    int bits = 0;
    for (int r = view.vehicles - 1; r >= 0; --r) {
      const int v = session.id_order()[r];
      int width = 0;
      while (width < 32 && (int64_t{1} << width) < view.count[v]) ++width;
      shift_[v] = width == 0 ? -1 : bits;
      bits += width;
    }
    packed_ = bits <= 64;
  }
  bool packed() const { return packed_; }
  uint64_t Key(const LocalIndexTable& locals, int64_t action) const {
    uint64_t key = 0;
    for (int v = 0; v < view_.vehicles; ++v)
      if (shift_[v] >= 0)
        key |= uint64_t(session_.TrajectoryRank(v, view_.first[v] + locals.Local(action, v)))
               << shift_[v];
    return key;
  }

 private:
  const SolveSession& session_;
  const NodeView& view_;
  std::array<int, kMaxVehicles> shift_{};
  bool packed_ = true;
};

// is every other vehicle's part of joint action e (of the view `locals` is fitted to)
// believed? (believed[j]: j's flags by local index; vehicle i's own entry unused)
bool AllOthersBelieved(const std::array<BelievedFlags, kMaxVehicles>& believed,
                       const LocalIndexTable& locals, int64_t e, int n, int i) {
  for (int j = 0; j < n; ++j)
    if (j != i && !believed[j][size_t(locals.Local(e, j))]) return false;
  return true;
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

std::vector<std::string> LevelKCellModels(const LevelKOptions& options, int levels) {
  if (options.level > 1) return {"l" + std::to_string(options.level - 1)};
  std::vector<std::string> names = {"ac", "nac"};
  if (options.switching_level0)
    for (int w : BelievedPatiences(levels)) names.push_back("impatient:patience=" + std::to_string(w));
  return names;
}

LevelKSolver::LevelKSolver(const SolveSession& session, int vehicle, double gamma,
                           const LevelKOptions& options, const LevelKBeliefs& beliefs)
    : LevelKSolver(session, vehicle, gamma, options, beliefs, /*solve=*/true) {}

LevelKSolver::LevelKSolver(const SolveSession& session, int vehicle, double gamma,
                           const LevelKOptions& options, const LevelKBeliefs& beliefs, bool solve)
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

void LevelKSolver::SolveNode(int level, int64_t node) {
  const GameTree& tree = session_.tree();
  const int n = tree.vehicle_count(), i = vehicle_;
  const NodeView view = MakeNodeView(tree, level, node);
  LevelKNode& out = nodes_.Fresh(level, node);
  if (view.actions == 0) {
    out.value = rule_.DeadEnd();
    return;
  }
  std::array<BelievedFlags, kMaxVehicles> believed{};
  for (int j = 0; j < n; ++j)
    if (j != i) believed[j] = Believed(level, node, j);
  const bool last = level + 1 == tree.levels();
  const ChildIndex children = last ? ChildIndex{} : MakeChildIndex(tree, view);

  // value of every joint action whose others' parts are believed
  // (a buffer of the solver's, reused: SolveNode is never re-entered, what it calls solves
  // other solvers)
  std::vector<Pair>& pairs = pairs_;
  pairs.clear();
  // the thread's table, fitted here and read only in the loop below and in Choose, which
  // solve nothing else (so no nested solver refits it)
  thread_local LocalIndexTable locals;
  locals.Fit(view);
  for (int64_t e = 0; e < view.actions; ++e) {
    if (!AllOthersBelieved(believed, locals, e, n, i)) continue;
    const PathValue child =
        last ? PathValue{} : nodes_.at(level + 1, ChildAt(children, view, locals, e)).value;
    pairs.push_back({e, EdgeValueAt(tree, rule_, view, locals, e, i, child)});
  }
  Choose(view, locals, out);
}

void LevelKSolver::Choose(const NodeView& view, const LocalIndexTable& locals, LevelKNode& out) {
  const int i = vehicle_;
  const std::vector<Pair>& pairs = pairs_;
  // the pair (or action) that sets the value when several tie: the geometric key decides
  auto earlier = [&](int64_t a, int64_t b) { return session_.KeyLess(view, a, b); };
  std::vector<int>& solution = solution_;
  solution.clear();
  switch (options_.response) {
    case LevelKResponse::kPairs: {
      // equation (3): the best (own, believed) pairs; ties are common (a far pair's safety
      // saturates), so the geometric key is packed into one integer per action when the
      // node's ranks fit (KeyLess otherwise)
      const TieKeys keys(session_, view);
      const Pair* best = nullptr;
      uint64_t best_key = 0;
      bool best_keyed = false;
      for (const Pair& p : pairs) {
        if (!best || p.value.score > best->value.score + kTie) {
          best = &p;
          best_keyed = false;
        } else if (p.value.score >= best->value.score - kTie) {
          if (!keys.packed()) {
            if (earlier(p.action, best->action)) best = &p;
            continue;
          }
          if (!best_keyed) best_key = keys.Key(locals, best->action);
          best_keyed = true;
          const uint64_t key = keys.Key(locals, p.action);
          if (key < best_key) {
            best = &p;
            best_key = key;
          }
        }
      }
      for (const Pair& p : pairs)
        if (p.value.score >= best->value.score - kTie)
          solution.push_back(locals.Local(p.action, i));
      out.value = best->value;
      break;
    }
    case LevelKResponse::kExpected: {
      // best response to the uniform mixture over the believed joint actions of the others
      std::vector<std::vector<PathValue>> by_own(view.count[i]);
      for (const Pair& p : pairs) by_own[locals.Local(p.action, i)].push_back(p.value);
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
      for (const Pair& p : pairs)
        by_others[p.action - locals.Local(p.action, i) * view.stride[i]].push_back(&p);
      std::vector<PathValue> bests;
      for (const auto& [others, list] : by_others) {
        double top = -std::numeric_limits<double>::infinity();
        for (const Pair* p : list) top = std::max(top, p->value.score);
        bool first = true;
        for (const Pair* p : list) {
          if (p->value.score < top - kTie) continue;
          solution.push_back(locals.Local(p->action, i));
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
  // kept by the solver, in its arena
  out.solution = solutions_.Store(solution);
}

std::vector<std::unique_ptr<LevelKSolver>> LevelKSolver::SolveMany(
    const SolveSession& session, int vehicle, const std::vector<double>& gammas,
    const LevelKOptions& options, const LevelKBeliefs& beliefs) {
  std::vector<std::unique_ptr<LevelKSolver>> solvers;
  for (double gamma : gammas)
    solvers.push_back(std::unique_ptr<LevelKSolver>(
        new LevelKSolver(session, vehicle, gamma, options, beliefs, /*solve=*/false)));
  if (solvers.empty()) return solvers;
  // the last level together (almost all of the work): each believed pair's edge read and its
  // safety and progress backed up once, the score per type; then each solver's choice
  const GameTree& tree = session.tree();
  const int n = tree.vehicle_count(), i = vehicle, last = tree.levels() - 1;
  const ValueRule& shared = solvers.front()->rule_;
  auto dead_end = [&](int64_t node) {
    for (auto& s : solvers) s->nodes_.Fresh(last, node).value = s->rule_.DeadEnd();
  };
  LocalIndexTable locals;
  // every type's believed pairs and choice at a node
  auto choose_at = [&](int64_t node) {
    const NodeView view = MakeNodeView(tree, last, node);
    if (view.actions == 0) return dead_end(node);
    locals.Fit(view);
    std::array<BelievedFlags, kMaxVehicles> believed{};
    for (int j = 0; j < n; ++j)
      if (j != i) believed[j] = beliefs.Believed(last, node, j);
    for (auto& s : solvers) s->pairs_.clear();
    for (int64_t e = 0; e < view.actions; ++e) {
      if (!AllOthersBelieved(believed, locals, e, n, i)) continue;
      // LeafEdgeValue's operations, its type-free parts once
      const LeafEdgeParts parts(tree, shared, view.utility_row + e, i,
                                view.first[i] + locals.Local(e, i));
      for (auto& s : solvers) {
        Pair& pair = s->pairs_.emplace_back();
        pair.action = e;
        parts.WriteFor(s->rule_, &pair.value);
      }
    }
    for (size_t k = 0; k < solvers.size(); ++k) {
      LevelKSolver& s = *solvers[k];
      LevelKNode& out = s.nodes_.Fresh(last, node);
      // a type whose scores are the previous type's bit for bit (no safety at the node lies
      // between the two types) chooses as it did: copied
      if (k > 0 && SameScores(solvers[k - 1]->pairs_, s.pairs_,
                              [](const Pair& p) { return p.value.score; })) {
        const LevelKNode& previous = solvers[k - 1]->nodes_.at(last, node);
        out.value = previous.value;
        out.solution = s.solutions_.Store(previous.solution.begin(), previous.solution.size());
        continue;
      }
      s.Choose(view, locals, out);
    }
  };
  // a node like an earlier one where the same actions of the others are believed has that
  // one's believed pairs and their values: every type's choice there, shared
  auto same_beliefs = [&](int64_t kind, int64_t node) {
    for (int j = 0; j < n; ++j)
      if (j != i && beliefs.Believed(last, node, j) != beliefs.Believed(last, kind, j)) return false;
    return true;
  };
  ForEachNodeByKind(tree, last, choose_at, [&](int64_t kind, int64_t node) {
    if (tree.action_count(last, node) == 0) return dead_end(node);
    if (!same_beliefs(kind, node)) return choose_at(node);
    for (auto& s : solvers) s->nodes_.Share(last, node, kind);
  });
  // the levels above, one solver at a time
  for (auto& s : solvers)
    SolveLevelsBottomUp(tree, last, [&](int level, int64_t node) { s->SolveNode(level, node); });
  return solvers;
}

LevelKSolver& LevelKFor(SolveSession& session, int vehicle, double gamma,
                        const LevelKOptions& options) {
  LevelKCache& cache = session.Cache<LevelKCache>();
  const LevelKKey k{vehicle, gamma, options.Tuple()};
  auto it = cache.solvers.find(k);
  if (it == cache.solvers.end()) {
    session.RequireWritable("a level-k solver");
    // the beliefs first (above level 1 they build lower-level solvers), then the solver
    LevelKBeliefs& beliefs = LevelKBeliefsFor(session, options);
    for (int j = 0; j < session.tree().vehicle_count(); ++j)
      if (j != vehicle) beliefs.Fill(j);
    auto solver = std::make_unique<LevelKSolver>(session, vehicle, gamma, options, beliefs);
    it = cache.solvers.emplace(k, std::move(solver)).first;
  }
  return *it->second;
}

void SolveLevelKAhead(SolveSession& session, const std::vector<LevelKRequest>& requests,
                      int threads, const std::function<bool()>& stop) {
  LevelKCache& cache = session.Cache<LevelKCache>();
  const int n = session.tree().vehicle_count();
  const std::vector<double>& grid = session.type_grid();
  // the requests and the lower-level solvers their beliefs read, by level, each once
  std::map<int, std::map<LevelKKey, LevelKRequest>> by_level;
  std::vector<LevelKRequest> open = requests;
  while (!open.empty()) {
    const LevelKRequest r = open.back();
    open.pop_back();
    const LevelKKey key{r.vehicle, r.gamma, r.options.Tuple()};
    if (cache.solvers.count(key) || !by_level[r.options.level].emplace(key, r).second) continue;
    if (r.options.level <= 1) continue;
    // the same options LevelKBeliefs asks the lower level for
    LevelKOptions lower = LevelKBeliefFamily(r.options);
    lower.level = r.options.level - 1;
    for (int j = 0; j < n; ++j)
      if (j != r.vehicle)
        for (double g : grid) open.push_back({j, g, lower});
  }
  for (auto& [level, level_requests] : by_level) {
    // each belief family's beliefs about every vehicle its solvers observe
    std::vector<std::pair<LevelKBeliefs*, int>> fills;
    std::vector<std::pair<StepSafetyReference, int>> step_safety;
    for (const auto& [key, r] : level_requests) {
      LevelKBeliefs* beliefs = &LevelKBeliefsFor(session, r.options);
      for (int j = 0; j < n; ++j) {
        if (j == r.vehicle || beliefs->filled(j)) continue;
        const std::pair<LevelKBeliefs*, int> fill{beliefs, j};
        if (std::find(fills.begin(), fills.end(), fill) == fills.end()) fills.push_back(fill);
        const std::pair<StepSafetyReference, int> safety{r.options.step_safety, j};
        if (std::find(step_safety.begin(), step_safety.end(), safety) == step_safety.end())
          step_safety.push_back(safety);
      }
    }
    if (level <= 1) {
      // the automata read the vehicles' step safety: each (reference, vehicle) filled once,
      // then the families fill their beliefs about different vehicles side by side
      if (!FillStepSafetyAhead(session, step_safety, threads, stop)) return;
      ParallelFor(fills.size(), threads,
                  [&](size_t t, int) { fills[t].first->Fill(fills[t].second); }, stop);
    } else {
      // above level 1 the beliefs look the lower solvers up in the session: this thread only
      for (const auto& [beliefs, j] : fills) {
        if (stop && stop()) return;
        beliefs->Fill(j);
      }
    }
    // stopped before every belief was filled: the solvers must not read a partial one
    for (const auto& [beliefs, j] : fills)
      if (!beliefs->filled(j)) return;
    // then the solvers, which read the session and their beliefs only: one task per vehicle
    // and options with all its types (SolveMany shares their last level)
    std::vector<LevelKRequest> todo;
    for (const auto& [key, r] : level_requests) todo.push_back(r);
    std::vector<const LevelKBeliefs*> beliefs;  // looked up here, not on the threads
    for (const std::vector<size_t>& g : GroupForSolveMany(todo, threads))
      beliefs.push_back(&LevelKBeliefsFor(session, todo[g.front()].options));
    const SolveSession& reader = session;
    BuildSolversInGroups<LevelKSolver>(
        todo, threads, stop,
        [&](size_t t, const std::vector<size_t>& group) {
          std::vector<double> gammas;
          for (size_t r : group) gammas.push_back(todo[r].gamma);
          const LevelKRequest& first = todo[group.front()];
          return LevelKSolver::SolveMany(reader, first.vehicle, gammas, first.options, *beliefs[t]);
        },
        [&](const LevelKRequest& r, std::unique_ptr<LevelKSolver> solver) {
          cache.solvers.emplace(LevelKKey{r.vehicle, r.gamma, r.options.Tuple()}, std::move(solver));
        });
    if (stop && stop()) return;
  }
}

}  // namespace gdch
