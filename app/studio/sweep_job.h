// The critical-scenario sweep of the open scenario, in the background (the studio's Sweep
// panel): every initial state of its sweep axes x type combination x model.
#pragma once

#include <atomic>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/sim/sweep.h"

namespace gdch::studio {

class SweepJob {
 public:
  ~SweepJob();
  /// Starts a sweep of `scenario` (cancelling one under way).
  void Start(const Scenario& scenario, const SweepOptions& options);
  void Cancel() { cancel_ = true; }
  void Wait();
  bool running() const { return running_.load(); }
  /// Rollouts done and planned.
  int64_t done() const { return done_.load(); }
  int64_t total() const { return total_.load(); }
  std::string error() const;
  /// The summary and rows of the last finished (or cancelled: the finished rows) sweep.
  std::vector<SummaryRow> summary() const;
  std::vector<SweepRow> rows() const;

 private:
  std::thread worker_;
  std::atomic<bool> running_{false}, cancel_{false};
  std::atomic<int64_t> done_{0}, total_{0};
  mutable std::mutex mutex_;
  std::string error_;
  std::vector<SweepRow> rows_;
  std::vector<SummaryRow> summary_;
};

}  // namespace gdch::studio
