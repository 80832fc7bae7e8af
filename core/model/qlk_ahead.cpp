// QLk solved ahead for many profiles on several threads (qlk.h).
#include <algorithm>
#include <map>
#include <memory>
#include <tuple>

#include "core/base/parallel_for.h"
#include "core/model/level_k_beliefs.h"
#include "core/model/qlk.h"
#include "core/model/qlk_level0.h"
#include "core/model/qlk_solver.h"

namespace gdch {

using namespace qlk;

// a batch of SolveQlkAhead: per request and own type, the profiles not solved yet
struct QlkAhead::Batch {
  int vehicle;
  double lambda;
  std::vector<std::vector<double>> profiles;
  std::vector<std::vector<const QuantalMaxmax*>> level0;
  std::vector<std::unique_ptr<QlkResult>> solved;
};

// what Run reads and fills, all looked up or reserved by the constructor
struct QlkAhead::State {
  State(const SolveSession& s, QlkCache& c, QuantalMaxmaxCache& l)
      : session(s), cache(c), level0(l) {}
  const SolveSession& session;  // read through its filled best-case step safety only
  QlkCache& cache;
  QuantalMaxmaxCache& level0;
  std::vector<Batch> batches;
  std::vector<std::shared_ptr<const SliceOffsets>> offsets_of;
  // the level-0 distributions to build (their slots, reserved empty)
  std::vector<std::pair<std::tuple<int, double, double>, std::unique_ptr<QuantalMaxmax>*>> missing;
  bool best_decides = false;
  bool ready = true;  // false when stopped before the step safety they read was filled
};

QlkAhead::QlkAhead(SolveSession& session, const std::vector<QlkRequest>& requests,
                   const std::vector<std::vector<double>>& profiles, int threads,
                   const std::function<bool()>& stop) {
  const GameTree& tree = session.tree();
  const int n = tree.vehicle_count();
  state_ = std::make_unique<State>(session, session.Cache<QlkCache>(),
                                   session.Cache<QuantalMaxmaxCache>());
  state_->best_decides = BestSafetyDecides(tree);
  State& x = *state_;
  // batches: per request and own type, the profiles not solved yet (each once)
  std::map<std::tuple<int, double, double>, size_t> batch_of;  // (vehicle, lambda, own type)
  for (const QlkRequest& r : requests) {
    for (const std::vector<double>& types : profiles) {
      if (x.cache.results.count(std::make_tuple(r.vehicle, r.lambda, types))) continue;
      const auto key = std::make_tuple(r.vehicle, r.lambda, types[r.vehicle]);
      auto it = batch_of.find(key);
      if (it == batch_of.end()) {
        it = batch_of.emplace(key, x.batches.size()).first;
        x.batches.push_back({r.vehicle, r.lambda, {}, {}, {}});
      }
      Batch& b = x.batches[it->second];
      if (std::find(b.profiles.begin(), b.profiles.end(), types) == b.profiles.end())
        b.profiles.push_back(types);
    }
  }
  if (x.batches.empty()) return;
  // what the batches read: the offsets, and the level-0 distributions and best safeties,
  // whose missing slots are reserved here for Run to fill (each task its own slot)
  x.offsets_of.resize(size_t(n));
  for (int j = 0; j < n; ++j) x.offsets_of[j] = SliceOffsetsFor(session, j);
  for (Batch& b : x.batches) {
    for (const std::vector<double>& types : b.profiles)
      for (int j = 0; j < n; ++j) {
        if (j == b.vehicle) continue;
        const auto key = std::make_tuple(j, types[j], b.lambda);
        auto& slot = x.level0.by_key[key];
        if (!slot) {
          bool listed = false;
          for (const auto& m : x.missing) listed |= m.second == &slot;
          if (!listed) x.missing.push_back({key, &slot});
        }
      }
  }
  // and the best-case step safety those distributions read, filled here (the automata read
  // the same rows, so it is often there already)
  std::vector<std::pair<StepSafetyReference, int>> fill;
  for (const auto& m : x.missing) {
    const std::pair<StepSafetyReference, int> row{StepSafetyReference::kBestCase,
                                                  std::get<0>(m.first)};
    if (x.best_decides && !session.step_safety_filled(row.first, row.second) &&
        std::find(fill.begin(), fill.end(), row) == fill.end())
      fill.push_back(row);
  }
  x.ready = FillStepSafetyAhead(session, fill, threads, stop);
}

QlkAhead::~QlkAhead() = default;

void QlkAhead::Run(int threads, const std::function<bool()>& stop) {
  State& x = *state_;
  if (x.batches.empty() || !x.ready) return;
  const GameTree& tree = x.session.tree();
  const int n = tree.vehicle_count();
  // the level-0 distributions, then the batches
  ParallelFor(
      x.missing.size(), threads,
      [&](size_t k, int) {
        const auto& [key, slot] = x.missing[k];
        const int j = std::get<0>(key);
        *slot = std::make_unique<QuantalMaxmax>(tree, x.offsets_of[j], j, std::get<1>(key),
                                                std::get<2>(key),
                                                x.best_decides ? &x.session : nullptr);
      },
      stop);
  for (const auto& m : x.missing)
    if (!*m.second) return;  // stopped: nothing to solve the batches from
  for (Batch& b : x.batches) {
    b.level0.assign(b.profiles.size(), std::vector<const QuantalMaxmax*>(n, nullptr));
    for (size_t k = 0; k < b.profiles.size(); ++k)
      for (int j = 0; j < n; ++j)
        if (j != b.vehicle)
          b.level0[k][j] = x.level0.by_key.at(std::make_tuple(j, b.profiles[k][j], b.lambda)).get();
  }
  // the batches of one (vehicle, lambda) solved together, in increasing own type (neighbours
  // are the likeliest to copy each other's values), in as many pieces as keep the threads busy
  const int workers = ThreadCount(threads);
  std::map<std::pair<int, double>, std::vector<size_t>> groups;
  for (size_t k = 0; k < x.batches.size(); ++k)
    groups[{x.batches[k].vehicle, x.batches[k].lambda}].push_back(k);
  std::vector<std::vector<size_t>> tasks;
  for (auto& [key, members] : groups) {
    const int vehicle = key.first;
    std::sort(members.begin(), members.end(), [&](size_t a, size_t b) {
      return x.batches[a].profiles[0][vehicle] < x.batches[b].profiles[0][vehicle];
    });
    const size_t pieces =
        workers == 1
            ? 1
            : std::min(members.size(), (2 * size_t(workers) + groups.size() - 1) / groups.size());
    for (size_t p = 0; p < pieces; ++p)
      tasks.emplace_back(members.begin() + members.size() * p / pieces,
                         members.begin() + members.size() * (p + 1) / pieces);
  }
  // each thread with its own scratch
  std::vector<std::unique_ptr<QlkLevelScratch>> scratch;
  for (int w = 0; w < workers; ++w) scratch.push_back(std::make_unique<QlkLevelScratch>(tree));
  ParallelFor(
      tasks.size(), workers,
      [&](size_t t, int worker) {
        std::vector<QlkBatchInput> inputs;
        for (size_t k : tasks[t]) inputs.push_back({&x.batches[k].profiles, &x.batches[k].level0});
        const Batch& first = x.batches[tasks[t].front()];
        auto solved = SolveQlkBatches(tree, first.vehicle, first.lambda, inputs,
                                      x.offsets_of[first.vehicle], *scratch[size_t(worker)]);
        for (size_t k = 0; k < tasks[t].size(); ++k)
          x.batches[tasks[t][k]].solved = std::move(solved[k]);
      },
      stop);
}

void QlkAhead::Commit() {
  State& x = *state_;
  // into the session: a later profile of the same own type is then solved in a batch too
  for (Batch& b : x.batches) {
    if (b.solved.empty()) continue;
    for (size_t k = 0; k < b.profiles.size(); ++k)
      x.cache.results.emplace(std::make_tuple(b.vehicle, b.lambda, b.profiles[k]),
                              std::move(b.solved[k]));
    ++x.cache.solved_alone[{b.vehicle, b.profiles[0][b.vehicle], b.lambda}];
    b.solved.clear();
  }
}

void SolveQlkAhead(SolveSession& session, const std::vector<QlkRequest>& requests,
                   const std::vector<std::vector<double>>& profiles, int threads,
                   const std::function<bool()>& stop) {
  QlkAhead ahead(session, requests, profiles, threads, stop);
  ahead.Run(threads, stop);
  ahead.Commit();
}

void QlkAheadJob::Add(const QlkRequest& request) {
  for (const QlkRequest& r : requests_)
    if (r.vehicle == request.vehicle && r.lambda == request.lambda) return;
  requests_.push_back(request);
}

void QlkAheadJob::Run(SolveSession& session, const std::vector<std::vector<double>>& combinations,
                      int threads, const std::function<bool()>& stop) {
  SolveQlkAhead(session, requests_, combinations, threads, stop);
}

namespace {

// QlkAhead's three steps as a job beside the others
class QlkBeside : public AheadJob::Beside {
 public:
  QlkBeside(SolveSession& session, const std::vector<QlkRequest>& requests,
            const std::vector<std::vector<double>>& combinations, int threads,
            const std::function<bool()>& stop)
      : ahead_(session, requests, combinations, threads, stop) {}
  void Compute(int threads, const std::function<bool()>& stop) override {
    ahead_.Run(threads, stop);
  }
  void Commit() override { ahead_.Commit(); }

 private:
  QlkAhead ahead_;
};

}  // namespace

std::unique_ptr<AheadJob::Beside> QlkAheadJob::PrepareBeside(
    SolveSession& session, const std::vector<std::vector<double>>& combinations, int threads,
    const std::function<bool()>& stop) {
  return std::make_unique<QlkBeside>(session, requests_, combinations, threads, stop);
}

}  // namespace gdch
