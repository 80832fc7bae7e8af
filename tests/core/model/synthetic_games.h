// Small synthetic games shared by the model tests.
#pragma once

#include <cmath>
#include <random>

#include "core/model/automaton.h"
#include "core/model/solve_play.h"
#include "core/tree/game_tree.h"
#include "tests/core/test_util.h"

namespace gdch::test {

constexpr Maneuver W = Maneuver::kWait;
constexpr Maneuver P = Maneuver::kProceed;

/// Chicken over one level: both wait or proceed; both proceeding crashes. Progress 0.2 for a
/// wait, 1 for a proceed; the continuation repeats the step.
inline SyntheticGame Chicken() {
  SyntheticGame g;
  g.maneuvers = {{W, P}, {W, P}};
  g.levels = 1;
  g.pair_safety = [](int, int, int, int ti, int tj) { return ti == 1 && tj == 1 ? -1.0 : 1.0; };
  g.continuation_safety = [](int, int, int ti, int tj) { return ti == 1 && tj == 1 ? -1.0 : 1.0; };
  g.progress = [](int, int t) { return t % 2 == 0 ? 0.2 : 1.0; };
  g.continuation_progress = g.progress;
  return g;
}

/// A random game: random pair safeties (a fifth saturated at +1, a tenth at -1, to make ties)
/// and progress, for property tests.
inline SyntheticGame RandomGame(std::mt19937_64& rng, int vehicles, int levels, int per_node) {
  SyntheticGame g;
  g.levels = levels;
  for (int i = 0; i < vehicles; ++i) {
    std::vector<Maneuver> m;
    for (int k = 0; k < per_node; ++k) m.push_back(k < (per_node + 1) / 2 ? W : P);
    // now and then a maneuver is missing at every node
    if (per_node > 1 && std::uniform_int_distribution<int>(0, 9)(rng) == 0) m.assign(per_node, P);
    g.maneuvers.push_back(m);
  }
  const uint64_t seed = rng();
  auto hash = [seed](uint64_t a, uint64_t b, uint64_t c, uint64_t d, uint64_t e) {
    uint64_t h = seed ^ (a * 0x9E3779B97F4A7C15ull) ^ (b * 0xC2B2AE3D27D4EB4Full) ^ (c * 0x165667B19E3779F9ull) ^
                 (d * 0xD6E8FEB86659FD93ull) ^ (e * 0xFF51AFD7ED558CCDull);
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    return (h >> 11) * (1.0 / 9007199254740992.0);  // in [0, 1)
  };
  auto safety = [hash](uint64_t level, uint64_t i, uint64_t j, uint64_t ti, uint64_t tj) {
    const double u = hash(level + 1, i + 1, j + 1, ti + 1, tj + 1);
    if (u < 0.2) return 1.0;
    if (u < 0.3) return -1.0;
    return -1.0 + 2.0 * hash(level + 7, i + 3, j + 5, ti + 11, tj + 13);
  };
  g.pair_safety = [safety](int level, int i, int j, int ti, int tj) { return safety(level, i, j, ti, tj); };
  g.continuation_safety = [safety](int i, int j, int ti, int tj) { return safety(99, i, j, ti, tj); };
  g.progress = [hash](int i, int t) { return hash(5, i + 1, t + 1, 1, 1); };
  g.continuation_progress = [hash](int i, int t) { return hash(6, i + 1, t + 1, 2, 2); };
  return g;
}

/// A random history of observed nodes for the automata's closed forms: at each node up to
/// three waits and three proceeds with step safeties on a quarter grid of [-1, 1] (a maneuver
/// sometimes missing, so that the observed one was forced), and the trajectory observed there.
struct RandomHistory {
  std::vector<std::pair<std::vector<float>, std::vector<Maneuver>>> nodes;  // safeties, maneuvers
  std::vector<int> observed;                                                 // local index
  std::vector<ManeuverObservation> history;
};
inline RandomHistory MakeRandomHistory(std::mt19937_64& rng, int length) {
  RandomHistory h;
  for (int k = 0; k < length; ++k) {
    std::vector<float> s;
    std::vector<Maneuver> m;
    const int waits = static_cast<int>(rng() % 4),
              proceeds = waits == 0 ? 1 + static_cast<int>(rng() % 3) : static_cast<int>(rng() % 4);
    for (int w = 0; w < waits; ++w) {
      s.push_back(static_cast<float>(std::round(Uniform(rng, -1.0, 1.0) * 4) / 4));
      m.push_back(W);
    }
    for (int p = 0; p < proceeds; ++p) {
      s.push_back(static_cast<float>(std::round(Uniform(rng, -1.0, 1.0) * 4) / 4));
      m.push_back(P);
    }
    const int obs = static_cast<int>(rng() % s.size());
    h.nodes.push_back({s, m});
    h.observed.push_back(obs);
    h.history.push_back({BestStepSafety(s, m), m[size_t(obs)]});
  }
  return h;
}

/// The lattice-wide trajectories of a solution at the root, as local indices (root: equal).
inline std::vector<int> Root(SolveSession& s, const std::string& model, std::vector<double> types, int vehicle,
                             ModelOptions options = {}) {
  return s.Solve(model, ModelQuery{vehicle, std::move(types), options}, 0, 0).trajectories;
}

}  // namespace gdch::test
