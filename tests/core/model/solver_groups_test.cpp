#include "core/model/solver_groups.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <vector>

#include "core/model/level_k.h"

namespace gdch {
namespace {

// every request in exactly one task, each task of one (vehicle, options)
void CheckPartition(const std::vector<LevelKRequest>& requests,
                    const std::vector<std::vector<size_t>>& tasks) {
  std::vector<int> seen(requests.size(), 0);
  for (const std::vector<size_t>& task : tasks) {
    REQUIRE_FALSE(task.empty());
    for (size_t r : task) {
      ++seen[r];
      CHECK(requests[r].vehicle == requests[task.front()].vehicle);
      CHECK(requests[r].options.Tuple() == requests[task.front()].options.Tuple());
    }
  }
  for (int s : seen) CHECK(s == 1);
}

std::vector<size_t> Sizes(const std::vector<std::vector<size_t>>& tasks) {
  std::vector<size_t> out;
  for (const auto& t : tasks) out.push_back(t.size());
  return out;
}

TEST_CASE("solver groups: split until two tasks per thread and largest first") {
  LevelKOptions union_rule;
  union_rule.response = LevelKResponse::kUnion;
  // two vehicles with five types each (LT): 4 tasks on 2 threads, 3 + 2 per vehicle
  std::vector<LevelKRequest> lt;
  for (int v = 0; v < 2; ++v)
    for (double g : {-1.0, -0.5, 0.0, 0.5, 1.0}) lt.push_back({v, g, {}});
  auto tasks = GroupForSolveMany(lt, 2);
  CheckPartition(lt, tasks);
  CHECK(Sizes(tasks) == std::vector<size_t>{3, 3, 2, 2});
  // the halves keep the request order: the first half the larger
  CHECK(tasks[0] == std::vector<size_t>{0, 1, 2});
  CHECK(tasks[1] == std::vector<size_t>{5, 6, 7});
  CHECK(tasks[2] == std::vector<size_t>{3, 4});
  CHECK(tasks[3] == std::vector<size_t>{8, 9});
  // one thread: two tasks already
  CHECK(Sizes(GroupForSolveMany(lt, 1)) == std::vector<size_t>{5, 5});
  // three vehicles on two threads: one halved, the whole ones first
  std::vector<LevelKRequest> ic;
  for (int v = 0; v < 3; ++v)
    for (double g : {-1.0, -0.5, 0.0, 0.5, 1.0}) ic.push_back({v, g, {}});
  tasks = GroupForSolveMany(ic, 2);
  CheckPartition(ic, tasks);
  CHECK(Sizes(tasks) == std::vector<size_t>{5, 5, 3, 2});
  // options split groups too; single requests are never split further
  std::vector<LevelKRequest> mixed = {{0, 0.0, {}}, {0, 0.0, union_rule}, {1, 0.5, {}}};
  tasks = GroupForSolveMany(mixed, 4);
  CheckPartition(mixed, tasks);
  CHECK(tasks.size() == 3);
  CHECK(GroupForSolveMany(std::vector<LevelKRequest>{}, 2).empty());
}

}  // namespace
}  // namespace gdch
