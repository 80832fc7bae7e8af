// [SECTION] index
// - edge values
// - last-level best responses, shared by every type profile
// - backward induction for one type profile
// - accessors and the session cache (and profiles solved ahead on several threads)
#include "core/model/subgame_perfect.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <utility>

#include "core/base/huge_page_allocator.h"
#include "core/base/parallel_for.h"
#include "core/tree/like_nodes.h"

namespace gdch {
namespace {

constexpr double kTie = 1e-9;

// best[a * n + i]: vehicle i's best score over its own actions with the others' parts of joint
// action a fixed, from the full table score[a * n + i]
void BestResponseScores(const NodeView& view, const std::vector<double>& score,
                        std::vector<double>* best) {
  const int n = view.vehicles;
  best->assign(size_t(view.actions) * n, -1e300);
  for (int i = 0; i < n; ++i) {
    ForEachOwnGroup(view, i, [&](int64_t base) {
      double m = -1e300;
      for (int k = 0; k < view.count[i]; ++k)
        m = std::max(m, score[size_t(base + k * view.stride[i]) * n + i]);
      for (int k = 0; k < view.count[i]; ++k)
        (*best)[size_t(base + k * view.stride[i]) * n + i] = m;
    });
  }
}

}  // namespace

// [SECTION] last-level best responses, shared by every type profile

// For one vehicle and own type, at every last-level joint node, the joint actions at which
// the vehicle's part is a best response to the others' parts (a bit per action): a leaf's
// payoff depends on the vehicle's own type alone. Kept by kind of node (nodes like each other
// have the same scores, so the same bits; GameTree::KindIndex). The scores themselves are not
// kept: an equilibrium's payoffs are computed again where they are read (a few per node, from
// the node's own rows), which costs less than a fresh pool of them (tens of MiB in a deep tree,
// most never read).
struct LeafBestResponses {
  const GameTree* tree = nullptr;
  int last = 0;                                             // the tree's last level
  int words = 0;                                            // 64-bit words per node
  std::vector<uint64_t, HugePageAllocator<uint64_t>> bits;  // [Slot(node) * words + w]
  // the tables built together (BuildLeafBestResponses) share a token; at each node,
  // score_class[slot] is the place, among them, of the first with the same bits and the same
  // scores at them (SameAtNode)
  std::shared_ptr<const char> build;
  std::vector<uint16_t> score_class;  // [Slot(node)]

  /// Where a last-level node's bits are kept: its kind's number.
  size_t Slot(int64_t node) const { return size_t(tree->KindIndex(last, node)); }
  /// A node's bits (words of them).
  const uint64_t* Bits(int64_t node) const { return &bits[Slot(node) * size_t(words)]; }

  /// Sized for the tree's last level, nothing filled (BuildLeafBestResponses).
  explicit LeafBestResponses(const GameTree& game_tree)
      : tree(&game_tree), last(game_tree.levels() - 1) {
    int64_t most = 0;
    for (int64_t node = 0; node < game_tree.node_count(last); ++node)
      most = std::max(most, game_tree.action_count(last, node));
    words = static_cast<int>((most + 63) / 64);
    bits.assign(size_t(game_tree.kind_count(last)) * words, 0);
    score_class.assign(size_t(game_tree.kind_count(last)), 0);
  }
};

namespace {

// Fills vehicle i's tables for several own types of one game (tables[t] for rules[t]) in one
// pass over the last level. At a node where a type's scores are the same bits as an earlier
// type's, its bits are copied from that type's; the edges' type-free inputs are read once for
// all of them.
void BuildLeafBestResponses(const GameTree& tree, int i, const std::vector<ValueRule>& rules,
                            const std::vector<LeafBestResponses*>& tables) {
  const int last = tree.levels() - 1;
  const size_t types = rules.size();
  if (types > size_t(std::numeric_limits<uint16_t>::max()))
    throw std::length_error("more own types than a best-response build numbers");
  std::vector<double> progress, continuation, step_safety, cont_safety;
  std::vector<std::vector<double>> score(types);
  std::vector<size_t> same(types);  // per type: the first type with the same scores at the node
  const auto build = std::make_shared<const char>(0);
  for (LeafBestResponses* table : tables) table->build = build;
  LocalIndexTable locals;
  auto tables_at = [&](int64_t node) {
    const NodeView view = MakeNodeView(tree, last, node);
    if (view.actions == 0) return;
    locals.Fit(view);
    const int count = view.count[i];
    progress.resize(count);
    continuation.resize(count);
    for (int k = 0; k < count; ++k) {
      progress[k] = tree.progress(i, view.first[i] + k);
      continuation[k] = tree.continuation_progress(i, view.first[i] + k);
    }
    // the edges' safeties in edge order (the tree's arrays are read front to back, once)
    step_safety.resize(size_t(view.actions));
    cont_safety.resize(size_t(view.actions));
    for (int64_t a = 0; a < view.actions; ++a) {
      step_safety[size_t(a)] = tree.row_safety(last, view.utility_row + a, i);
      cont_safety[size_t(a)] = tree.row_continuation_safety(view.utility_row + a, i);
    }
    // every type's scores; with four types or more (of one game) each of a score's four
    // cases is computed once and each type takes its own (LeafScoreCase: the same operations,
    // so the same bits; four divisions that the compiler pairs instead of one per type)
    for (size_t t = 0; t < types; ++t) score[t].resize(size_t(view.actions));
    const bool by_case = types >= 4 && rules[0].combines_steps();
    for (int64_t a = 0; a < view.actions; ++a) {
      const int k = locals.Local(a, i);
      const double ss = step_safety[size_t(a)], cs = cont_safety[size_t(a)];
      if (!by_case) {
        for (size_t t = 0; t < types; ++t)
          score[t][size_t(a)] = rules[t].LeafScore(ss, progress[k], cs, continuation[k]);
        continue;
      }
      std::array<double, 4> of_case;
      for (int c = 0; c < 4; ++c)
        of_case[size_t(c)] = rules[0].LeafScoreOfCase(c, ss, progress[k], cs, continuation[k]);
      for (size_t t = 0; t < types; ++t)
        score[t][size_t(a)] = of_case[size_t(rules[t].LeafScoreCase(ss, cs))];
    }
    const int64_t stride = view.stride[i];
    for (size_t t = 0; t < types; ++t) {
      const std::vector<double>& sc = score[t];
      same[t] = t;
      for (size_t u = 0; u < t; ++u)
        if (same[u] == u && SameScores(score[u], sc, [](double x) { return x; })) {
          same[t] = u;
          break;
        }
      LeafBestResponses& table = *tables[t];
      const size_t slot = table.Slot(node);
      uint64_t* out = &table.bits[slot * table.words];
      if (same[t] != t) {
        // the same scores: the same best responses, read from the earlier type's
        const LeafBestResponses& from = *tables[same[t]];
        std::copy(from.Bits(node), from.Bits(node) + table.words, out);
        table.score_class[slot] = from.score_class[slot];
        continue;
      }
      ForEachOwnGroup(view, i, [&](int64_t base) {
        double best = -1e300;
        for (int k = 0; k < count; ++k) best = std::max(best, sc[base + k * stride]);
        // the same test as a zero regret: best - score <= tie
        for (int k = 0; k < count; ++k) {
          const int64_t a = base + k * stride;
          if (best - sc[a] <= kTie) out[a >> 6] |= uint64_t{1} << (a & 63);
        }
      });
      // the first earlier type with these bits and these scores at them (its own class)
      table.score_class[slot] = static_cast<uint16_t>(t);
      for (size_t u = 0; u < t; ++u) {
        const LeafBestResponses& other = *tables[u];
        if (other.score_class[slot] != u) continue;
        const uint64_t* theirs = other.Bits(node);
        if (!std::equal(out, out + table.words, theirs)) continue;
        bool equal = true;
        for (int w = 0; w < table.words && equal; ++w)
          for (uint64_t m = out[w]; m != 0 && equal; m &= m - 1) {
            const size_t a = size_t(w) * 64 + size_t(__builtin_ctzll(m));
            equal = SameBits(score[u][a], sc[a]);
          }
        if (equal) {
          table.score_class[slot] = static_cast<uint16_t>(u);
          break;
        }
      }
    }
  };
  // a node like an earlier one (GameTree::LikeNode) has that one's scores, so its bits: kept
  // by kind
  ForEachNodeByKind(tree, last, tables_at, [](int64_t, int64_t) {});
}

}  // namespace

namespace {

struct LeafBestResponseCache {
  explicit LeafBestResponseCache(const GameTree&) {}
  std::map<std::pair<int, double>, std::unique_ptr<LeafBestResponses>> by_vehicle_type;
};

const LeafBestResponses& LeafBestResponsesFor(SolveSession& session, int i, const ValueRule& rule) {
  LeafBestResponseCache& cache = session.Cache<LeafBestResponseCache>();
  return *FindOrBuild(session, cache.by_vehicle_type, std::make_pair(i, rule.gamma()),
                      "last-level best responses", [&] {
                        auto table = std::make_unique<LeafBestResponses>(session.tree());
                        BuildLeafBestResponses(session.tree(), i, {rule}, {table.get()});
                        return table;
                      });
}

}  // namespace

// [SECTION] backward induction for one type profile

struct SubgamePerfect::LeafBuffer {
  // by kind of last-level node (GameTree::KindIndex)
  std::vector<PathValue> values;  // [kind * N + i] (see leaf_values_)
};

// Each profile reads the same of the tree above its selections: a leaf's edge from the kind's
// view, and at the level above the last each joint action's child kind. Read once for all the
// profiles (a view per kind and per profile cost more than the values read through it).
struct SubgamePerfect::KindPlan {
  explicit KindPlan(const GameTree& tree);
  // [kind] the utility row of the kind's first node (of its action 0)
  std::vector<int64_t> row;
  // [kind * N + i] vehicle i's first trajectory, trajectory count and stride there (as the
  // kind's NodeView)
  std::vector<int> first, count;
  std::vector<int64_t> stride;
  // the level above the last: each joint action's child kind, by the tree's edge numbering
  // (node k's actions from GameTree::edge_begin(level, k))
  std::vector<int32_t> child_kind;
};

SubgamePerfect::KindPlan::KindPlan(const GameTree& tree) {
  const int n = tree.vehicle_count(), last = tree.levels() - 1;
  const int64_t kinds = tree.kind_count(last);
  row.assign(size_t(kinds), 0);
  first.assign(size_t(kinds) * n, 0);
  count.assign(size_t(kinds) * n, 1);
  stride.assign(size_t(kinds) * n, 1);
  for (int64_t node = 0; node < tree.node_count(last); ++node) {
    if (!FirstOfKind(tree, last, node)) continue;
    const size_t kind = size_t(tree.KindIndex(last, node));
    const NodeView view = MakeNodeView(tree, last, node);
    row[kind] = view.utility_row;
    for (int i = 0; i < n; ++i) {
      first[kind * n + i] = view.first[i];
      count[kind * n + i] = view.count[i];
      stride[kind * n + i] = view.stride[i];
    }
  }
  if (last == 0) return;
  const int above = last - 1;
  child_kind.resize(size_t(tree.edge_count(above)));
  LocalIndexTable locals;
  for (int64_t node = 0; node < tree.node_count(above); ++node) {
    const NodeView view = MakeNodeView(tree, above, node);
    if (view.actions == 0) continue;
    locals.Fit(view);
    const ChildIndex children = MakeChildIndex(tree, view);
    int32_t* out = child_kind.data() + view.edge_begin;
    for (int64_t a = 0; a < view.actions; ++a)
      out[a] = static_cast<int32_t>(tree.KindIndex(last, ChildAt(children, view, locals, a)));
  }
}

namespace {

// the session's LeafBuffer, for profiles solved one at a time, and its plan, for all
struct SpneLeafScratch {
  explicit SpneLeafScratch(const GameTree& tree) : plan(tree) {}
  SubgamePerfect::LeafBuffer buffer;
  SubgamePerfect::KindPlan plan;
};

}  // namespace

SubgamePerfect::SubgamePerfect(SolveSession& session, const std::vector<double>& types)
    : session_(session), tree_(session.tree()), types_(types) {
  const int n = tree_.vehicle_count();
  for (int i = 0; i < n; ++i) rules_.emplace_back(tree_.scenario().game, types_[i]);
  for (int i = 0; i < n; ++i) responses_.push_back(&LeafBestResponsesFor(session, i, rules_[i]));
  Allocate();
  SpneLeafScratch& scratch = session.Cache<SpneLeafScratch>();
  Solve(scratch.buffer, scratch.plan);
}

SubgamePerfect::SubgamePerfect(SolveSession& session, const std::vector<double>& types,
                               std::vector<const LeafBestResponses*> responses, Unsolved)
    : session_(session), tree_(session.tree()), types_(types), responses_(std::move(responses)) {
  for (int i = 0; i < tree_.vehicle_count(); ++i)
    rules_.emplace_back(tree_.scenario().game, types_[i]);
  Allocate();
}

void SubgamePerfect::Allocate() {
  const int n = tree_.vehicle_count();
  const int levels = tree_.levels();
  selected_.resize(levels);
  equilibria_.resize(levels);
  values_.resize(levels);
  for (int level = 0; level < levels; ++level) {
    const int64_t slots = level + 1 == levels ? tree_.kind_count(level) : tree_.node_count(level);
    selected_[level].assign(size_t(slots), -1);
    equilibria_[level].assign(size_t(slots), 0);
    if (level + 1 < levels) values_[level].resize(size_t(tree_.node_count(level)) * n);
  }
}

void SubgamePerfect::SolveLeafNode(const NodeView& view, NodeScratch& scratch) {
  const int last = tree_.levels() - 1;
  const size_t slot = Slot(last, view.node);
  selected_[last][slot] = static_cast<int32_t>(Analyse(view, scratch, false));
  equilibria_[last][slot] = static_cast<int32_t>(scratch.equilibria_count);
}

void SubgamePerfect::Solve(LeafBuffer& buffer, const KindPlan& plan) {
  const int last = tree_.levels() - 1;
  NodeScratch scratch;
  auto solve_node = [&](int64_t node) {
    const NodeView view = MakeNodeView(tree_, last, node);
    if (view.actions == 0) return;
    SolveLeafNode(view, scratch);
  };
  // a node like an earlier one has its tables and scores: its selection, kept by kind
  ForEachNodeByKind(tree_, last, solve_node, [](int64_t, int64_t) {});
  SolveAbove(buffer, plan);
}

void SubgamePerfect::SolveAbove(LeafBuffer& buffer, const KindPlan& plan) {
  const int n = tree_.vehicle_count();
  const int last = tree_.levels() - 1;
  // the last level by kind (GameTree::KindIndex): like nodes selected the same joint action
  // of the same numbers (SolveLeavesTogether), so they have the same values
  const int64_t kinds = tree_.kind_count(last);
  std::vector<PathValue>& leaf = buffer.values;
  leaf.resize(size_t(kinds) * n);
  leaf_values_ = &leaf;
  plan_ = &plan;
  const std::vector<int32_t>& selected = selected_[last];
  // a leaf's value is its selected edge's: the edge's row from the kind's, read from the
  // tree's edge arrays with the prefetch ahead (scattered reads, a cache miss each otherwise)
  constexpr int64_t kAhead = 16;
  for (int64_t kind = 0; kind < kinds; ++kind) {
    const int64_t ahead = kind + kAhead;
    if (ahead < kinds && selected[size_t(ahead)] >= 0) {
      const int64_t row = plan.row[size_t(ahead)] + selected[size_t(ahead)];
      __builtin_prefetch(tree_.row_safeties(last, row));
      __builtin_prefetch(tree_.row_continuation_safeties(row));
    }
    const int64_t action = selected[size_t(kind)];
    PathValue* value = &leaf[size_t(kind) * n];
    if (action < 0) {
      for (int i = 0; i < n; ++i) value[i] = rules_[i].DeadEnd();
      continue;
    }
    const int64_t row = plan.row[size_t(kind)] + action;
    for (int i = 0; i < n; ++i) {
      const size_t at = size_t(kind) * n + i;
      // (NodeView::Trajectory of the kind's view)
      const int t = plan.first[at] + static_cast<int>((action / plan.stride[at]) % plan.count[at]);
      value[i] = LeafEdgeValue(tree_, rules_[i], row, i, t);
    }
  }
  // bottom-up: a node's payoffs need the selected equilibria below it
  NodeScratch scratch;
  for (int level = last - 1; level >= 0; --level) {
    for (int64_t node = 0; node < tree_.node_count(level); ++node) {
      const NodeView view = MakeNodeView(tree_, level, node);
      PathValue* value = &values_[level][size_t(node) * n];
      if (view.actions == 0) {
        for (int i = 0; i < n; ++i) value[i] = rules_[i].DeadEnd();
        continue;
      }
      const int64_t selected = Analyse(view, scratch, false);
      selected_[level][size_t(node)] = static_cast<int32_t>(selected);
      equilibria_[level][size_t(node)] = static_cast<int32_t>(scratch.equilibria_count);
      for (int i = 0; i < n; ++i) value[i] = ActionValue(view, selected, i);
    }
  }
  leaf_values_ = nullptr;
  plan_ = nullptr;
}

// [SECTION] profiles solved together

namespace {

// whether two best-response tables of one vehicle hold the same bits and scores at a node:
// told by their score classes when they were built together; else not known, and the caller
// analyses both (the same result, only not shared)
bool SameAtNode(const LeafBestResponses& a, const LeafBestResponses& b, int64_t node) {
  if (&a == &b) return true;
  if (a.build != b.build) return false;
  const size_t slot = a.Slot(node);
  return a.score_class[slot] == b.score_class[slot];
}

}  // namespace

bool SubgamePerfect::SolveLeavesTogether(const std::vector<SubgamePerfect*>& profiles, int threads,
                                         const std::function<bool()>& stop) {
  if (profiles.empty()) return true;
  const GameTree& tree = profiles.front()->tree_;
  const int n = tree.vehicle_count();
  const int last = tree.levels() - 1;
  const int64_t nodes = tree.node_count(last);
  // the distinct tables of each vehicle, and each profile's among them
  std::array<std::vector<const LeafBestResponses*>, kMaxVehicles> tables;
  std::vector<std::array<int, kMaxVehicles>> table_of(profiles.size());
  for (size_t p = 0; p < profiles.size(); ++p)
    for (int i = 0; i < n; ++i) {
      const LeafBestResponses* t = profiles[p]->responses_[size_t(i)];
      auto& list = tables[size_t(i)];
      const auto at = std::find(list.begin(), list.end(), t);
      table_of[p][size_t(i)] = static_cast<int>(at - list.begin());
      if (at == list.end()) list.push_back(t);
    }
  // a profile's key at a node: each vehicle's table replaced by the first of its tables that
  // holds the same there, in mixed radix
  std::array<size_t, kMaxVehicles> radix{};
  size_t keys = 1;
  for (int i = 0; i < n; ++i) {
    radix[size_t(i)] = keys;
    keys *= tables[size_t(i)].size();
  }
  // a node's analysis reads each vehicle's bits and the scores at them only (where it has an
  // equilibrium; the fallback reads every score, and is never copied): profiles with the same
  // key at a node select the same action there, bit for bit
  // (with very many distinct tables, as profiles of many off-grid types would give, the keys
  // outgrow a small table and the comparisons the analyses they save: every profile analyses
  // every node then)
  constexpr size_t kMostKeys = size_t{1} << 16;
  bool share = true;
  for (int i = 0; i < n; ++i) share &= tables[size_t(i)].size() <= 64;
  share &= keys <= kMostKeys;
  constexpr int64_t kChunk = 256;
  const size_t chunks = size_t((nodes + kChunk - 1) / kChunk);
  std::atomic<size_t> done{0};
  ParallelFor(
      chunks, threads,
      [&](size_t c, int) {
        NodeScratch scratch;
        std::array<std::vector<int>, kMaxVehicles> first_same;
        for (int i = 0; i < n; ++i) first_same[size_t(i)].resize(tables[size_t(i)].size());
        std::vector<int> analysed(share ? keys : 0, -1);  // by key: the profile that analysed it
        std::vector<size_t> touched;
        const int64_t end = std::min(nodes, int64_t(c + 1) * kChunk);
        for (int64_t node = int64_t(c) * kChunk; node < end; ++node) {
          // (a node like an earlier one takes its selections after, below)
          if (!FirstOfKind(tree, last, node)) continue;
          const NodeView view = MakeNodeView(tree, last, node);
          if (view.actions == 0) continue;
          if (!share) {
            for (SubgamePerfect* profile : profiles) profile->SolveLeafNode(view, scratch);
            continue;
          }
          for (int i = 0; i < n; ++i) {
            const auto& list = tables[size_t(i)];
            std::vector<int>& same = first_same[size_t(i)];
            for (size_t t = 0; t < list.size(); ++t) {
              same[t] = static_cast<int>(t);
              for (size_t u = 0; u < t; ++u)
                if (same[u] == static_cast<int>(u) && SameAtNode(*list[u], *list[t], node)) {
                  same[t] = static_cast<int>(u);
                  break;
                }
            }
          }
          for (size_t p = 0; p < profiles.size(); ++p) {
            size_t key = 0;
            for (int i = 0; i < n; ++i)
              key +=
                  size_t(first_same[size_t(i)][size_t(table_of[p][size_t(i)])]) * radix[size_t(i)];
            SubgamePerfect& profile = *profiles[p];
            if (analysed[key] >= 0) {
              const SubgamePerfect& from = *profiles[size_t(analysed[key])];
              const size_t slot = profile.Slot(last, node);
              profile.selected_[last][slot] = from.selected_[last][slot];
              profile.equilibria_[last][slot] = from.equilibria_[last][slot];
              continue;
            }
            profile.SolveLeafNode(view, scratch);
            if (scratch.equilibria_count > 0) {
              analysed[key] = static_cast<int>(p);
              touched.push_back(key);
            }
          }
          for (size_t key : touched) analysed[key] = -1;
          touched.clear();
        }
        ++done;
      },
      stop);
  // (a node like an earlier one (GameTree::LikeNode) has the same tables and scores in every
  // profile: the same selection, kept by kind)
  return done == chunks;
}

PathValue SubgamePerfect::LeafValue(int64_t node, int vehicle) const {
  return Value(MakeNodeView(tree_, tree_.levels() - 1, node), vehicle);
}

int64_t SubgamePerfect::Analyse(const NodeView& view, NodeScratch& scratch, bool order_all) const {
  const int n = tree_.vehicle_count();
  const int level = view.level;
  const bool last = level + 1 == tree_.levels();
  std::vector<int64_t>& equilibria = scratch.equilibria;
  std::vector<double>& score = scratch.score;
  scratch.locals.Fit(view);
  const LocalIndexTable& locals = scratch.locals;
  auto leaf_score = [&](int64_t a, int i) {
    const int64_t row = view.utility_row + a;
    const int t = view.first[i] + locals.Local(a, i);
    return rules_[i].LeafScore(tree_.row_safety(level, row, i), tree_.progress(i, t),
                               tree_.row_continuation_safety(row, i),
                               tree_.continuation_progress(i, t));
  };
  equilibria.clear();
  bool full_scores = true;
  if (last) {
    // the equilibria: joint actions where every vehicle best-responds
    const int words = responses_[0]->words;
    for (int w = 0; w < words; ++w) {
      uint64_t m = ~uint64_t{0};
      for (int i = 0; i < n; ++i) m &= responses_[i]->Bits(view.node)[w];
      for (; m != 0; m &= m - 1) equilibria.push_back(int64_t(w) * 64 + __builtin_ctzll(m));
    }
    if (!equilibria.empty()) {
      // payoffs of the equilibria only, kept with the best responses
      full_scores = false;
      score.resize(equilibria.size() * n);
      if (equilibria.size() > 1)
        for (size_t k = 0; k < equilibria.size(); ++k)
          for (int i = 0; i < n; ++i) score[k * n + i] = leaf_score(equilibria[k], i);
    } else {
      score.resize(size_t(view.actions) * n);
      for (int64_t a = 0; a < view.actions; ++a)
        for (int i = 0; i < n; ++i) score[size_t(a) * n + i] = leaf_score(a, i);
    }
  } else if (plan_ && level + 2 == tree_.levels()) {
    ScoresAboveLeaves(view, locals, score);
  } else {
    // payoffs: each edge's step backed up with the selected equilibrium below it
    const ChildIndex children = MakeChildIndex(tree_, view);
    score.resize(size_t(view.actions) * n);
    for (int64_t a = 0; a < view.actions; ++a) {
      const int64_t child = ChildAt(children, view, locals, a);
      const int64_t row = view.utility_row + a;
      for (int i = 0; i < n; ++i)
        score[size_t(a) * n + i] = rules_[i].StepScore(
            tree_.row_safety(level, row, i), tree_.progress(i, view.first[i] + locals.Local(a, i)),
            Value(level + 1, child, i), level);
    }
  }
  if (!last) {
    // best responses: the best score over each vehicle's own actions with the others fixed
    std::vector<double>& best = scratch.best;
    BestResponseScores(view, score, &best);
    for (int64_t a = 0; a < view.actions; ++a) {
      bool nash = true;
      for (int i = 0; i < n && nash; ++i)
        nash = best[size_t(a) * n + i] - score[size_t(a) * n + i] <= kTie;
      if (nash) equilibria.push_back(a);
    }
  }
  scratch.equilibria_count = equilibria.size();
  return Select(view, scratch, full_scores, order_all);
}

void SubgamePerfect::ScoresAboveLeaves(const NodeView& view, const LocalIndexTable& locals,
                                       std::vector<double>& score) const {
  const int n = tree_.vehicle_count();
  const int level = view.level;
  // (Value(level + 1, child, i) of the loop in Analyse: the child's value by its kind)
  const int32_t* child_kind = plan_->child_kind.data() + view.edge_begin;
  const PathValue* leaf = leaf_values_->data();
  score.resize(size_t(view.actions) * n);
  for (int64_t a = 0; a < view.actions; ++a) {
    const PathValue* below = leaf + size_t(child_kind[a]) * n;
    const int64_t row = view.utility_row + a;
    for (int i = 0; i < n; ++i)
      score[size_t(a) * n + i] = rules_[i].StepScore(
          tree_.row_safety(level, row, i), tree_.progress(i, view.first[i] + locals.Local(a, i)),
          below[i], level);
  }
}

int64_t SubgamePerfect::Select(const NodeView& view, NodeScratch& scratch, bool full_scores,
                               bool order_all) const {
  const int n = tree_.vehicle_count();
  const LocalIndexTable& locals = scratch.locals;
  std::vector<int64_t>& equilibria = scratch.equilibria;
  const std::vector<double>& score = scratch.score;
  // the sum of the vehicles' scores; without the full table `score` holds the equilibria's rows
  auto sum_at = [&](size_t row) {
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += score[row * n + i];
    return s;
  };
  // selection order: most total score, then the geometric key
  auto better = [&](int64_t a, int64_t b) {
    const double sa = sum_at(size_t(a)), sb = sum_at(size_t(b));
    if (sa > sb + kTie) return true;
    if (sb > sa + kTie) return false;
    return session_.KeyLess(view, a, b);
  };
  if (!equilibria.empty()) {
    if (equilibria.size() > 1) {
      // the order of `better`, with each equilibrium's sum and geometric ranks computed once
      const size_t count = equilibria.size();
      std::vector<double>& sums = scratch.sums;
      std::vector<int>& ranks = scratch.ranks;
      sums.resize(count);
      ranks.resize(count * n);
      for (size_t k = 0; k < count; ++k) {
        sums[k] = sum_at(full_scores ? size_t(equilibria[k]) : k);
        for (int r = 0; r < n; ++r) {
          const int i = session_.id_order()[r];
          ranks[k * n + r] =
              session_.TrajectoryRank(i, view.first[i] + locals.Local(equilibria[k], i));
        }
      }
      auto precedes = [&](size_t x, size_t y) {
        if (sums[x] > sums[y] + kTie) return true;
        if (sums[y] > sums[x] + kTie) return false;
        return std::lexicographical_compare(&ranks[x * n], &ranks[x * n] + n, &ranks[y * n],
                                            &ranks[y * n] + n);
      };
      // the selected equilibrium: one that no other precedes (a scan, not a sort)
      size_t pick = 0;
      for (size_t k = 1; k < count; ++k)
        if (precedes(k, pick)) pick = k;
      const int64_t selected = equilibria[pick];
      if (order_all) {
        std::vector<size_t>& order = scratch.order;
        order.resize(count);
        for (size_t k = 0; k < count; ++k) order[k] = k;
        std::sort(order.begin(), order.end(), precedes);
        // the tolerance makes near-ties intransitive: the listing starts with the selection
        const auto at = std::find(order.begin(), order.end(), pick);
        std::rotate(order.begin(), at, at + 1);
        std::vector<int64_t>& sorted = scratch.sorted;
        sorted.resize(count);
        for (size_t k = 0; k < count; ++k) sorted[k] = equilibria[order[k]];
        equilibria.swap(sorted);
      }
      return selected;
    }
    return equilibria.front();
  }
  // no pure equilibrium: the joint action of least maximal regret (full scores only)
  std::vector<double>& best = scratch.best;
  BestResponseScores(view, score, &best);
  auto regret = [&](int64_t a) {
    double r = 0.0;
    for (int i = 0; i < n; ++i) r = std::max(r, best[size_t(a) * n + i] - score[size_t(a) * n + i]);
    return r;
  };
  int64_t pick = 0;
  double pick_regret = regret(0);
  for (int64_t a = 1; a < view.actions; ++a) {
    const double r = regret(a);
    if (r < pick_regret - kTie || (r <= pick_regret + kTie && better(a, pick))) {
      pick = a;
      pick_regret = std::min(pick_regret, r);
    }
  }
  return pick;
}

// [SECTION] accessors and the session cache

EquilibriumNode SubgamePerfect::At(int level, int64_t node) const {
  EquilibriumNode e;
  e.selected = Selected(level, node);
  e.equilibria = equilibria_[level][Slot(level, node)];
  for (int i = 0; i < tree_.vehicle_count(); ++i) e.value[i] = Value(level, node, i);
  if (e.equilibria > 0) {
    // the listed equilibria are not stored: the node's analysis is repeated (microseconds)
    NodeScratch scratch;
    Analyse(MakeNodeView(tree_, level, node), scratch, true);
    e.listed = scratch.equilibria;
    if (e.listed.size() > static_cast<size_t>(kListedEquilibria))
      e.listed.resize(kListedEquilibria);
  }
  return e;
}

PathValue SubgamePerfect::ActionValue(int level, int64_t node, int64_t action, int vehicle) const {
  return ActionValue(MakeNodeView(tree_, level, node), action, vehicle);
}

int64_t SubgamePerfect::ChildOf(const NodeView& view, int64_t action) const {
  // the child's lattice nodes from the vehicles' trajectories
  std::array<int, kMaxVehicles> members{};
  for (int i = 0; i < view.vehicles; ++i)
    members[i] = tree_.lattice(i).child_of(view.Trajectory(i, action));
  return tree_.NodeOf(view.level + 1, members.data());
}

PathValue SubgamePerfect::ActionValue(const NodeView& view, int64_t action, int vehicle) const {
  PathValue child;
  if (view.level + 1 < tree_.levels())
    child = Value(view.level + 1, ChildOf(view, action), vehicle);
  return EdgeValue(tree_, rules_[vehicle], view, action, vehicle, child);
}

double SubgamePerfect::ActionSafety(const NodeView& view, int64_t action, int vehicle) const {
  const int last = tree_.levels() - 1;
  const ValueRule& rule = rules_[vehicle];
  const int64_t row = view.utility_row + action;
  if (view.level == last)
    return rule.LeafSafety(tree_.row_safety(last, row, vehicle),
                           tree_.row_continuation_safety(row, vehicle));
  // deeper, or while the last level's values are in the buffer: the whole value
  if (view.level + 1 < last || leaf_values_) return ActionValue(view, action, vehicle).safety;
  // the child is a last-level node: its value's safety is its selected edge's (Leaf's)
  const int64_t child = ChildOf(view, action);
  const int64_t selected = Selected(last, child);
  double child_safety = rule.DeadEnd().safety;
  if (selected >= 0) {
    const int64_t child_row = tree_.utility_row(last, child) + selected;
    child_safety = rule.LeafSafety(tree_.row_safety(last, child_row, vehicle),
                                   tree_.row_continuation_safety(child_row, vehicle));
  }
  return rule.StepSafety(tree_.row_safety(view.level, row, vehicle), child_safety, view.level);
}

namespace {

// the session's solved profiles, by type profile
struct SpneCache {
  explicit SpneCache(const GameTree&) {}
  std::map<std::vector<double>, std::unique_ptr<SubgamePerfect>> by_types;
};

}  // namespace

const SubgamePerfect& SpneFor(SolveSession& session, const std::vector<double>& types) {
  SpneCache& cache = session.Cache<SpneCache>();
  return *FindOrBuild(session, cache.by_types, types, "an equilibrium",
                      [&] { return std::make_unique<SubgamePerfect>(session, types); });
}

void SolveEquilibria(SolveSession& session, const std::vector<std::vector<double>>& profiles,
                     int threads, const std::function<bool()>& stop) {
  const GameTree& tree = session.tree();
  const int n = tree.vehicle_count();
  SpneCache& cache = session.Cache<SpneCache>();
  LeafBestResponseCache& tables = session.Cache<LeafBestResponseCache>();
  // the profiles not solved yet, each once, and the best-response tables they lack
  std::vector<std::vector<double>> todo;
  for (const std::vector<double>& types : profiles)
    if (!cache.by_types.count(types) && std::find(todo.begin(), todo.end(), types) == todo.end())
      todo.push_back(types);
  if (todo.empty()) return;
  // the tables missing, by vehicle (each type once)
  std::vector<std::vector<double>> missing(static_cast<size_t>(n));
  for (const std::vector<double>& types : todo)
    for (int i = 0; i < n; ++i) {
      auto& list = missing[size_t(i)];
      if (!tables.by_vehicle_type[{i, types[i]}] &&
          std::find(list.begin(), list.end(), types[i]) == list.end())
        list.push_back(types[i]);
    }
  // a vehicle's tables in one task, in increasing type (the order does not change them); each
  // task writes only its own tables, moved into the cache after
  std::vector<std::vector<std::unique_ptr<LeafBestResponses>>> built(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    std::sort(missing[size_t(i)].begin(), missing[size_t(i)].end());
    for (size_t t = 0; t < missing[size_t(i)].size(); ++t)
      built[size_t(i)].push_back(std::make_unique<LeafBestResponses>(tree));
  }
  std::vector<char> filled(size_t(n), 0);
  ParallelFor(
      size_t(n), threads,
      [&](size_t i, int) {
        std::vector<ValueRule> rules;
        std::vector<LeafBestResponses*> out;
        for (size_t t = 0; t < missing[i].size(); ++t) {
          rules.emplace_back(tree.scenario().game, missing[i][t]);
          out.push_back(built[i][t].get());
        }
        if (!out.empty()) BuildLeafBestResponses(tree, static_cast<int>(i), rules, out);
        filled[i] = 1;
      },
      stop);
  // stopped before every table was built: nothing to solve the profiles from
  for (int i = 0; i < n; ++i)
    if (!filled[size_t(i)]) return;
  for (int i = 0; i < n; ++i)
    for (size_t t = 0; t < missing[size_t(i)].size(); ++t)
      tables.by_vehicle_type[{i, missing[size_t(i)][t]}] = std::move(built[size_t(i)][t]);
  std::vector<std::vector<const LeafBestResponses*>> responses(todo.size());
  for (size_t p = 0; p < todo.size(); ++p)
    for (int i = 0; i < n; ++i)
      responses[p].push_back(tables.by_vehicle_type.at({i, todo[p][i]}).get());
  // the last level of every profile together, then the levels above profile by profile
  const int workers = ThreadCount(threads);
  std::vector<std::unique_ptr<SubgamePerfect>> solved(todo.size());
  std::vector<SubgamePerfect*> unsolved;
  for (size_t p = 0; p < todo.size(); ++p) {
    // (new: the constructor is private to SubgamePerfect and this friend)
    solved[p].reset(new SubgamePerfect(session, todo[p], responses[p], SubgamePerfect::Unsolved{}));
    unsolved.push_back(solved[p].get());
  }
  if (!SubgamePerfect::SolveLeavesTogether(unsolved, workers, stop)) return;
  std::vector<SubgamePerfect::LeafBuffer> buffers(static_cast<size_t>(workers));
  // (the session's plan, which profiles solved one at a time read too; the threads only read it)
  const SubgamePerfect::KindPlan& plan = session.Cache<SpneLeafScratch>().plan;
  std::vector<char> finished(todo.size(), 0);
  ParallelFor(
      todo.size(), workers,
      [&](size_t p, int worker) {
        solved[p]->SolveAbove(buffers[worker], plan);
        finished[p] = 1;
      },
      stop);
  for (size_t p = 0; p < todo.size(); ++p)
    if (!finished[p]) solved[p].reset();
  for (size_t p = 0; p < todo.size(); ++p)
    if (solved[p]) cache.by_types.emplace(todo[p], std::move(solved[p]));
}

}  // namespace gdch
