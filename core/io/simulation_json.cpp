#include "core/io/simulation_json.h"

#include <nlohmann/json.hpp>

namespace gdch {

std::string SimulationToJson(const GameTree& tree, const std::vector<VehicleModel>& assignment,
                             const std::vector<double>& types, const SimulationResult& r, uint64_t seed) {
  const Scenario& s = tree.scenario();
  nlohmann::ordered_json j;
  j["schema"] = "gdch-simulate/1";
  j["scenario"] = s.name;
  j["mode"] = r.mode == ChoiceMode::kEnumerate ? "enumerated" : "sampled";
  j["fell_back_to_sampling"] = r.fell_back;
  j["seed"] = seed;
  nlohmann::ordered_json models = nlohmann::ordered_json::array();
  for (const VehicleModel& m : assignment) models.push_back(m.model);
  j["models"] = models;
  j["types"] = types;
  j["success_probability"] = r.success_probability;
  j["crash_probability"] = r.crash_probability;
  j["expected_min_gap_m"] = r.expected_min_gap_m;
  j["min_gap_m"] = r.min_gap_m;
  j["most_probable"] = r.most_probable;
  nlohmann::ordered_json outcomes = nlohmann::ordered_json::array();
  for (const RolloutOutcome& o : r.outcomes) {
    nlohmann::ordered_json jo;
    jo["weight"] = o.weight;
    jo["nodes"] = o.nodes;
    jo["actions"] = o.actions;
    jo["maneuvers"] = ManeuverText(s, o);
    jo["crash"] = o.crash;
    if (o.crash) {
      jo["crash_time_s"] = o.crash_time_s;
      jo["crash_vehicles"] = {s.vehicles[o.crash_a].id, s.vehicles[o.crash_b].id};
    }
    jo["min_gap_m"] = o.min_gap_m;
    jo["success"] = o.success;
    outcomes.push_back(jo);
  }
  j["outcomes"] = outcomes;
  return j.dump(1) + "\n";
}

}  // namespace gdch
