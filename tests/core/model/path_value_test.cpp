// The value rules over the horizon, against the weights each one states (docs/models.md).
#include <doctest/doctest.h>

#include "core/model/path_value.h"

namespace gdch {
namespace {

GameSettings ThreeLevels(GameSettings::ValueMode mode, double discount = 1.0) {
  GameSettings g;
  g.dt_p_s = 2.0;
  g.dt_h_s = 6.0;
  g.value_mode = mode;
  g.discount = discount;
  return g;
}

// the value of a path of steps with safety s0, s1, s2 and continuation safety sc (progress
// 0.5 throughout, type -1 so that the combined utility is 1 + progress everywhere but the
// dead end): backward induction through the rule
PathValue PathOf(const ValueRule& rule, const double (&s)[3], double sc) {
  PathValue v = rule.Leaf(s[2], 0.5, sc, 0.5);
  v = rule.Step(s[1], 0.5, v, 1);
  return rule.Step(s[0], 0.5, v, 0);
}

TEST_CASE("value rules: the discounted mean, and the authors' recursive halving") {
  const double s[3] = {0.2, 0.4, 0.6};
  const double sc = 1.0;
  // combine_steps at delta = 1: a plain mean of four terms
  const ValueRule mean(ThreeLevels(GameSettings::ValueMode::kCombineSteps), -1.0);
  CHECK(PathOf(mean, s, sc).safety == doctest::Approx((0.2 + 0.4 + 0.6 + 1.0) / 4));
  // at delta = 0.5: (s0 + s1/2 + s2/4 + sc/8) / (1 + 1/2 + 1/4 + 1/8)
  const ValueRule discounted(ThreeLevels(GameSettings::ValueMode::kCombineSteps, 0.5), -1.0);
  CHECK(PathOf(discounted, s, sc).safety ==
        doctest::Approx((0.2 + 0.4 / 2 + 0.6 / 4 + 1.0 / 8) / (1 + 0.5 + 0.25 + 0.125)));
  // authors_recursive: each step averaged with its child, so 1/2, 1/4, 1/8 and 1/8
  const ValueRule halving(ThreeLevels(GameSettings::ValueMode::kAuthorsRecursive), -1.0);
  const PathValue v = PathOf(halving, s, sc);
  CHECK(v.safety == doctest::Approx(0.2 / 2 + 0.4 / 4 + 0.6 / 8 + 1.0 / 8));
  CHECK(v.progress == doctest::Approx(0.5));
  // combined per step: with type -1 every step's combined utility is 1.5
  CHECK(v.score == doctest::Approx(1.5));
  CHECK(halving.combines_steps());
  // the leaf alone: (step + continuation) / 2 under both per-step rules
  CHECK(halving.LeafSafety(0.6, 1.0) == doctest::Approx(0.8));
  CHECK(mean.LeafSafety(0.6, 1.0) == doctest::Approx(0.8));
  // with a type of 0.3 the first step (safety 0.2) combines to its safety: 0.2 / 2 + 1.5 / 2
  const ValueRule typed(ThreeLevels(GameSettings::ValueMode::kAuthorsRecursive), 0.3);
  CHECK(PathOf(typed, s, sc).score == doctest::Approx(0.2 / 2 + 1.5 / 4 + 1.5 / 8 + 1.5 / 8));
}

}  // namespace
}  // namespace gdch
