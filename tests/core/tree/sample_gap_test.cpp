// The packed gap kernel against the plain one, and the tree's use of it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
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
      // far exactly when the nearest pair of same-chunk boxes says so (every box read: the
      // kernel may stop early, never decide otherwise)
      double nearest = std::numeric_limits<double>::infinity();
      const int chunks = std::min(pa.chunks(trial), pb.chunks(trial));
      for (int c = 0; c < chunks; ++c) {
        const ChunkBox &x = pa.boxes(trial)[c], &y = pb.boxes(trial)[c];
        const double dx = std::max({0.0, x.min_x - y.max_x, y.min_x - x.max_x});
        const double dy = std::max({0.0, x.min_y - y.max_y, y.min_y - x.max_y});
        nearest = std::min(nearest, std::hypot(dx, dy));
      }
      const double bound = std::max(0.0, nearest - 1e-9) - (centre_kind ? 0.0 : radii);
      // (hypot and the kernel's square root of the sum may differ in the last bit)
      if (std::abs(bound - far_m) > 1e-12) CHECK(g.far == (bound >= far_m));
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
  // the sequence's bounds are its centres' extremes, exactly
  double min_x = s[0].x_m, max_x = s[0].x_m, min_y = s[0].y_m, max_y = s[0].y_m;
  for (const auto& sample : s) {
    min_x = std::min(min_x, sample.x_m);
    max_x = std::max(max_x, sample.x_m);
    min_y = std::min(min_y, sample.y_m);
    max_y = std::max(max_y, sample.y_m);
  }
  CHECK(p.bounds(1).min_x == min_x);
  CHECK(p.bounds(1).max_x == max_x);
  CHECK(p.bounds(1).min_y == min_y);
  CHECK(p.bounds(1).max_y == max_y);
  // the last chunk's box is spanned by its two samples alone
  CHECK(p.boxes(1)[2].min_x == std::min(s[10].x_m, s[11].x_m));
  CHECK(p.boxes(1)[2].max_y == std::max(s[10].y_m, s[11].y_m));
  // an empty sequence against another: no samples, no gap
  const BoundedGap g = MinGapPacked(p, 0, VehicleDef{}, p, 1, VehicleDef{}, 7.0, false, 4.8);
  CHECK_FALSE(g.far);
  CHECK(std::isinf(g.exact.gap));
}

TEST_CASE("distinct packing: equal sequences share one packed copy, any differing bit does not") {
  std::mt19937_64 rng(11);
  const auto a = RandomMotion(rng, 12, 10.0);
  const auto b = RandomMotion(rng, 12, 10.0);
  // a's copy differing only in what the kernel does not read (time, arc length, speed)
  auto a_unread = a;
  for (TrajectorySample& x : a_unread) {
    x.t_s += 1.0;
    x.s_m += 3.0;
    x.v_mps += 0.5;
    x.heading_rad += 6.283185307179586;
  }
  // one bit off in one read field of one sample, each field in turn
  auto a_x = a, a_y = a, a_cos = a, a_sin = a;
  a_x[7].x_m = std::nextafter(a_x[7].x_m, 1e9);
  a_y[0].y_m = std::nextafter(a_y[0].y_m, -1e9);
  a_cos[11].cos_heading = std::nextafter(a_cos[11].cos_heading, 2.0);
  a_sin[3].sin_heading = -a_sin[3].sin_heading;
  // the same samples, one fewer (a prefix is another sequence)
  const std::vector<TrajectorySample> a_short(a.begin(), a.end() - 1);
  // -0 and +0 are different bits (the kernel's arithmetic may tell them apart)
  std::vector<TrajectorySample> zero(3), negative_zero(3);
  negative_zero[1].y_m = -0.0;
  const std::vector<TrajectorySample> empty;
  const std::vector<const std::vector<TrajectorySample>*> sequences = {
      &a, &b, &a_unread, &a_x, &a, &a_y, &a_cos, &a_sin, &a_short, &zero, &negative_zero,
      &empty, &b, &zero, &empty};
  const DistinctPackedSamples d = PackDistinct(sequences);
  const std::vector<int> expected = {0, 1, 0, 2, 0, 3, 4, 5, 6, 7, 8, 9, 1, 7, 9};
  CHECK(d.index == expected);
  REQUIRE(d.packed.size() == 10);
  // each packed sequence is its first occurrence's samples
  const std::vector<const std::vector<TrajectorySample>*> firsts = {
      &a, &b, &a_x, &a_y, &a_cos, &a_sin, &a_short, &zero, &negative_zero, &empty};
  for (int q = 0; q < d.packed.size(); ++q) {
    CAPTURE(q);
    const auto& seq = *firsts[size_t(q)];
    REQUIRE(d.packed.samples(q) == static_cast<int>(seq.size()));
    for (size_t k = 0; k < seq.size(); ++k) {
      CHECK(std::memcmp(&d.packed.x(q)[k], &seq[k].x_m, sizeof(double)) == 0);
      CHECK(std::memcmp(&d.packed.y(q)[k], &seq[k].y_m, sizeof(double)) == 0);
      CHECK(d.packed.cos(q)[k] == seq[k].cos_heading);
      CHECK(d.packed.sin(q)[k] == seq[k].sin_heading);
    }
  }
  // many random sequences with repeats: the index names a bit-equal sequence, and sequences
  // with different indices differ
  std::vector<std::vector<TrajectorySample>> pool;
  for (int k = 0; k < 40; ++k) pool.push_back(RandomMotion(rng, 1 + rng() % 30, 20.0));
  std::vector<const std::vector<TrajectorySample>*> many;
  for (int k = 0; k < 500; ++k) many.push_back(&pool[rng() % pool.size()]);
  const DistinctPackedSamples m = PackDistinct(many);
  auto same = [](const std::vector<TrajectorySample>& u, const std::vector<TrajectorySample>& v) {
    if (u.size() != v.size()) return false;
    for (size_t k = 0; k < u.size(); ++k)
      if (u[k].x_m != v[k].x_m || u[k].y_m != v[k].y_m || u[k].cos_heading != v[k].cos_heading ||
          u[k].sin_heading != v[k].sin_heading)
        return false;
    return true;
  };
  CHECK(m.packed.size() <= 40);
  for (size_t k = 0; k < many.size(); ++k)
    for (size_t l = 0; l < k; ++l) CHECK((m.index[k] == m.index[l]) == same(*many[k], *many[l]));
}

TEST_CASE("tree: every cell of every pair table is its own trajectories' kernel result") {
  // LT has many repeated trajectories at the last level (a vehicle waiting, paths merging):
  // the tables are computed over distinct sequences and copied, so check every cell against
  // the plain kernel on the cell's own trajectories, in both distance kinds
  for (const SafetyPreset preset : {SafetyPreset::kLogistic, SafetyPreset::kAuthorsErf}) {
    CAPTURE(static_cast<int>(preset));
    Scenario s = LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/lt.json");
    s.game.safety.preset = preset;
    const GameTree tree(s);
    const bool centre = tree.safety_curve().distance_kind() == SafetyDistance::kCentreDistance;
    const VehicleLattice& l0 = tree.lattice(0);
    const VehicleLattice& l1 = tree.lattice(1);
    int64_t repeated = 0, cells = 0, wrong_step = 0, wrong_cont = 0, wrong_safety = 0;
    for (int k = 0; k < tree.levels(); ++k) {
      const bool last = k + 1 == tree.levels();
      const int a0 = l0.level_trajectory_begin(k), b0 = l1.level_trajectory_begin(k);
      for (int a = a0; a < a0 + l0.level_trajectory_count(k); ++a) {
        // (a trajectory whose step repeats an earlier one's of its level, sample for sample)
        for (int e = a0; e < a; ++e) {
          const auto &u = l0.trajectories()[e].step, &v = l0.trajectories()[a].step;
          bool equal = u.size() == v.size();
          for (size_t q = 0; equal && q < u.size(); ++q)
            equal = u[q].x_m == v[q].x_m && u[q].y_m == v[q].y_m &&
                    u[q].cos_heading == v[q].cos_heading && u[q].sin_heading == v[q].sin_heading;
          if (equal) {
            ++repeated;
            break;
          }
        }
        for (int b = b0; b < b0 + l1.level_trajectory_count(k); ++b) {
          ++cells;
          const SampleGap step = MinGapOverSamples(l0.trajectories()[a].step, s.vehicles[0],
                                                   l1.trajectories()[b].step, s.vehicles[1]);
          wrong_step += tree.PairGap(k, 0, 1, a, b) != static_cast<float>(step.gap);
          wrong_safety += tree.PairSafety(k, 0, 1, a, b) !=
                          static_cast<float>(tree.safety_curve()(centre ? step.centre : step.gap));
          if (last) {
            const SampleGap cont = MinGapOverSamples(l0.continuation(a), s.vehicles[0],
                                                     l1.continuation(b), s.vehicles[1]);
            wrong_cont += tree.PairContinuationGap(0, 1, a, b) != static_cast<float>(cont.gap);
          }
        }
      }
    }
    CHECK(cells > 190000);
    CHECK(repeated > 100);
    CHECK(wrong_step == 0);
    CHECK(wrong_cont == 0);
    CHECK(wrong_safety == 0);
  }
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
