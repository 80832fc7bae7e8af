// How the solving-ahead functions split solvers into tasks that solve several types at once.
#pragma once

#include <cstddef>
#include <vector>

#include "core/base/parallel_for.h"

namespace gdch {

/// The requests (each with `vehicle` and `options`) grouped by (vehicle, options), in the
/// order first seen: each group is one task of a SolveMany (level-k, robust), whose members
/// share the last level's edge reads. When the groups do not divide evenly over `threads`
/// threads (0: one per core), each group is halved (its first half the larger), so that no
/// thread idles through a whole last round. Returns each group's request indices.
template <typename Request>
std::vector<std::vector<size_t>> GroupForSolveMany(const std::vector<Request>& requests,
                                                   int threads) {
  std::vector<std::vector<size_t>> groups;
  for (size_t r = 0; r < requests.size(); ++r) {
    std::vector<size_t>* group = nullptr;
    for (std::vector<size_t>& g : groups) {
      const Request& first = requests[g.front()];
      if (first.vehicle == requests[r].vehicle &&
          first.options.Tuple() == requests[r].options.Tuple())
        group = &g;
    }
    if (group)
      group->push_back(r);
    else
      groups.push_back({r});
  }
  if (groups.size() % size_t(ThreadCount(threads)) == 0) return groups;
  std::vector<std::vector<size_t>> halves;
  for (const std::vector<size_t>& g : groups) {
    const auto middle = g.begin() + static_cast<std::ptrdiff_t>((g.size() + 1) / 2);
    halves.emplace_back(g.begin(), middle);
    if (middle != g.end()) halves.emplace_back(middle, g.end());
  }
  return halves;
}

}  // namespace gdch
