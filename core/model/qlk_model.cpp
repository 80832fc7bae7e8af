// qlk (baseline): quantal level-1 against quantal-maxmax level-0 agents, looking ahead.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <tuple>

#include "core/model/behaviour_model.h"
#include "core/model/one_step_response.h"
#include "core/model/solve_play.h"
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

// Where each joint node's slice of one vehicle's numbers over its own trajectories begins,
// per level: the same for every profile, so computed once per vehicle and shared.
struct SliceOffsets {
  std::vector<std::vector<uint32_t>> begin;  // [level][node + 1]
  SliceOffsets(const GameTree& tree, int vehicle) {
    for (int level = 0; level < tree.levels(); ++level) {
      std::vector<uint32_t> b(size_t(tree.node_count(level)) + 1, 0);
      for (int64_t node = 0; node < tree.node_count(level); ++node)
        b[size_t(node) + 1] = b[size_t(node)] + MakeNodeView(tree, level, node).count[vehicle];
      begin.push_back(std::move(b));
    }
  }
};

struct SliceOffsetCache {
  explicit SliceOffsetCache(const GameTree&) {}
  std::map<int, std::shared_ptr<const SliceOffsets>> by_vehicle;
};

std::shared_ptr<const SliceOffsets> SliceOffsetsFor(SolveSession& session, int vehicle) {
  auto& slot = session.Cache<SliceOffsetCache>("qlk_slice_offsets").by_vehicle[vehicle];
  if (!slot) slot = std::make_shared<const SliceOffsets>(session.tree(), vehicle);
  return slot;
}

// Per-joint-node storage of one vehicle's numbers over its own trajectories (local indices):
// a flat pool per level with each node's slice.
struct NodeSlices {
  std::shared_ptr<const SliceOffsets> offsets;
  std::vector<std::vector<double>> pool;  // [level]
  /// `skip_last_level`: no storage for the last level (its slices must not be used).
  explicit NodeSlices(std::shared_ptr<const SliceOffsets> o, bool skip_last_level = false)
      : offsets(std::move(o)) {
    for (size_t level = 0; level < offsets->begin.size(); ++level)
      pool.emplace_back(
          skip_last_level && level + 1 == offsets->begin.size() ? 0 : offsets->begin[level].back(),
          0.0);
  }
  double* at(int level, int64_t node) { return &pool[level][offsets->begin[level][size_t(node)]]; }
  const double* at(int level, int64_t node) const {
    return &pool[level][offsets->begin[level][size_t(node)]];
  }
};

// The level-0 agent's distribution for vehicle j of type gamma at every node: quantal maxmax
// over its best-case combined step utility. It depends on (j, gamma, lambda) alone, so every
// level-1 solver of the session shares it.
struct QuantalMaxmax {
  NodeSlices p;
  QuantalMaxmax(const GameTree& tree, std::shared_ptr<const SliceOffsets> offsets, int j,
                double gamma, double lambda)
      : p(std::move(offsets)) {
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
          u[b] = std::max(u[b], CombinedUtility(tree.safety(level, view.edge_begin + e, j),
                                                tree.progress(j, view.first[j] + b), gamma, agg));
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
  if (!slot)
    slot = std::make_unique<QuantalMaxmax>(session.tree(), SliceOffsetsFor(session, j), j, gamma,
                                           lambda);
  return *slot;
}

// One vehicle's QLk distributions above the last level for one type profile and precision
// (a last-level node's distribution needs no children, so it is recomputed when asked).
struct QlkResult {
  NodeSlices probability;  // over own local trajectories, per node; the last level left empty
  explicit QlkResult(std::shared_ptr<const SliceOffsets> offsets)
      : probability(std::move(offsets), true) {}
};

// reusable buffers of one node's computation
struct QlkNodeScratch {
  LocalIndexTable locals;
  // profile-minor so the innermost loops run over the profiles: the others' mixture weight of
  // each of their joint actions, and the expected safety, progress and score of each own action
  std::vector<double> weight, eu_safety, eu_progress, eu_score, scores, probability;
  std::vector<int64_t> others;  // [e] the others' joint action of e (own part removed)
};

// Vehicle i's level-1 response at one node for K profiles at once. p0[k * n + j]: vehicle j's
// level-0 distribution there under profile k; child_value(k, child): the value of the child
// node reached (interior levels). Writes each profile's distribution to probability[k] and its
// value to value[k]. Every profile's numbers are accumulated in the same order as for that
// profile alone, so results do not depend on the batch.
template <typename ChildValue>
void SolveQlkNode(const GameTree& tree, const ValueRule& rule, int i, double lambda,
                  const NodeView& view, const std::vector<const double*>& p0, size_t K,
                  ChildValue child_value, QlkNodeScratch& x, double* const* probability,
                  PathValue* value) {
  const int n = tree.vehicle_count();
  const int level = view.level;
  const bool last = level + 1 == tree.levels();
  x.locals.Fit(view);
  const LocalIndexTable& locals = x.locals;
  const int count = view.count[i];
  // the weights: the product of the others' level-0 probabilities, in vehicle order
  const int64_t stride = view.stride[i], block = stride * count;
  x.others.resize(size_t(view.actions));
  x.weight.resize(size_t(view.actions / count) * K);
  for (int64_t e = 0; e < view.actions; ++e) {
    x.others[e] = (e / block) * stride + e % stride;
    if (locals.Local(e, i) != 0) continue;
    for (size_t k = 0; k < K; ++k) {
      double w = 1.0;
      for (int j = 0; j < n; ++j)
        if (j != i) w *= p0[k * n + j][locals.Local(e, j)];
      x.weight[size_t(x.others[e]) * K + k] = w;
    }
  }
  // level 1: expected value of each own action against the level-0 mixture
  ChildIndex children;
  if (!last) children = MakeChildIndex(tree, view);
  x.eu_safety.assign(size_t(count) * K, 0.0);
  x.eu_progress.assign(size_t(count) * K, 0.0);
  x.eu_score.assign(size_t(count) * K, 0.0);
  for (int64_t e = 0; e < view.actions; ++e) {
    const int own = locals.Local(e, i);
    const int t = view.first[i] + own;
    const int64_t edge = view.edge_begin + e;
    const double ss = tree.safety(level, edge, i), sp = tree.progress(i, t);
    const double* w = &x.weight[size_t(x.others[e]) * K];
    double* acc_s = &x.eu_safety[size_t(own) * K];
    double* acc_p = &x.eu_progress[size_t(own) * K];
    double* acc_c = &x.eu_score[size_t(own) * K];
    if (last) {
      // the leaf's value depends on the own type alone: once for every profile
      const PathValue v =
          rule.Leaf(ss, sp, tree.continuation_safety(edge, i), tree.continuation_progress(i, t));
      for (size_t k = 0; k < K; ++k) {
        acc_s[k] += w[k] * v.safety;
        acc_p[k] += w[k] * v.progress;
        acc_c[k] += w[k] * v.score;
      }
    } else {
      const int64_t child = ChildAt(children, view, locals, e);
      for (size_t k = 0; k < K; ++k) {
        const PathValue v = rule.Step(ss, sp, child_value(k, child), level);
        acc_s[k] += w[k] * v.safety;
        acc_p[k] += w[k] * v.progress;
        acc_c[k] += w[k] * v.score;
      }
    }
  }
  x.scores.resize(count);
  for (size_t k = 0; k < K; ++k) {
    for (int a = 0; a < count; ++a) x.scores[a] = x.eu_score[size_t(a) * K + k];
    double* p = probability[k];
    Softmax(x.scores, lambda, p);
    PathValue& v = value[k];
    v = PathValue{0, 0, 0};
    for (int a = 0; a < count; ++a) {
      v.safety += p[a] * x.eu_safety[size_t(a) * K + k];
      v.progress += p[a] * x.eu_progress[size_t(a) * K + k];
      v.score += p[a] * x.eu_score[size_t(a) * K + k];
    }
  }
}

// the values of the level being solved and of the one below it, for every profile of a batch
// (session-owned and reused: fresh memory per batch costs more in page faults than the solve)
struct QlkLevelScratch {
  explicit QlkLevelScratch(const GameTree&) {}
  std::vector<PathValue> here, below;  // [k * nodes + node]
  std::vector<double> probability;     // [k * count + a], last-level distributions
  QlkNodeScratch node;
};

// Solves vehicle i's QLk for several profiles at once: they share i's own type (so the
// last level's edge values, the costly part, are computed once for all of them) and differ in
// the others' types.
std::vector<std::unique_ptr<QlkResult>> SolveQlk(SolveSession& session, int i, double lambda,
                                                 const std::vector<std::vector<double>>& profiles) {
  const GameTree& tree = session.tree();
  const int n = tree.vehicle_count();
  const size_t K = profiles.size();
  const ValueRule rule(tree.scenario().game, profiles[0][i]);
  std::vector<std::unique_ptr<QlkResult>> out;
  std::vector<std::vector<const QuantalMaxmax*>> level0(
      K, std::vector<const QuantalMaxmax*>(n, nullptr));
  for (size_t k = 0; k < K; ++k) {
    out.push_back(std::make_unique<QlkResult>(SliceOffsetsFor(session, i)));
    for (int j = 0; j < n; ++j)
      if (j != i) level0[k][j] = &QuantalMaxmaxFor(session, j, profiles[k][j], lambda);
  }
  QlkLevelScratch& scratch = session.Cache<QlkLevelScratch>("qlk_level_scratch");
  std::vector<const double*> p0(K * n, nullptr);
  std::vector<double*> probability(K);
  std::vector<PathValue> value(K);
  for (int level = tree.levels() - 1; level >= 0; --level) {
    const bool last = level + 1 == tree.levels();
    const int64_t nodes = tree.node_count(level);
    std::swap(scratch.here, scratch.below);
    scratch.here.resize(size_t(nodes) * K);
    const int64_t below_nodes = last ? 0 : tree.node_count(level + 1);
    auto child_value = [&](size_t k, int64_t child) -> const PathValue& {
      return scratch.below[k * below_nodes + child];
    };
    for (int64_t node = 0; node < nodes; ++node) {
      const NodeView view = MakeNodeView(tree, level, node);
      if (view.actions == 0) {
        for (size_t k = 0; k < K; ++k) scratch.here[k * nodes + node] = rule.DeadEnd();
        continue;
      }
      for (size_t k = 0; k < K; ++k)
        for (int j = 0; j < n; ++j)
          if (j != i) p0[k * n + j] = level0[k][j]->p.at(level, node);
      // the last level's distributions are not kept (recomputed when asked)
      if (last) scratch.probability.resize(K * view.count[i]);
      for (size_t k = 0; k < K; ++k)
        probability[k] =
            last ? &scratch.probability[k * view.count[i]] : out[k]->probability.at(level, node);
      SolveQlkNode(tree, rule, i, lambda, view, p0, K, child_value, scratch.node,
                   probability.data(), value.data());
      for (size_t k = 0; k < K; ++k) scratch.here[k * nodes + node] = value[k];
    }
  }
  return out;
}

// A last-level node's distribution for one profile, as SolveQlk computed it.
std::vector<double> LastLevelQlk(SolveSession& session, int i, double lambda,
                                 const std::vector<double>& types, const NodeView& view) {
  const GameTree& tree = session.tree();
  const int n = tree.vehicle_count();
  std::vector<double> p(view.count[i], 0.0);
  if (view.actions == 0) return p;
  std::vector<const double*> p0(n, nullptr);
  for (int j = 0; j < n; ++j)
    if (j != i) p0[j] = QuantalMaxmaxFor(session, j, types[j], lambda).p.at(view.level, view.node);
  const ValueRule rule(tree.scenario().game, types[i]);
  QlkNodeScratch scratch;
  double* out = p.data();
  PathValue value;
  SolveQlkNode(
      tree, rule, i, lambda, view, p0, 1, [](size_t, int64_t) { return PathValue{}; }, scratch,
      &out, &value);
  return p;
}

// Solved profiles by (vehicle, lambda, types). The first profile of a (vehicle, own type,
// lambda) is solved alone; a second one means a multi-profile workload (a sweep, a match, all
// type combinations), and then every combination of the others' grid types is solved in one
// batch, when the others' types are all on the grid.
struct QlkCache {
  explicit QlkCache(const GameTree&) {}
  std::map<std::tuple<int, double, std::vector<double>>, std::unique_ptr<QlkResult>> results;
  std::map<std::tuple<int, double, double>, int> solved_alone;  // (vehicle, own type, lambda)
};

const QlkResult& QlkFor(SolveSession& session, int i, double lambda,
                        const std::vector<double>& types) {
  QlkCache& cache = session.Cache<QlkCache>("qlk");
  const auto key = std::make_tuple(i, lambda, types);
  auto it = cache.results.find(key);
  if (it != cache.results.end()) return *it->second;
  const std::vector<double>& grid = session.type_grid();
  bool on_grid = true;
  for (size_t j = 0; j < types.size(); ++j)
    if (int(j) != i) on_grid &= std::find(grid.begin(), grid.end(), types[j]) != grid.end();
  int& alone = cache.solved_alone[{i, types[i], lambda}];
  std::vector<std::vector<double>> profiles = {types};
  if (on_grid && alone > 0) {
    // every combination of the others' grid types not solved yet, with i's own type
    profiles.clear();
    const int others = static_cast<int>(types.size()) - 1;
    for (const std::vector<double>& combo : AllTypeCombinations(grid, others)) {
      std::vector<double> t;
      for (int j = 0, c = 0; j < static_cast<int>(types.size()); ++j)
        t.push_back(j == i ? types[i] : combo[c++]);
      if (!cache.results.count(std::make_tuple(i, lambda, t))) profiles.push_back(t);
    }
  }
  ++alone;
  std::vector<std::unique_ptr<QlkResult>> solved = SolveQlk(session, i, lambda, profiles);
  for (size_t k = 0; k < profiles.size(); ++k)
    cache.results.emplace(std::make_tuple(i, lambda, profiles[k]), std::move(solved[k]));
  return *cache.results.at(key);
}

class QlkModel : public BehaviourModel {
 public:
  std::string name() const override { return "qlk"; }
  std::string layer() const override { return "strategic"; }
  std::string summary() const override {
    return "quantal level-k (baseline): quantal response P(a) ~ exp(lambda EU(a)) to "
           "quantal-maxmax level-0 agents";
  }
  bool complete_information() const override { return true; }
  Solution Solve(SolveSession& session, const ModelQuery& q, int level,
                 int64_t node) const override {
    const NodeView view = MakeNodeView(session.tree(), level, node);
    const QlkResult& result = QlkFor(session, q.vehicle, q.options.lambda, q.types);
    std::vector<double> recomputed;
    const double* probability = nullptr;
    if (level + 1 == session.tree().levels()) {
      recomputed = LastLevelQlk(session, q.vehicle, q.options.lambda, q.types, view);
      probability = recomputed.data();
    } else {
      probability = result.probability.at(level, node);
    }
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

std::unique_ptr<BehaviourModel> MakeQlkModel() {
  return std::make_unique<QlkModel>();
}

}  // namespace gdch
