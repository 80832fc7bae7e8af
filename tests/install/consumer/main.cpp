// Embeds the engine: loads a scenario, builds its game tree and solves a model at the root.
// Prints "VERSION JOINT_ACTIONS MODEL: TRAJECTORY NAMES..." for the install test to compare
// with the CLI's.
#include <cstdio>

#include "core/base/input_error.h"
#include "core/base/version.h"
#include "core/io/scenario_json.h"
#include "core/model/solve_session.h"
#include "core/traj/trajectory_name.h"
#include "core/tree/game_tree.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer SCENARIO.json MODEL\n");
    return 2;
  }
  try {
    const gdch::Scenario scenario = gdch::LoadScenarioFile(argv[1]);
    const gdch::GameTree tree(scenario);
    long long actions = 0;
    for (int k = 0; k < tree.levels(); ++k) actions += tree.edge_count(k);
    gdch::SolveSession session(tree);
    std::printf("%s %lld %s:", GDCH_VERSION_STRING, actions, argv[2]);
    for (int i = 0; i < tree.vehicle_count(); ++i) {
      gdch::ModelQuery query;
      query.vehicle = i;
      for (const gdch::VehicleDef& v : scenario.vehicles) query.types.push_back(v.gamma);
      const gdch::Solution s = session.Solve(argv[2], query, 0, 0);
      for (int t : s.trajectories)
        std::printf(" %s", gdch::TrajectoryName(tree.lattice(i).trajectories()[static_cast<size_t>(t)], t).c_str());
    }
    std::printf("\n");
  } catch (const gdch::InputError& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  }
  return 0;
}
