// qlk (baseline): quantal level-1 against quantal-maxmax level-0 agents, looking ahead.
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "core/model/behaviour_model.h"
#include "core/model/one_step_response.h"
#include "core/model/subgame_perfect.h"
#include "core/utility/combined_utility.h"

namespace gdch {
namespace {

struct QlkNode {
  PathValue value;
  std::vector<double> probability;  // over own local indices
};

// softmax with precision lambda, shifted by the maximum for numerical safety
std::vector<double> Softmax(const std::vector<double>& u, double lambda) {
  std::vector<double> p(u.size(), 0.0);
  if (u.empty()) return p;
  double top = u[0];
  for (double x : u) top = std::max(top, x);
  double sum = 0.0;
  for (size_t k = 0; k < u.size(); ++k) sum += p[k] = std::exp(lambda * (u[k] - top));
  for (double& x : p) x /= sum;
  return p;
}

// the whole tree for one vehicle, type profile and precision
class QlkSolver {
 public:
  QlkSolver(SolveSession& session, int vehicle, const std::vector<double>& types, double lambda) : nodes_(session.tree()) {
    const GameTree& tree = session.tree();
    const int n = tree.vehicle_count(), i = vehicle;
    const ValueRule rule(tree.scenario().game, types[i]);
    const Aggregation agg = tree.scenario().game.aggregation;
    for (int level = tree.levels() - 1; level >= 0; --level) {
      const bool last = level + 1 == tree.levels();
      for (int64_t node = 0; node < tree.node_count(level); ++node) {
        const NodeView view = MakeNodeView(tree, level, node);
        QlkNode& out = nodes_.at(level, node);
        if (view.actions == 0) {
          out.value = rule.DeadEnd();
          continue;
        }
        // level 0: quantal maxmax over each other vehicle's best-case combined step utility
        std::vector<std::vector<double>> p0(n);
        for (int j = 0; j < n; ++j) {
          if (j == i) continue;
          std::vector<double> u(view.count[j], -1e300);
          for (int64_t e = 0; e < view.actions; ++e) {
            const int b = view.Local(j, e);
            u[b] = std::max(u[b], CombinedUtility(tree.safety(level, view.edge_begin + e, j),
                                                  tree.progress(j, view.first[j] + b), types[j], agg));
          }
          p0[j] = Softmax(u, lambda);
        }
        // level 1: expected value of each own action against the level-0 mixture
        const ChildIndex children = last ? ChildIndex{} : MakeChildIndex(tree, view);
        std::vector<PathValue> eu(view.count[i], PathValue{0, 0, 0});
        for (int64_t e = 0; e < view.actions; ++e) {
          double w = 1.0;
          for (int j = 0; j < n; ++j)
            if (j != i) w *= p0[j][view.Local(j, e)];
          const PathValue child = last ? PathValue{} : nodes_.at(level + 1, children.Child(view, e)).value;
          const PathValue v = EdgeValue(tree, rule, view, e, i, child);
          PathValue& acc = eu[view.Local(i, e)];
          acc.safety += w * v.safety;
          acc.progress += w * v.progress;
          acc.score += w * v.score;
        }
        std::vector<double> scores;
        for (const PathValue& v : eu) scores.push_back(v.score);
        out.probability = Softmax(scores, lambda);
        out.value = PathValue{0, 0, 0};
        for (int a = 0; a < view.count[i]; ++a) {
          out.value.safety += out.probability[a] * eu[a].safety;
          out.value.progress += out.probability[a] * eu[a].progress;
          out.value.score += out.probability[a] * eu[a].score;
        }
      }
    }
  }
  const QlkNode& At(int level, int64_t node) const { return nodes_.at(level, node); }

 private:
  NodeTable<QlkNode> nodes_;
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
    const QlkNode& r = it->second->At(level, node);
    const NodeView view = MakeNodeView(session.tree(), level, node);
    Solution s;
    s.mixed = true;
    for (int a = 0; a < view.count[q.vehicle]; ++a) {
      s.trajectories.push_back(view.first[q.vehicle] + a);
      s.probabilities.push_back(r.probability[a]);
    }
    return s;
  }
};

}  // namespace

std::unique_ptr<BehaviourModel> MakeQlkModel() { return std::make_unique<QlkModel>(); }

}  // namespace gdch
