#include "core/tree/tree_summary.h"

#include <cstdio>

namespace gdch {

TreeSummary SummarizeTree(const GameTree& tree) {
  TreeSummary s;
  s.levels = tree.levels();
  s.dt_p_s = tree.scenario().game.dt_p_s;
  for (int k = 0; k < tree.levels(); ++k) {
    s.nodes_per_level.push_back(static_cast<double>(tree.node_count(k)));
    s.edges_per_level.push_back(static_cast<double>(tree.edge_count(k)));
    s.total_edges += static_cast<double>(tree.edge_count(k));
  }
  for (int i = 0; i < tree.vehicle_count(); ++i) {
    const VehicleLattice& lat = tree.lattice(i);
    VehicleTreeSummary v;
    v.id = tree.scenario().vehicles[i].id;
    v.name = tree.scenario().vehicles[i].name;
    v.candidates = lat.report().candidates;
    v.dropped_infeasible = lat.report().dropped_infeasible;
    v.dropped_merged = lat.report().dropped_merged;
    v.capped_for_curve = lat.report().capped_for_curve;
    for (int k = 0; k < tree.levels(); ++k) {
      LevelTrajectoryCounts c;
      c.nodes = lat.level_node_count(k);
      for (int n = lat.level_node_begin(k); n < lat.level_node_begin(k) + c.nodes; ++n) {
        const LatticeNode& node = lat.nodes()[n];
        int wait = 0, proceed = 0;
        for (int t = node.first_trajectory; t < node.first_trajectory + node.trajectory_count; ++t) {
          const Trajectory& tr = lat.trajectories()[t];
          (tr.maneuver == Maneuver::kWait ? wait : proceed)++;
          c.aggressive += tr.aggressive ? 1 : 0;
        }
        c.wait += wait;
        c.proceed += proceed;
        c.nodes_without_wait += wait == 0 ? 1 : 0;
        c.nodes_without_proceed += proceed == 0 ? 1 : 0;
      }
      v.levels.push_back(c);
    }
    s.vehicles.push_back(v);
  }
  s.build_seconds = tree.build_seconds();
  s.memory_mib = tree.memory_bytes() / (1024.0 * 1024.0);
  s.estimated_mib = tree.estimate().mib();
  s.budget_mib = tree.scenario().game.memory_budget_mib;
  return s;
}

std::string TreeSummaryText(const TreeSummary& s) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-6s %-6s %14s %16s\n", "level", "t [s]", "joint nodes", "joint actions");
  out += buf;
  for (int k = 0; k < s.levels; ++k) {
    std::snprintf(buf, sizeof buf, "%-6d %-6g %14.0f %16.0f\n", k, k * s.dt_p_s, s.nodes_per_level[k], s.edges_per_level[k]);
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "total joint actions: %.0f\n\n", s.total_edges);
  out += buf;
  std::snprintf(buf, sizeof buf, "%-8s %-22s %-6s %8s %8s %8s %10s\n", "vehicle", "name", "level", "wait", "proceed",
                "aggr.", "nodes");
  out += buf;
  for (const VehicleTreeSummary& v : s.vehicles) {
    for (int k = 0; k < s.levels; ++k) {
      const LevelTrajectoryCounts& c = v.levels[k];
      std::snprintf(buf, sizeof buf, "%-8d %-22.22s %-6d %8d %8d %8d %10d\n", v.id, v.name.c_str(), k, c.wait, c.proceed,
                    c.aggressive, c.nodes);
      out += buf;
    }
    std::snprintf(buf, sizeof buf, "         candidates %d, capped for a curve %d, dropped as infeasible %d, merged %d\n",
                  v.candidates, v.capped_for_curve, v.dropped_infeasible, v.dropped_merged);
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "\nbuild time: %.3f s, memory: %.2f MiB (estimated %.2f MiB, budget %.0f MiB)\n",
                s.build_seconds, s.memory_mib, s.estimated_mib, s.budget_mib);
  out += buf;
  return out;
}

}  // namespace gdch
