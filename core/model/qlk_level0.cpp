#include "core/model/qlk_level0.h"

#include <algorithm>
#include <cmath>

#include "core/tree/like_nodes.h"
#include "core/utility/combined_utility.h"

namespace gdch::qlk {


// Where each joint node's slice of one vehicle's numbers over its own trajectories begins,

std::shared_ptr<const SliceOffsets> SliceOffsetsFor(SolveSession& session, int vehicle) {
  auto& map = session.Cache<SliceOffsetCache>().by_vehicle;
  return FindOrBuild(session, map, vehicle, "qlk slice offsets",
                     [&] { return std::make_shared<const SliceOffsets>(session.tree(), vehicle); });
}

// whether a level-0 agent's best case is the combination of its best-case step safety: the
// lexicographic combination is non-decreasing in the safety, so the best combined utility
// over the others' joint actions combines the best safety over them, which is the session's
// best-case step safety (SolveSession::StepSafety; the maximum over the others' joint
// actions of the least pair safety is the least over the others of each one's best, since
// they choose independently), the same for every type
bool BestSafetyDecides(const GameTree& tree) {
  return tree.scenario().game.aggregation == Aggregation::kLexicographic;
}

QuantalMaxmax::QuantalMaxmax(const GameTree& tree, std::shared_ptr<const SliceOffsets> offsets,
                             int j, double gamma, double lambda, const SolveSession* best_case)
    : p(std::move(offsets)) {
  const Aggregation agg = tree.scenario().game.aggregation;
  LocalIndexTable locals;
  std::vector<double> u;
  auto distribution_at = [&](int level, int64_t node) {
    const NodeView view = MakeNodeView(tree, level, node);
    if (view.actions == 0) return;
    if (best_case) {
      const FloatSpan best =
          best_case->FilledStepSafety(StepSafetyReference::kBestCase, level, node, j);
      u.resize(view.count[j]);
      for (int b = 0; b < view.count[j]; ++b)
        u[b] = CombinedUtility(best[b], tree.progress(j, view.first[j] + b), gamma, agg);
    } else {
      locals.Fit(view);
      u.assign(view.count[j], -1e300);
      for (int64_t e = 0; e < view.actions; ++e) {
        const int b = locals.Local(e, j);
        u[b] = std::max(u[b], CombinedUtility(tree.row_safety(level, view.utility_row + e, j),
                                              tree.progress(j, view.first[j] + b), gamma, agg));
      }
    }
    Softmax(u, lambda, p.at(level, node));
  };
  const int last = tree.levels() - 1;
  for (int level = 0; level < last; ++level)
    for (int64_t node = 0; node < tree.node_count(level); ++node) distribution_at(level, node);
  // a last-level node like an earlier one (GameTree::LikeNode) has its step safety and
  // progress, so its distribution: it reads its kind's slice (SliceOffsets)
  ForEachNodeByKind(
      tree, last, [&](int64_t node) { distribution_at(last, node); }, [](int64_t, int64_t) {});
}

const QuantalMaxmax& QuantalMaxmaxFor(SolveSession& session, int j, double gamma, double lambda) {
  auto& map = session.Cache<QuantalMaxmaxCache>().by_key;
  return *FindOrBuild(session, map, std::make_tuple(j, gamma, lambda), "a qlk level-0 agent", [&] {
    const bool best_decides = BestSafetyDecides(session.tree());
    if (best_decides) session.FillStepSafety(StepSafetyReference::kBestCase, j);
    return std::make_unique<QuantalMaxmax>(session.tree(), SliceOffsetsFor(session, j), j, gamma,
                                           lambda, best_decides ? &session : nullptr);
  });
}

}  // namespace gdch::qlk
