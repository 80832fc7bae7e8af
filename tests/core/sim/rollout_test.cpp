#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/sim/outcome_evaluations.h"
#include "core/sim/rollout.h"
#include "core/sim/success_predicate.h"
#include "core/tree/game_tree.h"
#include "tests/core/test_util.h"

using namespace gdch;

TEST_CASE("two vehicles that must crash") {
  // only one trajectory each: keep 12 m/s; both reach the crossing at t = 30 / 12 = 2.5 s
  Scenario s = test::Crossing(0, 1);
  s.road.paths[0].proceed_speed_mps = SpeedRange{12, 12};
  s.road.paths[1].proceed_speed_mps = SpeedRange{12, 12};
  const GameTree tree(s);
  SolveSession session(tree);
  const SimulationResult r = Simulate(session, ScenarioAssignment(s), {0.0, 0.0}, {});
  REQUIRE(r.outcomes.size() == 1);
  const RolloutOutcome& o = r.outcomes[0];
  CHECK(o.crash);
  CHECK(r.crash_probability == 1.0);
  CHECK(r.success_probability == 0.0);
  CHECK(o.min_gap_m <= s.game.crash_gap_m);
  // the footprints (4.5 x 1.8) first touch when the centres are 2.25 + 0.9 from the crossing
  // along each road: 30 - 3.15 m at 12 m/s is 2.24 s, on the 0.1 s grid 2.3 s
  CHECK(o.crash_time_s == doctest::Approx(2.3).epsilon(0.05));
  CHECK(((o.crash_a == 0 && o.crash_b == 1) || (o.crash_a == 1 && o.crash_b == 0)));
  CHECK(ManeuverText(s, o) == "1:PPP 2:PPP");
}

TEST_CASE("two vehicles that cannot meet") {
  Scenario s = test::Crossing(2, 2);
  s.road.paths[1].points = {{0, 100}, {300, 100}};  // a parallel road 100 m away
  s.vehicles[1].s0_m = 10;
  const GameTree tree(s);
  SolveSession session(tree);
  for (const char* model : {"ac", "nac", "l1", "robust", "sspe"}) {
    const SimulationResult r = Simulate(session, HomogeneousAssignment(s, model), {0.5, -0.5}, {});
    CHECK(r.crash_probability == 0.0);
    CHECK(r.success_probability == doctest::Approx(1.0));  // no predicate: success is no crash
    CHECK(r.min_gap_m >= 100.0 - 1.8 - 1e-3);              // gaps are stored as float
    double total = 0;
    for (const RolloutOutcome& o : r.outcomes) total += o.weight;
    CHECK(total == doctest::Approx(1.0));
  }
}

TEST_CASE("enumerated weights are the products of uniform choices, sampling is seeded") {
  Scenario s = test::Crossing(2, 2);
  const GameTree tree(s);
  SolveSession session(tree);
  // sspe with low types: set-valued choices at every level
  const auto assignment = HomogeneousAssignment(s, "sspe");
  const SimulationResult e = Simulate(session, assignment, {-1.0, -1.0}, {});
  CHECK(e.mode == ChoiceMode::kEnumerate);
  CHECK(e.outcomes.size() > 1);
  double total = 0;
  for (const RolloutOutcome& o : e.outcomes) total += o.weight;
  CHECK(total == doctest::Approx(1.0));
  // sampling: the same seed gives the same outcomes; the frequency approaches the enumerated one
  RolloutOptions ro;
  ro.mode = ChoiceMode::kSample;
  ro.samples = 4000;
  ro.seed = 9;
  const SimulationResult a = Simulate(session, assignment, {-1.0, -1.0}, ro);
  const SimulationResult b = Simulate(session, assignment, {-1.0, -1.0}, ro);
  REQUIRE(a.outcomes.size() == 4000);
  for (size_t k = 0; k < a.outcomes.size(); ++k)
    CHECK(a.outcomes[k].actions == b.outcomes[k].actions);
  CHECK(a.crash_probability == doctest::Approx(e.crash_probability).epsilon(0.05).scale(1.0));
  // enumeration past the budget falls back to sampling and says so
  RolloutOptions small;
  small.max_outcomes = 1;
  small.samples = 7;
  const SimulationResult f = Simulate(session, assignment, {-1.0, -1.0}, small);
  CHECK(f.fell_back);
  CHECK(f.mode == ChoiceMode::kSample);
  CHECK(f.outcomes.size() == 7);
  // the budget is a bound on the count: exactly as many outcomes as it allows enumerate, one
  // more falls back
  RolloutOptions exact;
  exact.max_outcomes = static_cast<int64_t>(e.outcomes.size());
  const SimulationResult g = Simulate(session, assignment, {-1.0, -1.0}, exact);
  CHECK_FALSE(g.fell_back);
  REQUIRE(g.outcomes.size() == e.outcomes.size());
  for (size_t k = 0; k < g.outcomes.size(); ++k) CHECK(g.outcomes[k].actions == e.outcomes[k].actions);
  exact.max_outcomes -= 1;
  CHECK(Simulate(session, assignment, {-1.0, -1.0}, exact).fell_back);
}

// every field of two outcomes
void CheckSameOutcome(const RolloutOutcome& x, const RolloutOutcome& y) {
  CHECK(x.nodes == y.nodes);
  CHECK(x.actions == y.actions);
  CHECK(x.weight == y.weight);
  CHECK(x.crash == y.crash);
  CHECK(x.crash_time_s == y.crash_time_s);
  CHECK(x.crash_a == y.crash_a);
  CHECK(x.crash_b == y.crash_b);
  CHECK(x.min_gap_m == y.min_gap_m);
  CHECK(x.maneuvers == y.maneuvers);
  CHECK(x.success == y.success);
}

TEST_CASE(
    "a rollout's summary is its outcomes' totals bit for bit, and its most probable outcome") {
  // crossings close enough to crash in some plays, with set-valued and mixed choices
  int crashing = 0;  // rollouts with a crash among their outcomes
  for (const double offset_m : {0.0, 3.0}) {
    Scenario s = test::Crossing(2, 2);
    s.vehicles[1].s0_m += offset_m;
    const GameTree tree(s);
    RolloutOptions sampled;
    sampled.mode = ChoiceMode::kSample;
    sampled.samples = 50;
    sampled.seed = 3;
    RolloutOptions fallback;
    fallback.max_outcomes = 2;
    fallback.samples = 9;
    RolloutOptions selected;
    selected.play = PlayRule::kSelected;
    // the summaries on a session of their own and, after the full rollouts, on the same one
    // (each path then looked up)
    SolveSession shared(tree);
    for (const char* model : {"sspe", "l1", "qlk", "robust", "maxmin"}) {
      CAPTURE(model);
      for (const std::vector<double>& types : {std::vector<double>{-1.0, -1.0}, {0.5, 0.0}}) {
        for (const RolloutOptions& ro : {RolloutOptions{}, sampled, fallback, selected}) {
          const auto assignment = HomogeneousAssignment(s, model);
          SolveSession own(tree);
          const SimulationSummary alone = SimulateSummary(own, assignment, types, ro);
          const SimulationResult r = Simulate(shared, assignment, types, ro);
          const SimulationSummary again = SimulateSummary(shared, assignment, types, ro);
          crashing += r.crash_probability > 0.0;
          for (const SimulationSummary* m : {&alone, &again}) {
            CHECK(m->mode == r.mode);
            CHECK(m->fell_back == r.fell_back);
            REQUIRE(m->outcome_count == static_cast<int64_t>(r.outcomes.size()));
            CHECK(m->success_probability == r.success_probability);
            CHECK(m->crash_probability == r.crash_probability);
            CHECK(m->expected_min_gap_m == r.expected_min_gap_m);
            CHECK(m->min_gap_m == r.min_gap_m);
            REQUIRE(m->most_probable == r.most_probable);
            CheckSameOutcome(m->most_probable_outcome, r.outcomes[r.most_probable]);
          }
          // the totals are the outcomes' (summed here in their order: the same bits), the
          // most probable the first of the largest weight (to 1e-12)
          double success = 0.0, crash = 0.0, expected = 0.0, least = 1e300, top = 0.0;
          for (const RolloutOutcome& o : r.outcomes) {
            success += o.weight * (o.success ? 1.0 : 0.0);
            crash += o.weight * (o.crash ? 1.0 : 0.0);
            expected += o.weight * o.min_gap_m;
            least = std::min(least, o.min_gap_m);
            top = std::max(top, o.weight);
          }
          CHECK(r.success_probability == success);
          CHECK(r.crash_probability == crash);
          CHECK(r.expected_min_gap_m == expected);
          CHECK(r.min_gap_m == least);
          const double chosen = r.outcomes[r.most_probable].weight;
          CHECK(chosen >= top - 1e-12);
          for (size_t k = 0; k < r.most_probable; ++k) CHECK(r.outcomes[k].weight < chosen);
          // and the outcomes are those EvaluateOutcome gives each path on its own
          for (const RolloutOutcome& o : r.outcomes) {
            RolloutOutcome fresh;
            fresh.nodes = o.nodes;
            fresh.actions = o.actions;
            fresh.weight = o.weight;
            EvaluateOutcome(tree, &fresh);
            CheckSameOutcome(fresh, o);
          }
        }
      }
    }
  }
  CHECK(crashing > 0);  // the crash fields were compared where they are set
}

TEST_CASE("a path evaluated again on a session is evaluated as the first time") {
  // the session keeps each path's evaluation: every model's outcomes on a fresh session (each
  // path evaluated on its own) equal those on one session shared by all models, in order
  Scenario s = test::Crossing(2, 2);
  const GameTree tree(s);
  SolveSession shared(tree);
  size_t paths = 0;
  for (const char* model : {"sspe", "l1", "nac", "robust", "qlk"}) {
    CAPTURE(model);
    for (const std::vector<double>& types : {std::vector<double>{-1.0, -1.0}, {0.5, 0.0}}) {
      const auto assignment = HomogeneousAssignment(s, model);
      SolveSession fresh(tree);
      const SimulationResult a = Simulate(fresh, assignment, types, {});
      const SimulationResult b = Simulate(shared, assignment, types, {});
      REQUIRE(a.outcomes.size() == b.outcomes.size());
      paths += a.outcomes.size();
      for (size_t k = 0; k < a.outcomes.size(); ++k) {
        const RolloutOutcome &x = a.outcomes[k], &y = b.outcomes[k];
        CHECK(x.actions == y.actions);
        CHECK(x.crash == y.crash);
        CHECK(x.crash_time_s == y.crash_time_s);
        CHECK(x.min_gap_m == y.min_gap_m);
        CHECK(x.maneuvers == y.maneuvers);
        CHECK(x.success == y.success);
        CHECK(x.weight == y.weight);
      }
      CHECK(a.success_probability == b.success_probability);
      CHECK(a.expected_min_gap_m == b.expected_min_gap_m);
    }
  }
  // the shared session saw paths again (what the cache saves)
  CHECK(shared.Cache<OutcomeEvaluations>().size() < paths);
}

TEST_CASE("every sampled outcome plays, at each level, trajectories its models give weight there") {
  // the samples of a play share the choices solved at each node; each sample's trajectories
  // are checked against the models' solutions asked afresh at its nodes, and the paths are
  // the tree's (each node the child of the one before along the action played)
  Scenario s = test::Crossing(2, 2);
  const GameTree tree(s);
  SolveSession session(tree);
  RolloutOptions sampled;
  sampled.mode = ChoiceMode::kSample;
  sampled.samples = 300;
  sampled.seed = 21;
  for (const std::string model : {"qlk", "sspe", "l1", "robust"}) {
    CAPTURE(model);
    const std::vector<double> types{-0.5, 0.5};
    const auto assignment = HomogeneousAssignment(s, model);
    const SimulationResult r = Simulate(session, assignment, types, sampled);
    REQUIRE(r.outcomes.size() == 300);
    std::set<std::vector<int64_t>> distinct;
    for (const RolloutOutcome& o : r.outcomes) {
      distinct.insert(o.actions);
      REQUIRE(o.nodes.size() == o.actions.size());
      for (size_t k = 0; k < o.actions.size(); ++k) {
        const int level = static_cast<int>(k);
        if (k > 0) CHECK(o.nodes[k] == tree.Child(level - 1, o.nodes[k - 1], o.actions[k - 1]));
        int played[2];
        tree.ActionMembers(level, o.nodes[k], o.actions[k], played);
        for (int i = 0; i < 2; ++i) {
          const Solution sol = session.registry().Find(model)->Solve(
              session, ModelQuery{i, types, assignment[i].options}, level, o.nodes[k]);
          bool weighted = false;
          for (size_t j = 0; j < sol.trajectories.size(); ++j)
            weighted |= sol.trajectories[j] == played[i] && sol.probabilities[j] > 0.0;
          CHECK(weighted);
        }
      }
    }
    if (model == "qlk") CHECK(distinct.size() > 1);  // a mixed play goes more than one way
  }
}

TEST_CASE("--play selected plays each model's one representative choice") {
  Scenario s = test::Crossing(2, 2);
  const GameTree tree(s);
  SolveSession session(tree);
  const ModelRegistry& registry = session.registry();
  RolloutOptions selected;
  selected.play = PlayRule::kSelected;
  for (const char* model : {"ac", "nac", "maxmax", "l1", "sspe", "mspe", "qlk", "robust"}) {
    CAPTURE(model);
    for (const std::vector<double>& types : {std::vector<double>{-1.0, -1.0}, {0.5, 0.0}, {1.0, 1.0}}) {
      const auto assignment = HomogeneousAssignment(s, model);
      const SimulationResult r = Simulate(session, assignment, types, selected);
      REQUIRE(r.outcomes.size() == 1);  // one choice per vehicle and level: one path
      const RolloutOutcome& o = r.outcomes[0];
      CHECK(o.weight == 1.0);
      // the selected path is one of the paths the uniform play enumerates
      bool among = false;
      for (const RolloutOutcome& u : Simulate(session, assignment, types, {}).outcomes) among |= u.actions == o.actions;
      CHECK(among);
      // at every level each vehicle's trajectory is, independently of BehaviourModel::Selected:
      // the selected equilibrium's action for the satisficing equilibria; else the member of
      // largest probability, ties to the smallest geometric rank
      for (size_t k = 0; k < o.actions.size(); ++k) {
        const int level = static_cast<int>(k);
        int played[2];
        tree.ActionMembers(level, o.nodes[k], o.actions[k], played);
        for (int i = 0; i < 2; ++i) {
          const ModelQuery q{i, types, assignment[i].options};
          const Solution sol = registry.Find(model)->Solve(session, q, level, o.nodes[k]);
          int expected = -1;
          const std::string m = model;
          if (m == "sspe" || m == "mspe") {
            expected = session.Solve("spne", ModelQuery{i, types, {}}, level, o.nodes[k]).trajectories.front();
            CHECK(sol.Contains(expected));
          } else {
            double best_p = -1.0;
            for (size_t j = 0; j < sol.trajectories.size(); ++j) {
              const int t = sol.trajectories[j];
              const double p = sol.probabilities[j];
              if (p > best_p + 1e-12 ||
                  (std::abs(p - best_p) <= 1e-12 && session.TrajectoryRank(i, t) < session.TrajectoryRank(i, expected))) {
                best_p = std::max(best_p, p);
                expected = t;
              }
            }
          }
          CHECK(played[i] == expected);
        }
      }
    }
  }
}

namespace {

// a motion where each vehicle holds one pose from t = 0.1 to 6 s, except as overridden
PlayedMotion Hold(const Scenario& s, const World& w,
                  const std::vector<std::pair<double, double>>& s_and_speed) {
  PlayedMotion m;
  for (size_t i = 0; i < s.vehicles.size(); ++i) {
    const Path& p = w.path(w.PathIndex(s.vehicles[i].path));
    std::vector<TrajectorySample> x;
    for (int k = 1; k <= 60; ++k) {
      const PathPose pose = p.PoseAt(s_and_speed[i].first);
      x.push_back({0.1 * k, s_and_speed[i].first, s_and_speed[i].second, 0, pose.position.x(),
                   pose.position.y(), pose.heading_rad});
    }
    m.samples.push_back(x);
  }
  return m;
}

}  // namespace

TEST_CASE("intersection clearance on hand-made end states") {
  const Scenario s = test::Shipped("ic");
  const World w(s.road);
  // the box spans 13.25 m either side of the centre; nb_left reaches it at s = 50
  const double clear = 50 + 50, inside = 50 + 10;
  CHECK(EvaluateSuccess(s, w, Hold(s, w, {{clear, 5}, {90, 10}, {90, 10}}), false));
  CHECK_FALSE(
      EvaluateSuccess(s, w, Hold(s, w, {{clear, 5}, {90, 10}, {90, 10}}), true));  // a crash
  CHECK_FALSE(
      EvaluateSuccess(s, w, Hold(s, w, {{inside, 2}, {90, 10}, {90, 10}}), false));  // still inside
  // an oncoming vehicle at rest inside the box
  CHECK_FALSE(EvaluateSuccess(s, w, Hold(s, w, {{clear, 5}, {56, 0}, {20, 0}}), false));
  // at rest before its stop line is fine
  CHECK(EvaluateSuccess(s, w, Hold(s, w, {{clear, 5}, {45, 0}, {20, 0}}), false));
}

TEST_CASE("merge before intersection on hand-made end states") {
  const Scenario s = test::Shipped("mbi");
  const World w(s.road);
  // merge: the lane change ends 20 m before the stop line (s = 60 on "merge"); turn_left starts at
  // y = -80 merged and ahead: merging at y = -10 (s ~ 70), on-lane at y = -20 (s = 60)
  const double merge_s_at_minus_10 = w.path(w.PathIndex("merge")).Project({1.75, -10});
  CHECK(EvaluateSuccess(s, w, Hold(s, w, {{merge_s_at_minus_10, 6}, {60, 6}}), false));
  // merged but behind
  CHECK_FALSE(EvaluateSuccess(s, w, Hold(s, w, {{merge_s_at_minus_10, 6}, {75, 6}}), false));
  // still in the through lane (before the lane change) though ahead of the on-lane vehicle
  CHECK_FALSE(EvaluateSuccess(s, w, Hold(s, w, {{30, 6}, {20, 6}}), false));
}

TEST_CASE("parking pullout on hand-made motions") {
  const Scenario s = test::Shipped("pp");
  const World w(s.road);
  const Path& pull = w.path(w.PathIndex("pullout"));
  const Path& travel = w.path(w.PathIndex("travel"));
  auto motion = [&](double parked_from, double parked_to, double start_move_s, double approach_v) {
    PlayedMotion m;
    m.samples.resize(2);
    for (int k = 1; k <= 60; ++k) {
      const double t = 0.1 * k;
      const double sp = t < start_move_s
                            ? parked_from
                            : std::min(parked_to, parked_from + 4.0 * (t - start_move_s));
      const PathPose a = pull.PoseAt(sp);
      m.samples[0].push_back({t, sp, 0, 0, a.position.x(), a.position.y(), a.heading_rad});
      const double sa = s.vehicles[1].s0_m + approach_v * t;
      const PathPose b = travel.PoseAt(sa);
      m.samples[1].push_back({t, sa, approach_v, 0, b.position.x(), b.position.y(), b.heading_rad});
    }
    return m;
  };
  // the approaching vehicle (30 m behind at 10 m/s) has passed after about 3.5 s
  CHECK(EvaluateSuccess(s, w, motion(2, 40, 4.0, 10), false));  // waits, then pulls out
  CHECK_FALSE(
      EvaluateSuccess(s, w, motion(2, 40, 0.0, 10), false));   // pulls out at once, ahead of it
  CHECK(EvaluateSuccess(s, w, motion(2, 2, 0.0, 10), false));  // never moves
  CHECK_FALSE(EvaluateSuccess(s, w, motion(2, 2, 0.0, 10), true));  // a crash
}
