#include "core/io/trajectories_csv.h"

#include "core/data/text_table.h"

namespace gdch {

namespace {

// one outcome's rows: each vehicle's initial state, then its played steps' samples
void OutcomeRows(const GameTree& tree, const RolloutOutcome& o, size_t index, const std::string& scenario,
                 TextTable& table) {
  const Scenario& s = tree.scenario();
  const int n = tree.vehicle_count();
  const double dt_p = s.game.dt_p_s;
  std::vector<int> members(static_cast<size_t>(n));
  const std::string outcome = std::to_string(index), weight = TextTable::Num(o.weight);
  for (int i = 0; i < n; ++i) {
    const std::string vehicle = std::to_string(s.vehicles[static_cast<size_t>(i)].id);
    const VehicleLattice& lat = tree.lattice(i);
    const LatticeNode& root = lat.nodes()[static_cast<size_t>(lat.level_node_begin(0))];
    const PathPose start = tree.world().path(lat.path_index()).PoseAt(root.state.s_m);
    table.Row({scenario, outcome, weight, vehicle, "0", TextTable::Num(start.position.x()),
               TextTable::Num(start.position.y()), TextTable::Num(start.heading_rad), TextTable::Num(root.state.v_mps)});
    for (size_t k = 0; k < o.actions.size(); ++k) {
      tree.ActionMembers(static_cast<int>(k), o.nodes[k], o.actions[k], members.data());
      for (const TrajectorySample& x : lat.trajectories()[static_cast<size_t>(members[static_cast<size_t>(i)])].step)
        table.Row({scenario, outcome, weight, vehicle, TextTable::Num(static_cast<double>(k) * dt_p + x.t_s),
                   TextTable::Num(x.x_m), TextTable::Num(x.y_m), TextTable::Num(x.heading_rad), TextTable::Num(x.v_mps)});
    }
  }
}

}  // namespace

std::string TrajectoriesCsv(const GameTree& tree, const SimulationResult& result, OutcomeSelection selection,
                            const std::string& scenario) {
  TextTable table({"scenario", "outcome", "weight", "vehicle", "t_s", "x_m", "y_m", "heading_rad", "speed_mps"});
  const std::string label = TextTable::Quoted(scenario);
  if (selection == OutcomeSelection::kMostProbable) {
    if (!result.outcomes.empty())
      OutcomeRows(tree, result.outcomes[result.most_probable], result.most_probable, label, table);
  } else {
    for (size_t k = 0; k < result.outcomes.size(); ++k) OutcomeRows(tree, result.outcomes[k], k, label, table);
  }
  return table.str();
}

}  // namespace gdch
