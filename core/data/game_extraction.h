// Finding unprotected left-turn (LT) and right-turn (RT) games in a recording, and
// instantiating each as a scenario whose reference paths are the observed paths
// (docs/data.md states the rule).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/data/observed_play.h"
#include "core/data/recording.h"
#include "core/data/track_geometry.h"
#include "core/geom/path.h"
#include "core/scenario/scenario.h"

namespace gdch {

enum class GameKind : uint8_t { kLeftTurn, kRightTurn };
/// "LT" and "RT".
const char* GameKindName(GameKind kind);
/// The kind of a game scenario: from its first vehicle's path kind; nullopt for a scenario
/// that is not a two-vehicle turn game.
std::optional<GameKind> GameKindOf(const Scenario& scenario);

/// The extraction rule's parameters, with the defaults documented in docs/data.md.
struct ExtractionOptions {
  /// Decision period and horizon of the instantiated games [s].
  double dt_p_s = 2.0;
  double dt_h_s = 6.0;
  /// Which tracks turn and which go straight.
  TrackShapeRule shape;
  /// LT: the other vehicle's start direction is within this of the reverse of the turner's
  /// start direction (oncoming); RT: within this of the turner's end direction (the traffic
  /// the turner merges into) [deg].
  double direction_tolerance_deg = 35.0;
  /// RT: the paths merge where they come within this of each other [m].
  double merge_radius_m = 1.0;
  /// The game starts at the first common frame at which both vehicles are at most this far
  /// (along their paths) before their conflict points [m].
  double approach_m = 40.0;
  /// Wait trajectories stop with the front bumper this far before the conflict point [m].
  double stop_clearance_m = 3.0;
  /// Half the side of the intersection box drawn around the conflict point [m].
  double box_half_m = 6.0;
  /// Reference paths keep this much before the start position and this much after the
  /// conflict point [m], resampled at `path_spacing_m`.
  double path_before_m = 10.0;
  double path_after_m = 80.0;
  double path_spacing_m = 1.0;
  /// Trajectories per maneuver of the games (the default for two vehicles: 4 + 4).
  int wait_trajectories = 4;
  int proceed_trajectories = 4;
  /// How an observed step is mapped to a generated trajectory (observed maneuvers).
  NearestRule nearest = NearestRule::kPositionRms;
  /// For formats without a recorded acceleration, the initial acceleration is the slope at
  /// t0 of a quadratic fitted to the speed over t0 +- this [s].
  double accel_fit_half_window_s = 0.5;
};

/// The slope at `t_s` of a least-squares quadratic through the track's speeds within
/// `half_window_s` of it [m/s^2] (0 with fewer than three samples there).
double FittedAcceleration(const RecordedTrack& track, double t_s, double half_window_s);

/// One vehicle of a game before instantiation.
struct GameVehicleSpec {
  int64_t track_id = 0;
  /// The reference path, starting at or before the vehicle [m, world frame].
  std::vector<Vec2> path_points;
  PathKind kind = PathKind::kThrough;
  /// State at the game's start: arc position on Path(path_points) [m], speed [m/s],
  /// acceleration [m/s^2].
  double s0_m = 0.0;
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;
  double length_m = 4.5;
  double width_m = 1.8;
};

/// Where two reference paths meet: LT the first crossing along the turner's path, RT the
/// first point of the turner's path within merge_radius of the other's. Arc positions are
/// on Path(points) of each. nullopt when they do not meet.
struct Conflict {
  Vec2 point = Vec2::Zero();
  double turner_s_m = 0.0;
  double other_s_m = 0.0;
};
std::optional<Conflict> FindConflict(GameKind kind, const std::vector<Vec2>& turner_path,
                                     const std::vector<Vec2>& other_path,
                                     const ExtractionOptions& options);
/// The same on paths already built (extraction tests every pair of a recording's tracks).
std::optional<Conflict> FindConflict(GameKind kind, const Path& turner, const Path& other,
                                     const ExtractionOptions& options);

/// The scenario of a game: vehicle 1 the turner, 2 the other, both "l1" at gamma 0 (the
/// model under evaluation replaces them); paths trimmed to [s0 - path_before, conflict +
/// path_after], explicit stop points stop_clearance before the conflict, a box around it.
/// Throws InputError when the vehicles have passed the conflict point.
Scenario InstantiateGame(GameKind kind, const GameVehicleSpec& turner, const GameVehicleSpec& other,
                         const ExtractionOptions& options, const std::string& name);

/// A game found in a recording.
struct ExtractedGame {
  GameKind kind = GameKind::kLeftTurn;
  int64_t turner_track = 0, other_track = 0;
  /// Start of the game, recording time [s].
  double t0_s = 0.0;
  /// The instantiated game with `observed` filled: the tracks from t0 (times relative to
  /// t0) and the observed maneuvers (ObservedLatticePath).
  Scenario scenario;
  /// The observed play of each vehicle (turner, other) on the game's lattices.
  ObservedPlay plays[2];
};

/// Why a candidate pair (a turning track and a straight one) was not made a game.
enum class SkipReason : uint8_t {
  kPathNotBuilt,         // a track's path could not be built (the track is in no pair)
  kNotOncoming,          // LT: the straight track does not come from the opposite direction
  kNotMergedInto,        // RT: the straight track is not the traffic the turner merges into
  kNoTimeOverlap,        // not present together for one decision period
  kNoConflict,           // the paths do not cross (LT) or merge (RT)
  kPassedConflict,       // a vehicle reached the conflict point before both were near it
  kNeverWithinApproach,  // never both within approach_m of the conflict point together
  kNotInstantiable,      // the game could not be built (no feasible trajectory, ...)
  kNotObserved,          // no decision level is observed for both vehicles
};
/// The reason's name in skipped.csv: "path_not_built", "not_oncoming", "not_merged_into",
/// "no_time_overlap", "no_conflict", "passed_conflict", "never_within_approach",
/// "not_instantiable", "not_observed".
const char* SkipReasonName(SkipReason reason);
/// Every reason, in the order above.
const std::vector<SkipReason>& AllSkipReasons();

/// A candidate pair that is not a game, and why (24 bytes: a recording of n tracks has up to
/// n^2 / 4 of them). For kPathNotBuilt the one track is `turner_track` (a turning track) or
/// `other_track` (a straight one), the other -1.
struct SkippedPair {
  int64_t turner_track = -1, other_track = -1;
  GameKind kind = GameKind::kLeftTurn;
  SkipReason reason = SkipReason::kNoConflict;
  /// What failed, in words: an index into ExtractionReport::details, -1 when the reason says
  /// it all.
  int32_t detail = -1;
};

/// Every LT and RT game of a recording, in order of start time (then track ids). Every
/// candidate pair, a turning track with each straight one, is a game or is in `skipped`
/// with its reason (in the order the pairs were tried).
struct ExtractionReport {
  std::vector<ExtractedGame> games;
  int turning_tracks = 0;
  int64_t candidate_pairs = 0;
  std::vector<SkippedPair> skipped;
  std::vector<std::string> details;
  /// The pair's detail ("" when it has none).
  const std::string& Detail(const SkippedPair& pair) const;
};
/// Takes the skipped pairs found so far (in `report.skipped` and `report.details`), which
/// ExtractGames then drops: memory stays bounded however many pairs a recording has.
using SkippedSink = std::function<void(const ExtractionReport& report)>;

/// On `threads` threads (0: one per core); the report is the same on any number. With
/// `on_skipped`, the skipped pairs go to it in order, a few turners' pairs at a time, and the
/// returned report holds none.
ExtractionReport ExtractGames(const Recording& recording, const ExtractionOptions& options,
                              int threads = 1, const SkippedSink& on_skipped = {});

}  // namespace gdch
