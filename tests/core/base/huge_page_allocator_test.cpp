#include "core/base/huge_page_allocator.h"

#include <doctest/doctest.h>

#include <cstdint>
#include <numeric>
#include <vector>

using gdch::HugePageAllocator;

TEST_CASE("huge-page allocator: small and large vectors hold their values") {
  // below half a huge page the allocator is operator new; from there on, a block aligned to
  // 2 MiB; growth across the threshold copies the values
  std::vector<float, HugePageAllocator<float>> v;
  const size_t large = HugePageAllocator<float>::kHugePageBytes / sizeof(float) * 3 + 17;
  for (size_t k = 0; k < large; ++k) v.push_back(static_cast<float>(k % 1000));
  REQUIRE(v.size() == large);
  CHECK(reinterpret_cast<uintptr_t>(v.data()) % HugePageAllocator<float>::kHugePageBytes == 0);
  bool all = true;
  for (size_t k = 0; k < large; ++k) all = all && v[k] == static_cast<float>(k % 1000);
  CHECK(all);
  // assign, copy and shrink go through the same allocator
  std::vector<float, HugePageAllocator<float>> copy = v;
  CHECK(copy == v);
  copy.assign(10, 1.0f);
  copy.shrink_to_fit();
  CHECK(std::accumulate(copy.begin(), copy.end(), 0.0f) == 10.0f);
  std::vector<double, HugePageAllocator<double>> small(5, 2.5);
  CHECK(small[4] == 2.5);
  // just at the threshold: aligned too
  std::vector<char, HugePageAllocator<char>> half(HugePageAllocator<char>::kMinBytes, 'x');
  CHECK(reinterpret_cast<uintptr_t>(half.data()) % HugePageAllocator<char>::kHugePageBytes == 0);
  CHECK(half.back() == 'x');
}
