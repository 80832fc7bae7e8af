// The packed gap kernel against the plain one, and the tree's use of it (issue 9).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/geom/footprint.h"
#include "core/io/scenario_json.h"
#include "core/tree/game_tree.h"
#include "core/tree/packed_samples.h"
#include "core/tree/sample_gap.h"
#include "core/utility/safety_curve.h"

using namespace gdch;

namespace {

// a smooth random motion: position, heading and speed drift from a random start
std::vector<TrajectorySample> RandomMotion(std::mt19937_64& rng, size_t samples, double spread_m) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<TrajectorySample> out(samples);
  double x = spread_m * u(rng), y = spread_m * u(rng), h = 3.14159 * u(rng), v = 5.0 + 5.0 * u(rng);
  for (size_t k = 0; k < samples; ++k) {
    h += 0.1 * u(rng);
    v = std::max(0.0, v + 0.5 * u(rng));
    x += 0.1 * v * std::cos(h);
    y += 0.1 * v * std::sin(h);
    out[k].t_s = 0.1 * (k + 1);
    out[k].x_m = x;
    out[k].y_m = y;
    out[k].heading_rad = h;
    out[k].cos_heading = std::cos(h);
    out[k].sin_heading = std::sin(h);
  }
  return out;
}

}  // namespace

TEST_CASE(
    "packed gap kernel: the same gap and centre distance bit for bit, or far only when every "
    "sample is beyond the distance") {
  std::mt19937_64 rng(11);
  VehicleDef va, vb;
  vb.length_m = 5.2;
  vb.width_m = 2.0;
  const double radii =
      0.5 * std::hypot(va.length_m, va.width_m) + 0.5 * std::hypot(vb.length_m, vb.width_m);
  CHECK(CircumRadii(va, vb) == radii);
  // every trial's pair is appended to the same two stores, so sequences are read at offsets
  PackedSamples pa, pb;
  int far = 0, exact = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    // mostly equal lengths (the tree's case), a tenth of the pairs one or a few samples apart
    const size_t samples = 1 + rng() % 61;
    const size_t other = trial % 10 == 0 ? 1 + rng() % 61 : samples;
    const double spread = trial % 3 == 0 ? 40.0 : trial % 3 == 1 ? 12.0 : 5.0;
    const auto a = RandomMotion(rng, samples, spread), b = RandomMotion(rng, other, spread);
    pa.Add(a);
    pb.Add(b);
    REQUIRE(pa.samples(trial) == static_cast<int>(samples));
    REQUIRE(pa.chunks(trial) == static_cast<int>((samples + 4) / 5));
    const SampleGap plain = MinGapOverSamples(a, va, b, vb);
    for (const bool centre_kind : {false, true}) {
      const double far_m = centre_kind ? 30.0 : 7.0;
      const BoundedGap g = MinGapPacked(pa, trial, va, pb, trial, vb, far_m, centre_kind, radii);
      if (g.far) {
        ++far;
        // far is a promise about every sample: no centre distance (less the radii) below far_m
        CHECK((centre_kind ? plain.centre : plain.centre - radii) >= far_m);
        if (!centre_kind) CHECK(plain.gap >= far_m);
      } else {
        ++exact;
        CHECK(g.exact.gap == plain.gap);
        CHECK(g.exact.centre == plain.centre);
      }
    }
  }
  // both branches were exercised
  CHECK(far > 500);
  CHECK(exact > 500);
}

TEST_CASE("packed samples: runs and chunk boxes hold the sequence") {
  std::mt19937_64 rng(5);
  PackedSamples p;
  p.Add({});
  const auto s = RandomMotion(rng, 12, 10.0);
  p.Add(s);
  REQUIRE(p.size() == 2);
  CHECK(p.samples(0) == 0);
  CHECK(p.chunks(0) == 0);
  REQUIRE(p.samples(1) == 12);
  REQUIRE(p.chunks(1) == 3);
  for (int k = 0; k < 12; ++k) {
    CHECK(p.x(1)[k] == s[k].x_m);
    CHECK(p.y(1)[k] == s[k].y_m);
    CHECK(p.cos(1)[k] == s[k].cos_heading);
    CHECK(p.sin(1)[k] == s[k].sin_heading);
    const ChunkBox& b = p.boxes(1)[k / 5];
    CHECK(b.min_x <= s[k].x_m);
    CHECK(b.max_x >= s[k].x_m);
    CHECK(b.min_y <= s[k].y_m);
    CHECK(b.max_y >= s[k].y_m);
  }
  // the last chunk's box is spanned by its two samples alone
  CHECK(p.boxes(1)[2].min_x == std::min(s[10].x_m, s[11].x_m));
  CHECK(p.boxes(1)[2].max_y == std::max(s[10].y_m, s[11].y_m));
  // an empty sequence against another: no samples, no gap
  const BoundedGap g = MinGapPacked(p, 0, VehicleDef{}, p, 1, VehicleDef{}, 7.0, false, 4.8);
  CHECK_FALSE(g.far);
  CHECK(std::isinf(g.exact.gap));
}

TEST_CASE(
    "saturation distance: u_s rounds to 1 in single precision from there on, and not just before") {
  for (const SafetyPreset preset : {SafetyPreset::kLogistic, SafetyPreset::kAuthorsErf}) {
    SafetyCurveConfig config;
    config.preset = preset;
    const SafetyCurve curve(config, 0.1);
    const double d = curve.SaturationDistance();
    REQUIRE(std::isfinite(d));
    for (double x = d; x < d + 1000.0; x += 0.37) CHECK(static_cast<float>(curve(x)) == 1.0f);
    CHECK(static_cast<float>(curve(d - 0.05)) < 1.0f);
  }
  // a curve that never gets there within 10 km prunes nothing
  SafetyCurveConfig flat;
  flat.logistic_steepness_per_m = 1e-4;
  CHECK(std::isinf(SafetyCurve(flat, 0.1).SaturationDistance()));
}

TEST_CASE("tree: gaps skipped as far are computed on demand and equal the plain kernel's") {
  const Scenario s = LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/lt.json");
  const GameTree tree(s, 1);
  const int last = tree.levels() - 1;
  const VehicleLattice& l0 = tree.lattice(0);
  const VehicleLattice& l1 = tree.lattice(1);
  int far = 0;
  for (int a = l0.level_trajectory_begin(last);
       a < l0.level_trajectory_begin(last) + l0.level_trajectory_count(last); a += 7) {
    for (int b = l1.level_trajectory_begin(last);
         b < l1.level_trajectory_begin(last) + l1.level_trajectory_count(last); b += 5) {
      const SampleGap step = MinGapOverSamples(l0.trajectories()[a].step, s.vehicles[0],
                                               l1.trajectories()[b].step, s.vehicles[1]);
      const SampleGap cont =
          MinGapOverSamples(l0.continuation(a), s.vehicles[0], l1.continuation(b), s.vehicles[1]);
      CHECK(tree.PairGap(last, 0, 1, a, b) == static_cast<float>(step.gap));
      CHECK(tree.PairGap(last, 1, 0, b, a) == static_cast<float>(step.gap));
      CHECK(tree.PairContinuationGap(0, 1, a, b) == static_cast<float>(cont.gap));
      CHECK(tree.PairSafety(last, 0, 1, a, b) == static_cast<float>(tree.safety_curve()(step.gap)));
      far += step.gap > tree.safety_curve().SaturationDistance() + 5.0;
    }
  }
  CHECK(far >
        100);  // many pairs lie beyond the saturation distance, where the builder may skip them
}
