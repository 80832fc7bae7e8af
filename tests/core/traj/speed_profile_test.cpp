#include <doctest/doctest.h>

#include <cmath>
#include <cstring>

#include "core/traj/speed_profile.h"
#include "tests/core/test_util.h"

using gdch::SpeedProfile;

TEST_CASE("speed change with a plateau: hand-computed phases") {
  // 0 -> 10 m/s, peak 2 m/s^2, jerk 1 m/s^3: ramp 2 s (+2 m/s), hold 3 s (+6), ramp 2 s (+2)
  const SpeedProfile p = SpeedProfile::ToSpeed(0, 0, 10, 2, 1);
  REQUIRE(p.segments().size() == 3);
  CHECK(p.segments()[0].duration_s == doctest::Approx(2.0));
  CHECK(p.segments()[1].duration_s == doctest::Approx(3.0));
  CHECK(p.segments()[2].duration_s == doctest::Approx(2.0));
  CHECK(p.transient_duration_s() == doctest::Approx(7.0));
  CHECK(p.At(2.0).a_mps2 == doctest::Approx(2.0));
  CHECK(p.At(1.0).jerk_mps3 == doctest::Approx(1.0));
  CHECK(p.At(1.0).v_mps == doctest::Approx(0.5));
  CHECK(p.At(1.0).s_m == doctest::Approx(1.0 / 6.0));
  CHECK(p.At(7.0).v_mps == doctest::Approx(10.0));
  CHECK(p.At(7.0).a_mps2 == doctest::Approx(0.0));
  // symmetric profile: mean speed over the transient is 5 m/s
  CHECK(p.transient_distance_m() == doctest::Approx(35.0));
  CHECK(p.At(9.0).s_m == doctest::Approx(55.0));  // then holds 10 m/s
  CHECK(p.peak_abs_accel_mps2() == doctest::Approx(2.0));
  CHECK(p.peak_abs_jerk_mps3() == doctest::Approx(1.0));
}

TEST_CASE("speed change without a plateau peaks at sqrt(J dv)") {
  const SpeedProfile p = SpeedProfile::ToSpeed(0, 0, 2, 2, 1);
  CHECK(p.peak_abs_accel_mps2() == doctest::Approx(std::sqrt(2.0)));
  CHECK(p.transient_duration_s() == doctest::Approx(2.0 * std::sqrt(2.0)));
  CHECK(p.final_speed_mps() == doctest::Approx(2.0));
}

TEST_CASE("stopping from 10 m/s at the normal limits") {
  // peak 2, jerk 0.9: ramps of 2.222 s lose 2.222 m/s each, plateau (10 - 4.444) / 2 = 2.778 s
  const SpeedProfile p = SpeedProfile::ToSpeed(10, 0, 0, 2, 0.9);
  CHECK(p.transient_duration_s() == doctest::Approx(2 * 2.0 / 0.9 + (10 - 4.0 / 0.9) / 2));
  CHECK(p.transient_distance_m() == doctest::Approx(10.0 * p.transient_duration_s() / 2.0));
  CHECK(p.At(100).v_mps == 0.0);
  CHECK(p.At(100).s_m == doctest::Approx(p.transient_distance_m()));
  CHECK(p.min_speed_mps() >= -1e-9);
}

TEST_CASE("a stop the jerk limit cannot finish ends in a brake hold") {
  // 0.5 m/s braking at -2 m/s^2: easing the brake at 2 m/s^3 cannot reach a = 0 before v = 0
  const SpeedProfile p = SpeedProfile::ToSpeed(0.5, -2, 0, 2, 2);
  CHECK(p.min_speed_mps() >= -1e-9);
  CHECK(p.At(10).v_mps == 0.0);
  CHECK(p.At(10).s_m == doctest::Approx(p.transient_distance_m()));
  CHECK(p.At(p.transient_duration_s() * 0.999).v_mps >= 0.0);
}

TEST_CASE("random speed changes: continuity, limits, end state") {
  auto rng = gdch::test::Rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    const double v0 = gdch::test::Uniform(rng, 0, 20), a0 = gdch::test::Uniform(rng, -3, 3);
    const double vt = gdch::test::Uniform(rng, 0, 20), A = gdch::test::Uniform(rng, 0.5, 5), J = gdch::test::Uniform(rng, 0.5, 3);
    const SpeedProfile p = SpeedProfile::ToSpeed(v0, a0, vt, A, J);
    const bool brake_hold = vt == 0.0 && p.min_speed_mps() >= 0 && p.At(1e4).v_mps == 0.0;
    CHECK(p.At(0).v_mps == doctest::Approx(v0));
    CHECK(p.At(0).a_mps2 == doctest::Approx(a0));
    CHECK(p.peak_abs_jerk_mps3() <= J + 1e-9);
    CHECK(p.peak_abs_accel_mps2() <= std::max(A, std::abs(a0)) + 1e-9);
    if (!brake_hold) CHECK(p.final_speed_mps() == doctest::Approx(vt).epsilon(1e-6));
    // numerical derivatives agree with the reported speed and acceleration
    const double T = p.transient_duration_s();
    for (int k = 1; k < 50; ++k) {
      const double t = T * k / 50.0, h = 1e-5;
      const auto x0 = p.At(t - h), x1 = p.At(t + h);
      CHECK((x1.s_m - x0.s_m) / (2 * h) == doctest::Approx(p.At(t).v_mps).epsilon(1e-4).scale(1.0));
      CHECK((x1.v_mps - x0.v_mps) / (2 * h) == doctest::Approx(p.At(t).a_mps2).epsilon(1e-3).scale(1.0));
    }
  }
}

TEST_CASE("the transient distance without a profile is the profile's, bit for bit") {
  // every branch of ToSpeed: speed-ups, slow-downs, stops with and without a brake hold,
  // and changes that only bring the acceleration to zero
  auto rng = gdch::test::Rng(11);
  for (int trial = 0; trial < 2000; ++trial) {
    const double v0 = gdch::test::Uniform(rng, 0, 20), a0 = gdch::test::Uniform(rng, -4, 3);
    const double vt = trial % 3 == 0 ? 0.0 : gdch::test::Uniform(rng, 0, 20);
    const double A = gdch::test::Uniform(rng, 0.05, 6), J = gdch::test::Uniform(rng, 0.3, 3);
    const double from_profile = SpeedProfile::ToSpeed(v0, a0, vt, A, J).transient_distance_m();
    const double direct = SpeedProfile::TransientDistance(v0, a0, vt, A, J);
    CHECK(std::memcmp(&from_profile, &direct, sizeof(double)) == 0);
  }
  // the exact case of a change that only brings the acceleration to zero
  const double v0 = 10.0, a0 = -2.0, J = 1.0;  // v_zero = 10 - 2 * 2 / 2 = 8
  CHECK(SpeedProfile::TransientDistance(v0, a0, 8.0, 3.0, J) ==
        SpeedProfile::ToSpeed(v0, a0, 8.0, 3.0, J).transient_distance_m());
  // hand-computed: 2 s at jerk +1 from (10, -2): 10 * 2 - 0.5 * 2 * 4 + 8 / 6 = 17.333...
  CHECK(SpeedProfile::TransientDistance(v0, a0, 8.0, 3.0, J) == doctest::Approx(52.0 / 3.0));
}
