// How the solving-ahead functions split solvers into tasks that solve several types at once.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/base/parallel_for.h"

namespace gdch {

/// The requests (each with `vehicle` and `options`) grouped by (vehicle, options), in the
/// order first seen: each group is one task of a SolveMany (level-k, robust), whose members
/// share the last level's edge reads. While there are fewer than two tasks per thread
/// (`threads`, 0: one per core), the largest group is halved (its first half the larger):
/// a few long tasks of unequal length leave a thread idle through the last of them, and a
/// split costs only the shared reads. The tasks come largest first, so that the threads,
/// taking them in order, start the long ones first. Returns each task's request indices.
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
  const size_t wanted = 2 * size_t(ThreadCount(threads));
  while (groups.size() < wanted) {
    auto largest = std::max_element(groups.begin(), groups.end(),
                                    [](const std::vector<size_t>& a, const std::vector<size_t>& b) {
                                      return a.size() < b.size();
                                    });
    if (largest == groups.end() || largest->size() < 2) break;
    const auto middle = largest->begin() + static_cast<std::ptrdiff_t>((largest->size() + 1) / 2);
    std::vector<size_t> second(middle, largest->end());
    largest->erase(middle, largest->end());
    groups.insert(largest + 1, std::move(second));
  }
  std::stable_sort(groups.begin(), groups.end(),
                   [](const std::vector<size_t>& a, const std::vector<size_t>& b) {
                     return a.size() > b.size();
                   });
  return groups;
}

}  // namespace gdch
