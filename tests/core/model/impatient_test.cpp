// The impatient automaton: its play at every node of random games, and the closed form of
// the (patience, type) pairs a history is consistent with, against brute force.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "core/base/input_error.h"
#include "core/model/impatient.h"
#include "core/model/level_k.h"
#include "core/model/level_k_beliefs.h"
#include "core/model/one_step_response.h"
#include "core/model/robust.h"
#include "core/model/robust_beliefs.h"
#include "core/model/solve_session.h"
#include "tests/core/model/synthetic_games.h"

using namespace gdch;
using namespace gdch::test;

namespace {

ModelOptions Patience(int w) {
  ImpatientOptions o;
  o.patience = w;
  return o;
}

// one step of a random path from `node` of `level`: j's observation there appended to the
// history, the node moved to the child; false at the last level or a node without actions
bool StepAtRandom(std::mt19937_64& rng, SolveSession& session, StepSafetyReference reference, int j,
                  int level, int64_t* node, std::vector<ManeuverObservation>* history) {
  const GameTree& tree = session.tree();
  const NodeView view = MakeNodeView(tree, level, *node);
  if (view.actions == 0 || level + 1 == tree.levels()) return false;
  const int64_t action = static_cast<int64_t>(rng() % static_cast<uint64_t>(view.actions));
  const FloatSpan s = session.StepSafety(reference, level, *node, j);
  const std::vector<Maneuver>& m = NodeManeuvers(tree, view, j);
  history->push_back({BestStepSafety(s, m), m[size_t(view.Local(j, action))]});
  *node = tree.Child(level, *node, action);
  return true;
}

}  // namespace

TEST_CASE("impatient: AC before `patience` waits, NAC from then on, at every node") {
  auto rng = Rng(41);
  int switched_nodes = 0, ac_nodes = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int vehicles = 2 + trial % 2, levels = 3;
    const GameTree tree(RandomGame(rng, vehicles, levels, 3));
    SolveSession session(tree);
    const std::vector<double>& grid = session.type_grid();
    for (int level = 0; level < levels; ++level)
      for (int64_t node = 0; node < tree.node_count(level); ++node) {
        const NodeView view = MakeNodeView(tree, level, node);
        if (view.actions == 0) continue;
        for (int i = 0; i < vehicles; ++i) {
          // the own waits on the way here, counted from the joint history
          int waits = 0;
          for (int k = level, n = static_cast<int>(node); k > 0; --k) {
            int64_t parent = 0, action = 0;
            ParentOf(tree, k, n, &parent, &action);
            const NodeView up = MakeNodeView(tree, k - 1, parent);
            waits += tree.lattice(i).trajectories()[size_t(up.Trajectory(i, action))].maneuver == W;
            n = static_cast<int>(parent);
          }
          const double gamma = grid[size_t(trial + i) % grid.size()];
          const ModelQuery ac{i, std::vector<double>(size_t(vehicles), gamma), {}};
          const std::vector<int> as_ac = session.Solve("ac", ac, level, node).trajectories;
          const std::vector<int> as_nac = session.Solve("nac", ac, level, node).trajectories;
          for (int w = 0; w <= levels + 1; ++w) {
            const ModelQuery q{i, std::vector<double>(size_t(vehicles), gamma), Patience(w)};
            const std::vector<int> got = session.Solve("impatient", q, level, node).trajectories;
            CHECK(got == (waits >= w ? as_nac : as_ac));
          }
          switched_nodes += waits >= 1 ? 1 : 0;
          ac_nodes += waits == 0 ? 1 : 0;
        }
      }
  }
  // both modes were exercised at nodes below the root
  CHECK(switched_nodes > 100);
  CHECK(ac_nodes > 100);
}

TEST_CASE("impatient: the closed-form (patience, type) pairs equal brute force at maneuver level") {
  auto rng = Rng(43);
  int consistent_switches = 0;
  for (int trial = 0; trial < 800; ++trial) {
    const int length = 1 + static_cast<int>(rng() % 5);
    const RandomHistory h = MakeRandomHistory(rng, length);
    const auto& nodes = h.nodes;
    const auto& observed = h.observed;
    const auto& history = h.history;
    const std::vector<PatienceRange> closed = ConsistentPatienceTypes(history);
    // ranges are disjoint in patience and increasing
    for (size_t r = 1; r < closed.size(); ++r)
      CHECK(closed[r].min_patience > closed[r - 1].max_patience);
    for (int w = 0; w <= length + 2; ++w)
      for (int g = -100; g <= 100; ++g)
        for (double eps : {0.0, 1e-6, -1e-6}) {
          const double gamma = g / 100.0 + eps;
          // brute force: replay the history level by level, the mode from the waits so far
          bool brute = true;
          int waits = 0;
          for (int k = 0; k < length; ++k) {
            brute = brute && AutomatonConsistent(ImpatientMode(waits, w), nodes[size_t(k)].first,
                                                 nodes[size_t(k)].second, gamma, observed[size_t(k)],
                                                 BeliefRule::kManeuver);
            waits += history[size_t(k)].observed == W ? 1 : 0;
          }
          bool in = false;
          for (const PatienceRange& r : closed) in = in || r.Contains(w, gamma);
          CAPTURE(trial);
          CAPTURE(w);
          CAPTURE(gamma);
          CHECK(in == brute);
          if (brute && w > 0 && w <= waits - (history.back().observed == W ? 1 : 0))
            ++consistent_switches;
        }
  }
  // histories that a driver who did switch explains were among the cases
  CHECK(consistent_switches > 1000);
}

TEST_CASE("impatient: options are checked") {
  const ModelRegistry registry = BuiltinModels();
  const BehaviourModel* m = registry.Find("impatient");
  REQUIRE(m != nullptr);
  CHECK(m->ParseOptions({{"patience", OptionValue(2.0)}}, "/o").As<ImpatientOptions>().patience == 2);
  CHECK_THROWS_WITH_AS(m->ParseOptions({{"patience", OptionValue(1.5)}}, "/o"),
                       doctest::Contains("/o/patience"), InputError);
  CHECK_THROWS_WITH_AS(m->ParseOptions({{"patience", OptionValue(-1.0)}}, "/o"),
                       doctest::Contains("/o/patience"), InputError);
  CHECK_THROWS_WITH_AS(m->ParseOptions({{"wait", OptionValue(1.0)}}, "/o"),
                       doctest::Contains("patience"), InputError);
}

TEST_CASE("impatient as l1's level-0 cells: the beliefs equal the closed form along random histories") {
  auto rng = Rng(47);
  LevelKOptions o;
  o.switching_level0 = true;
  o.belief_rule = BeliefRule::kManeuver;
  int checked = 0, switching_consistent = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const GameTree tree(RandomGame(rng, 2, 3, 3));
    SolveSession session(tree);
    const std::vector<double>& grid = session.type_grid();
    LevelKBeliefs& beliefs = LevelKBeliefsFor(session, o);
    const int j = 1;
    beliefs.Fill(j);
    REQUIRE(LevelKCellModels(o, tree.levels()) ==
            std::vector<std::string>{"ac", "nac", "impatient:patience=1", "impatient:patience=2"});
    // a random path; at each node the beliefs about j against the closed form of its history
    std::vector<ManeuverObservation> history;
    int64_t node = 0;
    for (int level = 0; level < tree.levels(); ++level) {
      const CellMasks& masks = beliefs.Beliefs(level, node, j);
      if (masks.reset) break;  // no cell explained the history: the beliefs restarted
      REQUIRE(masks.masks.size() == 4);
      const TypeInterval ac = ConsistentTypeInterval(Automaton::kAccommodating, history),
                         nac = ConsistentTypeInterval(Automaton::kNonAccommodating, history);
      const std::vector<PatienceRange> switching = ConsistentPatienceTypes(history);
      for (size_t g = 0; g < grid.size(); ++g) {
        const bool in[4] = {ac.Contains(grid[g]), nac.Contains(grid[g]),
                            std::any_of(switching.begin(), switching.end(), [&](const PatienceRange& r) { return r.Contains(1, grid[g]); }),
                            std::any_of(switching.begin(), switching.end(), [&](const PatienceRange& r) { return r.Contains(2, grid[g]); })};
        for (size_t m = 0; m < 4; ++m) {
          CAPTURE(trial);
          CAPTURE(level);
          CAPTURE(m);
          CAPTURE(g);
          CHECK(((masks.masks[m] >> g) & 1) == (in[m] ? 1u : 0u));
        }
        switching_consistent += level >= 2 && in[2] && !in[0] ? 1 : 0;
      }
      ++checked;
      if (!StepAtRandom(rng, session, o.step_safety, j, level, &node, &history)) break;
    }
  }
  CHECK(checked > 150);
  // histories only a switch explains (impatient consistent where AC is not) were among them
  CHECK(switching_consistent > 0);
}

TEST_CASE("l1's level0 option: automata by default, switching on request, anything else refused") {
  const ModelRegistry registry = BuiltinModels();
  const BehaviourModel* l1 = registry.Find("l1");
  CHECK_FALSE(l1->ParseOptions({}, "/o").As<LevelKOptions>().switching_level0);
  CHECK(l1->ParseOptions({{"level0", OptionValue(std::string("switching"))}}, "/o").As<LevelKOptions>().switching_level0);
  CHECK_THROWS_WITH_AS(l1->ParseOptions({{"level0", OptionValue(std::string("humans"))}}, "/o"),
                       doctest::Contains("/o/level0"), InputError);
  // a level-1 agent that believes in switching drivers is a model of its own on every game
  auto rng = Rng(49);
  int differ = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const GameTree tree(RandomGame(rng, 2, 3, 3));
    SolveSession session(tree);
    LevelKOptions sw;
    sw.switching_level0 = true;
    for (int64_t node = 0; node < tree.node_count(2); ++node) {
      const ModelQuery plain{0, {0.0, 0.0}, {}}, switching{0, {0.0, 0.0}, sw};
      differ += session.Solve("l1", plain, 2, node).trajectories != session.Solve("l1", switching, 2, node).trajectories;
    }
  }
  CHECK(differ > 0);
}

TEST_CASE("impatient as robust's cells: the beliefs equal the closed form, and the paper's cells are unchanged") {
  auto rng = Rng(53);
  RobustOptions o;
  o.switching_cells = true;
  o.belief_rule = BeliefRule::kManeuver;
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const GameTree tree(RandomGame(rng, 2, 3, 3));
    SolveSession session(tree);
    const std::vector<double>& grid = session.type_grid();
    const int j = 1;
    RobustBeliefs& beliefs = RobustBeliefsFor(session, 0.0, o);
    beliefs.Prepare(j);
    beliefs.Fill(j);
    REQUIRE(beliefs.cell_models() == std::vector<std::string>{"ac", "nac", "l1", "sspe", "mspe",
                                                              "impatient:patience=1", "impatient:patience=2"});
    // the paper's expansion: the same masks on its five cells, at every node
    RobustOptions paper = o;
    paper.switching_cells = false;
    RobustBeliefs& plain = RobustBeliefsFor(session, 0.0, paper);
    plain.Prepare(j);
    plain.Fill(j);
    // (below a reset of either, each restarted from every cell of its own expansion)
    std::vector<std::vector<char>> reset_above(size_t(tree.levels()));
    int compared = 0;
    for (int level = 0; level < tree.levels(); ++level)
      for (int64_t node = 0; node < tree.node_count(level); ++node) {
        const CellMasks &a = beliefs.Beliefs(level, node, j), &b = plain.Beliefs(level, node, j);
        bool reset = a.reset || b.reset;
        if (level > 0) {
          int64_t parent = 0, action = 0;
          ParentOf(tree, level, node, &parent, &action);
          reset = reset || reset_above[size_t(level - 1)][size_t(parent)];
        }
        reset_above[size_t(level)].push_back(reset);
        if (reset) continue;
        ++compared;
        for (size_t m = 0; m < 5; ++m) CHECK(a.masks[m] == b.masks[m]);
      }
    CHECK(compared > 0);
    // along a random path, the impatient cells against the closed form
    std::vector<ManeuverObservation> history;
    int64_t node = 0;
    for (int level = 0; level < tree.levels(); ++level) {
      const CellMasks& masks = beliefs.Beliefs(level, node, j);
      if (masks.reset) break;
      const std::vector<PatienceRange> switching = ConsistentPatienceTypes(history);
      for (size_t g = 0; g < grid.size(); ++g)
        for (int w = 1; w <= 2; ++w) {
          const bool in = std::any_of(switching.begin(), switching.end(),
                                      [&](const PatienceRange& r) { return r.Contains(w, grid[g]); });
          CHECK(((masks.masks[size_t(4 + w)] >> g) & 1) == (in ? 1u : 0u));
        }
      ++checked;
      if (!StepAtRandom(rng, session, o.step_safety, j, level, &node, &history)) break;
    }
  }
  CHECK(checked > 80);
  // the option, and a robust agent of the switching expansion solves
  const ModelRegistry registry = BuiltinModels();
  CHECK(registry.Find("robust")->ParseOptions({{"cells", OptionValue(std::string("switching"))}}, "/o")
            .As<RobustOptions>().switching_cells);
  CHECK_THROWS_WITH_AS(registry.Find("robust")->ParseOptions({{"cells", OptionValue(std::string("all"))}}, "/o"),
                       doctest::Contains("/o/cells"), InputError);
  const GameTree tree(RandomGame(rng, 2, 3, 3));
  SolveSession session(tree);
  RobustOptions sw;
  sw.switching_cells = true;
  CHECK_FALSE(session.Solve("robust", ModelQuery{0, {0.0, 0.0}, sw}, 0, 0).trajectories.empty());
}
