#include "core/base/index_arena.h"

#include <doctest/doctest.h>

#include <random>
#include <vector>

namespace gdch {
namespace {

TEST_CASE("index arena: every stored run reads back unchanged while later runs are stored") {
  // runs of 0 to 40 ints and a few larger than the largest block, so blocks fill, grow
  // and are allocated for one run alone; every span must still read its run at the end
  std::mt19937_64 rng(5);
  IndexArena arena;
  std::vector<std::vector<int>> runs;
  std::vector<IndexSpan> spans;
  for (int k = 0; k < 5000; ++k) {
    const size_t size = k % 997 == 0 ? 20000 + rng() % 100 : rng() % 41;
    std::vector<int> run(size);
    for (int& x : run) x = static_cast<int>(rng() % 100000) - 50000;
    spans.push_back(arena.Store(run));
    runs.push_back(run);
  }
  for (size_t k = 0; k < runs.size(); ++k) {
    REQUIRE(spans[k].size() == runs[k].size());
    CHECK(spans[k] == runs[k]);
    CHECK(spans[k].ToVector() == runs[k]);
    CHECK(spans[k].empty() == runs[k].empty());
    if (!runs[k].empty()) CHECK(spans[k].front() == runs[k].front());
  }
  // equality between spans compares contents, not places
  const IndexSpan a = arena.Store(std::vector<int>{1, 2, 3});
  const IndexSpan b = arena.Store(std::vector<int>{1, 2, 3});
  CHECK(a == b);
  CHECK(a != arena.Store(std::vector<int>{1, 2}));
  CHECK(IndexSpan() == std::vector<int>{});
}

}  // namespace
}  // namespace gdch
