#include "app/studio/sweep_job.h"

namespace gdch::studio {

SweepJob::~SweepJob() {
  Cancel();
  Wait();
}

void SweepJob::Start(const Scenario& scenario, const SweepOptions& options) {
  Cancel();
  Wait();
  cancel_ = false;
  running_ = true;
  done_ = 0;
  total_ = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    error_.clear();
  }
  worker_ = std::thread([this, scenario, options] {
    try {
      const std::vector<SweepUnit> units =
          PlanSweep({{scenario.name.empty() ? "scenario" : scenario.name, scenario}}, options);
      int64_t total = 0;
      for (const SweepUnit& u : units) total += RolloutsPerUnit(u, options);
      total_ = total;
      std::vector<SweepRow> rows = RunSweep(
          units, options, [this](int64_t done, int64_t) { done_ = done; }, &cancel_);
      std::vector<SummaryRow> summary = Summarize(rows);
      std::lock_guard<std::mutex> lock(mutex_);
      rows_ = std::move(rows);
      summary_ = std::move(summary);
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = e.what();
    }
    running_ = false;
  });
}

void SweepJob::Wait() {
  if (worker_.joinable()) worker_.join();
}

std::string SweepJob::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

std::vector<SummaryRow> SweepJob::summary() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return summary_;
}

std::vector<SweepRow> SweepJob::rows() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rows_;
}

}  // namespace gdch::studio
