// A session's step safety: every node's row against the definition, filled and computed on
// demand alike, like nodes sharing one row.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstring>
#include <limits>

#include "core/model/node_view.h"
#include "core/model/solve_session.h"
#include "tests/core/test_util.h"

namespace gdch {
namespace {

// the definition: against the nearest other vehicle, the best (or worst) of its trajectories
float DefinedStepSafety(const GameTree& tree, const NodeView& view, int j, int local, bool best) {
  double s = 1.0;
  for (int k = 0; k < tree.vehicle_count(); ++k) {
    if (k == j || view.count[k] == 0) continue;
    double against = best ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    for (int b = 0; b < view.count[k]; ++b) {
      const double v = tree.PairSafety(view.level, j, k, view.first[j] + local, view.first[k] + b);
      against = best ? std::max(against, v) : std::min(against, v);
    }
    s = std::min(s, against);
  }
  return static_cast<float>(s);
}

bool SameBits(FloatSpan a, FloatSpan b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

}  // namespace

TEST_CASE("step safety: the definition at every node, filled or on demand, one row per kind") {
  for (const char* name : {"lt", "ic"}) {
    CAPTURE(name);
    const GameTree tree(test::Shipped(name));
    for (const StepSafetyReference reference :
         {StepSafetyReference::kBestCase, StepSafetyReference::kWorstCase, StepSafetyReference::kConstantVelocity}) {
      CAPTURE(static_cast<int>(reference));
      SolveSession filled(tree), on_demand(tree);
      int64_t wrong = 0, unshared = 0, mismatched = 0, like_nodes = 0;
      for (int j = 0; j < tree.vehicle_count(); ++j) {
        filled.FillStepSafety(reference, j);
        REQUIRE(filled.step_safety_filled(reference, j));
        // on demand from the last level up, so a like node is often asked before its kind's first
        for (int level = tree.levels() - 1; level >= 0; --level)
          for (int64_t node = tree.node_count(level) - 1; node >= 0; --node) {
            const NodeView view = MakeNodeView(tree, level, node);
            const FloatSpan row = filled.FilledStepSafety(reference, level, node, j);
            const FloatSpan asked = on_demand.StepSafety(reference, level, node, j);
            mismatched += !SameBits(row, asked) || row.size() != size_t(view.count[j]);
            const int64_t like = tree.LikeNode(level, node);
            if (like != node) {
              ++like_nodes;
              unshared += row.data() != filled.FilledStepSafety(reference, level, like, j).data();
            }
            if (reference == StepSafetyReference::kConstantVelocity) continue;
            for (int a = 0; a < view.count[j]; ++a)
              wrong += row[size_t(a)] !=
                       DefinedStepSafety(tree, view, j, a, reference == StepSafetyReference::kBestCase);
          }
      }
      CHECK(wrong == 0);
      CHECK(mismatched == 0);
      CHECK(unshared == 0);
      CHECK(like_nodes > 0);
    }
  }
}

TEST_CASE("step safety: reading an unfilled vehicle is refused, a frozen session does not compute") {
  const GameTree tree(test::Shipped("lt"));
  SolveSession session(tree);
  CHECK_THROWS_AS(session.FilledStepSafety(StepSafetyReference::kBestCase, 0, 0, 0), std::logic_error);
  session.Freeze(true);
  CHECK_THROWS_AS(session.StepSafety(StepSafetyReference::kBestCase, 0, 0, 0), SessionFrozen);
  session.Freeze(false);
  CHECK(session.StepSafety(StepSafetyReference::kBestCase, 0, 0, 0).size() ==
        size_t(MakeNodeView(tree, 0, 0).count[0]));
}

}  // namespace gdch
