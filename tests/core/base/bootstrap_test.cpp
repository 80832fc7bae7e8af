// Percentile bootstrap intervals against an exact enumeration of every resample, and the
// intervals of sweep summaries and match tables.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/base/bootstrap.h"
#include "core/sim/sweep.h"

namespace gdch {
namespace {

// the exact bootstrap distribution of the mean: every one of the n^n resamples, sorted
std::vector<double> EveryResampleMean(const std::vector<double>& values) {
  const size_t n = values.size();
  std::vector<size_t> pick(n, 0);
  std::vector<double> means;
  while (true) {
    double sum = 0.0;
    for (size_t k = 0; k < n; ++k) sum += values[pick[k]];
    means.push_back(sum / static_cast<double>(n));
    size_t k = 0;
    while (k < n && ++pick[k] == n) pick[k++] = 0;
    if (k == n) break;
  }
  std::sort(means.begin(), means.end());
  return means;
}

TEST_CASE("bootstrap: the interval of a fixed sample equals the exact resampling distribution's") {
  // five games, three matched: the resampled mean is k/5 with k ~ Binomial(5, 0.6), so
  // P(mean <= 0) = 0.010 and P(mean <= 0.2) = 0.087 put the 2.5 % point at 0.2, and
  // P(mean <= 0.8) = 0.922 puts the 97.5 % point at 1
  const std::vector<double> sample = {0, 1, 1, 0, 1};
  const std::vector<double> exact = EveryResampleMean(sample);
  REQUIRE(exact.size() == 3125);
  const double exact_low = exact[static_cast<size_t>(std::ceil(3125 * 0.025)) - 1];
  const double exact_high = exact[static_cast<size_t>(std::ceil(3125 * 0.975)) - 1];
  CHECK(exact_low == doctest::Approx(0.2));
  CHECK(exact_high == doctest::Approx(1.0));
  std::mt19937_64 rng(7);
  const ConfidenceInterval ci = BootstrapMeanInterval(sample, rng, 20000);
  CHECK(ci.low == doctest::Approx(exact_low));
  CHECK(ci.high == doctest::Approx(exact_high));
}

TEST_CASE("bootstrap: a large sample's interval is the mean plus or minus 1.96 standard errors") {
  std::vector<double> sample;
  std::mt19937_64 draw(3);
  for (int k = 0; k < 400; ++k) sample.push_back(static_cast<double>(draw() % 1000) / 1000.0);
  double mean = 0.0, var = 0.0;
  for (double x : sample) mean += x;
  mean /= sample.size();
  for (double x : sample) var += (x - mean) * (x - mean);
  const double se = std::sqrt(var / sample.size()) / std::sqrt(static_cast<double>(sample.size()));
  std::mt19937_64 rng(11);
  const ConfidenceInterval ci = BootstrapMeanInterval(sample, rng, 4000);
  CHECK(ci.low == doctest::Approx(mean - 1.96 * se).epsilon(0.01));
  CHECK(ci.high == doctest::Approx(mean + 1.96 * se).epsilon(0.01));
}

TEST_CASE("bootstrap: degenerate samples, determinism, the seed from a text") {
  std::mt19937_64 rng(1);
  const ConfidenceInterval none = BootstrapMeanInterval({}, rng);
  CHECK((none.low == 0.0 && none.high == 0.0));
  const ConfidenceInterval one = BootstrapMeanInterval({0.25}, rng);
  CHECK((one.low == 0.25 && one.high == 0.25));
  const ConfidenceInterval same = BootstrapMeanInterval({1, 1, 1}, rng);
  CHECK((same.low == 1.0 && same.high == 1.0));
  std::mt19937_64 a(5), b(5);
  const ConfidenceInterval x = BootstrapMeanInterval({0, 0.5, 1, 0.2}, a);
  const ConfidenceInterval y = BootstrapMeanInterval({0, 0.5, 1, 0.2}, b);
  CHECK((x.low == y.low && x.high == y.high));
  // FNV-1a's published 64-bit values
  CHECK(SeedFromText("") == 0xcbf29ce484222325ull);
  CHECK(SeedFromText("a") == 0xaf63dc4c8601ec8cull);
}

SweepRow Row(int state, double type, double success, double crash) {
  SweepRow r;
  r.scenario = "pp";
  r.population = "l1";
  r.state = state;
  r.types = {type, 0.0};
  r.success = success;
  r.crash = crash;
  return r;
}

TEST_CASE("sweep summary: intervals over (type combination, state) cells, in any row order") {
  // two cells, success 0 and 1: resampled means 0, 0.5, 1 with probabilities 1/4, 1/2, 1/4,
  // so the 95 % interval is [0, 1]; crash 0 everywhere: [0, 0]
  std::vector<SweepRow> rows = {Row(0, -0.5, 0.0, 0.0), Row(0, 0.5, 1.0, 0.0)};
  const std::vector<SummaryRow> s = Summarize(rows);
  REQUIRE(s.size() == 1);
  CHECK(s[0].mean_success == 0.5);
  CHECK(s[0].success_ci_low == 0.0);
  CHECK(s[0].success_ci_high == 1.0);
  CHECK(s[0].crash_ci_low == 0.0);
  CHECK(s[0].crash_ci_high == 0.0);
  // forty cells: the interval holds the mean, lies in [0, 1], and does not depend on the rows'
  // order (shards merged in another order give the same summary)
  rows.clear();
  for (int state = 0; state < 8; ++state)
    for (int t = 0; t < 5; ++t)
      rows.push_back(Row(state, -1.0 + 0.5 * t, (state * 7 + t * 3) % 10 / 10.0,
                         (state + t) % 4 == 0 ? 1.0 : 0.0));
  const SummaryRow ordered = Summarize(rows)[0];
  std::reverse(rows.begin(), rows.end());
  const SummaryRow reversed = Summarize(rows)[0];
  CHECK(ordered.success_ci_low <= ordered.mean_success);
  CHECK(ordered.success_ci_high >= ordered.mean_success);
  CHECK(ordered.success_ci_low > 0.0);
  CHECK(ordered.success_ci_high < 1.0);
  CHECK(ordered.crash_ci_low <= ordered.crash_rate);
  CHECK(ordered.crash_ci_high >= ordered.crash_rate);
  CHECK(ordered.success_ci_low == reversed.success_ci_low);
  CHECK(ordered.success_ci_high == reversed.success_ci_high);
  CHECK(ordered.crash_ci_high == reversed.crash_ci_high);
}

}  // namespace
}  // namespace gdch
