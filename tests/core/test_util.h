// Helpers shared by the core tests.
#pragma once

#include <random>
#include <string>

#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/io/scenario_json.h"
#include "core/tree/game_tree.h"

namespace gdch::test {

/// Absolute path of a file in the source tree.
inline std::string SourcePath(const std::string& relative) { return std::string(GDCH_SOURCE_DIR) + "/" + relative; }

/// A shipped scenario, loaded and checked.
inline Scenario Shipped(const std::string& name) { return LoadScenarioFile(SourcePath("scenarios/" + name + ".json")); }

/// The deterministic generator every randomised test uses.
inline std::mt19937_64 Rng(uint64_t seed = 20221) { return std::mt19937_64(seed); }

inline double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// Two vehicles on straight roads crossing at (40, 0), both 30 m from the crossing at
/// 12 m/s, with `wait` and `proceed` trajectories per maneuver.
inline Scenario Crossing(int wait, int proceed) {
  Scenario s;
  PathDef a, b;
  a.id = "east";
  a.points = {{0, 0}, {300, 0}};
  b.id = "north";
  b.points = {{40, -60}, {40, 300}};
  s.road.paths = {a, b};
  VehicleDef v1;
  v1.id = 1;
  v1.path = "east";
  v1.s0_m = 10;
  v1.speed_mps = 12;
  v1.model = "ac";
  VehicleDef v2 = v1;
  v2.id = 2;
  v2.path = "north";
  v2.s0_m = 30;
  s.vehicles = {v1, v2};
  s.game.trajectories = {wait, proceed};
  return s;
}

/// A synthetic game of two vehicles with a wait and a proceed trajectory each at every node,
/// two levels (1 + 4 joint nodes), every safety and progress 0.5.
inline SyntheticGame FlatSyntheticGame() {
  SyntheticGame g;
  g.maneuvers = {{Maneuver::kWait, Maneuver::kProceed}, {Maneuver::kWait, Maneuver::kProceed}};
  g.levels = 2;
  g.pair_safety = [](int, int, int, int, int) { return 0.5; };
  g.continuation_safety = [](int, int, int, int) { return 0.5; };
  g.progress = [](int, int) { return 0.5; };
  g.continuation_progress = [](int, int) { return 0.5; };
  return g;
}

/// The message of the InputError `f` throws ("" when it throws none).
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace gdch::test
