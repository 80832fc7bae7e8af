// Every model on the shipped scenarios.
#include <doctest/doctest.h>

#include <cstring>
#include <map>
#include <set>

#include "core/model/robust_beliefs.h"
#include "core/model/solve_play.h"
#include "core/tree/game_tree.h"
#include "tests/core/test_util.h"

using namespace gdch;

namespace {

// every model, every given type combination: non-empty solutions at every reached node, and
// beliefs that shrink or stay along the reached histories except at a recorded reset
void CheckScenarioModels(const std::string& name, const std::vector<std::vector<double>>& combos) {
  const Scenario s = test::Shipped(name);
  const GameTree tree(s);
  SolveSession session(tree);
  for (const std::string& model : BuiltinModels().Names()) {
    const std::vector<VehicleModel> assignment = HomogeneousAssignment(s, model);
    for (const std::vector<double>& types : combos) {
      CAPTURE(name);
      CAPTURE(model);
      const PlayResult play = SolvePlay(session, assignment, types, 400);
      REQUIRE(!play.nodes.empty());
      std::map<std::pair<int, int64_t>, const ReachedNode*> by_node;
      for (const ReachedNode& r : play.nodes) {
        by_node[{r.level, r.node}] = &r;
        const NodeView view = MakeNodeView(tree, r.level, r.node);
        if (view.actions == 0) continue;
        for (size_t i = 0; i < r.solutions.size(); ++i) CHECK(!PlayedTrajectories(r.solutions[i]).empty());
      }
      for (const ReachedNode& r : play.nodes) {
        if (r.level == 0) continue;
        int64_t parent = 0, action = 0;
        ParentOf(tree, r.level, r.node, &parent, &action);
        auto up = by_node.find({r.level - 1, parent});
        REQUIRE(up != by_node.end());  // breadth first: the parent was reached
        for (size_t i = 0; i < r.beliefs.size(); ++i) {
          for (size_t k = 0; k < r.beliefs[i].about.size(); ++k) {
            const VehicleBelief& child = r.beliefs[i].about[k];
            const VehicleBelief& before = up->second->beliefs[i].about[k];
            if (child.reset) continue;
            for (size_t m = 0; m < child.masks.size(); ++m) CHECK((child.masks[m] & ~before.masks[m]) == 0);
          }
        }
      }
    }
  }
}

}  // namespace

TEST_CASE("every model solves every type combination of the two-vehicle scenarios") {
  for (const char* name : {"lt", "rt", "mbi", "pp"}) {
    const Scenario s = test::Shipped(name);
    CheckScenarioModels(name, AllTypeCombinations(s.game.type_grid, 2));
  }
}

TEST_CASE("every model solves every type combination of the intersection-clearance scenario") {
  const Scenario s = test::Shipped("ic");
  CheckScenarioModels("ic", AllTypeCombinations(s.game.type_grid, 3));
}

TEST_CASE("solutions on a real scenario do not depend on the order of vehicles in the file") {
  const Scenario s = test::Shipped("lt");
  Scenario swapped = s;
  std::swap(swapped.vehicles[0], swapped.vehicles[1]);
  const GameTree a(s), b(swapped);
  SolveSession sa(a), sb(b);
  for (const std::string& model : BuiltinModels().Names()) {
    for (const std::vector<double>& types : std::vector<std::vector<double>>{{0.5, -0.5}, {-1.0, 1.0}, {0.0, 0.0}}) {
      const std::vector<double> reversed = {types[1], types[0]};
      for (int i = 0; i < 2; ++i) {
        CAPTURE(model);
        const Solution x = sa.Solve(model, ModelQuery{i, types, {}}, 0, 0);
        const Solution y = sb.Solve(model, ModelQuery{1 - i, reversed, {}}, 0, 0);
        CHECK(x.trajectories == y.trajectories);
      }
    }
  }
}

TEST_CASE("a play cut at max_nodes is the first max_nodes nodes of the whole play, and says so") {
  // breadth first: the nodes explored under a cap are a prefix of the uncapped exploration;
  // `truncated` exactly when the uncapped one reaches more
  const Scenario s = test::Shipped("lt");
  const GameTree tree(s);
  SolveSession session(tree);
  const auto combos = AllTypeCombinations(s.game.type_grid, tree.vehicle_count());
  int cut = 0;
  for (const char* model : {"sspe", "maxmax", "l1", "qlk"}) {
    const std::vector<VehicleModel> assignment = HomogeneousAssignment(s, model);
    for (size_t c = 0; c < combos.size(); c += 4) {
      const PlayResult whole = SolvePlay(session, assignment, combos[c]);
      REQUIRE_FALSE(whole.truncated);
      for (size_t cap : {size_t{1}, size_t{2}, size_t{7}, size_t{30}, whole.nodes.size(),
                         whole.nodes.size() + 1}) {
        CAPTURE(model);
        CAPTURE(cap);
        const PlayResult part = SolvePlay(session, assignment, combos[c], cap);
        CHECK(part.truncated == (whole.nodes.size() > cap));
        cut += part.truncated;
        REQUIRE(part.nodes.size() == std::min(cap, whole.nodes.size()));
        for (size_t k = 0; k < part.nodes.size(); ++k) {
          CHECK(part.nodes[k].level == whole.nodes[k].level);
          CHECK(part.nodes[k].node == whole.nodes[k].node);
        }
      }
    }
  }
  CHECK(cut > 20);
}

TEST_CASE("sharing the work of like nodes changes no model's solution or beliefs at any node") {
  // the models copy their results between last-level nodes whose edges have the same numbers
  // (GameTree::LikeNode), the history-dependent ones where their beliefs agree too: against a
  // tree without like nodes, every model at every node of every level, every combination,
  // solved ahead as `gdch solve` does, and the equilibria also one profile at a time
  auto same_solution = [](const Solution& a, const Solution& b) {
    return a.trajectories == b.trajectories && a.mixed == b.mixed &&
           a.probabilities.size() == b.probabilities.size() &&
           (a.probabilities.empty() || std::memcmp(a.probabilities.data(), b.probabilities.data(),
                                                   a.probabilities.size() * sizeof(double)) == 0);
  };
  auto same_beliefs = [](const BeliefReport& a, const BeliefReport& b) {
    if (a.about.size() != b.about.size()) return false;
    for (size_t k = 0; k < a.about.size(); ++k)
      if (a.about[k].vehicle != b.about[k].vehicle || a.about[k].masks != b.about[k].masks ||
          a.about[k].reset != b.about[k].reset)
        return false;
    return true;
  };
  for (const char* name : {"lt", "pp"}) {
    CAPTURE(name);
    const Scenario s = test::Shipped(name);
    const GameTree tree(s);
    const GameTree plain(s, 0, GameTree::LikeNodes::kNone);
    const auto combos = AllTypeCombinations(s.game.type_grid, tree.vehicle_count());
    std::vector<std::vector<VehicleModel>> assignments;
    for (const std::string& model : BuiltinModels().Names())
      assignments.push_back(HomogeneousAssignment(s, model));
    SolveSession shared(tree), alone(plain), lazy(tree);
    PrepareRuns(shared, assignments, combos);
    PrepareRuns(alone, assignments, combos);
    int64_t compared_at_copies = 0, wrong = 0;
    for (const std::vector<VehicleModel>& assignment : assignments) {
      CAPTURE(assignment[0].model);
      const BehaviourModel* model = shared.registry().Find(assignment[0].model);
      const bool equilibrium = assignment[0].model == "spne" || assignment[0].model == "sspe";
      for (size_t c = 0; c < combos.size(); ++c)
        for (int i = 0; i < tree.vehicle_count(); ++i) {
          const ModelQuery q{i, combos[c], assignment[i].options};
          for (int k = 0; k < tree.levels(); ++k)
            for (int64_t node = 0; node < tree.node_count(k); ++node) {
              if (tree.action_count(k, node) == 0) continue;
              const Solution a = model->Solve(shared, q, k, node);
              const Solution b = model->Solve(alone, q, k, node);
              const bool same =
                  same_solution(a, b) && same_beliefs(model->Beliefs(shared, q, k, node),
                                                      model->Beliefs(alone, q, k, node));
              // (every fifth combination solved lazily, one profile at a time)
              const bool same_lazy = !equilibrium || c % 5 != 0 ||
                                     same_solution(model->Solve(lazy, q, k, node), b);
              wrong += !same || !same_lazy;
              compared_at_copies += tree.LikeNode(k, node) != node;
            }
        }
    }
    CHECK(wrong == 0);
    CHECK(compared_at_copies > 10000);
  }
}

TEST_CASE("robust cells predict alike at like nodes from the same input, except level-1 cells") {
  // robust's solvers share a prediction between like last-level nodes when the cell predicts
  // from the node's edges alone (RobustBeliefs::PredictsFromNodeAlone) and its input is the
  // same: check that claim at every pair of like nodes, and that level-1 cells need the node
  // (their solver's beliefs, so its solution, depend on the history)
  int64_t checked = 0, wrong = 0, level1_differ = 0;
  for (const char* name : {"lt", "pp", "rt"}) {
    CAPTURE(name);
    const Scenario s = test::Shipped(name);
    const GameTree tree(s);
    SolveSession session(tree);
    const auto combos = AllTypeCombinations(s.game.type_grid, tree.vehicle_count());
    const std::vector<VehicleModel> robust = HomogeneousAssignment(s, "robust");
    PrepareRuns(session, {robust}, combos);
    const int last = tree.levels() - 1;
    const int models = 5;  // the paper's type expansion
    const int types = static_cast<int>(s.game.type_grid.size());
    std::vector<int> at_node, at_like;
    for (double gamma : s.game.type_grid) {
      const RobustBeliefs& beliefs = RobustBeliefsFor(session, gamma, robust[0].options.As<RobustOptions>());
      for (int64_t node = 0; node < tree.node_count(last); ++node) {
        const int64_t like = tree.LikeNode(last, node);
        if (like == node || tree.action_count(last, node) == 0) continue;
        const NodeView a = MakeNodeView(tree, last, node), b = MakeNodeView(tree, last, like);
        for (int j = 0; j < tree.vehicle_count(); ++j)
          for (int m = 0; m < models; ++m)
            for (int g = 0; g < types; ++g) {
              if (beliefs.LeafPredictionInput(a, j, m, g) != beliefs.LeafPredictionInput(b, j, m, g))
                continue;
              beliefs.PredictInto(a, j, m, g, &at_node);
              beliefs.PredictInto(b, j, m, g, &at_like);
              if (RobustBeliefs::PredictsFromNodeAlone(m)) {
                ++checked;
                wrong += at_node != at_like;
              } else {
                level1_differ += at_node != at_like;
              }
            }
      }
    }
  }
  CHECK(checked > 100000);
  CHECK(wrong == 0);
  CHECK(level1_differ > 0);
}
