// gdch's public API: the whole path, from a scenario to its game tree, every model's
// solutions and beliefs, rollouts, sweeps, recorded games and match rates, in a few calls.
// Programs that embed gdch (and the Python module) need this header only; the types it
// names (Scenario, GameTree, PlayResult, ...) are documented where they are declared.
// Errors: InputError for wrong input, its location "SOURCE: /json/pointer" (SOURCE a file
// or the caller's name for the input), as `gdch` prints it before exiting 2; ResourceError
// when a valid input needs more than its budget (exit 1).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/base/input_error.h"
#include "core/base/version.h"
#include "core/data/dataset_format.h"
#include "core/data/game_extraction.h"
#include "core/data/match_rate.h"
#include "core/model/solve_play.h"
#include "core/scenario/scenario.h"
#include "core/sim/rollout.h"
#include "core/sim/sweep.h"
#include "core/tree/game_tree.h"

namespace gdch {

// [SECTION] scenarios

/// Reads and checks a scenario file (JSON, docs/scenario-format.md). InputError located
/// "PATH: /pointer" (or "PATH: line L, column C" for a syntax error).
Scenario LoadScenario(const std::string& path);
/// Parses and checks scenario JSON text; errors located "SOURCE: /pointer".
Scenario ParseScenario(const std::string& json_text, const std::string& source);
/// Checks a scenario built or edited in memory as a file is checked; errors located
/// "SOURCE: /pointer".
void ValidateScenario(const Scenario& scenario, const std::string& source);
/// The scenario as the JSON a file holds (what SaveScenario writes).
std::string ScenarioJson(const Scenario& scenario);
/// Writes the scenario to `path` (atomically: a failed write leaves the old file).
void SaveScenario(const Scenario& scenario, const std::string& path);

// [SECTION] models and types

/// The built-in models' names, in the registry's order (ac, nac, maxmax, ...).
std::vector<std::string> ModelNames();
/// What every vehicle plays: "" each vehicle its own model (the file's "model"); a model
/// name, or a name with options ("qlk:lambda=0.5"), every vehicle that model. InputError at
/// "model" for an unknown model or option.
std::vector<VehicleModel> AssignModels(const Scenario& scenario, const std::string& model);
/// The type (gamma) of each vehicle: empty, the file's; else one per vehicle in [-1, 1].
/// InputError at "types" otherwise.
std::vector<double> TypesFor(const Scenario& scenario, const std::vector<double>& types);

// [SECTION] one scenario's game

/// A checked scenario's game tree and the solve session every call on it shares (solving
/// another model or type combination reuses what is solved: the results are the same as
/// on a fresh tree). Not safe for calls from two threads at once.
class Game {
 public:
  /// Checks the scenario and builds its tree on `threads` threads (0: one per core).
  /// InputError located "SOURCE: /pointer"; ResourceError over game.memory_budget_mib.
  /// `progress` as GameTree's (the share built; an exception it throws abandons the build).
  explicit Game(const Scenario& scenario, const std::string& source = "scenario", int threads = 0,
                const std::function<void(double)>& progress = {});
  ~Game();
  Game(const Game&) = delete;
  Game& operator=(const Game&) = delete;

  const Scenario& scenario() const { return tree_->scenario(); }
  const GameTree& tree() const { return *tree_; }
  SolveSession& session() { return *session_; }

  /// Every vehicle's solution and beliefs at each node reached from the root when every
  /// vehicle plays its solution (breadth first, at most `max_nodes`). `model` and `types` as
  /// AssignModels and TypesFor read them.
  PlayResult Solve(const std::string& model, const std::vector<double>& types, size_t max_nodes = 10000);
  /// The game played forward: outcomes with their weights, crash and success probabilities.
  SimulationResult Simulate(const std::string& model, const std::vector<double>& types,
                            const RolloutOptions& options = {});

 private:
  std::unique_ptr<GameTree> tree_;
  std::unique_ptr<SolveSession> session_;
};

// [SECTION] sweeps

/// Every initial state of the scenarios' sweep axes x type combination x model of
/// `options` (PlanSweep, RunSweep): one row per rollout, in canonical order. `names` label
/// the scenarios' rows. `progress(done, total)` after each rollout (serialised, from the
/// worker threads); `cancel` stops between rollouts, keeping the rows finished.
std::vector<SweepRow> Sweep(const std::vector<std::pair<std::string, Scenario>>& named_scenarios,
                            const SweepOptions& options,
                            const std::function<void(int64_t done, int64_t total)>& progress = {},
                            const std::atomic<bool>* cancel = nullptr);
/// The rows of sweep folders written by shards of one sweep (runs.csv, runs_vehicles.csv,
/// state_values.csv each), in canonical order, as if the sweep had run unsharded.
/// InputError for an unreadable or broken table, or a rollout found twice.
std::vector<SweepRow> MergeSweeps(const std::vector<std::string>& folders);
/// Writes a sweep's tables into `folder` (docs/sweep-format.md), creating it.
void WriteSweep(const std::string& folder, const std::vector<SweepRow>& rows);

// [SECTION] recorded traffic

/// The games of every recording under `path` in `format` (ExtractGames on each recording,
/// read and checked first: InputError for a bad file), in recording order.
std::vector<ExtractedGame> ExtractGamesFrom(const std::string& path, DatasetFormat format,
                                           const ExtractionOptions& options = {}, int threads = 0);
/// The naturalistic games of a folder written by `gdch extract` (its index.csv, else every
/// *.json; or one game file), each named by its file's stem. InputError for a missing path
/// or a file that is not a turn game.
std::vector<Scenario> LoadGames(const std::string& folder);
/// Each game matched against each model of `options` (MatchGames): the per-game results,
/// with SummarizeMatches for the rates. `progress(done)` after each game; `cancel` stops
/// between games, keeping the finished ones.
MatchRun Match(const std::vector<Scenario>& games, const MatchOptions& options, int threads = 0,
               const std::function<void(size_t done)>& progress = {}, const std::atomic<bool>* cancel = nullptr);

}  // namespace gdch
