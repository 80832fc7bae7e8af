// Robust beliefs: the predictions kept above the last level are each consistent cell's own.
#include <doctest/doctest.h>

#include <stdexcept>

#include "core/model/robust_beliefs.h"
#include "core/model/solve_session.h"
#include "tests/core/model/synthetic_games.h"

namespace gdch {

TEST_CASE("robust beliefs keep every consistent cell's prediction above the last level, none below") {
  auto rng = test::Rng(77);
  for (int trial = 0; trial < 12; ++trial) {
    const int vehicles = 2 + trial % 2;
    const GameTree tree(test::RandomGame(rng, vehicles, 3, 3));
    SolveSession session(tree);
    RobustOptions options;
    options.switching_cells = trial % 3 == 0;
    options.belief_rule = trial % 2 ? BeliefRule::kManeuver : BeliefRule::kTrajectory;
    const double gamma = session.type_grid()[size_t(trial) % session.type_grid().size()];
    RobustBeliefs& beliefs = RobustBeliefsFor(session, gamma, options);
    const int models = static_cast<int>(beliefs.cell_models().size());
    const int types = static_cast<int>(session.type_grid().size());
    const int last = tree.levels() - 1;
    for (int j = 0; j < vehicles; ++j) {
      beliefs.Prepare(j);
      CHECK_THROWS_AS(beliefs.Kept(0, 0, j, 0, 0), std::logic_error);  // before Fill
      beliefs.Fill(j);
      int64_t wrong = 0, checked = 0;
      std::vector<int> predicted;
      for (int level = 0; level < last; ++level)
        for (int64_t node = 0; node < tree.node_count(level); ++node) {
          const NodeView view = MakeNodeView(tree, level, node);
          if (view.actions == 0) continue;
          const CellMasks& masks = beliefs.Beliefs(level, node, j);
          for (int m = 0; m < models; ++m)
            for (int g = 0; g < types; ++g) {
              if (!(masks.masks[size_t(m)] >> g & 1)) continue;
              beliefs.PredictInto(view, j, m, g, &predicted);
              wrong += !(beliefs.Kept(level, node, j, m, g) == predicted);
              ++checked;
            }
        }
      CHECK(wrong == 0);
      CHECK(checked > 0);
      CHECK_THROWS_AS(beliefs.Kept(last, 0, j, 0, 0), std::logic_error);
    }
  }
}

}  // namespace gdch
