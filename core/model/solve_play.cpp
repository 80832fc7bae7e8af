#include "core/model/solve_play.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unordered_set>

#include "core/base/input_error.h"
#include "core/base/parallel_for.h"

namespace gdch {

const BehaviourModel& ModelNamed(const ModelRegistry& registry, const std::string& name,
                                 const std::string& pointer) {
  const BehaviourModel* model = registry.Find(name);
  if (!model)
    throw InputError(pointer, "expected one of " + registry.NameList() + ", got \"" + name + "\"");
  return *model;
}

std::vector<VehicleModel> ScenarioAssignment(const Scenario& s, const ModelRegistry& registry) {
  std::vector<VehicleModel> out;
  for (size_t k = 0; k < s.vehicles.size(); ++k) {
    const std::string at = "/vehicles/" + std::to_string(k);
    const BehaviourModel& model = ModelNamed(registry, s.vehicles[k].model, at + "/model");
    out.push_back({s.vehicles[k].model, model.ParseOptions(s.vehicles[k].options, at + "/options")});
  }
  return out;
}

std::vector<VehicleModel> ScenarioAssignment(const Scenario& s) {
  return ScenarioAssignment(s, BuiltinModels());
}

std::vector<VehicleModel> HomogeneousAssignment(const Scenario& s, const std::string& model,
                                                const ModelRegistry& registry) {
  std::vector<VehicleModel> out;
  for (size_t k = 0; k < s.vehicles.size(); ++k) {
    ModelOptions o;
    if (s.vehicles[k].model == model)
      o = ModelNamed(registry, model, "/vehicles/" + std::to_string(k) + "/model")
              .ParseOptions(s.vehicles[k].options, "/vehicles/" + std::to_string(k) + "/options");
    out.push_back({model, o});
  }
  return out;
}

std::vector<VehicleModel> HomogeneousAssignment(const Scenario& s, const std::string& model) {
  return HomogeneousAssignment(s, model, BuiltinModels());
}

std::vector<int> PlayedTrajectories(const Solution& s) {
  std::vector<int> out;
  PlayedTrajectoriesInto(s, &out);
  return out;
}

void PlayedTrajectoriesInto(const Solution& s, std::vector<int>* out) {
  if (!s.mixed) {
    out->assign(s.trajectories.begin(), s.trajectories.end());
    return;
  }
  out->clear();
  double top = 0.0;
  for (double p : s.probabilities) top = std::max(top, p);
  for (size_t k = 0; k < s.trajectories.size(); ++k)
    if (s.probabilities[k] >= top - 1e-12) out->push_back(s.trajectories[k]);
}

namespace {

// drops repeated entries, keeping the order of the first ones (solutions list their
// trajectories increasing, for which this is std::unique)
void KeepFirstOccurrences(std::vector<int>* v) {
  if (std::is_sorted(v->begin(), v->end())) {
    v->erase(std::unique(v->begin(), v->end()), v->end());
    return;
  }
  std::unordered_set<int> kept;
  v->erase(std::remove_if(v->begin(), v->end(), [&](int t) { return !kept.insert(t).second; }),
           v->end());
}

}  // namespace

PlayResult SolvePlay(SolveSession& session, const std::vector<VehicleModel>& assignment, const std::vector<double>& types,
                     size_t max_nodes) {
  const GameTree& tree = session.tree();
  const int n = tree.vehicle_count();
  PlayResult result;
  result.nodes.reserve(std::min<size_t>(max_nodes, 64));
  std::deque<std::pair<int, int64_t>> queue = {{0, 0}};
  // nodes queued so far: the tree has one path to each node and the played parts of a node
  // are distinct, so no node is reached twice and no set of seen nodes is needed
  size_t queued = 1;
  // the vehicles' models and queries, looked up and built once
  std::vector<const BehaviourModel*> models(n);
  std::vector<ModelQuery> queries;
  for (int i = 0; i < n; ++i) {
    models[i] = session.registry().Find(assignment[i].model);
    if (!models[i])
      throw std::invalid_argument("unknown behaviour model \"" + assignment[i].model + "\"");
    queries.push_back(ModelQuery{i, types, assignment[i].options});
  }
  std::vector<std::vector<int>> played(n);
  std::vector<std::vector<int64_t>> term(n);
  std::vector<size_t> pick(n, 0);
  while (!queue.empty()) {
    if (result.nodes.size() >= max_nodes) {
      result.truncated = true;
      break;
    }
    const auto [level, node] = queue.front();
    queue.pop_front();
    ReachedNode r;
    r.level = level;
    r.node = node;
    r.solutions.reserve(n);
    r.beliefs.reserve(n);
    for (int i = 0; i < n; ++i) {
      r.solutions.push_back(models[i]->Solve(session, queries[i], level, node));
      r.beliefs.push_back(models[i]->Beliefs(session, queries[i], level, node));
    }
    // children: the product of what each vehicle plays, each child's number the sum of its
    // vehicles' terms (its lattice node's offset in the next level times the vehicle's stride)
    if (level + 1 < tree.levels()) {
      bool empty = false;
      int64_t stride = 1;
      for (int i = n - 1; i >= 0; --i) {
        const VehicleLattice& lattice = tree.lattice(i);
        PlayedTrajectoriesInto(r.solutions[i], &played[i]);
        KeepFirstOccurrences(&played[i]);
        term[i].clear();
        for (int t : played[i])
          term[i].push_back((lattice.child_of(t) - lattice.level_node_begin(level + 1)) * stride);
        stride *= lattice.level_node_count(level + 1);
        empty |= played[i].empty();
      }
      if (!empty) {
        std::fill(pick.begin(), pick.end(), 0);
        while (true) {
          int64_t child = 0;
          for (int i = 0; i < n; ++i) child += term[i][pick[i]];
          // a node queued after the first max_nodes is never explored: not queued at all,
          // but the exploration is cut short all the same
          if (queued < max_nodes) {
            queue.push_back({level + 1, child});
            ++queued;
          } else {
            result.truncated = true;
          }
          int i = n - 1;
          for (; i >= 0; --i) {
            if (++pick[i] < term[i].size()) break;
            pick[i] = 0;
          }
          if (i < 0) break;
        }
      }
    }
    result.nodes.push_back(std::move(r));
  }
  return result;
}

namespace {

// the session frozen for as long as the guard lives
class FrozenScope {
 public:
  explicit FrozenScope(SolveSession& session) : session_(session) { session_.Freeze(true); }
  ~FrozenScope() { session_.Freeze(false); }
  FrozenScope(const FrozenScope&) = delete;
  FrozenScope& operator=(const FrozenScope&) = delete;

 private:
  SolveSession& session_;
};

// the runs' results handed over in order. The thread that solved run `next` hands it over,
// once every run before it has been, so results are freed on the thread that allocated them
// (freeing on another thread contends for the allocator's locks, which cost more than the
// runs here). A run that missed or failed holds the rest back until the threads are done.
class InOrderHandOver {
 public:
  InOrderHandOver(size_t runs, const std::function<void(size_t, PlayResult&&)>& done)
      : slots_(runs), done_(done) {}

  // solves run k on a worker thread of a frozen session, then waits for its turn
  void SolveOnWorker(SolveSession& session, const PlayRequest& r, size_t k, size_t max_nodes) {
    Slot& slot = slots_[k];
    try {
      slot.result = SolvePlay(session, r.assignment, r.types, max_nodes);
      slot.state = kSolved;
    } catch (const SessionFrozen&) {
      slot.state = kMissed;
    } catch (...) {
      slot.error = std::current_exception();
      slot.state = kFailed;
    }
    std::unique_lock<std::mutex> lock(turn_mutex_);
    turn_.wait(lock, [&] { return next_ == k || held_; });
    if (held_ || slot.state != kSolved) {
      held_ = true;  // handed over after the threads, in order
    } else {
      try {
        HandOver(k);
      } catch (...) {
        held_ = true;
        turn_.notify_all();
        throw;
      }
      ++next_;
    }
    turn_.notify_all();
  }

  // after the threads, the rest in order: a run that missed something solved again here,
  // writable; a failed run's error rethrown; a run never started (stopped) ends the hand-over.
  // Returns how many runs were solved again.
  size_t Finish(SolveSession& session, const std::vector<PlayRequest>& requests,
                size_t max_nodes) {
    size_t solved_again = 0;
    for (; next_ < slots_.size(); ++next_) {
      Slot& slot = slots_[next_];
      if (slot.state == kPending) break;
      if (slot.state == kFailed) std::rethrow_exception(slot.error);
      if (slot.state == kMissed) {
        const PlayRequest& r = requests[next_];
        slot.result = SolvePlay(session, r.assignment, r.types, max_nodes);
        ++solved_again;
      }
      HandOver(next_);
    }
    return solved_again;
  }

 private:
  enum State { kPending, kSolved, kMissed, kFailed };
  // each run's slot, written by the thread that ran it
  struct Slot {
    PlayResult result;
    std::exception_ptr error;
    State state = kPending;
  };

  // hands run k's result over and frees it here, on the thread handing it over
  void HandOver(size_t k) {
    done_(k, std::move(slots_[k].result));
    slots_[k].result = PlayResult{};
  }

  std::vector<Slot> slots_;
  const std::function<void(size_t, PlayResult&&)>& done_;
  std::mutex turn_mutex_;
  std::condition_variable turn_;
  size_t next_ = 0;
  bool held_ = false;  // a run before next_ missed or failed, or done threw: the rest wait
};

}  // namespace

size_t SolvePlays(SolveSession& session, const std::vector<PlayRequest>& requests,
                  size_t max_nodes, int threads,
                  const std::function<void(size_t, PlayResult&&)>& done,
                  const std::function<bool()>& stop) {
  const int workers = ThreadCount(threads);
  // one thread (or one run, or a session frozen by the caller): one run after another
  if (workers == 1 || requests.size() <= 1 || session.frozen()) {
    for (size_t k = 0; k < requests.size(); ++k) {
      if (stop && stop()) return 0;
      done(k, SolvePlay(session, requests[k].assignment, requests[k].types, max_nodes));
    }
    return 0;
  }
  InOrderHandOver hand_over(requests.size(), done);
  {
    const FrozenScope frozen(session);
    ParallelFor(
        requests.size(), workers,
        [&](size_t k, int) { hand_over.SolveOnWorker(session, requests[k], k, max_nodes); },
        stop);
  }
  return hand_over.Finish(session, requests, max_nodes);
}

void PrepareRuns(SolveSession& session, const std::vector<std::vector<VehicleModel>>& assignments,
                 const std::vector<std::vector<double>>& combinations, int threads,
                 const std::function<bool()>& stop, const std::function<void(double)>& progress) {
  AheadPlan plan(combinations);
  for (const std::vector<VehicleModel>& assignment : assignments)
    for (size_t i = 0; i < assignment.size(); ++i)
      if (const BehaviourModel* model = session.registry().Find(assignment[i].model))
        model->PlanAhead(plan, static_cast<int>(i), assignment[i].options);
  const std::vector<AheadJob*> jobs = plan.jobs();
  size_t done = 0;
  const auto job_done = [&] {
    ++done;
    if (progress) progress(double(done) / double(std::max<size_t>(1, jobs.size())));
  };
  if (progress) progress(jobs.empty() ? 1.0 : 0.0);
  // a job that reads none of the others' results, nor they any of its, runs on a thread of
  // its own beside them: the tails of their phases, where one of their threads waits for the
  // other's last task, and the serial stretches between them are filled with its work
  std::unique_ptr<AheadJob::Beside> beside;
  size_t beside_job = jobs.size();
  if (jobs.size() >= 2 && ThreadCount(threads) >= 2)
    for (size_t k = 0; k < jobs.size() && !beside; ++k)
      if ((beside = jobs[k]->PrepareBeside(session, combinations, threads, stop))) beside_job = k;
  if (!beside) {
    for (AheadJob* job : jobs) {
      job->Run(session, combinations, threads, stop);
      job_done();
    }
    return;
  }
  std::exception_ptr beside_error;
  std::thread beside_thread([&] {
    try {
      beside->Compute(1, stop);
    } catch (...) {
      beside_error = std::current_exception();
    }
  });
  try {
    for (size_t k = 0; k < jobs.size(); ++k)
      if (k != beside_job) {
        jobs[k]->Run(session, combinations, threads, stop);
        job_done();
      }
  } catch (...) {
    beside_thread.join();
    throw;
  }
  beside_thread.join();
  if (beside_error) std::rethrow_exception(beside_error);
  beside->Commit();
  job_done();
}

std::vector<std::vector<double>> AllTypeCombinations(const std::vector<double>& grid, int vehicles) {
  std::vector<std::vector<double>> out;
  std::vector<size_t> pick(vehicles, 0);
  while (true) {
    std::vector<double> t(vehicles);
    for (int i = 0; i < vehicles; ++i) t[i] = grid[pick[i]];
    out.push_back(t);
    int i = vehicles - 1;
    for (; i >= 0; --i) {
      if (++pick[i] < grid.size()) break;
      pick[i] = 0;
    }
    if (i < 0) break;
  }
  return out;
}

}  // namespace gdch
