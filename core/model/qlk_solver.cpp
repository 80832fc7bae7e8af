#include "core/model/qlk_solver.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/model/solve_play.h"
#include "core/tree/like_nodes.h"

namespace gdch::qlk {
namespace {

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
    parts->emplace_back(tree, any_rule, view.utility_row + e, i, view.first[i] + locals.Local(e, i));
}

// Vehicle i's level-1 response at one node for the K profiles of a batch at once.
// child_slot(child): where a child node's values are kept, child_value(k, slot): the value
// of the child kept at `slot` under profile k (interior levels). Writes each profile's distribution
// to probability[k] and its value to value[k]. At the last level the edge values depend on i's own
// type alone and the partial sums are shared by the profiles; the caller has written the edges'
// leaf values to x.value (FillLeafValues). Above it the values depend on the profile, which is then
// solved alone (a lone batch has the same sums in the same order).
template <typename ChildSlot, typename ChildValue>
void SolveQlkNode(const GameTree& tree, const ValueRule& rule, int i, double lambda,
                  const NodeView& view, const QlkBatch& batch, const QlkBatch& lone,
                  const std::vector<std::vector<const QuantalMaxmax*>>& level0,
                  ChildSlot child_slot, ChildValue child_value, QlkNodeScratch& x,
                  double* const* probability, PathValue* value) {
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
    // each edge's child, found once for every profile
    const ChildIndex children = MakeChildIndex(tree, view);
    x.child_slot.resize(size_t(view.actions));
    for (int64_t e = 0; e < view.actions; ++e)
      x.child_slot[size_t(e)] = child_slot(ChildAt(children, view, locals, e));
    std::vector<std::vector<const QuantalMaxmax*>> one(1);
    for (size_t k = 0; k < K; ++k) {
      for (int64_t e = 0; e < view.actions; ++e) {
        const int t = view.first[i] + locals.Local(e, i);
        x.value[size_t(e)] =
            rule.Step(tree.row_safety(level, view.utility_row + e, i), tree.progress(i, t),
                      child_value(k, x.child_slot[size_t(e)]), level);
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

// the batch structure of a set of profiles' level-0 distributions
QlkBatch MakeBatch(int n, int i, const std::vector<std::vector<const QuantalMaxmax*>>& level0) {
  std::vector<std::vector<const void*>> keys;
  for (const auto& row : level0) keys.emplace_back(row.begin(), row.end());
  return QlkBatch(n, i, keys);
}

}  // namespace

namespace {

// one batch's levels above the last, bottom up from its last-level values `leaf` (by kind,
// [k * kinds + GameTree::KindIndex]; given back as it was, keeping its capacity); each
// node's distributions into `out`
void SolveQlkLevelsAbove(const GameTree& tree, int i, double lambda, const ValueRule& rule,
                         const QlkBatch& batch, const QlkBatch& lone,
                         const std::vector<std::vector<const QuantalMaxmax*>>& level0,
                         std::vector<PathValue>& leaf,
                         std::vector<std::unique_ptr<QlkResult>>& out, QlkLevelScratch& scratch) {
  const int last = tree.levels() - 1;
  const size_t K = out.size();
  std::vector<double*> probability(K);
  std::vector<PathValue> value(K);
  QlkNodeScratch& x = scratch.node;
  scratch.below.swap(leaf);
  for (int level = tree.levels() - 2; level >= 0; --level) {
    const int64_t nodes = tree.node_count(level);
    scratch.here.resize(size_t(nodes) * K);
    // the last level's values are stored by kind, the others' by node
    const bool below_last = level + 1 == last;
    const int64_t below_count = below_last ? tree.kind_count(last) : tree.node_count(level + 1);
    auto child_slot = [&](int64_t child) {
      return below_last ? tree.KindIndex(last, child) : child;
    };
    auto child_value = [&](size_t k, int64_t slot) -> const PathValue& {
      return scratch.below[k * below_count + slot];
    };
    for (int64_t node = 0; node < nodes; ++node) {
      const NodeView view = MakeNodeView(tree, level, node);
      if (view.actions == 0) {
        for (size_t k = 0; k < K; ++k) scratch.here[k * nodes + node] = rule.DeadEnd();
        continue;
      }
      for (size_t k = 0; k < K; ++k) probability[k] = out[k]->probability.at(level, node);
      SolveQlkNode(tree, rule, i, lambda, view, batch, lone, level0, child_slot, child_value, x,
                   probability.data(), value.data());
      for (size_t k = 0; k < K; ++k) scratch.here[k * nodes + node] = value[k];
    }
    std::swap(scratch.here, scratch.below);
  }
  scratch.below.swap(leaf);
}

}  // namespace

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

  // the last level, every batch at each kind of node (like nodes have the same edges and the
  // others' same level-0 distributions, computed from the same numbers: the same values)
  const int64_t kinds = tree.kind_count(last);
  scratch.leaf.resize(std::max(scratch.leaf.size(), B));
  for (size_t b = 0; b < B; ++b) scratch.leaf[b].resize(size_t(kinds) * inputs[b].profiles->size());
  QlkNodeScratch& x = scratch.node;
  auto dead_end = [&](int64_t slot) {
    for (size_t b = 0; b < B; ++b)
      for (size_t k = 0; k < inputs[b].profiles->size(); ++k)
        scratch.leaf[b][k * kinds + slot] = rules[b].DeadEnd();
  };
  auto leaf_values = [&](int64_t node) {
    const int64_t slot = tree.KindIndex(last, node);
    const NodeView view = MakeNodeView(tree, last, node);
    if (view.actions == 0) return dead_end(slot);
    x.locals.Fit(view);
    FillLeafParts(tree, rules[0], i, view, x.locals, &scratch.parts);
    for (size_t b = 0; b < B; ++b) {
      const size_t K = inputs[b].profiles->size();
      FillLeafValues(rules[b], view, scratch.parts, x);
      if (b > 0 && same_others[b] && SameScores(x.value, scratch.previous)) {
        for (size_t k = 0; k < K; ++k)
          scratch.leaf[b][k * kinds + slot] = scratch.leaf[b - 1][k * kinds + slot];
        continue;
      }
      // the last level's distributions are not kept (recomputed when asked)
      scratch.probability.resize(K * view.count[i]);
      probability.resize(K);
      value.resize(K);
      for (size_t k = 0; k < K; ++k) probability[k] = &scratch.probability[k * view.count[i]];
      auto no_slot = [](int64_t child) { return child; };
      auto no_child = [](size_t, int64_t) { return PathValue{}; };
      SolveQlkNode(tree, rules[b], i, lambda, view, batches[b], lones[b], *inputs[b].level0,
                   no_slot, no_child, x, probability.data(), value.data());
      for (size_t k = 0; k < K; ++k) scratch.leaf[b][k * kinds + slot] = value[k];
      // (SolveQlkNode leaves x.value as it found it at the last level)
      std::swap(scratch.previous, x.value);
    }
  };
  // a node like an earlier one reads its kind's values
  ForEachNodeByKind(tree, last, leaf_values, [](int64_t, int64_t) {});

  // the levels above, batch by batch
  for (size_t b = 0; b < B; ++b)
    SolveQlkLevelsAbove(tree, i, lambda, rules[b], batches[b], lones[b], *inputs[b].level0,
                        scratch.leaf[b], out[b], scratch);
  return out;
}

namespace {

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

}  // namespace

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
  // the buffers of the thread (the runs of a frozen session ask from several at once), kept
  // from call to call: a play asks at every last-level node it reaches
  thread_local QlkNodeScratch scratch;
  thread_local std::vector<LeafEdgeParts> parts;
  scratch.action_vehicle = -1;  // (the expectation's action order: rebuilt for this tree)
  scratch.locals.Fit(view);
  FillLeafParts(tree, rule, i, view, scratch.locals, &parts);
  FillLeafValues(rule, view, parts, scratch);
  double* out = p.data();
  PathValue value;
  SolveQlkNode(
      tree, rule, i, lambda, view, lone, lone, level0, [](int64_t child) { return child; },
      [](size_t, int64_t) { return PathValue{}; }, scratch, &out, &value);
  return p;
}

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

}  // namespace gdch::qlk
