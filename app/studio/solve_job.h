// Solving in the background: the tree and every vehicle's solution at the reached nodes,
// computed on a worker thread so the window never freezes.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/model/solve_play.h"
#include "core/tree/game_tree.h"

namespace gdch::studio {

/// A finished solve.
struct SolveOutput {
  /// The scenario as solved (the document may have changed since).
  Scenario scenario;
  std::unique_ptr<GameTree> tree;
  std::unique_ptr<SolveSession> session;
  std::vector<VehicleModel> assignment;
  std::vector<double> types;
  PlayResult play;
  double seconds = 0.0;
  /// What it was started for (AppState::SolveKey: document revision, model, types); it is
  /// stale once the key moves on.
  std::string key;
  /// The reached node (level, node) -> index in play.nodes, -1 when not reached.
  int Find(int level, int64_t node) const;
  /// (level, node) -> index in play.nodes, built by the worker.
  std::map<std::pair<int, int64_t>, int> index;
  /// With model comparison: every built-in model's played trajectories at each reached
  /// node, for the same types: compared[node index][model] = per vehicle trajectories.
  std::vector<std::string> compared_models;
  std::vector<std::vector<std::vector<std::vector<int>>>> compared;
};

class SolveJob {
 public:
  SolveJob() = default;
  ~SolveJob();
  /// Starts a solve (cancelling one under way). `model` empty: the scenario's own models.
  void Start(const Scenario& scenario, const std::string& model, const std::vector<double>& types,
             const std::string& key = "", bool compare_models = false);
  /// Asks the worker to stop; it stops between phases.
  void Cancel();
  /// Blocks until the worker is idle.
  void Wait();
  bool running() const { return running_.load(); }
  /// "building tree", "solving", "comparing models", "" when idle.
  std::string phase() const;
  /// How far the phase is, in [0, 1]: the tree's cells and edges built, the solvers' jobs
  /// done, the models compared; -1 before the first phase starts.
  double progress() const { return progress_.load(); }
  /// Seconds since the solve under way started (0 when idle).
  double elapsed_s() const;
  /// The last error ("" when none).
  std::string error() const;
  /// The latest finished output (nullptr before the first).
  const SolveOutput* output() const { return output_.get(); }
  /// Takes a finished output from the worker into output(); call once per frame.
  void Poll();

 private:
  void Run(Scenario scenario, std::string model, std::vector<double> types, std::string key,
           bool compare_models);
  std::thread worker_;
  std::atomic<bool> running_{false};
  std::atomic<bool> cancel_{false};
  std::atomic<double> progress_{-1.0};
  std::atomic<int64_t> started_ns_{0};
  mutable std::mutex mutex_;
  std::string phase_, error_;
  std::unique_ptr<SolveOutput> pending_, output_;
};

}  // namespace gdch::studio
