// QLk solved ahead for many profiles on several threads (the model itself: qlk_model.cpp).
#pragma once

#include <functional>
#include <memory>
#include <tuple>
#include <vector>

#include "core/model/ahead_work.h"
#include "core/model/solve_session.h"

namespace gdch {

/// qlk's options; the field is the option of the same name (docs/models.md).
struct QlkOptions {
  double lambda = 1.0;  // the quantal response's precision

  /// The fields as a comparable value (cache keys).
  auto Tuple() const { return std::make_tuple(lambda); }
};

/// A vehicle playing QLk with precision `lambda`.
struct QlkRequest {
  int vehicle = 0;
  double lambda = 1.0;
};

/// Solves ahead, on `threads` threads (0: one per core), each request's QLk for every profile
/// in `profiles` that the session does not hold yet: the level-0 distributions the profiles
/// need first, then one batch per (request, own type), a request's batches solved together in
/// increasing own type (one task, or a few when more threads than requests would idle), each
/// thread with its own buffers. A batch gives every profile the numbers it has solved alone
/// (docs/performance.md), so the results are unchanged; the qlk model then finds them.
/// The session is looked up and filled on the calling thread only (QlkAhead splits the work
/// off). When `stop` returns true the remaining work is skipped; finished batches are kept.
void SolveQlkAhead(SolveSession& session, const std::vector<QlkRequest>& requests,
                   const std::vector<std::vector<double>>& profiles, int threads = 0,
                   const std::function<bool()>& stop = {});

/// SolveQlkAhead in three steps, so that its work can overlap other work on the same session
/// (PrepareRuns): the constructor looks the session up, reserves the slots the work fills and
/// fills the best-case step safety the level-0 agents read (on the session's thread, that
/// filling on `threads` threads), Run computes (on any one thread at a time, `threads` threads
/// of its own; it reads that step safety and writes QLk's own slots, and nothing else of the
/// session, while nothing else writes either), and Commit keeps the results in the session
/// (on the session's thread, after Run). SolveQlkAhead is the three in a row. `stop` as
/// SolveQlkAhead's.
class QlkAhead {
 public:
  QlkAhead(SolveSession& session, const std::vector<QlkRequest>& requests,
           const std::vector<std::vector<double>>& profiles, int threads = 0,
           const std::function<bool()>& stop = {});
  ~QlkAhead();
  QlkAhead(const QlkAhead&) = delete;
  QlkAhead& operator=(const QlkAhead&) = delete;
  /// The work, on `threads` threads (0: one per core); `stop` as SolveQlkAhead's.
  void Run(int threads, const std::function<bool()>& stop = {});
  /// Keeps what Run solved (nothing when Run was not called or stopped before a batch).
  void Commit();

 private:
  struct Batch;
  struct State;
  std::unique_ptr<State> state_;
};

/// The QLk distributions of every vehicle playing qlk solved ahead (SolveQlkAhead), beside
/// the other jobs where there are threads to spare (QlkAhead).
class QlkAheadJob : public AheadJob {
 public:
  /// Asks for `request` (once, however often it is asked for).
  void Add(const QlkRequest& request);
  void Run(SolveSession& session, const std::vector<std::vector<double>>& combinations,
           int threads, const std::function<bool()>& stop) override;
  std::unique_ptr<Beside> PrepareBeside(SolveSession& session,
                                        const std::vector<std::vector<double>>& combinations,
                                        int threads, const std::function<bool()>& stop) override;

 private:
  std::vector<QlkRequest> requests_;
};

}  // namespace gdch
