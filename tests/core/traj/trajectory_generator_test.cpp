#include <doctest/doctest.h>

#include <cmath>
#include <cstring>

#include "core/traj/trajectory_generator.h"
#include "tests/core/test_util.h"

using namespace gdch;

namespace {

TrajectoryRequest StraightRequest(const Path& path, double s, double v, double a) {
  TrajectoryRequest rq;
  rq.path = &path;
  rq.state = {s, v, a};
  rq.proceed_speeds = {5, 18};
  rq.counts = {4, 4};
  return rq;
}

// checks every kinematic limit by finite differences of the sampled profile, until `span`
void CheckLimits(const TrajectoryRequest& rq, const Trajectory& t, double span) {
  const KinematicLimits& lim = rq.limits;
  const double h = 0.01;
  for (double time = h; time < span; time += h) {
    const auto x = t.profile.At(time);
    CHECK(x.v_mps >= -1e-9);
    CHECK(x.v_mps <= lim.max_speed_mps + 1e-9);
    CHECK(std::abs(x.a_mps2) <= lim.max_accel_mps2 + 1e-9);
    const double jerk = (t.profile.At(time + 1e-4).a_mps2 - t.profile.At(time - 1e-4).a_mps2) / 2e-4;
    const bool at_stop = t.profile.At(time + 1e-4).v_mps == 0.0;  // brake hold releases the brake
    if (!at_stop) CHECK(std::abs(jerk) <= lim.max_jerk_mps3 + 1e-3);
    const double kappa = std::abs(rq.path->PoseAt(rq.state.s_m + x.s_m).curvature_per_m);
    CHECK(x.v_mps * x.v_mps * kappa <= lim.max_lat_accel_mps2 + 1e-9);
  }
}

}  // namespace

TEST_CASE("trajectories start from the vehicle's state and respect every limit") {
  const Path path({{0, 0}, {400, 0}});
  for (double v : {0.0, 3.0, 10.0, 17.0}) {
    for (double a : {-1.5, 0.0, 1.0}) {
      if (v == 0.0 && a < 0) continue;
      const TrajectoryRequest rq = StraightRequest(path, 20.0, v, a);
      const auto set = GenerateTrajectories(rq);
      REQUIRE(!set.empty());
      for (const Trajectory& t : set) {
        CHECK(t.profile.At(0).v_mps == doctest::Approx(v));
        CHECK(t.profile.At(0).a_mps2 == doctest::Approx(a));
        CHECK(t.s_start_m == 20.0);
        REQUIRE(t.step.size() == 20);
        CHECK(t.step.front().t_s == doctest::Approx(0.1));
        CHECK(t.step.back().t_s == doctest::Approx(2.0));
        // positions come from the path at the profile's arc position
        CHECK(t.step[5].x_m == doctest::Approx(20.0 + t.profile.At(0.6).s_m));
        CheckLimits(rq, t, std::max(t.profile.transient_duration_s(), rq.dt_h_s) + 0.5);
        // the label matches the profile's peaks
        const bool normal = t.profile.peak_abs_accel_mps2() <= rq.limits.normal_accel_mps2 + 1e-6 &&
                            t.profile.peak_abs_jerk_mps3() <= rq.limits.normal_jerk_mps3 + 1e-6;
        CHECK(t.aggressive == !normal);
      }
    }
  }
}

TEST_CASE("wait trajectories come to rest no later than the stop point") {
  const Path path({{0, 0}, {400, 0}});
  TrajectoryRequest rq = StraightRequest(path, 10.0, 10.0, 0.0);
  rq.stop_centre_s_m = 60.0;  // 50 m ahead: reachable with normal braking (36 m needed)
  const auto set = GenerateTrajectories(rq);
  int waits = 0;
  double farthest = 0.0;
  for (const Trajectory& t : set) {
    if (t.maneuver != Maneuver::kWait) continue;
    ++waits;
    CHECK(t.profile.final_speed_mps() == 0.0);
    CHECK(t.s_transient_end_m <= 60.0 + 1e-6);
    CHECK(t.s_transient_end_m >= 60.0 - rq.stop_window_m - 1e-6);
    farthest = std::max(farthest, t.s_transient_end_m);
  }
  CHECK(waits == 4);
  CHECK(farthest == doctest::Approx(60.0).epsilon(1e-4));  // the gentlest stops at the point
}

TEST_CASE("a stop point out of reach: waits stop in the window past the minimum distance") {
  const Path path({{0, 0}, {400, 0}});
  TrajectoryRequest rq = StraightRequest(path, 0.0, 15.0, 0.0);
  rq.stop_centre_s_m = 10.0;  // far too close to stop from 15 m/s
  const auto set = GenerateTrajectories(rq);
  // minimum stopping distance at 5 m/s^2 and 2 m/s^3: v0 >= A^2/J, so T = v0/A + A/J = 5.5 s
  const double d_min = 15.0 * 5.5 / 2.0;
  for (const Trajectory& t : set) {
    if (t.maneuver != Maneuver::kWait) continue;
    CHECK(t.s_transient_end_m >= d_min - 1e-6);
    CHECK(t.s_transient_end_m <= d_min + rq.stop_window_m + 1e-6);
    CHECK(t.aggressive);
  }
}

TEST_CASE("a vehicle at rest has one wait trajectory: it stays at rest") {
  const Path path({{0, 0}, {400, 0}});
  const auto set = GenerateTrajectories(StraightRequest(path, 5.0, 0.0, 0.0));
  int waits = 0;
  for (const Trajectory& t : set) {
    if (t.maneuver != Maneuver::kWait) continue;
    ++waits;
    for (const auto& s : t.step) CHECK(s.s_m == 5.0);
  }
  CHECK(waits == 1);
}

TEST_CASE("proceed targets spread over the range, the nearest snapped to the current speed") {
  const Path path({{0, 0}, {400, 0}});
  const auto set = GenerateTrajectories(StraightRequest(path, 0.0, 10.0, 0.0));
  std::vector<double> targets;
  for (const Trajectory& t : set)
    if (t.maneuver == Maneuver::kProceed) targets.push_back(t.target_speed_mps);
  // linspace(5, 18, 4) = 5, 9.33, 13.67, 18, with 9.33 replaced by the current 10
  REQUIRE(targets.size() == 4);
  CHECK(targets[0] == doctest::Approx(5.0));
  CHECK(targets[1] == doctest::Approx(10.0));
  CHECK(targets[2] == doctest::Approx(13.0 + 2.0 / 3.0));
  CHECK(targets[3] == doctest::Approx(18.0));
}

namespace {

// a straight approach of 30 m, then a quarter circle of radius 12 m
Path TightCurve() {
  std::vector<Vec2> pts = {{0, -30}};
  for (int k = 0; k <= 45; ++k) {
    const double a = M_PI / 2 * k / 45.0;
    pts.emplace_back(-12 + 12 * std::cos(a), 12 * std::sin(a));
  }
  return Path(pts);
}

}  // namespace

TEST_CASE("proceed targets too fast for a curve ahead slow for it instead of being dropped") {
  const Path path = TightCurve();
  TrajectoryRequest rq = StraightRequest(path, 25.0, 5.0, 0.0);
  rq.proceed_speeds = {0.5, 12.0};
  GenerationReport report;
  const auto set = GenerateTrajectories(rq, &report);
  // targets 0.5, 5 (snapped to v0), 8.17 and 12 m/s; the arc's curve speed is
  // sqrt(5.6 m/s^2 / kappa) with kappa = 1/12 m (a little more where the smoothing bends the
  // entry), so 12 m/s is lowered to about 8.2 m/s; 8.17 is just below and kept as it is
  const double curve_speed = CurveSpeedCap(path, 25.0, 80.0, rq.limits.max_lat_accel_mps2);
  CHECK(curve_speed == doctest::Approx(std::sqrt(5.6 * 12.0)).epsilon(0.05));
  std::vector<double> proceed_targets;
  for (const Trajectory& t : set) {
    CheckLimits(rq, t, std::max(t.profile.transient_duration_s(), rq.dt_h_s));
    if (t.maneuver != Maneuver::kProceed) continue;
    proceed_targets.push_back(t.target_speed_mps);
    CHECK(t.target_speed_mps <= curve_speed + 1e-9);
    CHECK(t.capped_for_curve == (t.target_speed_mps == curve_speed));
  }
  CHECK(report.candidates == report.dropped_infeasible + report.dropped_merged + static_cast<int>(set.size()));
  CHECK(report.capped_for_curve >= 1);
  CHECK(proceed_targets.size() + report.dropped_infeasible + report.dropped_merged >= 4);
  // with the cap no target of this request is lost: the tightest lateral check passes at every one
  CHECK(report.dropped_infeasible == 0);
}

TEST_CASE("targets that cap to the same curve speed are kept once") {
  const Path path = TightCurve();
  TrajectoryRequest rq = StraightRequest(path, 25.0, 5.0, 0.0);
  rq.proceed_speeds = {0.5, 20.0};
  rq.counts = {0, 6};
  GenerationReport report;
  const auto set = GenerateTrajectories(rq, &report);
  // targets 0.5, 4.4 (snapped to 5), 8.3, 12.2, 16.1, 20. The curve speed of the stretch
  // ahead is sqrt(5.6 * 12) = 8.20 m/s (a little less where the smoothing bends the entry);
  // 8.3 passes the lateral check as it is (its peak lateral acceleration stays within the
  // limit on the stretch it covers); the last three fail it and cap to the curve speed, the
  // first of them kept and two merged into it
  const double curve_speed = CurveSpeedCap(path, 25.0, 80.0, rq.limits.max_lat_accel_mps2);
  CHECK(curve_speed == doctest::Approx(std::sqrt(5.6 * 12.0)).epsilon(0.01));
  std::vector<double> targets;
  int capped = 0;
  for (const Trajectory& t : set) {
    capped += t.capped_for_curve;
    targets.push_back(t.target_speed_mps);
  }
  REQUIRE(set.size() == 4);
  CHECK(targets[2] == doctest::Approx(8.3));
  CHECK(set[2].peak_lat_accel_mps2 <= rq.limits.max_lat_accel_mps2);
  CHECK(targets[3] == curve_speed);
  CHECK(capped == 1);
  CHECK(report.capped_for_curve == 1);
  CHECK(report.dropped_merged == 2);
}

TEST_CASE("a target below the proceed range after capping is dropped") {
  const Path path = TightCurve();
  TrajectoryRequest rq = StraightRequest(path, 25.0, 5.0, 0.0);
  rq.proceed_speeds = {9.0, 12.0};  // every target above the curve speed, and so is the range
  rq.counts = {0, 2};
  GenerationReport report;
  const auto set = GenerateTrajectories(rq, &report);
  CHECK(set.empty());
  CHECK(report.dropped_infeasible == 2);
  CHECK(report.capped_for_curve == 0);
}

TEST_CASE("the curve speed is infinite on a straight stretch") {
  const Path path({{0, 0}, {400, 0}});
  CHECK(std::isinf(CurveSpeedCap(path, 0.0, 100.0, 5.6)));
}

TEST_CASE("merging near-identical trajectories keeps the first of each cluster") {
  const Path path({{0, 0}, {400, 0}});
  TrajectoryRequest rq = StraightRequest(path, 0.0, 10.0, 0.0);
  rq.proceed_speeds = {10.0, 10.2};
  rq.counts = {0, 4};
  CHECK(GenerateTrajectories(rq).size() == 4);
  rq.merge_tolerance_m = 0.5;
  GenerationReport report;
  const auto merged = GenerateTrajectories(rq, &report);
  CHECK(merged.size() == 1);
  CHECK(report.dropped_merged == 3);
}

TEST_CASE(
    "each sample's cosine and sine are those of its own heading, also where headings repeat") {
  // a straight stretch (repeated headings), a bend (changing ones), and a stop (the same pose)
  const Path path({{0, 0}, {40, 0}, {60, 10}, {70, 30}, {70, 120}});
  for (double v : {0.0, 6.0, 14.0}) {
    TrajectoryRequest rq = StraightRequest(path, 25.0, v, 0.0);
    rq.stop_centre_s_m = 45.0;
    for (const Trajectory& t : GenerateTrajectories(rq))
      for (const TrajectorySample& s : t.step) {
        const double c = std::cos(s.heading_rad), sn = std::sin(s.heading_rad);
        CHECK(std::memcmp(&s.cos_heading, &c, sizeof(double)) == 0);
        CHECK(std::memcmp(&s.sin_heading, &sn, sizeof(double)) == 0);
      }
  }
}

TEST_CASE("the peak lateral acceleration is the largest over the checked samples, bit for bit") {
  // starts on the straight before a bend, far from it (every sample straight), and in it
  const Path path({{0, 0}, {80, 0}, {95, 4}, {105, 14}, {108, 30}, {108, 200}});
  for (double s : {5.0, 40.0, 75.0, 100.0, 140.0}) {
    for (double v : {0.0, 4.0, 9.0, 15.0}) {
      const TrajectoryRequest rq = StraightRequest(path, s, v, 0.0);
      for (const Trajectory& t : GenerateTrajectories(rq)) {
        // Realise's sampling, recomputed here over every sample
        const double span = std::max(t.profile.transient_duration_s(), rq.dt_h_s);
        const int n = static_cast<int>(std::ceil(span / rq.sample_dt_s - 1e-9));
        double peak = 0.0;
        for (int k = 0; k <= n; ++k) {
          const LongitudinalState st = t.profile.At(k * rq.sample_dt_s);
          const double kappa = std::abs(path.PoseAt(s + st.s_m).curvature_per_m);
          peak = std::max(peak, st.v_mps * st.v_mps * kappa);
        }
        CHECK(std::memcmp(&peak, &t.peak_lat_accel_mps2, sizeof(double)) == 0);
      }
    }
  }
}
