// How the solving-ahead functions split solvers into tasks that solve several types at once.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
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

/// Builds the solvers of `todo` on `threads` threads, one task per group of GroupForSolveMany:
/// build(t, group) returns the solvers of group t's requests (SolveMany, in the group's
/// order), then keep(request, solver) takes each on the calling thread, group by group. A
/// group `stop` skipped keeps nothing.
template <typename Solver, typename Request, typename Build, typename Keep>
void BuildSolversInGroups(const std::vector<Request>& todo, int threads,
                          const std::function<bool()>& stop, Build build, Keep keep) {
  const std::vector<std::vector<size_t>> groups = GroupForSolveMany(todo, threads);
  std::vector<std::vector<std::unique_ptr<Solver>>> built(groups.size());
  ParallelFor(groups.size(), threads, [&](size_t t, int) { built[t] = build(t, groups[t]); }, stop);
  for (size_t t = 0; t < groups.size(); ++t)
    for (size_t k = 0; k < built[t].size(); ++k) keep(todo[groups[t][k]], std::move(built[t][k]));
}

/// Calls solve(level, node) at every node of the levels below `top_level` and down to the
/// root, bottom-up (a node's value needs its children's): a solver's backward induction above
/// what it solved already. With top_level = tree.levels(), the whole tree.
template <typename Tree, typename Solve>
void SolveLevelsBottomUp(const Tree& tree, int top_level, Solve solve) {
  for (int level = top_level - 1; level >= 0; --level)
    for (int64_t node = 0; node < tree.node_count(level); ++node) solve(level, node);
}

}  // namespace gdch
