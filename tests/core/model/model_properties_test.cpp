// Properties of the models on hundreds of random games (docs/paper-notes.md, "Models").
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>

#include "core/io/scenario_json.h"
#include "core/model/automaton.h"
#include "core/model/level_k.h"
#include "core/model/one_step_response.h"
#include "core/model/qlk.h"
#include "core/model/robust.h"
#include "core/model/satisficing.h"
#include "core/model/solve_play.h"
#include "core/model/subgame_perfect.h"
#include "core/utility/combined_utility.h"
#include "tests/core/model/synthetic_games.h"

using namespace gdch;
using namespace gdch::test;

namespace {

struct Shape {
  int vehicles, levels, per_node;
};
const Shape kShapes[] = {{2, 1, 2}, {2, 2, 3}, {2, 3, 2}, {3, 1, 2}, {3, 2, 2}, {2, 2, 4}};

std::vector<double> RandomTypes(std::mt19937_64& rng, const GameTree& tree) {
  std::vector<double> t;
  for (int i = 0; i < tree.vehicle_count(); ++i)
    t.push_back(tree.scenario().game.type_grid[rng() % 5]);
  return t;
}

// an independent backward induction: vehicle i's value of every node, following the selected
// equilibrium actions, from the raw utilities alone
double BruteValue(const GameTree& tree, const SubgamePerfect& spne,
                  const std::vector<double>& types, int level, int64_t node, int i,
                  int64_t action) {
  const NodeView view = MakeNodeView(tree, level, node);
  const int t = view.Trajectory(i, action);
  const double step = CombinedUtility(tree.safety(level, view.edge_begin + action, i),
                                      tree.progress(i, t), types[i], Aggregation::kLexicographic);
  if (level + 1 == tree.levels()) {
    const double cont =
        CombinedUtility(tree.continuation_safety(view.edge_begin + action, i),
                        tree.continuation_progress(i, t), types[i], Aggregation::kLexicographic);
    return (step + cont) / 2.0;
  }
  const int64_t child = tree.Child(level, node, action);
  const EquilibriumNode& c = spne.At(level + 1, child);
  const double below =
      c.selected < 0 ? -1.0 : BruteValue(tree, spne, types, level + 1, child, i, c.selected);
  const int terms = tree.levels() - level;  // the child's steps and the continuation
  return (step + terms * below) / (1.0 + terms);
}

// every node of two solutions of the same profile agrees, bit for bit
void CheckSameEquilibria(const GameTree& tree, const SubgamePerfect& a, const SubgamePerfect& b) {
  for (int level = 0; level < tree.levels(); ++level)
    for (int64_t node = 0; node < tree.node_count(level); ++node) {
      const EquilibriumNode ea = a.At(level, node), eb = b.At(level, node);
      CHECK(ea.selected == eb.selected);
      CHECK(ea.equilibria == eb.equilibria);
      CHECK(ea.listed == eb.listed);
      for (int i = 0; i < tree.vehicle_count(); ++i) {
        CHECK(ea.value[i].safety == eb.value[i].safety);
        CHECK(ea.value[i].progress == eb.value[i].progress);
        CHECK(ea.value[i].score == eb.value[i].score);
      }
    }
}

// every node of two level-k solvers of the same (vehicle, type, options) agrees, bit for bit,
// with their beliefs about every other vehicle
void CheckSameLevelK(const GameTree& tree, int vehicle, const LevelKSolver& a,
                     const LevelKSolver& b) {
  for (int level = 0; level < tree.levels(); ++level)
    for (int64_t node = 0; node < tree.node_count(level); ++node) {
      CHECK(a.At(level, node).solution == b.At(level, node).solution);
      CHECK(a.At(level, node).value.score == b.At(level, node).value.score);
      CHECK(a.At(level, node).value.safety == b.At(level, node).value.safety);
      CHECK(a.At(level, node).value.progress == b.At(level, node).value.progress);
      for (int j = 0; j < tree.vehicle_count(); ++j) {
        if (j == vehicle) continue;
        CHECK(a.Beliefs(level, node, j).masks == b.Beliefs(level, node, j).masks);
        CHECK(a.Beliefs(level, node, j).reset == b.Beliefs(level, node, j).reset);
      }
    }
}

// the same for two robust solvers, with the cells that set each node's worst case
void CheckSameRobust(const GameTree& tree, int vehicle, const RobustSolver& a,
                     const RobustSolver& b) {
  for (int level = 0; level < tree.levels(); ++level)
    for (int64_t node = 0; node < tree.node_count(level); ++node) {
      CHECK(a.At(level, node).solution == b.At(level, node).solution);
      CHECK(a.At(level, node).worst_cell == b.At(level, node).worst_cell);
      CHECK(a.At(level, node).value.score == b.At(level, node).value.score);
      CHECK(a.At(level, node).value.safety == b.At(level, node).value.safety);
      for (int j = 0; j < tree.vehicle_count(); ++j) {
        if (j == vehicle) continue;
        CHECK(a.Beliefs(level, node, j).masks == b.Beliefs(level, node, j).masks);
        CHECK(a.Beliefs(level, node, j).reset == b.Beliefs(level, node, j).reset);
      }
    }
}

// f(options, l1, robust, level, node, parent, action) at every node below the root, with
// vehicle 0's level-1 and robust solvers (type 0) under each belief rule (`options`)
template <typename F>
void ForEachObservedNode(const GameTree& tree, SolveSession& s, F f) {
  for (BeliefRule rule : {BeliefRule::kTrajectory, BeliefRule::kManeuver}) {
    LevelKOptions o;
    o.belief_rule = rule;
    RobustOptions ro;
    ro.belief_rule = rule;
    LevelKSolver& l1 = LevelKFor(s, 0, 0.0, o);
    RobustSolver& robust = RobustFor(s, 0, 0.0, ro);
    for (int level = 1; level < tree.levels(); ++level) {
      for (int64_t node = 0; node < tree.node_count(level); ++node) {
        int64_t parent = 0, action = 0;
        ParentOf(tree, level, node, &parent, &action);
        f(o, l1, robust, level, node, parent, action);
      }
    }
  }
}

}  // namespace

TEST_CASE("equilibria on random games: selection, SSPE and MSPE contain the SPNE action") {
  auto rng = Rng(1);
  int games = 0;
  for (const Shape& shape : kShapes) {
    for (int trial = 0; trial < 50; ++trial, ++games) {
      const GameTree tree(RandomGame(rng, shape.vehicles, shape.levels, shape.per_node));
      SolveSession s(tree);
      const std::vector<double> types = RandomTypes(rng, tree);
      const SubgamePerfect& spne = SpneFor(s, types);
      for (int level = 0; level < tree.levels(); ++level) {
        for (int64_t node = 0; node < tree.node_count(level); ++node) {
          const EquilibriumNode& e = spne.At(level, node);
          const NodeView view = MakeNodeView(tree, level, node);
          REQUIRE(e.selected >= 0);
          // payoffs recomputed independently; the selection is an equilibrium of largest sum
          std::vector<std::vector<double>> pay(view.actions, std::vector<double>(view.vehicles));
          for (int64_t a = 0; a < view.actions; ++a)
            for (int i = 0; i < view.vehicles; ++i)
              pay[a][i] = BruteValue(tree, spne, types, level, node, i, a);
          auto regret = [&](int64_t a) {
            double r = 0;
            for (int i = 0; i < view.vehicles; ++i)
              for (int x = 0; x < view.count[i]; ++x)
                r = std::max(r, pay[view.WithLocal(a, i, x)][i] - pay[a][i]);
            return r;
          };
          double best_sum = -1e9, least_regret = 1e9;
          int64_t nash = 0;
          for (int64_t a = 0; a < view.actions; ++a) {
            least_regret = std::min(least_regret, regret(a));
            if (regret(a) > 1e-7) continue;
            ++nash;
            double sum = 0;
            for (double x : pay[a]) sum += x;
            best_sum = std::max(best_sum, sum);
          }
          CHECK(e.equilibria == nash);
          for (int i = 0; i < view.vehicles; ++i)
            CHECK(e.value[i].score == doctest::Approx(pay[e.selected][i]));
          if (nash > 0) {
            double sum = 0;
            for (double x : pay[e.selected]) sum += x;
            CHECK(regret(e.selected) <= 1e-7);
            CHECK(sum == doctest::Approx(best_sum));
          } else {
            CHECK(regret(e.selected) == doctest::Approx(least_regret));
          }
          // SSPE and MSPE around it
          for (int i = 0; i < view.vehicles; ++i) {
            const int star = view.Local(i, e.selected);
            const std::vector<int> ss = SafetySatisfied(s, types, i, level, node);
            const std::vector<int> ms = ManeuverSatisfied(s, types, i, level, node);
            CHECK(std::find(ss.begin(), ss.end(), star) != ss.end());
            CHECK(std::find(ms.begin(), ms.end(), star) != ms.end());
            const Maneuver m_star = tree.lattice(i).trajectories()[view.first[i] + star].maneuver;
            for (int a : ms)
              CHECK(tree.lattice(i).trajectories()[view.first[i] + a].maneuver == m_star);
          }
        }
      }
    }
  }
  CHECK(games == 300);
}

TEST_CASE("automata: the closed-form consistent types equal brute force at maneuver level") {
  auto rng = Rng(2);
  for (int trial = 0; trial < 600; ++trial) {
    const Automaton automaton =
        trial % 2 ? Automaton::kAccommodating : Automaton::kNonAccommodating;
    const int length = 1 + static_cast<int>(rng() % 4);
    const RandomHistory h = MakeRandomHistory(rng, length);
    const auto& nodes = h.nodes;
    const auto& observed = h.observed;
    const auto& history = h.history;
    const TypeInterval closed = ConsistentTypeInterval(automaton, history);
    // brute force over a fine grid that contains every safety value and points just beside them
    for (int g = -100; g <= 100; ++g) {
      for (double eps : {0.0, 1e-6, -1e-6}) {
        const double gamma = g / 100.0 + eps;
        bool brute = true;
        for (int k = 0; k < length; ++k)
          brute = brute && AutomatonConsistent(automaton, nodes[k].first, nodes[k].second, gamma,
                                               observed[k], BeliefRule::kManeuver);
        CAPTURE(trial);
        CAPTURE(gamma);
        CHECK(closed.Contains(gamma) == brute);
        // the trajectory rule is tighter
        bool traj = true;
        for (int k = 0; k < length; ++k)
          traj = traj && AutomatonConsistent(automaton, nodes[k].first, nodes[k].second, gamma,
                                             observed[k], BeliefRule::kTrajectory);
        if (traj) CHECK(brute);
      }
    }
  }
}

TEST_CASE("automata: consistency is membership in the automaton's action set") {
  // AutomatonConsistent decides without building the set; it must agree with the set itself,
  // including nodes with one maneuver only and ties at gamma
  auto rng = Rng(9);
  for (int trial = 0; trial < 5000; ++trial) {
    const int count = 1 + static_cast<int>(rng() % 6);
    std::vector<float> s(count);
    std::vector<Maneuver> m(count);
    const int only = static_cast<int>(rng() % 4);  // 0: wait only, 1: proceed only, else mixed
    for (int a = 0; a < count; ++a) {
      s[a] = static_cast<float>(static_cast<int>(rng() % 9) - 4) / 4.0f;
      m[a] = only == 0 ? W : only == 1 ? P : (rng() % 2 ? W : P);
    }
    const double gamma = static_cast<double>(static_cast<int>(rng() % 9) - 4) / 4.0;
    for (Automaton automaton : {Automaton::kAccommodating, Automaton::kNonAccommodating}) {
      const std::vector<int> actions = AutomatonActions(automaton, s, m, gamma);
      REQUIRE_FALSE(actions.empty());
      for (int observed = 0; observed < count; ++observed) {
        const bool in = std::count(actions.begin(), actions.end(), observed) > 0;
        bool same_maneuver = false;
        for (int a : actions) same_maneuver |= m[a] == m[observed];
        CHECK(AutomatonConsistent(automaton, s, m, gamma, observed, BeliefRule::kTrajectory) == in);
        CHECK(AutomatonConsistent(automaton, s, m, gamma, observed, BeliefRule::kManeuver) ==
              same_maneuver);
      }
    }
  }
}

TEST_CASE(
    "automata: the trajectory rule requires the observed trajectory itself to be safe enough") {
  // AC waited with a trajectory of step safety 0.2 while another wait had 0.9
  const std::vector<float> s = {0.2f, 0.9f, 0.5f};
  const std::vector<Maneuver> m = {W, W, P};
  // maneuver level: any gamma <= 0.9 explains a wait
  CHECK(AutomatonConsistent(Automaton::kAccommodating, s, m, 0.5, 0, BeliefRule::kManeuver));
  // trajectory level: the observed wait (0.2) is played only by types <= 0.2
  CHECK_FALSE(
      AutomatonConsistent(Automaton::kAccommodating, s, m, 0.5, 0, BeliefRule::kTrajectory));
  CHECK(AutomatonConsistent(Automaton::kAccommodating, s, m, 0.2, 0, BeliefRule::kTrajectory));
  // in P_AC (gamma above every wait) any proceed is played
  CHECK(AutomatonConsistent(Automaton::kAccommodating, s, m, 0.95, 2, BeliefRule::kTrajectory));
  // the paper's always-proceeding agent stays consistent with AC (types above m_W)
  CHECK(
      ConsistentTypeInterval(Automaton::kAccommodating, {{BestStepSafety(s, m), P}}).Contains(1.0));
}

TEST_CASE("beliefs shrink or stay along every history, except at a recorded reset") {
  auto rng = Rng(3);
  for (int trial = 0; trial < 60; ++trial) {
    const Shape shape = kShapes[1 + trial % 2];  // two and three levels
    const GameTree tree(RandomGame(rng, shape.vehicles, shape.levels, shape.per_node));
    SolveSession s(tree);
    ForEachObservedNode(
        tree, s,
        [&](const LevelKOptions&, LevelKSolver& l1, RobustSolver& robust, int level, int64_t node,
            int64_t parent, int64_t) {
          const std::pair<const CellMasks*, const CellMasks*> steps[] = {
              {&l1.Beliefs(level, node, 1), &l1.Beliefs(level - 1, parent, 1)},
              {&robust.Beliefs(level, node, 1), &robust.Beliefs(level - 1, parent, 1)}};
          for (const auto& [child, up] : steps) {
            if (child->reset) continue;
            bool any = false;
            for (size_t m = 0; m < child->masks.size(); ++m) {
              CHECK((child->masks[m] & ~up->masks[m]) == 0);
              any |= child->masks[m] != 0;
            }
            CHECK(any);
          }
        });
  }
}

TEST_CASE("a level-3 belief chain: the observer's belief, then the believed level-2's, then level-1's") {
  // at every node of random two-vehicle games: entry 0 is the level-3 solver's own belief,
  // entry 1 what a level-2 solver of the other vehicle believes about the observer, entry 2
  // what a level-1 solver of the observer believes about the other
  auto rng = Rng(29);
  for (int trial = 0; trial < 12; ++trial) {
    const GameTree tree(RandomGame(rng, 2, 3, 2));
    SolveSession s(tree);
    LevelKOptions o3;
    o3.level = 3;
    LevelKOptions o2 = o3, o1 = o3;
    o2.level = 2;
    o1.level = 1;
    const double g = tree.scenario().game.type_grid[trial % tree.scenario().game.type_grid.size()];
    LevelKSolver& l3 = LevelKFor(s, 0, g, o3);
    LevelKSolver& l2 = LevelKFor(s, 1, g, o2);
    LevelKSolver& l1 = LevelKFor(s, 0, g, o1);
    for (int level = 0; level < tree.levels(); ++level)
      for (int64_t node = 0; node < tree.node_count(level); ++node) {
        const std::vector<BeliefLevel> chain = LevelKBeliefChain(s, o3, 0, 1, level, node);
        REQUIRE(chain.size() == 3);
        const LevelKSolver* solvers[] = {&l3, &l2, &l1};
        for (int d = 0; d < 3; ++d) {
          CAPTURE(d);
          const int holder = d % 2 == 0 ? 0 : 1, subject = 1 - holder;
          CHECK(chain[d].level_k == 3 - d);
          CHECK(chain[d].holder == holder);
          CHECK(chain[d].belief.vehicle == subject);
          LevelKOptions at;
          at.level = 3 - d;
          CHECK(chain[d].belief.models == LevelKCellModels(at, tree.levels()));
          CHECK(chain[d].belief.masks == solvers[d]->Beliefs(level, node, subject).masks.ToVector());
          CHECK(chain[d].belief.reset == solvers[d]->Beliefs(level, node, subject).reset);
        }
      }
  }
}

TEST_CASE("beliefs at every node are the parent's cells that explain the observed action") {
  // the definition applied node by node, against the trackers (which share one computation
  // among the siblings reached with the same action of the observed vehicle)
  auto rng = Rng(23);
  const Shape shapes[] = {{2, 2, 3}, {2, 3, 2}, {3, 2, 2}};
  for (int trial = 0; trial < 45; ++trial) {
    const Shape shape = shapes[trial % 3];
    const GameTree tree(RandomGame(rng, shape.vehicles, shape.levels, shape.per_node));
    SolveSession s(tree);
    const std::vector<double>& grid = s.type_grid();
    const int types = static_cast<int>(grid.size());
    ForEachObservedNode(
        tree, s,
        [&](const LevelKOptions& o, LevelKSolver& l1, RobustSolver& robust, int level, int64_t node,
            int64_t parent, int64_t action) {
          const BeliefRule rule = o.belief_rule;
          const NodeView up = MakeNodeView(tree, level - 1, parent);
          for (int j = 1; j < tree.vehicle_count(); ++j) {
            const int observed = up.Local(j, action);
            const auto& maneuvers = NodeManeuvers(tree, up, j);
            auto explains = [&](const std::vector<int>& predicted) {
              for (int a : predicted)
                if (rule == BeliefRule::kTrajectory ? a == observed
                                                    : maneuvers[a] == maneuvers[observed])
                  return true;
              return false;
            };
            // level-1: the automata cells
            {
              const CellMasks& before = l1.Beliefs(level - 1, parent, j);
              std::vector<uint64_t> expected(2, 0);
              for (int m = 0; m < 2; ++m)
                for (int g = 0; g < types; ++g) {
                  if (!(before.masks[m] >> g & 1)) continue;
                  const Automaton a =
                      m == 0 ? Automaton::kAccommodating : Automaton::kNonAccommodating;
                  const std::vector<int> predicted = AutomatonActions(
                      a, s.StepSafety(o.step_safety, level - 1, parent, j), maneuvers, grid[g]);
                  if (explains(predicted)) expected[m] |= uint64_t{1} << g;
                }
              const CellMasks& now = l1.Beliefs(level, node, j);
              const bool none = expected[0] == 0 && expected[1] == 0;
              CHECK(now.reset == none);
              if (!none) CHECK(now.masks.ToVector() == expected);
            }
            // robust: every cell of the type expansion
            {
              const int models = static_cast<int>(robust.cell_models().size());
              const CellMasks& before = robust.Beliefs(level - 1, parent, j);
              std::vector<uint64_t> expected(models, 0);
              bool none = true;
              for (int m = 0; m < models; ++m)
                for (int g = 0; g < types; ++g) {
                  if (!(before.masks[m] >> g & 1)) continue;
                  if (explains(robust.Predict(level - 1, parent, j, m, g))) {
                    expected[m] |= uint64_t{1} << g;
                    none = false;
                  }
                }
              const CellMasks& now = robust.Beliefs(level, node, j);
              CHECK(now.reset == none);
              if (!none) CHECK(now.masks.ToVector() == expected);
            }
          }
        });
  }
}

TEST_CASE("robust is the best response to the worst of its cells' predictions") {
  // equation (4) with every other vehicle's distinct predicted sets: the worst over each
  // combination of one set per other vehicle of the inner operator over its joint actions,
  // computed here by brute force (two vehicles take the response's one-other path, three the
  // general one); a third of the trials have a single cell per vehicle, where it is the best
  // response to that cell's predictions
  auto rng = Rng(43);
  for (int trial = 0; trial < 400; ++trial) {
    const GameTree tree(RandomGame(rng, 2 + trial % 2, 1, 3));
    const NodeView view = MakeNodeView(tree, 0, 0);
    std::vector<PathValue> value(view.actions);
    for (PathValue& v : value) {
      v.score = std::round(Uniform(rng, -1.0, 2.0) * 8) / 8;  // with ties
      v.safety = Uniform(rng, -1.0, 1.0);
      v.progress = Uniform(rng, 0.0, 1.0);
    }
    std::vector<std::vector<std::vector<int>>> groups(view.vehicles);
    for (int j = 1; j < view.vehicles; ++j) {
      const int sets = trial % 3 == 0 ? 1 : 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < sets; ++k) {
        std::vector<int> set;
        for (int b = 0; b < view.count[j]; ++b)
          if (rng() % 2) set.push_back(b);
        if (set.empty()) set.push_back(static_cast<int>(rng() % view.count[j]));
        groups[j].push_back(set);
      }
    }
    for (RobustInner inner : {RobustInner::kMax, RobustInner::kMin, RobustInner::kMean}) {
      const RobustChoice choice = RobustResponse(view, 0, value, groups, inner);
      std::vector<double> worst(view.count[0], 1e9);
      for (int a = 0; a < view.count[0]; ++a) {
        // every combination of one set per other vehicle
        std::vector<size_t> pick(view.vehicles, 0);
        while (true) {
          double best = inner == RobustInner::kMin ? 1e9 : -1e9, sum = 0;
          int count = 0;
          for (int64_t e = 0; e < view.actions; ++e) {
            if (view.Local(0, e) != a) continue;
            bool in = true;
            for (int j = 1; j < view.vehicles; ++j) {
              const std::vector<int>& set = groups[j][pick[j]];
              in = in && std::count(set.begin(), set.end(), view.Local(j, e)) > 0;
            }
            if (!in) continue;
            best = inner == RobustInner::kMin ? std::min(best, value[e].score)
                                              : std::max(best, value[e].score);
            sum += value[e].score;
            ++count;
          }
          worst[a] = std::min(worst[a], inner == RobustInner::kMean ? sum / count : best);
          int j = 1;
          for (; j < view.vehicles; ++j) {
            if (++pick[j] < groups[j].size()) break;
            pick[j] = 0;
          }
          if (j == view.vehicles) break;
        }
        CHECK(choice.worst[a].score == doctest::Approx(worst[a]).epsilon(1e-12));
      }
      const double top = *std::max_element(worst.begin(), worst.end());
      std::vector<int> expected;
      for (int a = 0; a < view.count[0]; ++a)
        if (worst[a] >= top - 1e-9) expected.push_back(a);
      CHECK(choice.solution == expected);
    }
  }
}

TEST_CASE("QLk: a distribution that matches an independent computation and sharpens with lambda") {
  // two to four vehicles, one level: the expectation runs over the product of the others'
  // level-0 mixtures, here summed directly over the joint actions with product weights
  auto rng = Rng(5);
  for (int trial = 0; trial < 240; ++trial) {
    const int vehicles = 2 + trial % 3;
    const GameTree tree(RandomGame(rng, vehicles, 1, vehicles == 4 ? 2 : 3));
    SolveSession s(tree);
    const std::vector<double> types = RandomTypes(rng, tree);
    const NodeView view = MakeNodeView(tree, 0, 0);
    const int vehicle = static_cast<int>(rng() % vehicles);
    for (double lambda : {0.5, 1.0, 400.0}) {
      QlkOptions o;
      o.lambda = lambda;
      const Solution q = s.Solve("qlk", ModelQuery{vehicle, types, o}, 0, 0);
      double total = 0;
      for (double p : q.probabilities) total += p;
      CHECK(total == doctest::Approx(1.0));
      // independently: level-0 quantal maxmax for every other vehicle, then the quantal
      // response of `vehicle`
      auto u = [&](int i, int64_t e) {
        const int t = view.Trajectory(i, e);
        return CombinedUtility(tree.safety(0, e, i), tree.progress(i, t), types[i],
                               Aggregation::kLexicographic);
      };
      std::vector<std::vector<double>> p0(vehicles);
      for (int j = 0; j < vehicles; ++j) {
        if (j == vehicle) continue;
        std::vector<double> u0(view.count[j], -1e9);
        p0[j].resize(view.count[j]);
        for (int64_t e = 0; e < view.actions; ++e)
          u0[view.Local(j, e)] = std::max(u0[view.Local(j, e)], u(j, e));
        double z = 0, top0 = *std::max_element(u0.begin(), u0.end());
        for (int b = 0; b < view.count[j]; ++b) z += p0[j][b] = std::exp(lambda * (u0[b] - top0));
        for (double& p : p0[j]) p /= z;
      }
      std::vector<double> eu(view.count[vehicle], 0.0);
      for (int64_t e = 0; e < view.actions; ++e) {
        const int t = view.Trajectory(vehicle, e);
        const double cont = CombinedUtility(tree.continuation_safety(e, vehicle),
                                            tree.continuation_progress(vehicle, t), types[vehicle],
                                            Aggregation::kLexicographic);
        double w = 1.0;
        for (int j = 0; j < vehicles; ++j)
          if (j != vehicle) w *= p0[j][view.Local(j, e)];
        eu[view.Local(vehicle, e)] += w * (u(vehicle, e) + cont) / 2.0;
      }
      const double top = *std::max_element(eu.begin(), eu.end());
      double z1 = 0;
      for (double x : eu) z1 += std::exp(lambda * (x - top));
      for (int a = 0; a < view.count[vehicle]; ++a)
        CHECK(q.probabilities[a] == doctest::Approx(std::exp(lambda * (eu[a] - top)) / z1));
      if (lambda > 100) {
        // nearly all mass on the (near-)best responses
        double mass = 0;
        for (int a = 0; a < view.count[vehicle]; ++a)
          if (eu[a] >= top - 0.02) mass += q.probabilities[a];
        CHECK(mass > 0.99);
      }
    }
  }
}

TEST_CASE("QLk: looking ahead, every node's distribution matches an independent recursion") {
  // two and three vehicles, two and three levels, both aggregations (the level-0 agents take
  // the lexicographic best case from the best safety, the threshold one from every joint
  // action): the level-1 agent's value of a node is its expected score under its own quantal
  // response there, backed up into the parent's edges; here recomputed from the raw
  // utilities with product weights over the others' mixtures
  auto rng = Rng(17);
  for (int trial = 0; trial < 80; ++trial) {
    const int vehicles = 2 + trial % 2;
    const int levels = 2 + (trial / 2) % 2;
    const Aggregation agg =
        (trial / 4) % 2 == 0 ? Aggregation::kLexicographic : Aggregation::kThresholdScalar;
    SyntheticGame game = RandomGame(rng, vehicles, levels, vehicles == 3 && levels == 3 ? 2 : 3);
    game.game.aggregation = agg;
    const GameTree tree(game);
    SolveSession s(tree);
    const std::vector<double> types = RandomTypes(rng, tree);
    const int vehicle = static_cast<int>(rng() % vehicles);
    const double lambda = trial % 3 == 0 ? 0.5 : 1.0;
    QlkOptions o;
    o.lambda = lambda;
    auto step = [&](int level, const NodeView& view, int i, int64_t e) {
      return CombinedUtility(tree.safety(level, view.edge_begin + e, i),
                             tree.progress(i, view.Trajectory(i, e)), types[i], agg);
    };
    auto softmax = [&](const std::vector<double>& u) {
      const double top = *std::max_element(u.begin(), u.end());
      std::vector<double> p(u.size());
      double z = 0;
      for (size_t k = 0; k < u.size(); ++k) z += p[k] = std::exp(lambda * (u[k] - top));
      for (double& x : p) x /= z;
      return p;
    };
    // the expected score of each own action at a node, and (through `value`) the node's value
    std::function<std::vector<double>(int, int64_t)> expected;
    auto value = [&](int level, int64_t node) {
      const std::vector<double> eu = expected(level, node);
      const std::vector<double> p = softmax(eu);
      double v = 0;
      for (size_t a = 0; a < eu.size(); ++a) v += p[a] * eu[a];
      return v;
    };
    expected = [&](int level, int64_t node) {
      const NodeView view = MakeNodeView(tree, level, node);
      // the others' level-0 quantal maxmax over their best-case step utilities
      std::vector<std::vector<double>> p0(vehicles);
      for (int j = 0; j < vehicles; ++j) {
        if (j == vehicle) continue;
        std::vector<double> u0(view.count[j], -1e9);
        for (int64_t e = 0; e < view.actions; ++e)
          u0[view.Local(j, e)] = std::max(u0[view.Local(j, e)], step(level, view, j, e));
        p0[j] = softmax(u0);
      }
      std::vector<double> eu(view.count[vehicle], 0.0);
      const int terms = tree.levels() - level;
      for (int64_t e = 0; e < view.actions; ++e) {
        double below;
        if (level + 1 == tree.levels()) {
          below = CombinedUtility(tree.continuation_safety(view.edge_begin + e, vehicle),
                                  tree.continuation_progress(vehicle, view.Trajectory(vehicle, e)),
                                  types[vehicle], agg);
        } else {
          below = value(level + 1, tree.Child(level, node, e));
        }
        double w = 1.0;
        for (int j = 0; j < vehicles; ++j)
          if (j != vehicle) w *= p0[j][view.Local(j, e)];
        eu[view.Local(vehicle, e)] +=
            w * (step(level, view, vehicle, e) + terms * below) / (1.0 + terms);
      }
      return eu;
    };
    for (int level = 0; level < tree.levels(); ++level) {
      for (int64_t node = 0; node < tree.node_count(level); ++node) {
        const std::vector<double> p = softmax(expected(level, node));
        const Solution q = s.Solve("qlk", ModelQuery{vehicle, types, o}, level, node);
        REQUIRE(q.probabilities.size() == p.size());
        for (size_t a = 0; a < p.size(); ++a)
          CHECK(q.probabilities[a] == doctest::Approx(p[a]).epsilon(1e-12));
      }
    }
  }
}

TEST_CASE("QLk: a profile solved in a batch equals the profile solved alone") {
  // a second profile with the same own type solves every grid combination of the others'
  // types at once, sharing partial sums over the others; each profile's numbers must be those
  // of a fresh session that solves it alone
  auto rng = Rng(8);
  for (int trial = 0; trial < 24; ++trial) {
    const int vehicles = 3 + trial % 2;
    const int levels = 1 + trial % (vehicles == 3 ? 3 : 2);
    const GameTree tree(RandomGame(rng, vehicles, levels, 2));
    const int i = static_cast<int>(rng() % vehicles);
    std::vector<double> first = RandomTypes(rng, tree), second = RandomTypes(rng, tree);
    second[i] = first[i];
    SolveSession batch(tree);
    batch.Solve("qlk", ModelQuery{i, first, {}}, 0, 0);
    batch.Solve("qlk", ModelQuery{i, second, {}}, 0, 0);  // the batch
    for (int probe = 0; probe < 3; ++probe) {
      std::vector<double> types = RandomTypes(rng, tree);
      types[i] = first[i];
      SolveSession alone(tree);
      for (int level = 0; level < tree.levels(); ++level)
        for (int64_t node = 0; node < tree.node_count(level); ++node)
          CHECK(batch.Solve("qlk", ModelQuery{i, types, {}}, level, node).probabilities ==
                alone.Solve("qlk", ModelQuery{i, types, {}}, level, node).probabilities);
    }
  }
}

TEST_CASE("solutions do not depend on the order of vehicles") {
  auto rng = Rng(6);
  for (int trial = 0; trial < 40; ++trial) {
    const Shape shape = kShapes[trial % 6];
    SyntheticGame g = RandomGame(rng, shape.vehicles, shape.levels, shape.per_node);
    g.ids.clear();
    for (int i = 0; i < shape.vehicles; ++i) g.ids.push_back(10 * (i + 1));
    // the same game with the vehicles listed in reverse
    const int n = shape.vehicles;
    auto old = [n](int k) { return n - 1 - k; };
    SyntheticGame r = g;
    std::reverse(r.maneuvers.begin(), r.maneuvers.end());
    std::reverse(r.ids.begin(), r.ids.end());
    r.pair_safety = [g, old](int level, int i, int j, int ti, int tj) {
      const int a = old(i), b = old(j);
      return a < b ? g.pair_safety(level, a, b, ti, tj) : g.pair_safety(level, b, a, tj, ti);
    };
    r.continuation_safety = [g, old](int i, int j, int ti, int tj) {
      const int a = old(i), b = old(j);
      return a < b ? g.continuation_safety(a, b, ti, tj) : g.continuation_safety(b, a, tj, ti);
    };
    r.progress = [g, old](int i, int t) { return g.progress(old(i), t); };
    r.continuation_progress = [g, old](int i, int t) { return g.continuation_progress(old(i), t); };
    const GameTree ta(g), tb(r);
    SolveSession sa(ta), sb(tb);
    std::vector<double> types = RandomTypes(rng, ta), reversed(types.rbegin(), types.rend());
    for (const std::string& model : BuiltinModels().Names()) {
      for (int i = 0; i < n; ++i) {
        CAPTURE(model);
        const Solution a = sa.Solve(model, ModelQuery{i, types, {}}, 0, 0);
        const Solution b = sb.Solve(model, ModelQuery{old(i), reversed, {}}, 0, 0);
        CHECK(a.trajectories == b.trajectories);
        for (size_t k = 0; k < a.probabilities.size() && k < b.probabilities.size(); ++k)
          CHECK(a.probabilities[k] == doctest::Approx(b.probabilities[k]));
      }
    }
  }
}

TEST_CASE("equilibria solved ahead on two threads equal those solved one by one") {
  // SolveEquilibria builds the best-response tables and the profiles on two threads, each
  // profile from its own buffer; every node must match SpneFor in a fresh session, bit for bit
  auto rng = Rng(29);
  for (const Shape& shape : kShapes) {
    for (int trial = 0; trial < 6; ++trial) {
      const GameTree tree(RandomGame(rng, shape.vehicles, shape.levels, shape.per_node));
      std::vector<std::vector<double>> profiles;
      for (int k = 0; k < 6; ++k) profiles.push_back(RandomTypes(rng, tree));
      profiles.push_back(profiles.front());  // a repeat is solved once
      SolveSession ahead(tree), alone(tree);
      SpneFor(ahead, profiles[1]);  // one already held: kept, not solved again
      const SubgamePerfect* held = &SpneFor(ahead, profiles[1]);
      SolveEquilibria(ahead, profiles, 2);
      CHECK(&SpneFor(ahead, profiles[1]) == held);
      for (const auto& types : profiles)
        CheckSameEquilibria(tree, SpneFor(ahead, types), SpneFor(alone, types));
    }
  }
  // a real tree: LT, every combination
  const Scenario lt = LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/lt.json");
  const GameTree tree(lt, 1);
  const auto combos = AllTypeCombinations(lt.game.type_grid, tree.vehicle_count());
  SolveSession ahead(tree), alone(tree);
  PrepareRuns(ahead, {HomogeneousAssignment(lt, "sspe")}, combos, 2);
  for (size_t k = 0; k < combos.size(); k += 6)
    CheckSameEquilibria(tree, SpneFor(ahead, combos[k]), SpneFor(alone, combos[k]));
  // interrupted after a few profiles: those solved are kept, the rest solved on demand
  SolveSession partial(tree);
  std::atomic<int> asked{0};
  SolveEquilibria(partial, combos, 2, [&] { return ++asked > 14; });
  for (size_t k = 0; k < combos.size(); k += 4)
    CheckSameEquilibria(tree, SpneFor(partial, combos[k]), SpneFor(alone, combos[k]));
}

TEST_CASE("every type combination solved together equals each combination solved alone") {
  // SolveEquilibria analyses the last level of all its profiles node by node, a profile
  // copying an earlier one's selection where its vehicles' best-response tables agree there;
  // small games with few actions make such agreements common, and with them nodes without a
  // pure equilibrium, whose selection reads every score and must never be copied
  auto rng = Rng(37);
  int games = 0;
  for (const Shape& shape : {Shape{2, 1, 2}, Shape{2, 1, 3}, Shape{2, 2, 3}, Shape{3, 1, 2}}) {
    for (int trial = 0; trial < 60; ++trial, ++games) {
      const GameTree tree(RandomGame(rng, shape.vehicles, shape.levels, shape.per_node));
      const auto combos = AllTypeCombinations(tree.scenario().game.type_grid, shape.vehicles);
      SolveSession together(tree), alone(tree);
      SolveEquilibria(together, combos, 1 + trial % 2);
      for (const auto& types : combos)
        CheckSameEquilibria(tree, SpneFor(together, types), SpneFor(alone, types));
    }
  }
  CHECK(games == 240);
  // profiles of many distinct off-grid types (too many tables to compare at every node: each
  // profile analyses every node) give the same equilibria too
  for (const Shape& shape : {Shape{2, 2, 3}, Shape{3, 1, 2}}) {
    const GameTree tree(RandomGame(rng, shape.vehicles, shape.levels, shape.per_node));
    std::vector<std::vector<double>> profiles;
    for (int k = 0; k < 70; ++k) {
      std::vector<double> types;
      for (int i = 0; i < shape.vehicles; ++i) types.push_back(Uniform(rng, -1.0, 1.0));
      profiles.push_back(types);
    }
    SolveSession together(tree), alone(tree);
    SolveEquilibria(together, profiles, 2);
    for (const auto& types : profiles)
      CheckSameEquilibria(tree, SpneFor(together, types), SpneFor(alone, types));
  }
}

TEST_CASE("a leaf score from its case is LeafScore, bit for bit, in every value mode") {
  // LeafScoreCase names which of safety and progress each Combine returns; LeafScoreOfCase
  // computes that expression: the pair must give LeafScore's bits for any type, and types
  // with the same case the same score, under both aggregations and both value modes, with
  // safeties on and around the types (the boundaries of Combine's comparison)
  auto rng = Rng(47);
  const std::vector<double> grid = {-0.6, -0.2, 0.0, 0.3, 0.8};
  int compared = 0;
  for (const auto aggregation : {Aggregation::kLexicographic, Aggregation::kThresholdScalar})
    for (const auto mode :
         {GameSettings::ValueMode::kCombineSteps, GameSettings::ValueMode::kCombineMeans}) {
      GameSettings game;
      game.aggregation = aggregation;
      game.value_mode = mode;
      for (int trial = 0; trial < 2000; ++trial) {
        auto safety = [&] {
          return rng() % 3 == 0 ? grid[rng() % grid.size()] : Uniform(rng, -1.0, 1.0);
        };
        const double ss = safety(), cs = safety();
        const double sp = Uniform(rng, 0.0, 1.0), cp = Uniform(rng, 0.0, 1.0);
        for (double gamma : grid) {
          const ValueRule rule(game, gamma);
          const int c = rule.LeafScoreCase(ss, cs);
          REQUIRE(c >= 0);
          REQUIRE(c < 4);
          CHECK(SameBits(rule.LeafScoreOfCase(c, ss, sp, cs, cp), rule.LeafScore(ss, sp, cs, cp)));
          ++compared;
        }
      }
    }
  CHECK(compared == 40000);
}

TEST_CASE("an action's safety under the equilibrium is its value's safety, bit for bit") {
  // ActionSafety reads a last-level child's safety from its selected edge instead of its
  // value; at every level and action it must be ActionValue's safety exactly
  auto rng = Rng(41);
  int compared = 0;
  for (const Shape& shape : kShapes) {
    for (int trial = 0; trial < 8; ++trial) {
      const GameTree tree(RandomGame(rng, shape.vehicles, shape.levels, shape.per_node));
      SolveSession s(tree);
      const SubgamePerfect& spne = SpneFor(s, RandomTypes(rng, tree));
      for (int level = 0; level < tree.levels(); ++level)
        for (int64_t node = 0; node < tree.node_count(level); ++node) {
          const NodeView view = MakeNodeView(tree, level, node);
          for (int64_t a = 0; a < view.actions; ++a)
            for (int i = 0; i < view.vehicles; ++i, ++compared)
              CHECK(SameBits(spne.ActionSafety(view, a, i), spne.ActionValue(view, a, i).safety));
        }
    }
  }
  CHECK(compared > 5000);
}

TEST_CASE("QLk solved ahead on two threads equals QLk solved profile by profile") {
  // SolveQlkAhead builds the level-0 distributions and one batch per (vehicle, own type) on
  // two threads; every node's distribution must equal a fresh session's, bit for bit
  auto rng = Rng(31);
  auto compare = [](SolveSession& a, SolveSession& b, const GameTree& tree,
                    const std::vector<double>& types, double lambda) {
    QlkOptions o;
    o.lambda = lambda;
    for (int level = 0; level < tree.levels(); ++level)
      for (int64_t node = 0; node < tree.node_count(level); ++node)
        for (int i = 0; i < tree.vehicle_count(); ++i)
          CHECK(a.Solve("qlk", ModelQuery{i, types, o}, level, node).probabilities ==
                b.Solve("qlk", ModelQuery{i, types, o}, level, node).probabilities);
  };
  for (const Shape& shape : kShapes) {
    for (int trial = 0; trial < 4; ++trial) {
      const GameTree tree(RandomGame(rng, shape.vehicles, shape.levels, shape.per_node));
      std::vector<std::vector<double>> profiles;
      for (int k = 0; k < 6; ++k) profiles.push_back(RandomTypes(rng, tree));
      const double lambda = trial % 2 ? 0.5 : 1.0;
      std::vector<QlkRequest> requests;
      for (int i = 0; i < tree.vehicle_count(); ++i) requests.push_back({i, lambda});
      SolveSession ahead(tree), alone(tree);
      SolveQlkAhead(ahead, requests, profiles, 2);
      for (const auto& types : profiles) compare(ahead, alone, tree, types, lambda);
    }
  }
  // LT through PrepareRuns, every combination, and interrupted part way
  const Scenario lt = LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/lt.json");
  const GameTree tree(lt, 1);
  const auto combos = AllTypeCombinations(lt.game.type_grid, tree.vehicle_count());
  SolveSession ahead(tree), alone(tree), partial(tree);
  PrepareRuns(ahead, {HomogeneousAssignment(lt, "qlk")}, combos, 2);
  std::atomic<int> asked{0};
  SolveQlkAhead(partial, {{0, 1.0}, {1, 1.0}}, combos, 2, [&] { return ++asked > 12; });
  for (size_t k = 0; k < combos.size(); k += 7) {
    ModelOptions o;
    for (int i = 0; i < 2; ++i)
      for (int64_t node = 0; node < tree.node_count(1); node += 5) {
        const auto expected =
            alone.Solve("qlk", ModelQuery{i, combos[k], o}, 1, node).probabilities;
        CHECK(ahead.Solve("qlk", ModelQuery{i, combos[k], o}, 1, node).probabilities == expected);
        CHECK(partial.Solve("qlk", ModelQuery{i, combos[k], o}, 1, node).probabilities == expected);
      }
  }
}

TEST_CASE("level-1 at every node: the best believed pair's value, ties by the geometric key") {
  // equation (3) by brute force from the solver's believed actions: the pairs whose others'
  // parts are believed, valued with the children's recursion values; the best score sets the
  // value, a tie (within 1e-9; common, far pairs' safety saturates) going to the pair first by
  // SolveSession::KeyLess; the solution is every own action in a pair within 1e-9 of the best
  auto rng = Rng(41);
  int ties = 0;
  for (const Shape& shape : kShapes) {
    for (int trial = 0; trial < 5; ++trial) {
      const GameTree tree(RandomGame(rng, shape.vehicles, shape.levels, shape.per_node));
      SolveSession s(tree);
      const double gamma = tree.scenario().game.type_grid[rng() % 5];
      const ValueRule rule(tree.scenario().game, gamma);
      for (int i = 0; i < tree.vehicle_count(); ++i) {
        const LevelKSolver& solver = LevelKFor(s, i, gamma, {});
        NodeTable<PathValue> value(tree);
        for (int level = tree.levels() - 1; level >= 0; --level)
          for (int64_t node = 0; node < tree.node_count(level); ++node) {
            const NodeView view = MakeNodeView(tree, level, node);
            if (view.actions == 0) {
              value.at(level, node) = rule.DeadEnd();
              continue;
            }
            int64_t best = -1;
            PathValue best_value;
            std::vector<std::pair<int64_t, PathValue>> pairs;
            for (int64_t e = 0; e < view.actions; ++e) {
              bool believed = true;
              for (int j = 0; j < tree.vehicle_count(); ++j)
                if (j != i) believed &= solver.Believed(level, node, j)[view.Local(j, e)] != 0;
              if (!believed) continue;
              const PathValue child = level + 1 == tree.levels()
                                          ? PathValue{}
                                          : value.at(level + 1, tree.Child(level, node, e));
              pairs.push_back({e, EdgeValue(tree, rule, view, e, i, child)});
            }
            REQUIRE(!pairs.empty());
            for (const auto& [e, v] : pairs) {
              if (best < 0 || v.score > best_value.score + 1e-9) {
                best = e;
                best_value = v;
              } else if (v.score >= best_value.score - 1e-9) {
                ++ties;
                if (s.KeyLess(view, e, best)) {
                  best = e;
                  best_value = v;
                }
              }
            }
            std::vector<int> solution;
            for (const auto& [e, v] : pairs)
              if (v.score >= best_value.score - 1e-9) solution.push_back(view.Local(i, e));
            std::sort(solution.begin(), solution.end());
            solution.erase(std::unique(solution.begin(), solution.end()), solution.end());
            value.at(level, node) = best_value;
            CHECK(solver.At(level, node).solution == solution);
            CHECK(solver.At(level, node).value.score == best_value.score);
            CHECK(solver.At(level, node).value.safety == best_value.safety);
            CHECK(solver.At(level, node).value.progress == best_value.progress);
          }
      }
    }
  }
  CHECK(ties > 100);  // the tie-break was exercised
}

TEST_CASE("robust solved ahead at like nodes whose level-1 cells predict differently") {
  // at the last level of LT at four decision levels many nodes like each other (the same
  // edges) believe the same cells about the other vehicle but its l1 cells predict
  // differently (the level-1 solvers' beliefs on the way differ): solving ahead must not
  // take such a node's response from its kind's first node
  for (int per_maneuver : {2, 3}) {
    CAPTURE(per_maneuver);
    Scenario s = LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/lt.json");
    s.game.dt_h_s = 4 * s.game.dt_p_s;
    s.game.trajectories.wait = s.game.trajectories.proceed = per_maneuver;
    const GameTree tree(s, 1);
    const std::vector<double>& grid = s.game.type_grid;
    std::vector<RobustRequest> requests;
    for (int i = 0; i < tree.vehicle_count(); ++i)
      for (double gamma : grid) requests.push_back({i, gamma, RobustOptions{}});
    SolveSession ahead(tree), alone(tree);
    SolveRobustAhead(ahead, requests, 2);
    for (const RobustRequest& r : requests)
      CheckSameRobust(tree, r.vehicle, RobustFor(ahead, r.vehicle, r.gamma, r.options),
                      RobustFor(alone, r.vehicle, r.gamma, r.options));
  }
}

TEST_CASE("level-k and robust solvers solved ahead on two threads equal those solved one by one") {
  // SolveLevelKAhead fills the beliefs about each vehicle and builds the solvers on two
  // threads (level 2 through its level-1 solvers); SolveRobustAhead adds its cells' level-1
  // solvers and equilibria, its beliefs per (type, vehicle) and its solvers. Every node must
  // equal a fresh session's lazily built solver, bit for bit.
  auto rng = Rng(37);
  for (const Shape& shape : kShapes) {
    for (int trial = 0; trial < 4; ++trial) {
      const GameTree tree(RandomGame(rng, shape.vehicles, shape.levels, shape.per_node));
      LevelKOptions o;
      o.belief_rule = trial % 2 ? BeliefRule::kManeuver : BeliefRule::kTrajectory;
      o.step_safety = trial / 2 ? StepSafetyReference::kWorstCase : StepSafetyReference::kBestCase;
      LevelKOptions level2 = o;
      level2.level = 2;
      RobustOptions ro;
      ro.belief_rule = o.belief_rule;
      ro.step_safety = o.step_safety;
      RobustOptions mean = ro;
      mean.robust_inner = RobustInner::kMean;
      const std::vector<double>& grid = tree.scenario().game.type_grid;
      std::vector<LevelKRequest> level_k;
      std::vector<RobustRequest> robust;
      for (int i = 0; i < tree.vehicle_count(); ++i)
        for (int k = 0; k < 3; ++k) {
          const double gamma = grid[rng() % grid.size()];
          level_k.push_back({i, gamma, k == 2 ? level2 : o});
          robust.push_back({i, gamma, k == 1 ? mean : ro});
        }
      level_k.push_back(level_k.front());  // a repeat is solved once
      SolveSession ahead(tree), alone(tree);
      SolveLevelKAhead(ahead, level_k, 2);
      SolveRobustAhead(ahead, robust, 2);
      for (const LevelKRequest& r : level_k) {
        CAPTURE(r.options.level);
        CheckSameLevelK(tree, r.vehicle, LevelKFor(ahead, r.vehicle, r.gamma, r.options),
                        LevelKFor(alone, r.vehicle, r.gamma, r.options));
      }
      for (const RobustRequest& r : robust)
        CheckSameRobust(tree, r.vehicle, RobustFor(ahead, r.vehicle, r.gamma, r.options),
                        RobustFor(alone, r.vehicle, r.gamma, r.options));
    }
  }
  // a real tree: LT through PrepareRuns, every combination; and interrupted part way (what
  // was solved is kept, the rest built on demand)
  const Scenario lt = LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/lt.json");
  const GameTree tree(lt, 1);
  const auto combos = AllTypeCombinations(lt.game.type_grid, tree.vehicle_count());
  SolveSession ahead(tree), alone(tree);
  PrepareRuns(ahead, {HomogeneousAssignment(lt, "l1"), HomogeneousAssignment(lt, "robust")},
              combos, 2);
  const LevelKSolver* held = &LevelKFor(ahead, 1, lt.game.type_grid[2], {});
  // how often an uninterrupted run asks whether to stop, then stops at points through it
  const std::vector<VehicleModel> robust = HomogeneousAssignment(lt, "robust");
  std::atomic<int> asks{0};
  {
    SolveSession counted(tree);
    PrepareRuns(counted, {robust}, combos, 2, [&] { return ++asks < 0; });
  }
  REQUIRE(asks > 20);
  // (and a stop that holds for two asks only: the tasks it skipped must not leave a
  // partial result that a later phase reads)
  std::vector<int> stops = {asks / 5, asks / 2, asks * 4 / 5, asks - 3};
  for (int k = 1; k < 10; ++k) stops.push_back(-asks * k / 10);
  for (int stop_after : stops) {
    SolveSession partial(tree);
    std::atomic<int> asked{0};
    PrepareRuns(partial, {robust}, combos, 2, [&] {
      const int k = ++asked;
      return stop_after >= 0 ? k > stop_after : k > -stop_after && k <= -stop_after + 2;
    });
    for (int i = 0; i < 2; ++i)
      for (size_t g = 0; g < lt.game.type_grid.size(); g += 2) {
        const double gamma = lt.game.type_grid[g];
        CheckSameRobust(tree, i, RobustFor(partial, i, gamma, {}), RobustFor(alone, i, gamma, {}));
        CheckSameRobust(tree, i, RobustFor(ahead, i, gamma, {}), RobustFor(alone, i, gamma, {}));
        CheckSameLevelK(tree, i, LevelKFor(ahead, i, gamma, {}), LevelKFor(alone, i, gamma, {}));
      }
  }
  // solving ahead again finds everything held
  PrepareRuns(ahead, {HomogeneousAssignment(lt, "l1")}, combos, 2);
  CHECK(&LevelKFor(ahead, 1, lt.game.type_grid[2], {}) == held);
  // the progress of a plan of several jobs (every model: level-k, robust, QLk, equilibria),
  // one beside the others: 0 first, then a rise per job to 1
  std::vector<std::vector<VehicleModel>> every;
  for (const std::string& m : ahead.registry().Names()) every.push_back(HomogeneousAssignment(lt, m));
  SolveSession reported(tree);
  std::vector<double> seen;
  PrepareRuns(reported, every, combos, 2, {}, [&](double f) { seen.push_back(f); });
  REQUIRE(seen.size() >= 4);
  CHECK(seen.front() == 0.0);
  CHECK(seen.back() == 1.0);
  CHECK(std::is_sorted(seen.begin(), seen.end()));
  CHECK(std::adjacent_find(seen.begin(), seen.end()) == seen.end());
}

TEST_CASE("solutions do not depend on what the session solved before (shared per-type caches)") {
  // the equilibria share last-level best responses by (vehicle, type) and QLk its level-0
  // distributions: a profile solved after others must equal the same profile in a fresh session
  auto rng = Rng(7);
  for (const Shape& shape : kShapes) {
    for (int trial = 0; trial < 20; ++trial) {
      const GameTree tree(RandomGame(rng, shape.vehicles, shape.levels, shape.per_node));
      std::vector<std::vector<double>> profiles;
      for (int k = 0; k < 4; ++k) profiles.push_back(RandomTypes(rng, tree));
      SolveSession shared(tree);
      for (size_t k = 0; k + 1 < profiles.size(); ++k) {
        SpneFor(shared, profiles[k]);
        for (int i = 0; i < tree.vehicle_count(); ++i)
          shared.Solve("qlk", ModelQuery{i, profiles[k], {}}, 0, 0);
      }
      SolveSession fresh(tree);
      const std::vector<double>& types = profiles.back();
      CheckSameEquilibria(tree, SpneFor(shared, types), SpneFor(fresh, types));
      for (int level = 0; level < tree.levels(); ++level) {
        for (int64_t node = 0; node < tree.node_count(level); ++node) {
          for (int i = 0; i < tree.vehicle_count(); ++i) {
            const Solution qa = shared.Solve("qlk", ModelQuery{i, types, {}}, level, node);
            const Solution qb = fresh.Solve("qlk", ModelQuery{i, types, {}}, level, node);
            CHECK(qa.probabilities == qb.probabilities);
          }
        }
      }
    }
  }
}

namespace {

// two plays equal in every field: the nodes in order, every solution and belief
void CheckSamePlay(const PlayResult& a, const PlayResult& b) {
  CHECK(a.truncated == b.truncated);
  REQUIRE(a.nodes.size() == b.nodes.size());
  for (size_t k = 0; k < a.nodes.size(); ++k) {
    const ReachedNode& x = a.nodes[k];
    const ReachedNode& y = b.nodes[k];
    CHECK(x.level == y.level);
    CHECK(x.node == y.node);
    REQUIRE(x.solutions.size() == y.solutions.size());
    for (size_t i = 0; i < x.solutions.size(); ++i) {
      CHECK(x.solutions[i].trajectories == y.solutions[i].trajectories);
      CHECK(x.solutions[i].probabilities == y.solutions[i].probabilities);
      CHECK(x.solutions[i].mixed == y.solutions[i].mixed);
    }
    REQUIRE(x.beliefs.size() == y.beliefs.size());
    for (size_t i = 0; i < x.beliefs.size(); ++i) {
      REQUIRE(x.beliefs[i].about.size() == y.beliefs[i].about.size());
      for (size_t j = 0; j < x.beliefs[i].about.size(); ++j) {
        CHECK(x.beliefs[i].about[j].vehicle == y.beliefs[i].about[j].vehicle);
        CHECK(x.beliefs[i].about[j].models == y.beliefs[i].about[j].models);
        CHECK(x.beliefs[i].about[j].masks == y.beliefs[i].about[j].masks);
        CHECK(x.beliefs[i].about[j].reset == y.beliefs[i].about[j].reset);
      }
    }
  }
}

// every built-in model at every type combination of a tree's grid
std::vector<PlayRequest> EveryModelEveryType(const GameTree& tree) {
  std::vector<PlayRequest> runs;
  for (const std::string& model : BuiltinModels().Names())
    for (const auto& types :
         AllTypeCombinations(tree.scenario().game.type_grid, tree.vehicle_count()))
      runs.push_back({HomogeneousAssignment(tree.scenario(), model), types});
  return runs;
}

}  // namespace

TEST_CASE("runs solved on two threads equal the runs one after another, handed over in order") {
  // SolvePlays reads the session frozen on two threads: after PrepareRuns every run finds
  // what it reads; without it (or for what PrepareRuns does not solve, the automata's step
  // safety at other references) runs miss, are solved again writable, and must still equal a
  // fresh session's runs one by one, in request order
  auto check = [](const GameTree& tree, const std::vector<PlayRequest>& runs, bool prepare,
                  size_t max_nodes) {
    SolveSession parallel(tree), serial(tree);
    if (prepare) {
      std::vector<std::vector<VehicleModel>> assignments;
      std::vector<std::vector<double>> combos;
      for (const PlayRequest& r : runs) {
        assignments.push_back(r.assignment);
        combos.push_back(r.types);
      }
      PrepareRuns(parallel, assignments, combos, 2);
    }
    size_t next = 0;
    const size_t solved_again =
        SolvePlays(parallel, runs, max_nodes, 2, [&](size_t k, PlayResult&& result) {
          REQUIRE(k == next++);
          CAPTURE(runs[k].assignment[0].model);
          CheckSamePlay(result, SolvePlay(serial, runs[k].assignment, runs[k].types, max_nodes));
        });
    CHECK(next == runs.size());
    CHECK_FALSE(parallel.frozen());
    return solved_again;
  };
  auto rng = Rng(41);
  for (const Shape& shape : kShapes) {
    const GameTree tree(RandomGame(rng, shape.vehicles, shape.levels, shape.per_node));
    // prepared, nothing is missing; unprepared, the first run of each model misses
    CHECK(check(tree, EveryModelEveryType(tree), true, 100000) == 0);
    CHECK(check(tree, EveryModelEveryType(tree), false, 7) > 0);
  }
  const Scenario lt = LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/lt.json");
  const GameTree tree(lt, 1);
  std::vector<PlayRequest> runs = EveryModelEveryType(tree);
  CHECK(check(tree, runs, true, 64) == 0);
  // what PrepareRuns leaves to the runs: the automata's step safety (at the constant-velocity
  // reference, which no prepared model fills here)
  std::vector<PlayRequest> cv;
  for (const char* model : {"ac", "nac"})
    for (size_t c = 0; c < 25; c += 6) {
      PlayRequest r{HomogeneousAssignment(lt, model), runs[c].types};
      AutomatonOptions constant_velocity;
      constant_velocity.step_safety = StepSafetyReference::kConstantVelocity;
      for (VehicleModel& v : r.assignment) v.options = constant_velocity;
      cv.push_back(r);
    }
  CHECK(check(tree, cv, true, 64) > 0);

  // stopped part way: the runs handed over are the first ones, in order, and none after
  SolveSession session(tree);
  std::atomic<int> asks{0};
  std::vector<size_t> handed;
  SolvePlays(session, runs, 64, 2, [&](size_t k, PlayResult&&) { handed.push_back(k); },
             [&] { return ++asks > 30; });
  REQUIRE_FALSE(handed.empty());
  CHECK(handed.size() < runs.size());
  for (size_t k = 0; k < handed.size(); ++k) CHECK(handed[k] == k);
  CHECK_FALSE(session.frozen());

  // an unknown model: the runs before it are handed over, then its error
  std::vector<PlayRequest> bad(runs.begin(), runs.begin() + 11);
  bad[9].assignment[1].model = "no-such-model";
  handed.clear();
  CHECK_THROWS_AS(SolvePlays(session, bad, 64, 2,
                             [&](size_t k, PlayResult&&) { handed.push_back(k); }),
                  std::invalid_argument);
  CHECK(handed.size() == 9);
  CHECK_FALSE(session.frozen());

  // a hand-over that throws (a write failing, say): the runs stop, the error comes out
  handed.clear();
  CHECK_THROWS_WITH(SolvePlays(session, runs, 64, 2,
                               [&](size_t k, PlayResult&&) {
                                 handed.push_back(k);
                                 if (k == 5) throw std::runtime_error("disk full");
                               }),
                    "disk full");
  CHECK(handed.size() == 6);
  CHECK_FALSE(session.frozen());
}

TEST_CASE(
    "QLk solved ahead beside the other models, whole or stopped part way, leaves runs "
    "equal to a fresh session's") {
  // PrepareRuns runs QLk's work on a thread of its own beside the equilibria, level-k and
  // robust (QlkAhead); a stop that trips part way, asked from both threads, must leave the
  // session consistent: the runs then find what was kept and solve the rest themselves
  const Scenario lt = LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/lt.json");
  const GameTree tree(lt, 1);
  const auto combos = AllTypeCombinations(lt.game.type_grid, tree.vehicle_count());
  std::vector<std::vector<VehicleModel>> assignments;
  for (const char* model : {"qlk", "sspe", "l1", "robust"})
    assignments.push_back(HomogeneousAssignment(lt, model));
  SolveSession serial(tree);
  for (const int limit : {-1, 3, 40, 400}) {
    CAPTURE(limit);
    SolveSession ahead(tree);
    std::atomic<int> asks{0};
    PrepareRuns(ahead, assignments, combos, 2, [&] { return limit >= 0 && ++asks > limit; });
    if (limit < 0) {
      // whole: the qlk runs read only what was solved ahead
      ahead.Freeze(true);
      for (size_t c = 0; c < combos.size(); c += 4)
        CheckSamePlay(SolvePlay(ahead, assignments[0], combos[c], 64),
                      SolvePlay(serial, assignments[0], combos[c], 64));
      ahead.Freeze(false);
    }
    for (const auto& assignment : assignments)
      for (size_t c = 0; c < combos.size(); c += 6)
        CheckSamePlay(SolvePlay(ahead, assignment, combos[c], 64),
                      SolvePlay(serial, assignment, combos[c], 64));
  }
}

TEST_CASE("a frozen session refuses every write and keeps what it holds") {
  const Scenario lt = LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/lt.json");
  const GameTree tree(lt, 1);
  SolveSession session(tree);
  const std::vector<double> types = {0.0, 0.5};
  const ModelQuery q{0, types, {}};
  // nothing solved yet: every model that keeps something refuses, naming what it lacks
  session.Freeze(true);
  for (const char* model : {"spne", "sspe", "mspe", "qlk", "l1", "robust", "ac", "nac"})
    CHECK_THROWS_AS(session.Solve(model, q, 0, 0), SessionFrozen);
  CHECK_THROWS_WITH_AS(session.StepSafety(StepSafetyReference::kBestCase, 0, 0, 0),
                       doctest::Contains("step safety"), SessionFrozen);
  // maxmax and maxmin keep nothing
  CHECK_NOTHROW(session.Solve("maxmax", q, 0, 0));
  // solved writable, then read frozen: the same solutions
  session.Freeze(false);
  std::vector<Solution> writable;
  for (const char* model : {"spne", "qlk", "l1", "robust", "ac"})
    writable.push_back(session.Solve(model, q, 1, 3));
  session.Freeze(true);
  size_t m = 0;
  for (const char* model : {"spne", "qlk", "l1", "robust", "ac"}) {
    CAPTURE(model);
    CHECK(session.Solve(model, q, 1, 3).trajectories == writable[m++].trajectories);
  }
  // another profile's equilibrium is a new solve: refused
  CHECK_THROWS_AS(session.Solve("spne", ModelQuery{0, {1.0, 1.0}, {}}, 0, 0), SessionFrozen);
  session.Freeze(false);
}
