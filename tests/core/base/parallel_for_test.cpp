#include "core/base/parallel_for.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

using gdch::ParallelFor;

TEST_CASE("parallel for: every index once, on the threads asked for") {
  for (int threads : {0, 1, 2, 3}) {
    std::vector<std::atomic<int>> hits(1000);
    const size_t slots = std::max<size_t>(8, std::thread::hardware_concurrency());
    std::vector<std::atomic<int>> by_worker(slots);
    ParallelFor(hits.size(), threads, [&](size_t k, int worker) {
      ++hits[k];
      REQUIRE(worker >= 0);
      REQUIRE(size_t(worker) < slots);
      ++by_worker[size_t(worker)];
    });
    bool once = true;
    for (const auto& h : hits) once = once && h == 1;
    CHECK(once);
    int total = 0;
    for (const auto& w : by_worker) total += w;
    CHECK(total == 1000);
    // a worker index names one of the threads asked for (0: one per core)
    if (threads > 0)
      for (size_t w = size_t(threads); w < by_worker.size(); ++w) CHECK(by_worker[w] == 0);
  }
  // nothing to do, nothing called
  ParallelFor(0, 2, [](size_t, int) { FAIL("called"); });
}

TEST_CASE("parallel for: a task's exception reaches the caller, and stop skips the rest") {
  // on two threads the exception reaches the caller; on one, nothing runs after it
  CHECK_THROWS_AS(ParallelFor(500, 2,
                              [](size_t k, int) {
                                if (k == 7) throw std::runtime_error("task 7");
                              }),
                  std::runtime_error);
  int ran = 0;
  CHECK_THROWS_AS(ParallelFor(500, 1,
                              [&](size_t k, int) {
                                ++ran;
                                if (k == 7) throw std::runtime_error("task 7");
                              }),
                  std::runtime_error);
  CHECK(ran == 8);
  // stop is asked before every index: each thread runs at most one task after it turns true
  for (int threads : {1, 2}) {
    std::atomic<int> done{0};
    ParallelFor(
        500, threads, [&](size_t, int) { ++done; }, [&] { return done >= 20; });
    CHECK(done >= 20);
    CHECK(done <= 20 + threads - 1);
  }
}
