// Parameter sweeps of critical scenarios: every initial state x type combination x model.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/sim/escape_path.h"
#include "core/sim/rollout.h"

namespace gdch {

/// What a sweep runs.
struct SweepOptions {
  /// Homogeneous populations: every vehicle plays each of these models in turn (a name, or a
  /// name with options as ParseModelSpec reads it: "qlk:lambda=0.5").
  std::vector<std::string> models = {"l1", "sspe", "mspe", "qlk", "robust"};
  /// Also (or only) run the scenario's own mixed population, labelled "mixed".
  bool mixed = false;
  bool homogeneous = true;
  /// Every combination of the type grid, or only `types`.
  bool all_types = true;
  std::vector<double> types;
  /// Replaces every speed axis of the scenarios' sweeps by lo:hi:n.
  std::optional<SweepAxis> speeds;
  RolloutOptions rollout;
  /// Run only the units whose index is shard_index modulo shard_count.
  int shard_index = 0;
  int shard_count = 1;
  int threads = 1;
  /// Keep each rollout's most probable outcome's motion (SweepRow::motion; trajectories.csv).
  bool trajectories = false;
};

/// One rollout's result: a row of runs.csv.
struct SweepRow {
  std::string scenario;
  int state = 0;
  std::string state_values;  // "/vehicles/1/speed_mps=10;..."
  std::string population;    // the model, or "mixed"
  std::vector<double> types;
  std::string mode;  // "enumerated" or "sampled"
  int64_t outcomes = 0;
  double success = 0.0;
  double crash = 0.0;
  double expected_min_gap_m = 0.0;
  double min_gap_m = 0.0;
  /// The initial state's escape (FindEscapePath, the same for every rollout of the state):
  /// whether some joint path of its tree is crash-free, and that best path's smallest gap [m].
  bool avoidable = true;
  double best_min_gap_m = 0.0;
  /// Per vehicle (scenario order): its id, the model it played, and its maneuvers in the
  /// most probable outcome ("WPP", one letter per level; "" when there is no outcome).
  std::vector<int> vehicle_ids;
  std::vector<std::string> models;
  std::vector<std::string> maneuvers;
  /// With SweepOptions::trajectories: the most probable outcome (its index in the rollout's
  /// outcomes and its weight) and each vehicle's motion on it (OutcomeMotion, scenario
  /// order); empty otherwise, and when the rollout has no outcome.
  int64_t motion_outcome = -1;
  double motion_weight = 0.0;
  std::vector<std::vector<TrackSample>> motion;
};

/// One (scenario, initial state): a tree is built once for it and serves every rollout.
struct SweepUnit {
  std::string scenario;
  int scenario_index = 0;
  int state = 0;
  std::string state_values;
  Scenario instance;
};

/// Expands the scenarios' sweep axes (product, the first axis slowest) into units. Throws
/// InputError when --speeds is given for a scenario without a speed axis.
std::vector<SweepUnit> PlanSweep(const std::vector<std::pair<std::string, Scenario>>& scenarios, const SweepOptions& options);

/// Number of rollouts a unit runs.
int64_t RolloutsPerUnit(const SweepUnit& unit, const SweepOptions& options);

/// Runs the units of this shard on `options.threads` threads. `progress(done, total)` is
/// called after each rollout (from the worker threads, serialised); `cancel` stops the
/// sweep between rollouts, keeping finished rows. Rows come back in canonical order, the
/// same for any thread count.
std::vector<SweepRow> RunSweep(const std::vector<SweepUnit>& units, const SweepOptions& options,
                               const std::function<void(int64_t, int64_t)>& progress, const std::atomic<bool>* cancel);

/// Canonical row order: scenario, state, population, types.
void SortRows(std::vector<SweepRow>& rows);

/// Per scenario and population: mean success over states and types, the standard deviation
/// across type combinations of the per-combination mean success, mean crash probability, rows;
/// and 95 % percentile bootstrap intervals of the success and crash rates, resampling the
/// (type combination, initial state) cells with replacement (2,000 resamples, seeded from the
/// scenario and population: BootstrapMeanInterval, core/base/bootstrap.h). The same over the
/// avoidable initial states only (SweepRow::avoidable): the crashes a model could have
/// escaped; NaN when no state is avoidable.
struct SummaryRow {
  std::string scenario;
  std::string population;
  double mean_success = 0.0;
  double sd_success = 0.0;
  double crash_rate = 0.0;
  int64_t count = 0;
  double success_ci_low = 0.0, success_ci_high = 0.0;
  double crash_ci_low = 0.0, crash_ci_high = 0.0;
  /// Initial states, and those where every joint path crashes.
  int states = 0, unavoidable_states = 0;
  double success_avoidable = 0.0, crash_rate_avoidable = 0.0;
  double crash_avoidable_ci_low = 0.0, crash_avoidable_ci_high = 0.0;
};
std::vector<SummaryRow> Summarize(const std::vector<SweepRow>& rows);

/// Per scenario, initial state and population: the state's escape and the mean success and
/// crash over its type combinations (states.csv).
struct StateSummaryRow {
  std::string scenario;
  int state = 0;
  std::string state_values;
  std::string population;
  bool avoidable = true;
  double best_min_gap_m = 0.0;
  double mean_success = 0.0, crash_rate = 0.0;
  int64_t count = 0;
};
std::vector<StateSummaryRow> SummarizeStates(const std::vector<SweepRow>& rows);

}  // namespace gdch
