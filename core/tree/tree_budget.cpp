#include "core/tree/tree_budget.h"

#include <cmath>
#include <cstdio>

#include "core/traj/trajectory.h"

namespace gdch {

std::string TreeSizeEstimate::RefusalMessage(double budget_mib) const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "the game tree would need %.0f MiB (%.3g joint actions over %d levels, %.3g at the last level), "
                "more than the memory budget of %.0f MiB; reduce game.trajectories (wait/proceed per vehicle), "
                "the number of levels (dt_h_s / dt_p_s) or the number of vehicles, or raise game.memory_budget_mib",
                mib(), total_edges, levels, edges_per_level.empty() ? 0.0 : edges_per_level.back(), budget_mib);
  return buf;
}

int RowWidth(int vehicles) { return vehicles == 2 ? 1 : vehicles; }

double TreeBytes(int vehicles, const std::vector<double>& rows_per_level,
                 const std::vector<std::vector<double>>& trajectories_per_level, const GameSettings& game) {
  const int levels = static_cast<int>(rows_per_level.size());
  double bytes = 0.0;
  for (int k = 0; k < levels; ++k) {
    // the row's floats of safety (RowWidth), and the continuation's at the last level
    bytes += rows_per_level[k] * RowWidth(vehicles) * sizeof(float) * (k + 1 == levels ? 2 : 1);
    // pair tables: gap and value per pair of trajectories (and continuation at the last level);
    // the tree stores them over the distinct sequences, which are known only once the
    // trajectories are packed, so this bounds them from above
    for (int i = 0; i < vehicles; ++i)
      for (int j = i + 1; j < vehicles; ++j)
        bytes += trajectories_per_level[i][k] * trajectories_per_level[j][k] * 2 * sizeof(float) * (k + 1 == levels ? 2 : 1);
  }
  // trajectories with their step's samples and profile (a few jerk segments), and at the last
  // level each one's continuation (copies share theirs: this bounds them from above)
  const double step_samples = std::lround(game.dt_p_s / game.sample_dt_s);
  const double continuation_samples = std::lround(game.dt_h_s / game.sample_dt_s);
  const double trajectory_bytes = sizeof(Trajectory) + step_samples * sizeof(TrajectorySample) + 8 * 64;
  const double continuation_bytes =
      sizeof(std::vector<TrajectorySample>) + continuation_samples * sizeof(TrajectorySample) + sizeof(int);
  for (int i = 0; i < vehicles; ++i)
    for (int k = 0; k < levels; ++k)
      bytes += trajectories_per_level[i][k] * (trajectory_bytes + (k + 1 == levels ? continuation_bytes : 0.0));
  return bytes;
}

double NodeIndexBytes(int vehicles, const std::vector<double>& nodes_per_level) {
  double nodes = 0.0;
  for (double count : nodes_per_level) nodes += count;
  return nodes * (3 * sizeof(int64_t) + vehicles * sizeof(int) + 2 * sizeof(uint32_t));
}

TreeSizeEstimate UpperBoundTreeSize(const Scenario& s) {
  TreeSizeEstimate e;
  const int n = static_cast<int>(s.vehicles.size());
  e.levels = static_cast<int>(std::lround(s.game.dt_h_s / s.game.dt_p_s));
  const double per_node = s.game.trajectories.wait + s.game.trajectories.proceed;
  std::vector<std::vector<double>> traj(n, std::vector<double>(e.levels));
  for (int k = 0; k < e.levels; ++k) {
    const double nodes_i = std::pow(per_node, k);
    double nodes = 1.0, edges = 1.0;
    for (int i = 0; i < n; ++i) {
      traj[i][k] = nodes_i * per_node;
      nodes *= nodes_i;
      edges *= traj[i][k];
    }
    e.nodes_per_level.push_back(nodes);
    e.edges_per_level.push_back(edges);
    e.total_edges += edges;
  }
  e.bytes = NodeIndexBytes(n, e.nodes_per_level) + TreeBytes(n, e.edges_per_level, traj, s.game);
  return e;
}

}  // namespace gdch
