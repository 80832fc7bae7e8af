#include "core/io/solve_json.h"

#include <nlohmann/json.hpp>

namespace gdch {

using Json = nlohmann::ordered_json;

std::vector<double> MaskTypes(uint64_t mask, const std::vector<double>& grid) {
  std::vector<double> out;
  for (size_t g = 0; g < grid.size(); ++g)
    if (mask >> g & 1) out.push_back(grid[g]);
  return out;
}

SolveJsonWriter::SolveJsonWriter(std::ostream& out, const GameTree& tree) : out_(out), tree_(tree) {
  const Scenario& s = tree.scenario();
  Json head;
  head["schema"] = "gdch-solve/1";
  head["scenario"] = s.name;
  head["type_grid"] = s.game.type_grid;
  head["levels"] = tree.levels();
  head["dt_p_s"] = s.game.dt_p_s;
  Json vehicles = Json::array();
  for (const VehicleDef& v : s.vehicles) vehicles.push_back({{"id", v.id}, {"name", v.name}});
  head["vehicles"] = vehicles;
  std::string text = head.dump(1);
  text.pop_back();  // reopen the object to append the runs
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  out_ << text << ",\n \"runs\": [\n";
}

void SolveJsonWriter::WriteRun(const SolveRun& run) {
  const Scenario& s = tree_.scenario();
  Json r;
  r["label"] = run.label;
  Json models = Json::array();
  for (const VehicleModel& m : run.assignment) models.push_back(m.model);
  r["models"] = models;
  r["types"] = run.types;
  r["truncated"] = run.play.truncated;
  Json nodes = Json::array();
  for (const ReachedNode& node : run.play.nodes) {
    Json jn;
    jn["level"] = node.level;
    jn["node"] = node.node;
    jn["t_s"] = node.level * s.game.dt_p_s;
    Json vehicles = Json::array();
    for (size_t i = 0; i < node.solutions.size(); ++i) {
      const Solution& sol = node.solutions[i];
      const VehicleLattice& lat = tree_.lattice(static_cast<int>(i));
      Json jv;
      jv["id"] = s.vehicles[i].id;
      jv["model"] = run.assignment[i].model;
      Json members = Json::array();
      for (size_t k = 0; k < sol.trajectories.size(); ++k) {
        const Trajectory& t = lat.trajectories()[sol.trajectories[k]];
        members.push_back({{"trajectory", sol.trajectories[k]},
                           {"maneuver", ManeuverName(t.maneuver)},
                           {"target_speed_mps", t.target_speed_mps},
                           {"probability", sol.probabilities[k]}});
      }
      jv["mixed"] = sol.mixed;
      jv["solution"] = members;
      jv["wait_probability"] = sol.ManeuverProbability(lat, Maneuver::kWait);
      Json beliefs = Json::array();
      for (const VehicleBelief& b : node.beliefs[i].about) {
        Json cells = Json::object();
        for (size_t m = 0; m < b.models.size(); ++m) cells[b.models[m]] = MaskTypes(b.masks[m], s.game.type_grid);
        beliefs.push_back({{"about", s.vehicles[b.vehicle].id}, {"reset", b.reset}, {"consistent_types", cells}});
      }
      if (!beliefs.empty()) jv["beliefs"] = beliefs;
      vehicles.push_back(jv);
    }
    jn["vehicles"] = vehicles;
    nodes.push_back(jn);
  }
  r["nodes"] = nodes;
  out_ << (first_ ? "  " : ",\n  ") << r.dump();
  first_ = false;
}

void SolveJsonWriter::Finish() { out_ << "\n ]\n}\n"; }

}  // namespace gdch
