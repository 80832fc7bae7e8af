#include "core/io/tree_summary_json.h"

#include <nlohmann/json.hpp>

namespace gdch {

std::string TreeSummaryToJson(const TreeSummary& s) {
  nlohmann::ordered_json j;
  j["levels"] = s.levels;
  j["dt_p_s"] = s.dt_p_s;
  j["joint_nodes_per_level"] = s.nodes_per_level;
  j["joint_actions_per_level"] = s.edges_per_level;
  j["total_joint_actions"] = s.total_edges;
  nlohmann::ordered_json vehicles = nlohmann::ordered_json::array();
  for (const VehicleTreeSummary& v : s.vehicles) {
    nlohmann::ordered_json levels = nlohmann::ordered_json::array();
    for (const LevelTrajectoryCounts& c : v.levels)
      levels.push_back({{"wait", c.wait},
                        {"proceed", c.proceed},
                        {"aggressive", c.aggressive},
                        {"lattice_nodes", c.nodes},
                        {"nodes_without_wait", c.nodes_without_wait},
                        {"nodes_without_proceed", c.nodes_without_proceed}});
    vehicles.push_back({{"id", v.id},
                        {"name", v.name},
                        {"levels", levels},
                        {"candidates", v.candidates},
                        {"dropped_infeasible", v.dropped_infeasible},
                        {"dropped_merged", v.dropped_merged},
                        {"capped_for_curve", v.capped_for_curve}});
  }
  j["vehicles"] = vehicles;
  j["build_seconds"] = s.build_seconds;
  j["memory_mib"] = s.memory_mib;
  j["estimated_mib"] = s.estimated_mib;
  j["budget_mib"] = s.budget_mib;
  return j.dump(2) + "\n";
}

}  // namespace gdch
