// A scenario: road, vehicles, game settings, and the optional study blocks.
// Every struct here maps one-to-one to the scenario JSON (docs/scenario-format.md); the
// member initialisers are the documented defaults.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/road/road.h"

namespace gdch {

/// Current scenario-file schema version.
inline constexpr int kScenarioSchemaVersion = 1;
/// Decision levels a game may have (dt_h / dt_p): the tree grows exponentially with them.
inline constexpr int kMaxDecisionLevels = 12;

/// Most vehicles a scenario may hold (the joint tree grows as a product over vehicles).
inline constexpr int kMaxVehicles = 8;

/// A model option value: a number, a flag or a name.
using OptionValue = std::variant<double, bool, std::string>;

/// One vehicle and its behaviour model.
struct VehicleDef {
  /// Unique id; also the primary tie-break key between vehicles.
  int id = 0;
  std::string name;
  /// Id of the reference path in road.paths.
  std::string path;
  /// Initial arc position of the footprint centre along the path [m].
  double s0_m = 0.0;
  /// Initial speed along the path [m/s], >= 0.
  double speed_mps = 0.0;
  /// Initial longitudinal acceleration [m/s^2].
  double accel_mps2 = 0.0;
  /// Footprint length and width [m].
  double length_m = 4.5;
  double width_m = 1.8;
  /// Behaviour model name (see KnownModelNames()).
  std::string model = "l1";
  /// Safety aspiration (type) in [-1, 1].
  double gamma = 0.0;
  /// Model-specific options, by name.
  std::map<std::string, OptionValue> options;
};

/// Kinematic limits of trajectories (authors' values).
struct KinematicLimits {
  double max_speed_mps = 22.0;
  double max_accel_mps2 = 5.0;
  double max_jerk_mps3 = 2.0;
  double max_lat_accel_mps2 = 5.6;
  /// A trajectory is "normal" when it stays below all three, else "aggressive".
  double normal_accel_mps2 = 2.0;
  double normal_jerk_mps3 = 0.9;
  double normal_lat_accel_mps2 = 4.0;
};

/// Number of trajectories generated per maneuver at each node.
struct TrajectoryCounts {
  int wait = 4;
  int proceed = 4;
};

enum class SafetyPreset { kLogistic, kAuthorsErf };

/// Safety curve u_s in [-1, 1] (docs/models.md). `logistic` works on the footprint gap d:
/// u_s = -1 for d <= crash gap, rising as a logistic of midpoint `logistic_midpoint_m` and
/// steepness `logistic_steepness_per_m`, rescaled so u_s(crash gap) = -1 and u_s -> 1.
/// `authors_erf` works on the centre distance d_c: erf((d_c - c) / (2 s)) for d_c >= knee,
/// (erf((d_c - c) / (2 s)) + 2)^(d_c / knee) - 2 below, with c, s, knee below.
struct SafetyCurveConfig {
  SafetyPreset preset = SafetyPreset::kLogistic;
  double logistic_midpoint_m = 1.0;
  double logistic_steepness_per_m = 3.0;
  double erf_centre_m = 10.5;
  double erf_scale_m = 3.0;
  double erf_knee_m = 7.0;
};

/// Progress normalisation: the distance over the whole horizon that earns progress 1.
struct ProgressConfig {
  double turning_length_m = 17.0;
  double through_length_m = 60.0;
};

/// How safety and progress combine with the type gamma (docs/models.md).
enum class Aggregation { kLexicographic, kThresholdScalar };

/// Settings of the dynamic game.
struct GameSettings {
  /// Decision period and horizon [s]; dt_p must divide dt_h.
  double dt_p_s = 2.0;
  double dt_h_s = 6.0;
  /// Trajectory sample step [s]; must divide dt_p.
  double sample_dt_s = 0.1;
  /// Discount factor delta over decision levels, in (0, 1].
  double discount = 1.0;
  /// The discretised types Gamma, increasing, each in [-1, 1].
  std::vector<double> type_grid = {-1.0, -0.5, 0.0, 0.5, 1.0};
  /// Default: 4 + 4 for games of up to two vehicles, 2 + 3 for three or more.
  TrajectoryCounts trajectories;
  KinematicLimits limits;
  SafetyCurveConfig safety;
  ProgressConfig progress;
  Aggregation aggregation = Aggregation::kLexicographic;
  /// Value over the horizon (docs/models.md): combine safety and progress per step, then
  /// take the discounted mean (default, the authors' reading), or take the discounted means of
  /// safety and progress and combine them once.
  /// combine_steps: the discounted mean of the combined step utilities; combine_means: the
  /// discounted means of safety and progress, combined once; authors_recursive: combined
  /// per step, each step averaged with its child's value, (u + delta V_child) / (1 + delta)
  /// (the authors' code: three levels weigh 1/2, 1/4, 1/8 and the continuation 1/8).
  enum class ValueMode { kCombineSteps, kCombineMeans, kAuthorsRecursive };
  ValueMode value_mode = ValueMode::kCombineSteps;
  /// A footprint gap at or below this is a crash [m].
  double crash_gap_m = 0.1;
  /// Trajectories of one vehicle at one node whose samples all lie within this distance of
  /// an earlier one are merged [m]; 0 disables merging.
  double merge_tolerance_m = 0.0;
  /// Wait trajectories stop at most this far beyond the vehicle's minimum stopping distance
  /// when there is no reachable stop point [m].
  double stop_window_m = 10.0;
  /// The tree builder refuses trees whose estimated memory exceeds this [MiB].
  double memory_budget_mib = 4096.0;
};

/// The success predicate of a critical scenario (docs/scenario-format.md).
enum class SuccessKind { kNone, kIntersectionClearance, kMergeBeforeIntersection, kParkingPullout };

struct SuccessPredicate {
  SuccessKind kind = SuccessKind::kNone;
  /// intersection_clearance: the left-turner and the box it must leave.
  int turning_vehicle = -1;
  std::string box;
  /// merge_before_intersection: the merging and on-lane vehicles and the turn lane.
  int merging_vehicle = -1;
  int on_lane_vehicle = -1;
  std::string lane;
  /// parking_pullout: the parked and the approaching vehicle.
  int parked_vehicle = -1;
  int approaching_vehicle = -1;
};

/// One swept field: a JSON pointer to a numeric scenario field and its values. Given either
/// as an explicit list or as an inclusive range lo:hi with n evenly spaced values.
struct SweepAxis {
  std::string field;
  std::vector<double> values;
  /// When set, `values` came from this range and is saved back as the range.
  bool from_range = false;
  double range_lo = 0.0;
  double range_hi = 0.0;
  int range_n = 0;
};

/// The axis of `field` over `n` >= 1 values evenly spaced from `lo` to `hi` (`lo` alone when n
/// is 1), marked as that range.
SweepAxis RangeAxis(const std::string& field, double lo, double hi, int n);

/// Maneuver names shared by trajectories and observations.
enum class Maneuver { kWait, kProceed };

/// One sample of a recorded track: time since the game start [s], position [m], heading
/// [rad], speed [m/s].
struct TrackSample {
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  double speed_mps = 0.0;
};

struct ObservedTrack {
  int vehicle = 0;
  std::vector<TrackSample> samples;
};

/// The observed maneuver of a vehicle at each decision level.
struct ObservedManeuvers {
  int vehicle = 0;
  std::vector<Maneuver> levels;
};

/// Recorded behaviour for a scenario extracted from data.
struct Observed {
  /// Free text: dataset, recording and track ids.
  std::string source;
  std::vector<ObservedTrack> tracks;
  std::vector<ObservedManeuvers> maneuvers;
};

/// A whole scenario file.
struct Scenario {
  int schema_version = kScenarioSchemaVersion;
  std::string name;
  std::string description;
  Road road;
  std::vector<VehicleDef> vehicles;
  GameSettings game;
  SuccessPredicate success;
  std::vector<SweepAxis> sweep;
  std::optional<Observed> observed;

  const VehicleDef* FindVehicle(int id) const;
};

/// Scenario-file names.
const char* ManeuverName(Maneuver m);
const char* SafetyPresetName(SafetyPreset p);
const char* AggregationName(Aggregation a);
const char* ValueModeName(GameSettings::ValueMode m);
const char* SuccessKindName(SuccessKind k);

/// The type of `grid` nearest to `gamma` (the first of two equally near); `grid` non-empty.
double NearestType(const std::vector<double>& grid, double gamma);

/// The default trajectory counts for a game of `vehicle_count` vehicles (docs/paper-notes.md, "The game").
TrajectoryCounts DefaultTrajectoryCounts(int vehicle_count);

}  // namespace gdch
