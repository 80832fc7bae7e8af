#include "core/io/trajectories_csv.h"

#include "core/data/text_table.h"

namespace gdch {

namespace {

// one outcome's rows: each vehicle's initial state, then its played steps' samples
void OutcomeRows(const GameTree& tree, const RolloutOutcome& o, size_t index, const std::string& scenario,
                 TextTable& table) {
  const Scenario& s = tree.scenario();
  const std::string outcome = std::to_string(index), weight = TextTable::Num(o.weight);
  for (int i = 0; i < tree.vehicle_count(); ++i) {
    const std::string vehicle = std::to_string(s.vehicles[static_cast<size_t>(i)].id);
    for (const TrackSample& x : OutcomeMotion(tree, o, i))
      table.Row({scenario, outcome, weight, vehicle, TextTable::Num(x.t_s), TextTable::Num(x.x_m),
                 TextTable::Num(x.y_m), TextTable::Num(x.heading_rad), TextTable::Num(x.speed_mps)});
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
