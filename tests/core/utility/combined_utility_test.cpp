#include <doctest/doctest.h>

#include <vector>

#include "core/utility/combined_utility.h"
#include "tests/core/test_util.h"

using namespace gdch;

TEST_CASE("progress is the distance share, capped at 1") {
  CHECK(ProgressUtility(8.5, 17.0) == doctest::Approx(0.5));
  CHECK(ProgressUtility(30.0, 17.0) == 1.0);
  CHECK(ProgressUtility(0.0, 17.0) == 0.0);
}

TEST_CASE("lexicographic aggregation ranks safe-enough actions above unsafe ones") {
  // a just-unsafe fast action (u_s 0.4) and a safe slow one (u_p 0.1), gamma 0.5: the
  // paper's literal form misranks them (docs/paper-notes.md, "Utilities")
  const double just_unsafe = CombinedUtility(0.4, 1.0, 0.5, Aggregation::kLexicographic);
  const double safe_slow = CombinedUtility(0.9, 0.1, 0.5, Aggregation::kLexicographic);
  CHECK(just_unsafe == doctest::Approx(0.4));
  CHECK(safe_slow == doctest::Approx(1.1));
  CHECK(safe_slow > just_unsafe);
  // the paper's literal scalar ranks them the other way round
  CHECK(CombinedUtility(0.4, 1.0, 0.5, Aggregation::kThresholdScalar) == doctest::Approx(0.4));
  CHECK(CombinedUtility(0.9, 0.1, 0.5, Aggregation::kThresholdScalar) == doctest::Approx(0.1));
  // at the threshold itself safety still rules (progress counts only when u_s > gamma)
  CHECK(CombinedUtility(0.5, 1.0, 0.5, Aggregation::kLexicographic) == 0.5);
  CHECK(CombinedUtility(0.5, 1.0, 0.5, Aggregation::kThresholdScalar) == 0.5);
  // among safe-enough actions more progress is better; among unsafe, more safety
  CHECK(CombinedUtility(0.8, 0.6, 0.0, Aggregation::kLexicographic) > CombinedUtility(0.95, 0.5, 0.0, Aggregation::kLexicographic));
  CHECK(CombinedUtility(-0.2, 1.0, 0.0, Aggregation::kLexicographic) > CombinedUtility(-0.6, 1.0, 0.0, Aggregation::kLexicographic));
}

TEST_CASE("horizon value: discounted mean with the continuation") {
  const double u[] = {1.0, 0.0};
  // (1 + 0.5 * 0 + 0.25 * 1) / (1 + 0.5 + 0.25)
  CHECK(HorizonValue(u, 2, 1.0, 0.5) == doctest::Approx(1.25 / 1.75));
  CHECK(HorizonValue(u, 2, 1.0, 1.0) == doctest::Approx(2.0 / 3.0));
  CHECK(TailWeight(3, 0.5) == doctest::Approx(1.75));
}

TEST_CASE("backward induction reproduces the horizon value on random sequences") {
  auto rng = test::Rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const int steps = 1 + trial % 5;
    const double delta = test::Uniform(rng, 0.3, 1.0);
    std::vector<double> u(steps);
    for (double& x : u) x = test::Uniform(rng, -1.0, 2.0);
    const double cont = test::Uniform(rng, -1.0, 2.0);
    // from the leaf: the continuation alone is one term
    double value = cont;
    int terms = 1;
    for (int k = steps - 1; k >= 0; --k) {
      value = BackupValue(u[k], value, terms, delta);
      ++terms;
    }
    CHECK(value == doctest::Approx(HorizonValue(u.data(), steps, cont, delta)));
    // the value stays within the range of the step utilities
    CHECK(value >= -1.0 - 1e-12);
    CHECK(value <= 2.0 + 1e-12);
  }
}

TEST_CASE("aggregation order: combining per step differs from combining the sums") {
  // two steps (u_s, u_p) = (0.9, 1) and (0.2, 1), no continuation weight difference, gamma 0.5
  const double gamma = 0.5;
  const double per_step[] = {CombinedUtility(0.9, 1.0, gamma, Aggregation::kLexicographic),
                             CombinedUtility(0.2, 1.0, gamma, Aggregation::kLexicographic)};
  const double combine_then_average = HorizonValue(per_step, 2, per_step[1], 1.0);
  // the other reading: average safety and progress first, then combine once
  const double mean_safety = (0.9 + 0.2 + 0.2) / 3.0, mean_progress = 1.0;
  const double average_then_combine = CombinedUtility(mean_safety, mean_progress, gamma, Aggregation::kLexicographic);
  CHECK(combine_then_average == doctest::Approx((2.0 + 0.2 + 0.2) / 3.0));
  CHECK(average_then_combine == doctest::Approx(mean_safety));
  CHECK(combine_then_average != doctest::Approx(average_then_combine));
}
