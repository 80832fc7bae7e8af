// Match rate on naturalistic games (docs/paper-notes.md, "Evaluation"; the paper's Table 1): how often the observed
// maneuvers lie in a model's solution for some combination of types.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "core/data/game_extraction.h"
#include "core/scenario/scenario.h"

namespace gdch {

/// How a game counts (docs/paper-notes.md, "Evaluation").
enum class MatchCounting {
  /// One type combination must make both vehicles' observed maneuvers lie in their
  /// solutions; the game scores 1 or 0 (gdch's default).
  kGame,
  /// The authors' counting: each vehicle scores 1/2 when some combination makes its own
  /// observed maneuvers lie in its solution.
  kVehicle,
};
const char* MatchCountingName(MatchCounting counting);
bool ParseMatchCounting(const std::string& name, MatchCounting* counting);

struct MatchOptions {
  /// Models to evaluate (each with its default options, every vehicle playing it).
  std::vector<std::string> models = {"ac", "nac", "maxmax", "l1", "sspe", "mspe", "qlk", "robust"};
  MatchCounting counting = MatchCounting::kGame;
  /// A mixed solution (QLk) matches a level when the observed maneuver's probability is at
  /// least this.
  double mixed_threshold = 0.5;
  /// How observed steps map to generated trajectories.
  NearestRule nearest = NearestRule::kPositionRms;
};

/// One model on one game.
struct ModelMatch {
  std::string model;
  /// 1 or 0 (kGame); 0, 0.5 or 1 (kVehicle).
  double score = 0.0;
  /// Per vehicle: whether it matched, and the mean of its own type over the combinations
  /// that matched (for kGame those where the whole game matched).
  std::vector<bool> vehicle_matched;
  std::vector<double> mean_matched_type;
  /// Number of type combinations under which the whole game matched.
  int matching_combinations = 0;
};

/// One game's result for every model.
struct GameMatch {
  std::string game;
  GameKind kind = GameKind::kLeftTurn;
  /// Decision levels observed for both vehicles.
  int levels = 0;
  std::string observed;  // e.g. "1:WPP 2:PPP"
  std::vector<ModelMatch> models;
};

/// Matches one game (a scenario with an `observed` block); its tree is built on
/// `tree_threads` threads (0: one per core). Throws InputError for a scenario that is not a
/// two-vehicle turn game or has no observations.
GameMatch MatchGame(const Scenario& game, const MatchOptions& options, int tree_threads = 0);

/// Matches games on `threads` workers (0: one per core), in input order; with more than one
/// worker each tree is built on one thread. `progress` is
/// called after each game with the number done; `cancel` stops after the games under way
/// (`done` tells which finished). Errors of a game are reported in `errors` and the game
/// left out.
struct MatchRun {
  std::vector<GameMatch> results;  // finished games, input order
  std::vector<std::string> errors;
  bool cancelled = false;
};
MatchRun MatchGames(const std::vector<Scenario>& games, const MatchOptions& options, int threads,
                    const std::function<void(size_t)>& progress, const std::atomic<bool>* cancel);

/// A row of the match table: one model on one kind of game.
struct MatchTableRow {
  std::string model;
  GameKind kind = GameKind::kLeftTurn;
  int games = 0;
  double score = 0.0;
  double rate = 0.0;
  /// The rate's 95 % percentile bootstrap interval, resampling the games with replacement
  /// (2,000 resamples, seeded from the model and kind: BootstrapMeanInterval,
  /// core/base/bootstrap.h); NaN with no game.
  double rate_ci_low = 0.0, rate_ci_high = 0.0;
  /// Mean of the matched vehicles' mean matched types (NaN when nothing matched), and per
  /// role (turner, other).
  double mean_matched_type = 0.0;
  double mean_matched_type_turner = 0.0;
  double mean_matched_type_other = 0.0;
};
std::vector<MatchTableRow> SummarizeMatches(const std::vector<GameMatch>& results,
                                            const std::vector<std::string>& models);

}  // namespace gdch
