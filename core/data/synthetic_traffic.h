// Synthetic intersection traffic with known drivers: games at a four-way intersection whose
// vehicles follow given behaviour models and types, recorded as a dataset would record
// them. The ground truth it writes lets tests check that extraction and match rate recover
// what the drivers did (docs/data.md).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <istream>
#include <string>
#include <vector>

#include "core/data/game_extraction.h"
#include "core/data/recording.h"

namespace gdch {

struct SynthOptions {
  int games = 100;
  uint64_t seed = 1;
  /// Each vehicle's model is drawn uniformly from these (a name with its default options, or
  /// with options: "qlk:lambda=20", ParseModelSpec); each type uniformly from the game's
  /// type grid.
  std::vector<std::string> models = {"ac"};
  /// A known population instead: each vehicle draws one driver, a model and a type, with
  /// probability weight / (sum of weights); `models` is then not read.
  struct Driver {
    std::string model;  // a name or a name with options, as in `models`
    double gamma = 0.0;
    double weight = 1.0;
  };
  std::vector<Driver> population;
  /// The kinds of game drawn, uniformly.
  std::vector<GameKind> kinds = {GameKind::kLeftTurn, GameKind::kRightTurn};
  /// Games are instantiated by the extraction rule, so extraction finds the same games.
  ExtractionOptions extraction;
  /// Ranges of the initial speeds [m/s] and of the distances to the conflict point [m].
  double turner_speed_min_mps = 2.0, turner_speed_max_mps = 10.0;
  double other_speed_min_mps = 5.0, other_speed_max_mps = 14.0;
  double distance_min_m = 14.0, distance_max_m = 36.0;
  /// After the game each vehicle follows its last trajectory's continuation for dt_h, then
  /// drives on to the end of its path, accelerating at this rate to this speed [m/s^2, m/s].
  double drive_on_accel_mps2 = 1.5;
  double drive_on_speed_mps = 9.0;
  /// Idle time between one game's last sample and the next game's start [s].
  double gap_s = 3.0;
};

/// What one synthetic game's drivers were and did.
struct SynthTruth {
  int game = 0;
  GameKind kind = GameKind::kLeftTurn;
  int64_t turner_track = 0, other_track = 0;
  /// Recording time of the game's start [s].
  double t0_s = 0.0;
  std::string turner_model, other_model;
  double turner_gamma = 0.0, other_gamma = 0.0;
  /// "W"/"P" per decision level.
  std::string turner_maneuvers, other_maneuvers;
};

struct SynthResult {
  Recording recording;
  std::vector<SynthTruth> truth;
  /// The game each truth row played, exactly as the drivers saw it (models and types set).
  std::vector<Scenario> scenarios;
  /// The four-way intersection every game drives through.
  Road road;
};

/// Simulates `options.games` games one after another in time and samples every vehicle at
/// `frame_rate_hz` (a multiple of 5 Hz, so game starts on a 0.2 s grid fall on frames).
/// Deterministic in the seed. `progress` is called after each game with the number done;
/// `cancel` stops early, keeping the games done.
SynthResult SynthesizeTraffic(const SynthOptions& options, double frame_rate_hz,
                              const std::function<void(int)>& progress = {},
                              const std::atomic<bool>* cancel = nullptr);

/// A population from CSV (columns model, gamma, weight; any others ignored): each row a
/// driver, its model checked against the built-in models, gamma in [-1, 1], weight >= 0.
/// Throws InputError naming `source`, the line and the column.
std::vector<SynthOptions::Driver> ReadSynthPopulation(std::istream& in, const std::string& source);

/// The ground truth as CSV (game, kind, turner_track, other_track, t0_s, turner_model,
/// turner_gamma, turner_maneuvers, other_model, other_gamma, other_maneuvers).
std::string SynthTruthCsv(const std::vector<SynthTruth>& truth);

}  // namespace gdch
