#include "core/base/bootstrap.h"

#include <algorithm>
#include <cmath>

namespace gdch {

namespace {

// a uniform index in [0, n) from the generator's raw bits (no library distribution, so the
// draws are the same with every standard library)
size_t UniformIndex(std::mt19937_64& rng, size_t n) {
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;  // values at or above it are redrawn
  uint64_t x;
  do x = rng();
  while (x >= limit);
  return static_cast<size_t>(x % n);
}

// the mean at nearest rank ceil(B p) (1-based) of the sorted means
double NearestRank(const std::vector<double>& sorted, double p) {
  const size_t B = sorted.size();
  size_t rank = static_cast<size_t>(std::ceil(static_cast<double>(B) * p - 1e-9));
  rank = std::clamp<size_t>(rank, 1, B);
  return sorted[rank - 1];
}

}  // namespace

ConfidenceInterval BootstrapMeanInterval(const std::vector<double>& values, std::mt19937_64& rng,
                                         int resamples, double confidence) {
  const size_t n = values.size();
  if (n == 0) return {};
  if (n == 1 || resamples < 1) return {values[0], values[0]};
  std::vector<double> means(static_cast<size_t>(resamples));
  for (double& mean : means) {
    double sum = 0.0;
    for (size_t k = 0; k < n; ++k) sum += values[UniformIndex(rng, n)];
    mean = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  const double a = (1.0 - confidence) / 2.0;
  return {NearestRank(means, a), NearestRank(means, 1.0 - a)};
}

uint64_t SeedFromText(const std::string& text) {
  uint64_t h = 0xcbf29ce484222325ull;  // (FNV-1a 64: offset basis and prime)
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

}  // namespace gdch
