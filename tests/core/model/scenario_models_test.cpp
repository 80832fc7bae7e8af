// Every model on the shipped scenarios.
#include <doctest/doctest.h>

#include <map>
#include <set>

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
  for (const std::string& model : ModelRegistry::Builtin().Names()) {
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
  for (const std::string& model : ModelRegistry::Builtin().Names()) {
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
