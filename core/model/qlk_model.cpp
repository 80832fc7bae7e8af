// qlk (baseline): quantal level-1 against quantal-maxmax level-0 agents, looking ahead.
#include "core/model/qlk.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <tuple>

#include "core/base/parallel_for.h"
#include "core/model/behaviour_model.h"
#include "core/model/level_k_beliefs.h"
#include "core/model/one_step_response.h"
#include "core/model/solve_play.h"
#include "core/model/edge_value.h"
#include "core/tree/like_nodes.h"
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
  auto& map = session.Cache<SliceOffsetCache>().by_vehicle;
  return FindOrBuild(session, map, vehicle, "qlk slice offsets", [&] {
    return std::make_shared<const SliceOffsets>(session.tree(), vehicle);
  });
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

// whether a level-0 agent's best case is the combination of its best-case step safety: the
// lexicographic combination is non-decreasing in the safety, so the best combined utility
// over the others' joint actions combines the best safety over them, which is the session's
// best-case step safety (SolveSession::StepSafety; the maximum over the others' joint
// actions of the least pair safety is the least over the others of each one's best, since
// they choose independently), the same for every type
bool BestSafetyDecides(const GameTree& tree) {
  return tree.scenario().game.aggregation == Aggregation::kLexicographic;
}

// The level-0 agent's distribution for vehicle j of type gamma at every node: quantal maxmax
// over its best-case combined step utility. It depends on (j, gamma, lambda) alone, so every
// level-1 solver of the session shares it. With the lexicographic combination the best case
// combines the best-case step safety (BestSafetyDecides), read from `best_case`'s filled rows;
// the threshold combination is not monotone, so there every joint action is combined
// (`best_case` null).
struct QuantalMaxmax {
  NodeSlices p;
  QuantalMaxmax(const GameTree& tree, std::shared_ptr<const SliceOffsets> offsets, int j,
                double gamma, double lambda, const SolveSession* best_case)
      : p(std::move(offsets)) {
    const Aggregation agg = tree.scenario().game.aggregation;
    LocalIndexTable locals;
    std::vector<double> u;
    auto distribution_at = [&](int level, int64_t node) {
      const NodeView view = MakeNodeView(tree, level, node);
      if (view.actions == 0) return;
      if (best_case) {
        const std::vector<float>& best =
            best_case->FilledStepSafety(StepSafetyReference::kBestCase, level, node, j);
        u.resize(view.count[j]);
        for (int b = 0; b < view.count[j]; ++b)
          u[b] = CombinedUtility(best[b], tree.progress(j, view.first[j] + b), gamma, agg);
      } else {
        locals.Fit(view);
        u.assign(view.count[j], -1e300);
        for (int64_t e = 0; e < view.actions; ++e) {
          const int b = locals.Local(e, j);
          u[b] = std::max(u[b], CombinedUtility(tree.safety(level, view.edge_begin + e, j),
                                                tree.progress(j, view.first[j] + b), gamma, agg));
        }
      }
      Softmax(u, lambda, p.at(level, node));
    };
    const int last = tree.levels() - 1;
    for (int level = 0; level < last; ++level)
      for (int64_t node = 0; node < tree.node_count(level); ++node) distribution_at(level, node);
    // a last-level node like an earlier one (GameTree::LikeNode) has its step safety and
    // progress: its distribution
    ForEachNodeByKind(
        tree, last, [&](int64_t node) { distribution_at(last, node); },
        [&](int64_t kind, int64_t node) {
          const NodeView view = MakeNodeView(tree, last, node);
          if (view.actions > 0)
            std::copy(p.at(last, kind), p.at(last, kind) + view.count[j], p.at(last, node));
        });
  }
};

struct QuantalMaxmaxCache {
  explicit QuantalMaxmaxCache(const GameTree&) {}
  std::map<std::tuple<int, double, double>, std::unique_ptr<QuantalMaxmax>> by_key;
};

const QuantalMaxmax& QuantalMaxmaxFor(SolveSession& session, int j, double gamma, double lambda) {
  auto& map = session.Cache<QuantalMaxmaxCache>().by_key;
  return *FindOrBuild(session, map, std::make_tuple(j, gamma, lambda), "a qlk level-0 agent", [&] {
    const bool best_decides = BestSafetyDecides(session.tree());
    if (best_decides) session.FillStepSafety(StepSafetyReference::kBestCase, j);
    return std::make_unique<QuantalMaxmax>(session.tree(), SliceOffsetsFor(session, j), j, gamma,
                                           lambda, best_decides ? &session : nullptr);
  });
}

// One vehicle's QLk distributions above the last level for one type profile and precision
// (a last-level node's distribution needs no children, so it is recomputed when asked).
struct QlkResult {
  NodeSlices probability;  // over own local trajectories, per node; the last level left empty
  explicit QlkResult(std::shared_ptr<const SliceOffsets> offsets)
      : probability(std::move(offsets), true) {}
};

// How a batch of profiles shares the nested expectation's partial sums. The others (every
// vehicle but i, in vehicle order) are layers 0..m-1; a partial sum of layer r is the
// expectation over the others from r on, so it depends on their types alone: the profiles'
// distinct type suffixes from layer r on are that layer's entries, each naming the profile
// whose level-0 distributions it reads and the entry of layer r + 1 it continues with.
struct QlkBatch {
  std::vector<int> others;                  // [r] vehicle index
  std::vector<std::vector<size_t>> source;  // [r][s] a profile with this suffix
  std::vector<std::vector<int>> next;       // [r][s] entry of layer r + 1 (r < m - 1)
  std::vector<int> entry;                   // [k] profile k's entry of layer 0

  QlkBatch(int n, int i, const std::vector<std::vector<const void*>>& level0) {
    for (int j = 0; j < n; ++j)
      if (j != i) others.push_back(j);
    const int m = static_cast<int>(others.size());
    const size_t K = level0.size();
    source.resize(m);
    next.resize(m);
    std::vector<int> below(K, -1);  // each profile's entry of layer r + 1
    for (int r = m - 1; r >= 0; --r) {
      std::map<std::pair<const void*, int>, int> ids;
      std::vector<int> here(K);
      for (size_t k = 0; k < K; ++k) {
        const auto key = std::make_pair(level0[k][others[r]], below[k]);
        auto it = ids.find(key);
        if (it == ids.end()) {
          it = ids.emplace(key, static_cast<int>(source[r].size())).first;
          source[r].push_back(k);
          next[r].push_back(below[k]);
        }
        here[k] = it->second;
      }
      below = here;
    }
    entry = m > 0 ? below : std::vector<int>(K, 0);
  }
};

// reusable buffers of one node's computation
struct QlkNodeScratch {
  LocalIndexTable locals;
  std::vector<int64_t> action;  // [q] the joint action of nested index q (own, then others)
  int action_vehicle = -1;      // the vehicle and counts `action` was built for
  std::array<int, kMaxVehicles> action_count{};
  std::vector<PathValue> value;  // [e] the edge values the expectation averages
  // [r] partial sums of layer r: [prefix * entries + s], prefix over (own, b_0 .. b_{r-1})
  std::vector<std::vector<PathValue>> layer;
  std::vector<const double*> p;  // [s] the distributions of a layer's entries at the node
  // [r][s] the first entry of layer r whose partial sums equal entry s's at this node (its
  // distribution the same bits and its continuation the same): those sums are copied
  std::vector<std::vector<int>> same_as;
  std::vector<int> first_profile;  // [s] the first profile of layer 0's entry s, or -1
  // the expected safety, progress and score of each own action, profile-minor
  std::vector<double> eu_safety, eu_progress, eu_score, scores;
};

// The expectation of x.value over the others' level-0 mixtures as nested sums, the innermost
// over the last of the others: E[v | own] = sum_b0 p0(b0) sum_b1 p1(b1) ... v(own, b0, b1, ...).
// Each sum runs in increasing local index from 0, whatever the batch, so a profile's numbers
// do not depend on which profiles share its partial sums. Writes profile k's expected safety,
// progress and score of own action a to eu_safety[a * stride + k] (and so on).
void NestedExpectation(const NodeView& view, int i, const QlkBatch& batch,
                       const std::vector<std::vector<const QuantalMaxmax*>>& level0, size_t stride,
                       double* eu_safety, double* eu_progress, double* eu_score,
                       QlkNodeScratch& x) {
  const size_t K = batch.entry.size();
  const int m = static_cast<int>(batch.others.size());
  const int count = view.count[i];
  // joint actions in nested order: own most significant, then the others in vehicle order
  size_t nested = size_t(count);
  for (int j : batch.others) nested *= size_t(view.count[j]);
  // (the same for every node of the same shape: rebuilt only when the counts change)
  bool same = x.action_vehicle == i && x.action.size() == nested;
  for (int j = 0; same && j < view.vehicles; ++j) same = x.action_count[j] == view.count[j];
  if (!same) {
    x.action_vehicle = i;
    for (int j = 0; j < view.vehicles; ++j) x.action_count[j] = view.count[j];
    x.action.resize(nested);
    // an odometer over (own, b_0 .. b_{m-1}), the last of the others fastest
    std::array<int, kMaxVehicles> b{};
    int own = 0;
    for (size_t q = 0; q < nested; ++q) {
      int64_t e = int64_t(own) * view.stride[i];
      for (int r = 0; r < m; ++r) e += b[r] * view.stride[batch.others[r]];
      x.action[q] = e;
      int r = m - 1;
      for (; r >= 0; --r) {
        if (++b[r] < view.count[batch.others[r]]) break;
        b[r] = 0;
      }
      if (r < 0) ++own;
    }
  }
  x.layer.resize(std::max(m, 1));
  x.same_as.resize(std::max(m, 1));
  if (m == 0) {
    // nobody else: the expectation is the value itself
    for (int a = 0; a < count; ++a)
      for (size_t k = 0; k < K; ++k) {
        const PathValue& v = x.value[size_t(x.action[a])];
        eu_safety[size_t(a) * stride + k] = v.safety;
        eu_progress[size_t(a) * stride + k] = v.progress;
        eu_score[size_t(a) * stride + k] = v.score;
      }
    return;
  }
  // innermost first: layer r sums layer r + 1 (or the values) over the others' part b_r
  size_t prefixes = nested;
  for (int r = m - 1; r >= 0; --r) {
    const int j = batch.others[r];
    const int c = view.count[j];
    prefixes /= size_t(c);
    const size_t entries = batch.source[r].size();
    x.p.resize(entries);
    for (size_t s = 0; s < entries; ++s)
      x.p[s] = level0[batch.source[r][s]][j]->p.at(view.level, view.node);
    std::vector<PathValue>& out = x.layer[r];
    out.resize(prefixes * entries);
    const size_t below_entries = r + 1 < m ? batch.source[r + 1].size() : 0;
    // entries of different types often have the same distribution at a node (no best-case
    // safety between their types): the same operands give the same sums, so they are copied
    std::vector<int>& same_as = x.same_as[r];
    same_as.resize(entries);
    for (size_t s = 0; s < entries; ++s) {
      same_as[s] = int(s);
      for (size_t t = 0; t < s; ++t) {
        if (same_as[t] != int(t)) continue;
        if (r + 1 < m && x.same_as[r + 1][size_t(batch.next[r][t])] !=
                             x.same_as[r + 1][size_t(batch.next[r][s])])
          continue;
        if (std::memcmp(x.p[t], x.p[s], sizeof(double) * size_t(c)) != 0) continue;
        same_as[s] = int(t);
        break;
      }
    }
    for (size_t prefix = 0; prefix < prefixes; ++prefix) {
      for (size_t s = 0; s < entries; ++s) {
        if (same_as[s] != int(s)) {
          out[prefix * entries + s] = out[prefix * entries + size_t(same_as[s])];
          continue;
        }
        const double* p = x.p[s];
        PathValue acc{0.0, 0.0, 0.0};
        for (int b = 0; b < c; ++b) {
          const size_t q = prefix * size_t(c) + size_t(b);
          const PathValue& v = r + 1 < m
                                   ? x.layer[r + 1][q * below_entries + size_t(batch.next[r][s])]
                                   : x.value[size_t(x.action[q])];
          acc.safety += p[b] * v.safety;
          acc.progress += p[b] * v.progress;
          acc.score += p[b] * v.score;
        }
        out[prefix * entries + s] = acc;
      }
    }
  }
  const size_t entries0 = batch.source[0].size();
  for (int a = 0; a < count; ++a)
    for (size_t k = 0; k < K; ++k) {
      const PathValue& v = x.layer[0][size_t(a) * entries0 + size_t(batch.entry[k])];
      eu_safety[size_t(a) * stride + k] = v.safety;
      eu_progress[size_t(a) * stride + k] = v.progress;
      eu_score[size_t(a) * stride + k] = v.score;
    }
}

// the last-level edges' values for vehicle i under `rule` into x.value (LeafEdgeValue's
// operations: from parts whose type-free half serves every own type)
void FillLeafValues(const ValueRule& rule, const NodeView& view,
                    const std::vector<LeafEdgeParts>& parts, QlkNodeScratch& x) {
  x.value.resize(size_t(view.actions));
  for (int64_t e = 0; e < view.actions; ++e) parts[size_t(e)].WriteFor(rule, &x.value[size_t(e)]);
}

// the type-free parts of the last-level edges of `view` for vehicle i
void FillLeafParts(const GameTree& tree, const ValueRule& any_rule, int i, const NodeView& view,
                   const LocalIndexTable& locals, std::vector<LeafEdgeParts>* parts) {
  parts->clear();
  for (int64_t e = 0; e < view.actions; ++e)
    parts->emplace_back(tree, any_rule, view.edge_begin + e, i, view.first[i] + locals.Local(e, i));
}

// Vehicle i's level-1 response at one node for the K profiles of a batch at once.
// child_value(k, child): the value of the child node reached under profile k (interior
// levels). Writes each profile's distribution to probability[k] and its value to value[k].
// At the last level the edge values depend on i's own type alone and the partial sums are
// shared by the profiles; the caller has written the edges' leaf values to x.value
// (FillLeafValues). Above it the values depend on the profile, which is then solved alone (a
// lone batch has the same sums in the same order).
template <typename ChildValue>
void SolveQlkNode(const GameTree& tree, const ValueRule& rule, int i, double lambda,
                  const NodeView& view, const QlkBatch& batch, const QlkBatch& lone,
                  const std::vector<std::vector<const QuantalMaxmax*>>& level0,
                  ChildValue child_value, QlkNodeScratch& x, double* const* probability,
                  PathValue* value) {
  const int level = view.level;
  const bool last = level + 1 == tree.levels();
  const size_t K = level0.size();
  x.locals.Fit(view);
  const LocalIndexTable& locals = x.locals;
  const int count = view.count[i];
  x.eu_safety.resize(size_t(count) * K);
  x.eu_progress.resize(size_t(count) * K);
  x.eu_score.resize(size_t(count) * K);
  if (last) {
    // the leaf's value depends on the own type alone: once for every profile
    NestedExpectation(view, i, batch, level0, K, x.eu_safety.data(), x.eu_progress.data(),
                      x.eu_score.data(), x);
  } else {
    x.value.resize(size_t(view.actions));
    const ChildIndex children = MakeChildIndex(tree, view);
    std::vector<std::vector<const QuantalMaxmax*>> one(1);
    for (size_t k = 0; k < K; ++k) {
      for (int64_t e = 0; e < view.actions; ++e) {
        const int t = view.first[i] + locals.Local(e, i);
        x.value[size_t(e)] =
            rule.Step(tree.safety(level, view.edge_begin + e, i), tree.progress(i, t),
                      child_value(k, ChildAt(children, view, locals, e)), level);
      }
      one[0] = level0[k];
      // the lone batch's single column is column k
      NestedExpectation(view, i, lone, one, K, x.eu_safety.data() + k, x.eu_progress.data() + k,
                        x.eu_score.data() + k, x);
    }
  }
  x.scores.resize(count);
  // at the last level, profiles whose expectations were copied from the same entry have the
  // same scores: their distribution and value are copied too (the same bits)
  const bool shared = last && !batch.others.empty();
  if (shared) x.first_profile.assign(batch.source[0].size(), -1);
  for (size_t k = 0; k < K; ++k) {
    double* p = probability[k];
    if (shared) {
      int& first = x.first_profile[size_t(x.same_as[0][size_t(batch.entry[k])])];
      if (first >= 0) {
        std::copy(probability[first], probability[first] + count, p);
        value[k] = value[first];
        continue;
      }
      first = int(k);
    }
    for (int a = 0; a < count; ++a) x.scores[a] = x.eu_score[size_t(a) * K + k];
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
  // SolveQlkBatches' last level: each batch's values [b][k * nodes + node], the edges' parts
  // and the previous own type's leaf values
  std::vector<std::vector<PathValue>> leaf;
  std::vector<LeafEdgeParts> parts;
  std::vector<PathValue> previous;
};

// the batch structure of a set of profiles' level-0 distributions
QlkBatch MakeBatch(int n, int i, const std::vector<std::vector<const QuantalMaxmax*>>& level0) {
  std::vector<std::vector<const void*>> keys;
  for (const auto& row : level0) keys.emplace_back(row.begin(), row.end());
  return QlkBatch(n, i, keys);
}

// One own type's batch of vehicle i: profiles that share i's own type (so the last level's
// edge values and the partial sums over the others are computed once for all of them) and
// differ in the others' types, given by their level-0 distributions (level0[k][j], vehicle
// j's in profile k).
struct QlkBatchInput {
  const std::vector<std::vector<double>>* profiles;
  const std::vector<std::vector<const QuantalMaxmax*>>* level0;
};

// Solves vehicle i's QLk for several batches (own types) at once, each profile as it would be
// solved alone. The last level node by node for every batch: the edges' type-free parts read
// once, and a batch whose leaf values at a node are the previous batch's bit for bit, with the
// same level-0 distributions, copies that batch's values there (the same operands); then the
// levels above, batch by batch. From vehicle i's slice offsets, with `scratch` for the levels'
// values: touches no session, so calls run at once on different scratches (SolveQlkAhead).
std::vector<std::vector<std::unique_ptr<QlkResult>>> SolveQlkBatches(
    const GameTree& tree, int i, double lambda, const std::vector<QlkBatchInput>& inputs,
    const std::shared_ptr<const SliceOffsets>& offsets, QlkLevelScratch& scratch) {
  const int n = tree.vehicle_count();
  const int last = tree.levels() - 1;
  const size_t B = inputs.size();
  std::vector<ValueRule> rules;
  std::vector<QlkBatch> batches, lones;
  std::vector<std::vector<std::unique_ptr<QlkResult>>> out(B);
  for (const QlkBatchInput& in : inputs) {
    rules.emplace_back(tree.scenario().game, (*in.profiles)[0][i]);
    batches.push_back(MakeBatch(n, i, *in.level0));
    lones.push_back(MakeBatch(n, i, {(*in.level0)[0]}));
  }
  // (a batch may copy the previous one's values only where it reads the same distributions)
  std::vector<char> same_others(B, 0);
  for (size_t b = 1; b < B; ++b) same_others[b] = *inputs[b].level0 == *inputs[b - 1].level0;
  for (size_t b = 0; b < B; ++b)
    for (size_t k = 0; k < inputs[b].profiles->size(); ++k)
      out[b].push_back(std::make_unique<QlkResult>(offsets));
  std::vector<double*> probability;
  std::vector<PathValue> value;

  // the last level, every batch at each node
  const int64_t leaves = tree.node_count(last);
  scratch.leaf.resize(std::max(scratch.leaf.size(), B));
  for (size_t b = 0; b < B; ++b)
    scratch.leaf[b].resize(size_t(leaves) * inputs[b].profiles->size());
  QlkNodeScratch& x = scratch.node;
  auto dead_end = [&](int64_t node) {
    for (size_t b = 0; b < B; ++b)
      for (size_t k = 0; k < inputs[b].profiles->size(); ++k)
        scratch.leaf[b][k * leaves + node] = rules[b].DeadEnd();
  };
  auto leaf_values = [&](int64_t node) {
    const NodeView view = MakeNodeView(tree, last, node);
    if (view.actions == 0) return dead_end(node);
    x.locals.Fit(view);
    FillLeafParts(tree, rules[0], i, view, x.locals, &scratch.parts);
    for (size_t b = 0; b < B; ++b) {
      const size_t K = inputs[b].profiles->size();
      FillLeafValues(rules[b], view, scratch.parts, x);
      if (b > 0 && same_others[b] && SameScores(x.value, scratch.previous)) {
        for (size_t k = 0; k < K; ++k)
          scratch.leaf[b][k * leaves + node] = scratch.leaf[b - 1][k * leaves + node];
        continue;
      }
      // the last level's distributions are not kept (recomputed when asked)
      scratch.probability.resize(K * view.count[i]);
      probability.resize(K);
      value.resize(K);
      for (size_t k = 0; k < K; ++k) probability[k] = &scratch.probability[k * view.count[i]];
      auto no_child = [](size_t, int64_t) { return PathValue{}; };
      SolveQlkNode(tree, rules[b], i, lambda, view, batches[b], lones[b], *inputs[b].level0,
                   no_child, x, probability.data(), value.data());
      for (size_t k = 0; k < K; ++k) scratch.leaf[b][k * leaves + node] = value[k];
      // (SolveQlkNode leaves x.value as it found it at the last level)
      std::swap(scratch.previous, x.value);
    }
  };
  // a node like an earlier one has its edges and the others' level-0 distributions (they
  // are computed from the same numbers): every batch's values there
  auto copy_kind = [&](int64_t kind, int64_t node) {
    if (tree.action_count(last, node) == 0) return dead_end(node);
    for (size_t b = 0; b < B; ++b)
      for (size_t k = 0; k < inputs[b].profiles->size(); ++k)
        scratch.leaf[b][k * leaves + node] = scratch.leaf[b][k * leaves + kind];
  };
  ForEachNodeByKind(tree, last, leaf_values, copy_kind);

  // the levels above, batch by batch
  for (size_t b = 0; b < B; ++b) {
    const size_t K = inputs[b].profiles->size();
    const std::vector<std::vector<const QuantalMaxmax*>>& level0 = *inputs[b].level0;
    probability.resize(K);
    value.resize(K);
    scratch.below.swap(scratch.leaf[b]);
    for (int level = last - 1; level >= 0; --level) {
      const int64_t nodes = tree.node_count(level);
      scratch.here.resize(size_t(nodes) * K);
      const int64_t below_nodes = tree.node_count(level + 1);
      auto child_value = [&](size_t k, int64_t child) -> const PathValue& {
        return scratch.below[k * below_nodes + child];
      };
      for (int64_t node = 0; node < nodes; ++node) {
        const NodeView view = MakeNodeView(tree, level, node);
        if (view.actions == 0) {
          for (size_t k = 0; k < K; ++k) scratch.here[k * nodes + node] = rules[b].DeadEnd();
          continue;
        }
        for (size_t k = 0; k < K; ++k) probability[k] = out[b][k]->probability.at(level, node);
        SolveQlkNode(tree, rules[b], i, lambda, view, batches[b], lones[b], level0, child_value, x,
                     probability.data(), value.data());
        for (size_t k = 0; k < K; ++k) scratch.here[k * nodes + node] = value[k];
      }
      std::swap(scratch.here, scratch.below);
    }
    // (the buffer back to its batch's slot, keeping its capacity for the next call)
    scratch.below.swap(scratch.leaf[b]);
  }
  return out;
}

// SolveQlkBatches for one batch
std::vector<std::unique_ptr<QlkResult>> SolveQlkBatch(
    const GameTree& tree, int i, double lambda, const std::vector<std::vector<double>>& profiles,
    const std::vector<std::vector<const QuantalMaxmax*>>& level0,
    const std::shared_ptr<const SliceOffsets>& offsets, QlkLevelScratch& scratch) {
  return std::move(
      SolveQlkBatches(tree, i, lambda, {QlkBatchInput{&profiles, &level0}}, offsets, scratch)[0]);
}

// SolveQlkBatch with the session's level-0 distributions, offsets and scratch
std::vector<std::unique_ptr<QlkResult>> SolveQlk(SolveSession& session, int i, double lambda,
                                                 const std::vector<std::vector<double>>& profiles) {
  const int n = session.tree().vehicle_count();
  std::vector<std::vector<const QuantalMaxmax*>> level0(
      profiles.size(), std::vector<const QuantalMaxmax*>(n, nullptr));
  for (size_t k = 0; k < profiles.size(); ++k)
    for (int j = 0; j < n; ++j)
      if (j != i) level0[k][j] = &QuantalMaxmaxFor(session, j, profiles[k][j], lambda);
  return SolveQlkBatch(session.tree(), i, lambda, profiles, level0, SliceOffsetsFor(session, i),
                       session.Cache<QlkLevelScratch>());
}

// A last-level node's distribution for one profile, as SolveQlk computed it.
std::vector<double> LastLevelQlk(SolveSession& session, int i, double lambda,
                                 const std::vector<double>& types, const NodeView& view) {
  const GameTree& tree = session.tree();
  const int n = tree.vehicle_count();
  std::vector<double> p(view.count[i], 0.0);
  if (view.actions == 0) return p;
  std::vector<std::vector<const QuantalMaxmax*>> level0(
      1, std::vector<const QuantalMaxmax*>(n, nullptr));
  for (int j = 0; j < n; ++j)
    if (j != i) level0[0][j] = &QuantalMaxmaxFor(session, j, types[j], lambda);
  const QlkBatch lone = MakeBatch(n, i, level0);
  const ValueRule rule(tree.scenario().game, types[i]);
  QlkNodeScratch scratch;
  scratch.locals.Fit(view);
  std::vector<LeafEdgeParts> parts;
  FillLeafParts(tree, rule, i, view, scratch.locals, &parts);
  FillLeafValues(rule, view, parts, scratch);
  double* out = p.data();
  PathValue value;
  SolveQlkNode(
      tree, rule, i, lambda, view, lone, lone, level0, [](size_t, int64_t) { return PathValue{}; },
      scratch, &out, &value);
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
  QlkCache& cache = session.Cache<QlkCache>();
  const auto key = std::make_tuple(i, lambda, types);
  auto it = cache.results.find(key);
  if (it != cache.results.end()) return *it->second;
  session.RequireWritable("qlk distributions");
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

}  // namespace

// [SECTION] solving ahead

// a batch of SolveQlkAhead: per request and own type, the profiles not solved yet
struct QlkAhead::Batch {
  int vehicle;
  double lambda;
  std::vector<std::vector<double>> profiles;
  std::vector<std::vector<const QuantalMaxmax*>> level0;
  std::vector<std::unique_ptr<QlkResult>> solved;
};

// what Run reads and fills, all looked up or reserved by the constructor
struct QlkAhead::State {
  State(const SolveSession& s, QlkCache& c, QuantalMaxmaxCache& l)
      : session(s), cache(c), level0(l) {}
  const SolveSession& session;  // read through its filled best-case step safety only
  QlkCache& cache;
  QuantalMaxmaxCache& level0;
  std::vector<Batch> batches;
  std::vector<std::shared_ptr<const SliceOffsets>> offsets_of;
  // the level-0 distributions to build (their slots, reserved empty)
  std::vector<std::pair<std::tuple<int, double, double>, std::unique_ptr<QuantalMaxmax>*>> missing;
  bool best_decides = false;
  bool ready = true;  // false when stopped before the step safety they read was filled
};

QlkAhead::QlkAhead(SolveSession& session, const std::vector<QlkRequest>& requests,
                   const std::vector<std::vector<double>>& profiles, int threads,
                   const std::function<bool()>& stop) {
  const GameTree& tree = session.tree();
  const int n = tree.vehicle_count();
  state_ = std::make_unique<State>(session, session.Cache<QlkCache>(),
                                   session.Cache<QuantalMaxmaxCache>());
  state_->best_decides = BestSafetyDecides(tree);
  State& x = *state_;
  // batches: per request and own type, the profiles not solved yet (each once)
  std::map<std::tuple<int, double, double>, size_t> batch_of;  // (vehicle, lambda, own type)
  for (const QlkRequest& r : requests) {
    for (const std::vector<double>& types : profiles) {
      if (x.cache.results.count(std::make_tuple(r.vehicle, r.lambda, types))) continue;
      const auto key = std::make_tuple(r.vehicle, r.lambda, types[r.vehicle]);
      auto it = batch_of.find(key);
      if (it == batch_of.end()) {
        it = batch_of.emplace(key, x.batches.size()).first;
        x.batches.push_back({r.vehicle, r.lambda, {}, {}, {}});
      }
      Batch& b = x.batches[it->second];
      if (std::find(b.profiles.begin(), b.profiles.end(), types) == b.profiles.end())
        b.profiles.push_back(types);
    }
  }
  if (x.batches.empty()) return;
  // what the batches read: the offsets, and the level-0 distributions and best safeties,
  // whose missing slots are reserved here for Run to fill (each task its own slot)
  x.offsets_of.resize(size_t(n));
  for (int j = 0; j < n; ++j) x.offsets_of[j] = SliceOffsetsFor(session, j);
  for (Batch& b : x.batches) {
    for (const std::vector<double>& types : b.profiles)
      for (int j = 0; j < n; ++j) {
        if (j == b.vehicle) continue;
        const auto key = std::make_tuple(j, types[j], b.lambda);
        auto& slot = x.level0.by_key[key];
        if (!slot) {
          bool listed = false;
          for (const auto& m : x.missing) listed |= m.second == &slot;
          if (!listed) x.missing.push_back({key, &slot});
        }
      }
  }
  // and the best-case step safety those distributions read, filled here (the automata read
  // the same rows, so it is often there already)
  std::vector<std::pair<StepSafetyReference, int>> fill;
  for (const auto& m : x.missing) {
    const std::pair<StepSafetyReference, int> row{StepSafetyReference::kBestCase,
                                                  std::get<0>(m.first)};
    if (x.best_decides && !session.step_safety_filled(row.first, row.second) &&
        std::find(fill.begin(), fill.end(), row) == fill.end())
      fill.push_back(row);
  }
  x.ready = FillStepSafetyAhead(session, fill, threads, stop);
}

QlkAhead::~QlkAhead() = default;

void QlkAhead::Run(int threads, const std::function<bool()>& stop) {
  State& x = *state_;
  if (x.batches.empty() || !x.ready) return;
  const GameTree& tree = x.session.tree();
  const int n = tree.vehicle_count();
  // the level-0 distributions, then the batches
  ParallelFor(
      x.missing.size(), threads,
      [&](size_t k, int) {
        const auto& [key, slot] = x.missing[k];
        const int j = std::get<0>(key);
        *slot = std::make_unique<QuantalMaxmax>(
            tree, x.offsets_of[j], j, std::get<1>(key), std::get<2>(key),
            x.best_decides ? &x.session : nullptr);
      },
      stop);
  for (const auto& m : x.missing)
    if (!*m.second) return;  // stopped: nothing to solve the batches from
  for (Batch& b : x.batches) {
    b.level0.assign(b.profiles.size(), std::vector<const QuantalMaxmax*>(n, nullptr));
    for (size_t k = 0; k < b.profiles.size(); ++k)
      for (int j = 0; j < n; ++j)
        if (j != b.vehicle)
          b.level0[k][j] = x.level0.by_key.at(std::make_tuple(j, b.profiles[k][j], b.lambda)).get();
  }
  // the batches of one (vehicle, lambda) solved together, in increasing own type (neighbours
  // are the likeliest to copy each other's values), in as many pieces as keep the threads busy
  const int workers = ThreadCount(threads);
  std::map<std::pair<int, double>, std::vector<size_t>> groups;
  for (size_t k = 0; k < x.batches.size(); ++k)
    groups[{x.batches[k].vehicle, x.batches[k].lambda}].push_back(k);
  std::vector<std::vector<size_t>> tasks;
  for (auto& [key, members] : groups) {
    const int vehicle = key.first;
    std::sort(members.begin(), members.end(), [&](size_t a, size_t b) {
      return x.batches[a].profiles[0][vehicle] < x.batches[b].profiles[0][vehicle];
    });
    const size_t pieces =
        workers == 1
            ? 1
            : std::min(members.size(), (2 * size_t(workers) + groups.size() - 1) / groups.size());
    for (size_t p = 0; p < pieces; ++p)
      tasks.emplace_back(members.begin() + members.size() * p / pieces,
                         members.begin() + members.size() * (p + 1) / pieces);
  }
  // each thread with its own scratch
  std::vector<std::unique_ptr<QlkLevelScratch>> scratch;
  for (int w = 0; w < workers; ++w) scratch.push_back(std::make_unique<QlkLevelScratch>(tree));
  ParallelFor(
      tasks.size(), workers,
      [&](size_t t, int worker) {
        std::vector<QlkBatchInput> inputs;
        for (size_t k : tasks[t]) inputs.push_back({&x.batches[k].profiles, &x.batches[k].level0});
        const Batch& first = x.batches[tasks[t].front()];
        auto solved = SolveQlkBatches(tree, first.vehicle, first.lambda, inputs,
                                      x.offsets_of[first.vehicle], *scratch[size_t(worker)]);
        for (size_t k = 0; k < tasks[t].size(); ++k)
          x.batches[tasks[t][k]].solved = std::move(solved[k]);
      },
      stop);
}

void QlkAhead::Commit() {
  State& x = *state_;
  // into the session: a later profile of the same own type is then solved in a batch too
  for (Batch& b : x.batches) {
    if (b.solved.empty()) continue;
    for (size_t k = 0; k < b.profiles.size(); ++k)
      x.cache.results.emplace(std::make_tuple(b.vehicle, b.lambda, b.profiles[k]),
                              std::move(b.solved[k]));
    ++x.cache.solved_alone[{b.vehicle, b.profiles[0][b.vehicle], b.lambda}];
    b.solved.clear();
  }
}

void SolveQlkAhead(SolveSession& session, const std::vector<QlkRequest>& requests,
                   const std::vector<std::vector<double>>& profiles, int threads,
                   const std::function<bool()>& stop) {
  QlkAhead ahead(session, requests, profiles, threads, stop);
  ahead.Run(threads, stop);
  ahead.Commit();
}

void QlkAheadJob::Add(const QlkRequest& request) {
  for (const QlkRequest& r : requests_)
    if (r.vehicle == request.vehicle && r.lambda == request.lambda) return;
  requests_.push_back(request);
}

void QlkAheadJob::Run(SolveSession& session, const std::vector<std::vector<double>>& combinations,
                      int threads, const std::function<bool()>& stop) {
  SolveQlkAhead(session, requests_, combinations, threads, stop);
}

namespace {

// QlkAhead's three steps as a job beside the others
class QlkBeside : public AheadJob::Beside {
 public:
  QlkBeside(SolveSession& session, const std::vector<QlkRequest>& requests,
            const std::vector<std::vector<double>>& combinations, int threads,
            const std::function<bool()>& stop)
      : ahead_(session, requests, combinations, threads, stop) {}
  void Compute(int threads, const std::function<bool()>& stop) override { ahead_.Run(threads, stop); }
  void Commit() override { ahead_.Commit(); }

 private:
  QlkAhead ahead_;
};

}  // namespace

std::unique_ptr<AheadJob::Beside> QlkAheadJob::PrepareBeside(
    SolveSession& session, const std::vector<std::vector<double>>& combinations, int threads,
    const std::function<bool()>& stop) {
  return std::make_unique<QlkBeside>(session, requests_, combinations, threads, stop);
}

namespace {

class QlkModel : public BehaviourModel {
 public:
  std::string name() const override { return "qlk"; }
  std::string layer() const override { return "strategic"; }
  std::string summary() const override {
    return "quantal level-k (baseline): quantal response P(a) ~ exp(lambda EU(a)) to "
           "quantal-maxmax level-0 agents";
  }
  bool complete_information() const override { return true; }
  std::vector<std::string> option_names() const override { return {"lambda"}; }
  ModelOptions ParseOptions(const std::map<std::string, OptionValue>& options,
                            const std::string& pointer) const override {
    QlkOptions o;
    for (const auto& [key, value] : options) {
      RequireKnownOption(name(), key, pointer, option_names());
      o.lambda = OptionNumber(value, pointer + "/" + key, 0.0, 1000.0, false);
    }
    return o;
  }
  void PlanAhead(AheadPlan& plan, int vehicle, const ModelOptions& options) const override {
    plan.Get<QlkAheadJob>().Add({vehicle, options.As<QlkOptions>().lambda});
  }
  Solution Solve(SolveSession& session, const ModelQuery& q, int level,
                 int64_t node) const override {
    const NodeView view = MakeNodeView(session.tree(), level, node);
    const QlkResult& result = QlkFor(session, q.vehicle, q.options.As<QlkOptions>().lambda, q.types);
    std::vector<double> recomputed;
    const double* probability = nullptr;
    if (level + 1 == session.tree().levels()) {
      recomputed = LastLevelQlk(session, q.vehicle, q.options.As<QlkOptions>().lambda, q.types, view);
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
