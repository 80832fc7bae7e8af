// Embeds gdch through its public API: loads a scenario, builds its game, solves a model and
// plays the game forward, then draws the start as an SVG figure.
// Usage: consumer SCENARIO.json MODEL FIGURE.svg
// Prints "VERSION JOINT_ACTIONS MODEL: ROOT TRAJECTORIES..." and "success P crash Q".
#include <cstdio>
#include <fstream>

#include "core/api/gdch.h"
#include "core/traj/trajectory_name.h"
#include "render/figure.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: consumer SCENARIO.json MODEL FIGURE.svg\n");
    return 2;
  }
  try {
    const gdch::Scenario scenario = gdch::LoadScenario(argv[1]);  // "FILE: /pointer: message"
    gdch::Game game(scenario, argv[1]);                               // the tree, built once
    long long actions = 0;
    for (int k = 0; k < game.tree().levels(); ++k) actions += game.tree().edge_count(k);
    // every vehicle plays MODEL at the file's types; the root's solutions, by name
    const gdch::PlayResult play = game.Solve(argv[2], {});
    std::printf("%s %lld %s:", GDCH_VERSION_STRING, actions, argv[2]);
    for (size_t i = 0; i < play.nodes[0].solutions.size(); ++i)
      for (int t : play.nodes[0].solutions[i].trajectories)
        std::printf(" %s", gdch::TrajectoryName(game.tree().lattice(static_cast<int>(i)).trajectories()[t], t).c_str());
    // the game played forward (every outcome, weighted)
    const gdch::SimulationResult sim = game.Simulate(argv[2], {});
    std::printf("\nsuccess %.4f crash %.4f\n", sim.success_probability, sim.crash_probability);
    // the start drawn with MODEL's choices emphasised
    gdch::render::SceneFigureOptions figure;
    figure.model = argv[2];
    std::ofstream(argv[3], std::ios::binary)
        << gdch::render::RenderSceneFigure(game, figure, gdch::render::FigureFormat::kSvg).bytes;
  } catch (const gdch::InputError& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  }
  return 0;
}
