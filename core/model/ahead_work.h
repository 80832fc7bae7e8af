// Work the models solve ahead, in parallel, before runs at many type profiles (PrepareRuns):
// each model says what it needs by adding to a plan; the plan holds one job per kind of work.
#pragma once

#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "core/base/type_tag.h"

namespace gdch {

class SolveSession;

/// One kind of work solved ahead (the equilibria of the profiles, a vehicle's QLk
/// distributions, level-k or robust solvers): what the models asked for, gathered, then
/// solved at once. Solving ahead changes no result; the models later find it in the session.
class AheadJob {
 public:
  virtual ~AheadJob() = default;
  /// Solves the job on `threads` threads (0: one per core) for the runs' type `combinations`.
  /// When `stop` returns true the rest is skipped; what was solved is kept.
  virtual void Run(SolveSession& session, const std::vector<std::vector<double>>& combinations,
                   int threads, const std::function<bool()>& stop) = 0;

  /// A job solved beside the others on a thread of its own, in three steps.
  class Beside {
   public:
    virtual ~Beside() = default;
    /// The work, on `threads` threads of its own, from any one thread; it reads and writes
    /// nothing of the session that the other jobs write.
    virtual void Compute(int threads, const std::function<bool()>& stop) = 0;
    /// Keeps what Compute solved, on the session's thread, after Compute.
    virtual void Commit() = 0;
  };
  /// The job split so that it runs beside the others (it reads none of their results and
  /// they none of its), prepared here on the session's thread with `threads` threads; null
  /// for a job that runs in turn (the default).
  virtual std::unique_ptr<Beside> PrepareBeside(
      SolveSession& /*session*/, const std::vector<std::vector<double>>& /*combinations*/,
      int /*threads*/, const std::function<bool()>& /*stop*/) {
    return nullptr;
  }
};

/// What PrepareRuns solves ahead: each model of an assignment adds what its vehicle needs
/// (BehaviourModel::PlanAhead), and the plan keeps one job per kind, keyed by the job's type.
class AheadPlan {
 public:
  explicit AheadPlan(const std::vector<std::vector<double>>& combinations)
      : combinations_(combinations) {}

  /// The type combinations the runs will be solved at.
  const std::vector<std::vector<double>>& combinations() const { return combinations_; }

  /// The plan's job of kind Job, created (default-constructed) when first asked for.
  template <typename Job>
  Job& Get() {
    const void* key = TypeTag<Job>();
    for (auto& [k, job] : jobs_)
      if (k == key) return static_cast<Job&>(*job);
    jobs_.emplace_back(key, std::make_unique<Job>());
    return static_cast<Job&>(*jobs_.back().second);
  }

  /// The jobs in the order they were first asked for.
  std::vector<AheadJob*> jobs() const {
    std::vector<AheadJob*> out;
    for (const auto& entry : jobs_) out.push_back(entry.second.get());
    return out;
  }

 private:
  const std::vector<std::vector<double>>& combinations_;
  std::vector<std::pair<const void*, std::unique_ptr<AheadJob>>> jobs_;  // by TypeTag
};

/// The solvers of every vehicle playing a model, at each own type the combinations give it,
/// solved ahead by `SolveAhead` (SolveLevelKAhead, SolveRobustAhead); `Request` has the
/// vehicle, its own type `gamma` and the model's `options`.
template <typename Request, void (*SolveAhead)(SolveSession&, const std::vector<Request>&, int,
                                               const std::function<bool()>&)>
class SolversAheadJob : public AheadJob {
 public:
  /// Asks for `vehicle`'s solvers with `options` at its type in each of `combinations`.
  void Add(int vehicle, const decltype(Request::options)& options,
           const std::vector<std::vector<double>>& combinations) {
    for (const std::vector<double>& types : combinations)
      requests_.push_back({vehicle, types[size_t(vehicle)], options});
  }
  void Run(SolveSession& session, const std::vector<std::vector<double>>&, int threads,
           const std::function<bool()>& stop) override {
    SolveAhead(session, requests_, threads, stop);
  }

 private:
  std::vector<Request> requests_;  // (the solvers dedupe repeated requests)
};

}  // namespace gdch
