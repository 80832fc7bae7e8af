// QLk solved ahead for many profiles on several threads (the model itself: qlk_model.cpp).
#pragma once

#include <functional>
#include <vector>

#include "core/model/solve_session.h"

namespace gdch {

/// A vehicle playing QLk with precision `lambda`.
struct QlkRequest {
  int vehicle = 0;
  double lambda = 1.0;
};

/// Solves ahead, on `threads` threads (0: one per core), each request's QLk for every profile
/// in `profiles` that the session does not hold yet: the level-0 distributions the profiles
/// need first, then one batch per (request, own type), a thread taking the next batch as it
/// finishes, each with its own buffers. A batch gives every profile the numbers it has solved
/// alone (docs/performance.md), so the results are unchanged; the qlk model then finds them.
/// The session is looked up and filled on the calling thread only. When `stop` returns true
/// the remaining work is skipped; finished batches are kept.
void SolveQlkAhead(SolveSession& session, const std::vector<QlkRequest>& requests,
                   const std::vector<std::vector<double>>& profiles, int threads = 0,
                   const std::function<bool()>& stop = {});

}  // namespace gdch
