// Match rate on naturalistic games (docs/paper-notes.md, "Evaluation"; the paper's Table 1): how often the observed
// maneuvers lie in a model's solution for some combination of types.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "core/data/game_extraction.h"
#include "core/data/observation_likelihood.h"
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
  /// Every decision level of every vehicle is an observation of its own: it matches when
  /// some combination makes that level's observed maneuver lie in the vehicle's solution
  /// there; the game scores the share of its observations that match.
  kDecision,
};
/// "game", "vehicle", "decision".
const char* MatchCountingName(MatchCounting counting);
bool ParseMatchCounting(const std::string& name, MatchCounting* counting);

/// What an ambiguous level (the nearest trajectories hold both maneuvers) counts as.
enum class AmbiguityRule {
  /// Either maneuver matches (gdch's default: the observation cannot tell them apart).
  kLenient,
  /// Only the maneuver of the trajectory taken as observed (the nearest, ties broken by the
  /// continuation) matches.
  kStrict,
  /// The level is no observation; a game with a vehicle left without any is left out.
  kDrop,
};
/// "lenient", "strict", "drop".
const char* AmbiguityRuleName(AmbiguityRule rule);
bool ParseAmbiguityRule(const std::string& name, AmbiguityRule* rule);

struct MatchOptions {
  /// Models to evaluate, every vehicle playing it: a name (the model's default options) or a
  /// name with options ("qlk:lambda=0.5", ParseModelSpec), which is also the table's label.
  std::vector<std::string> models = {"ac", "nac", "maxmax", "l1", "sspe", "mspe", "qlk", "robust"};
  MatchCounting counting = MatchCounting::kGame;
  AmbiguityRule ambiguity = AmbiguityRule::kLenient;
  /// A mixed solution (QLk) matches a level when the observed maneuver's probability is at
  /// least this.
  double mixed_threshold = 0.5;
  /// How observed steps map to generated trajectories.
  NearestRule nearest = NearestRule::kPositionRms;
  /// Also compute every cell's probability of each observation (GameMatch::likelihoods), on
  /// the same tree and session: the population estimate's input.
  bool likelihoods = false;
};

/// One model on one game.
struct ModelMatch {
  std::string model;
  /// 1 or 0 (kGame); 0, 0.5 or 1 (kVehicle); the share of matched observations (kDecision).
  double score = 0.0;
  /// Per vehicle: whether it matched (kDecision: every one of its observations, each by
  /// some combination), and the mean of its own type over the combinations that matched
  /// (kGame: those where the whole game matched; kDecision: the mean over its matched
  /// observations of the mean over the combinations matching each).
  std::vector<bool> vehicle_matched;
  std::vector<double> mean_matched_type;
  /// Number of type combinations under which the whole game matched.
  int matching_combinations = 0;
  /// The score counted over the moderate types only: combinations where every vehicle's type
  /// is within kModerateType of 0 (the paper's argument against SSPE's low types).
  double moderate_score = 0.0;
};

/// |gamma| at most this is a moderate type ([-0.5, 0.5], the paper's "moderate safety
/// aspiration").
inline constexpr double kModerateType = 0.5;

/// One game's result for every model.
struct GameMatch {
  std::string game;
  GameKind kind = GameKind::kLeftTurn;
  /// Decision levels observed for both vehicles.
  int levels = 0;
  std::string observed;  // e.g. "1:WPP 2:PPP"
  /// Observed (vehicle, level) pairs, and how many of them are ambiguous.
  int observations = 0;
  int ambiguous_levels = 0;
  /// True when the ambiguity rule `drop` left a vehicle without any observation: the game
  /// is left out of the table (`models` is empty).
  bool dropped = false;
  std::vector<ModelMatch> models;
  /// With MatchOptions::likelihoods, what every cell makes of the observations (empty
  /// otherwise, and for a dropped game).
  GameLikelihoods likelihoods;
};

/// One vehicle's outcome at one observed level under one type combination.
enum class LevelOutcome : char {
  kMiss,           // the solution there does not hold the observed maneuver
  kHit,            // it does
  kNoObservation,  // the level is no observation (an ambiguous level, rule `drop`)
};
/// outcomes[v][a][b][k]: vehicle v (0 the turner) at level k under types (grid[a], grid[b]).
/// For `game` and `vehicle` counting the levels after a vehicle's first miss may be left as
/// misses unsolved.
using OutcomeTable = std::vector<std::vector<std::vector<std::vector<LevelOutcome>>>>;
/// A model's score on a game from its outcome table, counted as `counting` says (the
/// levels that are no observation left out), with each vehicle's matched flag and mean
/// matched type.
ModelMatch CountModelMatch(const std::string& model, const OutcomeTable& outcomes,
                           const std::vector<double>& grid, MatchCounting counting);

/// The score CountModelMatch gives when the grid holds only the moderate types (|gamma| <=
/// kModerateType): the outcome table cut to those rows and columns; 0 when there are none.
double ModerateScore(const OutcomeTable& outcomes, const std::vector<double>& grid, MatchCounting counting);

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

/// The games to keep with one game per turner (a turner can meet several oncoming or crossing
/// vehicles, so appear in several games): the indices of each turner's first game in
/// `games`' order (gdch extract orders a recording's games by start time, so the earliest).
/// The turner is named by the game's observed source up to its other track ("interaction
/// DR_USA_Intersection_EP0 vehicle_tracks_000 LT T12", as gdch extract writes it); a game
/// whose source is not in that form is its own turner.
std::vector<size_t> OneGamePerTurner(const std::vector<Scenario>& games);

/// How ambiguous the observations of matched games are: the share of games with an ambiguous
/// level, the share of (vehicle, level) observations that are ambiguous, and the games the
/// rule `drop` left out.
struct AmbiguityShares {
  double games = 0.0, levels = 0.0;
  size_t dropped = 0;
};
AmbiguityShares AmbiguityOf(const std::vector<GameMatch>& results);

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
  /// The rate over moderate types only (ModelMatch::moderate_score), with its interval.
  double moderate_rate = 0.0;
  double moderate_ci_low = 0.0, moderate_ci_high = 0.0;
};
std::vector<MatchTableRow> SummarizeMatches(const std::vector<GameMatch>& results,
                                            const std::vector<std::string>& models);

}  // namespace gdch
