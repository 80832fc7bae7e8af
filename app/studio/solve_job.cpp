#include "app/studio/solve_job.h"

#include <algorithm>
#include <chrono>

namespace gdch::studio {

int SolveOutput::Find(int level, int64_t node) const {
  const auto it = index.find({level, node});
  return it == index.end() ? -1 : it->second;
}

SolveJob::~SolveJob() {
  Cancel();
  Wait();
}

void SolveJob::Start(const Scenario& scenario, const std::string& model,
                     const std::vector<double>& types, const std::string& key,
                     bool compare_models) {
  Cancel();
  Wait();
  cancel_ = false;
  progress_ = -1.0;
  running_ = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    error_.clear();
    phase_ = "building tree";
  }
  worker_ = std::thread(&SolveJob::Run, this, scenario, model, types, key, compare_models);
}

void SolveJob::Cancel() {
  cancel_ = true;
}

void SolveJob::Wait() {
  if (worker_.joinable()) worker_.join();
  Poll();
}

double SolveJob::elapsed_s() const {
  if (!running_) return 0.0;
  const int64_t now =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
  return 1e-9 * static_cast<double>(now - started_ns_.load());
}

std::string SolveJob::phase() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return phase_;
}

std::string SolveJob::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

void SolveJob::Poll() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (pending_) output_ = std::move(pending_);
}

void SolveJob::Run(Scenario scenario, std::string model, std::vector<double> types, std::string key,
                   bool compare_models) {
  const auto start = std::chrono::steady_clock::now();
  started_ns_ = std::chrono::duration_cast<std::chrono::nanoseconds>(start.time_since_epoch()).count();
  progress_ = -1.0;
  auto out = std::make_unique<SolveOutput>();
  try {
    // the tree: pair tables over every trajectory pair (the longest phase)
    out->scenario = scenario;
    progress_ = 0.0;
    // (a cancel abandons the build at its next report, so that a new drag position does not
    // wait for a tree nobody will see)
    out->tree = std::make_unique<GameTree>(out->scenario, 0, GameTree::LikeNodes::kFind,
                                           [this](double f) {
                                             if (cancel_) throw std::runtime_error("cancelled");
                                             progress_ = f;
                                           });
    if (cancel_) throw std::runtime_error("cancelled");
    {
      std::lock_guard<std::mutex> lock(mutex_);
      phase_ = "solving";
      progress_ = 0.0;
    }
    // every vehicle's solution along the played branches
    out->session = std::make_unique<SolveSession>(*out->tree);
    out->assignment = model.empty() ? ScenarioAssignment(out->scenario)
                                    : HomogeneousAssignment(out->scenario, model);
    out->types = types;
    // what the play (and the comparison, every model) reads and both cores can solve ahead:
    // level-k, robust, QLk and the equilibria at these types (the same results, sooner)
    std::vector<std::vector<VehicleModel>> ahead = {out->assignment};
    if (compare_models)
      for (const std::string& m : out->session->registry().Names())
        ahead.push_back(HomogeneousAssignment(out->scenario, m));
    PrepareRuns(*out->session, ahead, {out->types}, 0, [this] { return cancel_.load(); },
                [this](double f) { progress_ = f; });
    if (cancel_) throw std::runtime_error("cancelled");
    out->play = SolvePlay(*out->session, out->assignment, out->types, 2000);
    for (size_t k = 0; k < out->play.nodes.size(); ++k)
      out->index[{out->play.nodes[k].level, out->play.nodes[k].node}] = static_cast<int>(k);
    out->key = key;
    if (cancel_) throw std::runtime_error("cancelled");
    // every model's choice at the reached nodes, each vehicle playing it, the same types
    if (compare_models) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        phase_ = "comparing models";
      }
      out->compared_models = out->session->registry().Names();
      out->compared.assign(out->play.nodes.size(), {});
      const double total = static_cast<double>(out->compared_models.size() * out->play.nodes.size());
      double done = 0.0;
      for (const std::string& m : out->compared_models) {
        const std::vector<VehicleModel> assignment = HomogeneousAssignment(out->scenario, m);
        for (size_t k = 0; k < out->play.nodes.size(); ++k) {
          if (cancel_) throw std::runtime_error("cancelled");
          progress_ = done++ / std::max(1.0, total);
          std::vector<std::vector<int>> per_vehicle;
          for (size_t i = 0; i < assignment.size(); ++i) {
            ModelQuery q;
            q.vehicle = static_cast<int>(i);
            q.types = out->types;
            q.options = assignment[i].options;
            per_vehicle.push_back(PlayedTrajectories(
                out->session->Solve(m, q, out->play.nodes[k].level, out->play.nodes[k].node)));
          }
          out->compared[k].push_back(std::move(per_vehicle));
        }
      }
    }
    out->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = std::move(out);
    phase_.clear();
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = e.what();
    phase_.clear();
  }
  running_ = false;
}

}  // namespace gdch::studio
