#include "core/model/subgame_perfect.h"

#include <algorithm>
#include <cstdio>
#include <memory>

namespace gdch {
namespace {

constexpr double kTie = 1e-9;

}  // namespace

PathValue EdgeValue(const GameTree& tree, const ValueRule& rule, const NodeView& view, int64_t action, int i,
                    const PathValue& child) {
  const int64_t edge = view.edge_begin + action;
  const int t = view.Trajectory(i, action);
  const double ss = tree.safety(view.level, edge, i);
  const double sp = tree.progress(i, t);
  if (view.level + 1 == tree.levels())
    return rule.Leaf(ss, sp, tree.continuation_safety(edge, i), tree.continuation_progress(i, t));
  return rule.Step(ss, sp, child, view.level);
}

SubgamePerfect::SubgamePerfect(SolveSession& session, const std::vector<double>& types)
    : tree_(session.tree()), types_(types), nodes_(session.tree()) {
  const int n = tree_.vehicle_count();
  for (int i = 0; i < n; ++i) rules_.emplace_back(tree_.scenario().game, types_[i]);
  std::vector<double> score, best;
  std::vector<PathValue> values;
  for (int level = tree_.levels() - 1; level >= 0; --level) {
    const bool last = level + 1 == tree_.levels();
    for (int64_t node = 0; node < tree_.node_count(level); ++node) {
      EquilibriumNode& out = nodes_.at(level, node);
      const NodeView view = MakeNodeView(tree_, level, node);
      if (view.actions == 0) {
        for (int i = 0; i < n; ++i) out.value[i] = rules_[i].DeadEnd();
        continue;
      }
      const ChildIndex children = last ? ChildIndex{} : MakeChildIndex(tree_, view);
      const int64_t A = view.actions;
      values.resize(size_t(A) * n);
      score.resize(size_t(A) * n);
      // payoffs: each edge's step backed up with the selected equilibrium below it
      for (int64_t a = 0; a < A; ++a) {
        const EquilibriumNode* child = last ? nullptr : &nodes_.at(level + 1, children.Child(view, a));
        for (int i = 0; i < n; ++i) {
          const PathValue v = EdgeValue(tree_, rules_[i], view, a, i, child ? child->value[i] : PathValue{});
          values[size_t(a) * n + i] = v;
          score[size_t(a) * n + i] = v.score;
        }
      }
      // best responses: for each vehicle, the best score over its own actions with the others fixed
      best.assign(size_t(A) * n, -1e300);
      for (int i = 0; i < n; ++i) {
        for (int64_t a = 0; a < A; ++a) {
          const int64_t base = view.WithLocal(a, i, 0);
          best[size_t(base) * n + i] = std::max(best[size_t(base) * n + i], score[size_t(a) * n + i]);
        }
      }
      auto regret = [&](int64_t a) {
        double r = 0.0;
        for (int i = 0; i < n; ++i) r = std::max(r, best[size_t(view.WithLocal(a, i, 0)) * n + i] - score[size_t(a) * n + i]);
        return r;
      };
      auto sum = [&](int64_t a) {
        double s = 0.0;
        for (int i = 0; i < n; ++i) s += score[size_t(a) * n + i];
        return s;
      };
      std::vector<int64_t> equilibria;
      for (int64_t a = 0; a < A; ++a)
        if (regret(a) <= kTie) equilibria.push_back(a);
      out.equilibria = static_cast<int64_t>(equilibria.size());
      // selection order: most total score, then the geometric key
      auto better = [&](int64_t a, int64_t b) {
        const double sa = sum(a), sb = sum(b);
        if (sa > sb + kTie) return true;
        if (sb > sa + kTie) return false;
        return session.KeyLess(view, a, b);
      };
      if (!equilibria.empty()) {
        std::sort(equilibria.begin(), equilibria.end(), better);
        out.selected = equilibria.front();
        if (equilibria.size() > static_cast<size_t>(kListedEquilibria)) equilibria.resize(kListedEquilibria);
        out.listed = equilibria;
      } else {
        // no pure equilibrium: the joint action of least maximal regret
        int64_t pick = 0;
        double pick_regret = regret(0);
        for (int64_t a = 1; a < A; ++a) {
          const double r = regret(a);
          if (r < pick_regret - kTie || (r <= pick_regret + kTie && better(a, pick))) {
            pick = a;
            pick_regret = std::min(pick_regret, r);
          }
        }
        out.selected = pick;
      }
      for (int i = 0; i < n; ++i) out.value[i] = values[size_t(out.selected) * n + i];
    }
  }
}

PathValue SubgamePerfect::ActionValue(int level, int64_t node, int64_t action, int vehicle) const {
  const NodeView view = MakeNodeView(tree_, level, node);
  PathValue child;
  if (level + 1 < tree_.levels()) child = nodes_.at(level + 1, tree_.Child(level, node, action)).value[vehicle];
  return EdgeValue(tree_, rules_[vehicle], view, action, vehicle, child);
}

namespace {

// the session's solved profiles, by type profile
struct SpneCache {
  explicit SpneCache(const GameTree&) {}
  std::map<std::vector<double>, std::unique_ptr<SubgamePerfect>> by_types;
};

}  // namespace

const SubgamePerfect& SpneFor(SolveSession& session, const std::vector<double>& types) {
  SpneCache& cache = session.Cache<SpneCache>("spne");
  auto it = cache.by_types.find(types);
  if (it == cache.by_types.end()) it = cache.by_types.emplace(types, std::make_unique<SubgamePerfect>(session, types)).first;
  return *it->second;
}

}  // namespace gdch
