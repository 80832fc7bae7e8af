#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sim/escape_path.h"
#include "core/sim/rollout.h"
#include "core/tree/game_tree.h"
#include "tests/core/test_util.h"

using namespace gdch;

namespace {

// every joint path of the tree, evaluated as a rollout evaluates it (brute force)
void EveryPath(const GameTree& tree, int level, int64_t node, RolloutOutcome& path, std::vector<RolloutOutcome>& out) {
  if (level == tree.levels() || tree.action_count(level, node) == 0) {
    RolloutOutcome o = path;
    EvaluateOutcome(tree, &o);
    out.push_back(o);
    return;
  }
  for (int64_t a = 0; a < tree.action_count(level, node); ++a) {
    path.nodes.push_back(node);
    path.actions.push_back(a);
    EveryPath(tree, level + 1, level + 1 < tree.levels() ? tree.Child(level, node, a) : 0, path, out);
    path.nodes.pop_back();
    path.actions.pop_back();
  }
}

}  // namespace

TEST_CASE("a state where every joint path crashes is unavoidable") {
  // one trajectory each, keep 12 m/s: both reach the crossing at t = 30 / 12 = 2.5 s
  Scenario s = test::Crossing(0, 1);
  s.road.paths[0].proceed_speed_mps = SpeedRange{12, 12};
  s.road.paths[1].proceed_speed_mps = SpeedRange{12, 12};
  const GameTree tree(s);
  const EscapePath escape = FindEscapePath(tree);
  CHECK_FALSE(escape.avoidable);
  CHECK(escape.min_gap_m <= s.game.crash_gap_m);
  REQUIRE(escape.actions.size() == 3);
  RolloutOutcome o;
  o.nodes = escape.nodes;
  o.actions = escape.actions;
  EvaluateOutcome(tree, &o);
  CHECK(o.crash);
}

TEST_CASE("a state with an escape is avoidable, and its path is crash-free") {
  // the through lanes' targets span 5 to 18 m/s: one vehicle can pass first
  const Scenario s = test::Crossing(2, 2);
  const GameTree tree(s);
  const EscapePath escape = FindEscapePath(tree);
  CHECK(escape.avoidable);
  REQUIRE(escape.actions.size() == 3);
  RolloutOutcome o;
  o.nodes = escape.nodes;
  o.actions = escape.actions;
  EvaluateOutcome(tree, &o);
  CHECK_FALSE(o.crash);
  CHECK(o.min_gap_m == doctest::Approx(escape.min_gap_m).epsilon(1e-6));
  CHECK(escape.min_gap_m > s.game.crash_gap_m);
}

TEST_CASE("the escape path is the best of every joint path (brute force on random crossings)") {
  std::mt19937_64 rng = test::Rng(7);
  int avoidable = 0, unavoidable = 0;
  for (int trial = 0; trial < 24; ++trial) {
    CAPTURE(trial);
    Scenario s = test::Crossing(2, 2);
    s.vehicles[0].s0_m = test::Uniform(rng, 5.0, 30.0);
    s.vehicles[1].s0_m = test::Uniform(rng, 25.0, 50.0);
    s.vehicles[0].speed_mps = test::Uniform(rng, 8.0, 16.0);
    s.vehicles[1].speed_mps = test::Uniform(rng, 8.0, 16.0);
    // narrow targets make some states unavoidable
    const double lo = test::Uniform(rng, 8.0, 14.0);
    s.road.paths[0].proceed_speed_mps = SpeedRange{lo, lo + 2.0};
    s.road.paths[1].proceed_speed_mps = SpeedRange{lo, lo + 2.0};
    const GameTree tree(s);
    std::vector<RolloutOutcome> all;
    RolloutOutcome path;
    EveryPath(tree, 0, 0, path, all);
    bool any_free = false;
    double best_free = -std::numeric_limits<double>::infinity(), best_any = best_free;
    for (const RolloutOutcome& o : all) {
      best_any = std::max(best_any, o.min_gap_m);
      if (!o.crash) {
        any_free = true;
        best_free = std::max(best_free, o.min_gap_m);
      }
    }
    const EscapePath escape = FindEscapePath(tree);
    CHECK(escape.avoidable == any_free);
    CHECK(escape.min_gap_m == doctest::Approx(any_free ? best_free : best_any).epsilon(1e-6));
    (any_free ? avoidable : unavoidable) += 1;
  }
  // the random cases hold both kinds
  CHECK(avoidable > 0);
  CHECK(unavoidable > 0);
}
