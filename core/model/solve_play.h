// Solving a scenario: each vehicle's solution at every node reached when all vehicles play
// their models' solutions from the root.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/model/solve_session.h"

namespace gdch {

/// The model a vehicle plays and its options.
struct VehicleModel {
  std::string model;
  ModelOptions options;
};

/// The scenario's own assignment (each vehicle's model and options from the file), the
/// options parsed by the models of `registry`. Throws InputError at /vehicles/K/model for a
/// model the registry lacks, and at /vehicles/K/options/NAME for options a model does not take.
std::vector<VehicleModel> ScenarioAssignment(const Scenario& scenario, const ModelRegistry& registry);
/// ScenarioAssignment with the built-in models.
std::vector<VehicleModel> ScenarioAssignment(const Scenario& scenario);
/// Every vehicle plays `model` with its options from the file where that vehicle already
/// names `model`, else with the defaults (a homogeneous population); InputError as
/// ScenarioAssignment's.
std::vector<VehicleModel> HomogeneousAssignment(const Scenario& scenario, const std::string& model,
                                                const ModelRegistry& registry);
/// HomogeneousAssignment with the built-in models.
std::vector<VehicleModel> HomogeneousAssignment(const Scenario& scenario, const std::string& model);

/// The registry's model `name`; InputError at `pointer` listing the registry's models when it
/// has none of that name.
const BehaviourModel& ModelNamed(const ModelRegistry& registry, const std::string& name,
                                 const std::string& pointer);

/// One reached node with every vehicle's solution and beliefs there.
struct ReachedNode {
  int level = 0;
  int64_t node = 0;
  std::vector<Solution> solutions;
  std::vector<BeliefReport> beliefs;
};

struct PlayResult {
  std::vector<ReachedNode> nodes;
  /// True when `max_nodes` cut the exploration short.
  bool truncated = false;
};

/// Explores the tree from the root: at each node every vehicle's solution; the children are
/// the joint actions whose parts are all in the solutions (for a mixed strategy, its most
/// probable trajectories). Breadth first; at most `max_nodes` nodes.
PlayResult SolvePlay(SolveSession& session, const std::vector<VehicleModel>& assignment, const std::vector<double>& types,
                     size_t max_nodes = 100000);

/// One run of SolvePlays: every vehicle plays its model of `assignment`, the types `types`.
struct PlayRequest {
  std::vector<VehicleModel> assignment;
  std::vector<double> types;
};

/// SolvePlay(session, r.assignment, r.types, max_nodes) for every request r, on `threads`
/// threads (0: one per core), each result handed to `done(index, result)` in request order,
/// one call at a time (from the thread that solved the run, so `done` must not depend on
/// which thread calls it, nor use the session): the results are SolvePlay's one run after
/// another. The threads read the session frozen (SolveSession::Freeze), so call PrepareRuns
/// first: a run that finds something missing there is solved again on the calling thread
/// once the others are done, with the session writable (correct, only not in parallel; the
/// runs after it wait for it). Returns how many runs were solved again so (0 when PrepareRuns
/// solved everything they read). On one thread, or on a session the caller froze, the runs go
/// one after another on the calling thread (on a frozen session a miss throws SessionFrozen).
/// When `stop` returns true no further run starts, and the runs finished before the first one
/// not started are handed over. An exception a run throws is rethrown after the runs before it
/// have been handed over.
size_t SolvePlays(SolveSession& session, const std::vector<PlayRequest>& requests,
                  size_t max_nodes, int threads,
                  const std::function<void(size_t, PlayResult&&)>& done,
                  const std::function<bool()>& stop = {});

/// Solves ahead, on `threads` threads (0: one per core), what SolvePlay will ask for every
/// assignment at every type combination and can be solved in parallel: each vehicle's model
/// adds its work to a plan (BehaviourModel::PlanAhead; the built-in models ask for the
/// combinations' equilibria, QLk distributions, level-k and robust solvers), and the plan's
/// jobs run one after another, with two threads or more one of them (QLk's) beside the
/// others on a thread of its own (AheadJob::PrepareBeside). The results are unchanged;
/// SolvePlay then finds them in the session. For callers that solve many runs on one tree
/// (`gdch solve --types all`; match rates and sweeps, on one thread per game or state, for
/// the work it shares across types: level-k and robust for every own type together, the last
/// level's best-response tables across type profiles). `stop`, when given, interrupts it
/// (what was solved is kept). `progress`, when given, is called on the calling thread with
/// the share of the plan's jobs done, in [0, 1], after each job (1 at the end).
void PrepareRuns(SolveSession& session, const std::vector<std::vector<VehicleModel>>& assignments,
                 const std::vector<std::vector<double>>& combinations, int threads = 0,
                 const std::function<bool()>& stop = {},
                 const std::function<void(double)>& progress = {});

/// The trajectories a vehicle is taken to play from a solution: all members of a set, the
/// most probable ones of a distribution.
std::vector<int> PlayedTrajectories(const Solution& solution);
/// PlayedTrajectories written into `out` (its capacity kept).
void PlayedTrajectoriesInto(const Solution& solution, std::vector<int>* out);

/// Every combination of types over the grid, vehicle 0 slowest (|grid|^N of them).
std::vector<std::vector<double>> AllTypeCombinations(const std::vector<double>& grid, int vehicles);

}  // namespace gdch
