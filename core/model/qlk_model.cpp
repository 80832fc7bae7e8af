// qlk (baseline): quantal level-1 against quantal-maxmax level-0 agents, looking ahead.
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>
#include <memory>

#include "core/model/behaviour_model.h"
#include "core/model/one_step_response.h"
#include "core/model/subgame_perfect.h"
#include "core/utility/combined_utility.h"

namespace gdch {
namespace {

// softmax with precision lambda, shifted by the maximum for numerical safety; writes u.size()
// probabilities to p
void Softmax(const std::vector<double>& u, double lambda, double* p) {
  if (u.empty()) return;
  double top = u[0];
  for (double x : u) top = std::max(top, x);
  double sum = 0.0;
  for (size_t k = 0; k < u.size(); ++k) sum += p[k] = std::exp(lambda * (u[k] - top));
  for (size_t k = 0; k < u.size(); ++k) p[k] /= sum;
}

// Per-joint-node storage of one vehicle's numbers over its own trajectories (local indices):
// a flat pool per level with each node's slice.
struct NodeSlices {
  std::vector<std::vector<double>> pool;       // [level]
  std::vector<std::vector<uint32_t>> begin;  // [level][node + 1]
  NodeSlices(const GameTree& tree, int vehicle) {
    for (int level = 0; level < tree.levels(); ++level) {
      std::vector<uint32_t> b(size_t(tree.node_count(level)) + 1, 0);
      for (int64_t node = 0; node < tree.node_count(level); ++node)
        b[size_t(node) + 1] = b[size_t(node)] + MakeNodeView(tree, level, node).count[vehicle];
      pool.emplace_back(b.back(), 0.0);
      begin.push_back(std::move(b));
    }
  }
  double* at(int level, int64_t node) { return &pool[level][begin[level][size_t(node)]]; }
  const double* at(int level, int64_t node) const { return &pool[level][begin[level][size_t(node)]]; }
};

// The level-0 agent's distribution for vehicle j of type gamma at every node: quantal maxmax
// over its best-case combined step utility. It depends on (j, gamma, lambda) alone, so every
// level-1 solver of the session shares it.
struct QuantalMaxmax {
  NodeSlices p;
  QuantalMaxmax(const GameTree& tree, int j, double gamma, double lambda) : p(tree, j) {
    const Aggregation agg = tree.scenario().game.aggregation;
    LocalIndexTable locals;
    std::vector<double> u;
    for (int level = 0; level < tree.levels(); ++level) {
      for (int64_t node = 0; node < tree.node_count(level); ++node) {
        const NodeView view = MakeNodeView(tree, level, node);
        if (view.actions == 0) continue;
        locals.Fit(view);
        u.assign(view.count[j], -1e300);
        for (int64_t e = 0; e < view.actions; ++e) {
          const int b = locals.Local(e, j);
          u[b] = std::max(u[b], CombinedUtility(tree.safety(level, view.edge_begin + e, j), tree.progress(j, view.first[j] + b),
                                                gamma, agg));
        }
        Softmax(u, lambda, p.at(level, node));
      }
    }
  }
};

struct QuantalMaxmaxCache {
  explicit QuantalMaxmaxCache(const GameTree&) {}
  std::map<std::tuple<int, double, double>, std::unique_ptr<QuantalMaxmax>> by_key;
};

const QuantalMaxmax& QuantalMaxmaxFor(SolveSession& session, int j, double gamma, double lambda) {
  auto& slot = session.Cache<QuantalMaxmaxCache>("qlk_level0").by_key[{j, gamma, lambda}];
  if (!slot) slot = std::make_unique<QuantalMaxmax>(session.tree(), j, gamma, lambda);
  return *slot;
}

// the whole tree for one vehicle, type profile and precision
class QlkSolver {
 public:
  QlkSolver(SolveSession& session, int vehicle, const std::vector<double>& types, double lambda)
      : probability_(session.tree(), vehicle), value_(session.tree()) {
    const GameTree& tree = session.tree();
    const int n = tree.vehicle_count(), i = vehicle;
    const ValueRule rule(tree.scenario().game, types[i]);
    std::vector<const QuantalMaxmax*> level0(n, nullptr);
    for (int j = 0; j < n; ++j)
      if (j != i) level0[j] = &QuantalMaxmaxFor(session, j, types[j], lambda);
    LocalIndexTable locals;
    std::vector<PathValue> eu;
    std::vector<double> scores;
    std::vector<const double*> p0(n, nullptr);
    for (int level = tree.levels() - 1; level >= 0; --level) {
      const bool last = level + 1 == tree.levels();
      for (int64_t node = 0; node < tree.node_count(level); ++node) {
        const NodeView view = MakeNodeView(tree, level, node);
        PathValue& out = value_.at(level, node);
        if (view.actions == 0) {
          out = rule.DeadEnd();
          continue;
        }
        locals.Fit(view);
        for (int j = 0; j < n; ++j)
          if (j != i) p0[j] = level0[j]->p.at(level, node);
        // level 1: expected value of each own action against the level-0 mixture
        const ChildIndex children = last ? ChildIndex{} : MakeChildIndex(tree, view);
        eu.assign(view.count[i], PathValue{0, 0, 0});
        for (int64_t e = 0; e < view.actions; ++e) {
          double w = 1.0;
          for (int j = 0; j < n; ++j)
            if (j != i) w *= p0[j][locals.Local(e, j)];
          const int own = locals.Local(e, i);
          const int t = view.first[i] + own;
          const int64_t edge = view.edge_begin + e;
          const double ss = tree.safety(level, edge, i), sp = tree.progress(i, t);
          PathValue v;
          if (last) {
            v = rule.Leaf(ss, sp, tree.continuation_safety(edge, i), tree.continuation_progress(i, t));
          } else {
            int64_t child = 0;
            for (int j = 0; j < n; ++j) child += children.term[j][locals.Local(e, j)];
            v = rule.Step(ss, sp, value_.at(level + 1, child), level);
          }
          PathValue& acc = eu[own];
          acc.safety += w * v.safety;
          acc.progress += w * v.progress;
          acc.score += w * v.score;
        }
        scores.resize(eu.size());
        for (size_t a = 0; a < eu.size(); ++a) scores[a] = eu[a].score;
        double* probability = probability_.at(level, node);
        Softmax(scores, lambda, probability);
        out = PathValue{0, 0, 0};
        for (int a = 0; a < view.count[i]; ++a) {
          out.safety += probability[a] * eu[a].safety;
          out.progress += probability[a] * eu[a].progress;
          out.score += probability[a] * eu[a].score;
        }
      }
    }
  }
  /// The vehicle's probabilities over its local trajectories at a node.
  const double* Probability(int level, int64_t node) const { return probability_.at(level, node); }

 private:
  NodeSlices probability_;
  NodeTable<PathValue> value_;
};

struct QlkCache {
  explicit QlkCache(const GameTree&) {}
  std::map<std::tuple<int, double, std::vector<double>>, std::unique_ptr<QlkSolver>> solvers;
};

class QlkModel : public BehaviourModel {
 public:
  std::string name() const override { return "qlk"; }
  std::string layer() const override { return "strategic"; }
  std::string summary() const override {
    return "quantal level-k (baseline): quantal response P(a) ~ exp(lambda EU(a)) to quantal-maxmax level-0 agents";
  }
  bool complete_information() const override { return true; }
  Solution Solve(SolveSession& session, const ModelQuery& q, int level, int64_t node) const override {
    QlkCache& cache = session.Cache<QlkCache>("qlk");
    const auto key = std::make_tuple(q.vehicle, q.options.lambda, q.types);
    auto it = cache.solvers.find(key);
    if (it == cache.solvers.end())
      it = cache.solvers.emplace(key, std::make_unique<QlkSolver>(session, q.vehicle, q.types, q.options.lambda)).first;
    const double* probability = it->second->Probability(level, node);
    const NodeView view = MakeNodeView(session.tree(), level, node);
    Solution s;
    s.mixed = true;
    for (int a = 0; a < view.count[q.vehicle]; ++a) {
      s.trajectories.push_back(view.first[q.vehicle] + a);
      s.probabilities.push_back(probability[a]);
    }
    return s;
  }
};

}  // namespace

std::unique_ptr<BehaviourModel> MakeQlkModel() { return std::make_unique<QlkModel>(); }

}  // namespace gdch
