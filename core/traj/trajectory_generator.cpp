#include "core/traj/trajectory_generator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/same_bits.h"

namespace gdch {
namespace {

constexpr double kEps = 1e-9;
// the weakest peak deceleration a wait trajectory uses [m/s^2]
constexpr double kGentlestDecel = 0.05;

double StopDistance(const VehicleState& x, double accel, double jerk) {
  return SpeedProfile::TransientDistance(x.v_mps, x.a_mps2, 0.0, accel, jerk);
}

// the weakest stop (within one jerk style) that comes to rest within `distance` [m]
SpeedProfile StopWithin(const VehicleState& x, double distance, double max_accel, double jerk) {
  double lo = kGentlestDecel, hi = max_accel;
  if (StopDistance(x, lo, jerk) <= distance) return SpeedProfile::ToSpeed(x.v_mps, x.a_mps2, 0.0, lo, jerk);
  // invariant: a peak of `hi` stops within the distance, `lo` does not
  for (int it = 0; it < 60 && hi - lo > 1e-7; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (StopDistance(x, mid, jerk) <= distance)
      hi = mid;
    else
      lo = mid;
  }
  return SpeedProfile::ToSpeed(x.v_mps, x.a_mps2, 0.0, hi, jerk);
}

// the stop profile of a wait trajectory at rest within `distance`: normal style if it can
SpeedProfile StopProfile(const VehicleState& x, double distance, const KinematicLimits& lim) {
  if (StopDistance(x, lim.normal_accel_mps2, lim.normal_jerk_mps3) <= distance + kEps)
    return StopWithin(x, distance, lim.normal_accel_mps2, lim.normal_jerk_mps3);
  return StopWithin(x, distance, lim.max_accel_mps2, lim.max_jerk_mps3);
}

// checks every limit over the span and fills the trajectory; false when infeasible
bool Realise(const TrajectoryRequest& rq, Maneuver maneuver, double target, const SpeedProfile& profile,
             Trajectory* out) {
  const KinematicLimits& lim = rq.limits;
  if (profile.min_speed_mps() < -1e-6) return false;
  if (profile.max_speed_mps() > lim.max_speed_mps + kEps) return false;
  if (profile.peak_abs_accel_mps2() > lim.max_accel_mps2 + 1e-6) return false;
  if (profile.peak_abs_jerk_mps3() > lim.max_jerk_mps3 + 1e-6) return false;

  // lateral acceleration v^2 |kappa| over the whole profile and at least the horizon
  const double span = std::max(profile.transient_duration_s(), rq.dt_h_s);
  double peak_lat = 0.0;
  const int n = static_cast<int>(std::ceil(span / rq.sample_dt_s - 1e-9));
  // a straight stretch (no curvature within a metre of the samples' arc positions, which
  // move on at speed >= 0) has none at any sample: the peak stays 0
  const double reach_m = profile.At(n * rq.sample_dt_s).s_m;
  const bool straight =
      rq.path->MaxAbsCurvature(rq.state.s_m - 1.0, rq.state.s_m + reach_m + 1.0) == 0.0;
  for (int k = 0; k <= n && !straight; ++k) {
    const LongitudinalState st = profile.At(k * rq.sample_dt_s);
    const double kappa = std::abs(rq.path->PoseAt(rq.state.s_m + st.s_m).curvature_per_m);
    peak_lat = std::max(peak_lat, st.v_mps * st.v_mps * kappa);
  }
  if (peak_lat > lim.max_lat_accel_mps2 + kEps) return false;

  Trajectory& t = *out;
  t.maneuver = maneuver;
  t.target_speed_mps = target;
  t.profile = profile;
  t.s_start_m = rq.state.s_m;
  t.s_transient_end_m = rq.state.s_m + profile.transient_distance_m();
  t.peak_lat_accel_mps2 = peak_lat;
  t.aggressive = profile.peak_abs_accel_mps2() > lim.normal_accel_mps2 + 1e-6 ||
                 profile.peak_abs_jerk_mps3() > lim.normal_jerk_mps3 + 1e-6 || peak_lat > lim.normal_lat_accel_mps2 + kEps;
  const int steps = static_cast<int>(std::lround(rq.dt_p_s / rq.sample_dt_s));
  t.step = SampleTrajectory(*rq.path, profile, rq.state.s_m, 0.0, rq.sample_dt_s, steps);
  return true;
}

// true when `t` lies within the tolerance of an earlier trajectory of the same maneuver
bool NearDuplicate(const std::vector<Trajectory>& kept, const Trajectory& t, double tolerance) {
  if (tolerance <= 0.0) return false;
  for (const Trajectory& k : kept) {
    if (k.maneuver != t.maneuver) continue;
    double worst = 0.0;
    for (size_t i = 0; i < t.step.size(); ++i) worst = std::max(worst, std::abs(k.step[i].s_m - t.step[i].s_m));
    if (worst <= tolerance) return true;
  }
  return false;
}

// the arc length a profile covers over the span the limits are checked on [m]
double CheckedDistance(const TrajectoryRequest& rq, const SpeedProfile& profile) {
  return profile.At(std::max(profile.transient_duration_s(), rq.dt_h_s)).s_m;
}

}  // namespace

double CurveSpeedCap(const Path& path, double s0_m, double s1_m, double max_lat_accel_mps2) {
  const double kappa = path.MaxAbsCurvature(s0_m, s1_m);
  if (kappa <= 0.0) return std::numeric_limits<double>::infinity();
  // a hair below the limit, so that the check of the capped profile cannot fail on rounding
  return std::sqrt(max_lat_accel_mps2 / kappa) * (1.0 - 1e-9);
}

std::vector<TrajectorySample> SampleTrajectory(const Path& path, const SpeedProfile& profile, double s_start_m,
                                               double t0_s, double sample_dt_s, int count) {
  std::vector<TrajectorySample> out;
  out.reserve(count);
  // a heading repeats along a straight stretch and at rest: its cosine and sine are the last
  // sample's (the same argument, so the same numbers)
  double heading = 0.0, cos_heading = 1.0, sin_heading = 0.0;
  for (int k = 1; k <= count; ++k) {
    const double t = t0_s + k * sample_dt_s;
    const LongitudinalState st = profile.At(t);
    const PathPose pose = path.PoseAt(s_start_m + st.s_m);
    if (k == 1 || !SameBits(pose.heading_rad, heading)) {
      heading = pose.heading_rad;
      cos_heading = std::cos(heading);
      sin_heading = std::sin(heading);
    }
    out.push_back({t, s_start_m + st.s_m, st.v_mps, st.a_mps2, pose.position.x(), pose.position.y(),
                   pose.heading_rad, cos_heading, sin_heading});
  }
  return out;
}

TrajectoryRequest TrajectoryRequestFor(const World& world, const VehicleDef& vehicle,
                                       const GameSettings& game, const VehicleState& state) {
  const int path = world.PathIndex(vehicle.path);
  const PathDef& def = world.road().paths[path];
  TrajectoryRequest rq;
  rq.path = &world.path(path);
  rq.state = state;
  rq.stop_centre_s_m = world.StopCentreAhead(path, state.s_m, 0.5 * vehicle.length_m);
  rq.proceed_speeds =
      def.proceed_speed_mps ? *def.proceed_speed_mps : DefaultProceedSpeeds(def.kind);
  rq.counts = game.trajectories;
  rq.limits = game.limits;
  rq.dt_p_s = game.dt_p_s;
  rq.dt_h_s = game.dt_h_s;
  rq.sample_dt_s = game.sample_dt_s;
  rq.stop_window_m = game.stop_window_m;
  rq.merge_tolerance_m = game.merge_tolerance_m;
  return rq;
}

namespace {

// the trajectories of one node as they are generated, and the report's counts
struct TrajectorySet {
  const TrajectoryRequest& rq;
  GenerationReport& rep;
  std::vector<Trajectory> out;

  // keeps a feasible trajectory unless it merges into an earlier one
  void Keep(Trajectory&& t) {
    if (NearDuplicate(out, t, rq.merge_tolerance_m)) {
      ++rep.dropped_merged;
      return;
    }
    out.push_back(std::move(t));
  }
  // a candidate: kept when feasible, else counted as dropped
  void Consider(Maneuver m, double target, const SpeedProfile& profile) {
    ++rep.candidates;
    Trajectory t;
    if (!Realise(rq, m, target, profile, &t)) {
      ++rep.dropped_infeasible;
      return;
    }
    Keep(std::move(t));
  }
  // a proceed target: the normal style if feasible, else the strong one
  bool RealiseProceed(double target, Trajectory* t) const {
    const VehicleState& x = rq.state;
    const KinematicLimits& lim = rq.limits;
    const SpeedProfile normal = SpeedProfile::ToSpeed(x.v_mps, x.a_mps2, target, lim.normal_accel_mps2, lim.normal_jerk_mps3);
    const SpeedProfile strong = SpeedProfile::ToSpeed(x.v_mps, x.a_mps2, target, lim.max_accel_mps2, lim.max_jerk_mps3);
    return Realise(rq, Maneuver::kProceed, target, normal, t) || Realise(rq, Maneuver::kProceed, target, strong, t);
  }
};

// wait: come to rest, the gentlest at the stop point (or the far end of the stop window)
void AddWaits(TrajectorySet& set) {
  const TrajectoryRequest& rq = set.rq;
  const VehicleState& x = rq.state;
  if (x.v_mps < 0.05 && std::abs(x.a_mps2) < 0.05) {
    set.Consider(Maneuver::kWait, 0.0, SpeedProfile(0.0, 0.0, {}, /*stop_at_zero=*/true));
    return;
  }
  const KinematicLimits& lim = rq.limits;
  const double d_min = StopDistance(x, lim.max_accel_mps2, lim.max_jerk_mps3);
  // the far end of the window: the stop point when it can be reached, else past d_min
  const bool stop_reachable = rq.stop_centre_s_m && *rq.stop_centre_s_m - x.s_m >= d_min;
  const double d_hi = stop_reachable ? *rq.stop_centre_s_m - x.s_m : d_min + rq.stop_window_m;
  const double d_lo = std::max(d_min, d_hi - rq.stop_window_m);
  const int w = rq.counts.wait;
  for (int k = 0; k < w; ++k) {
    const double d = w == 1 ? d_hi : d_hi - (d_hi - d_lo) * k / (w - 1);
    set.Consider(Maneuver::kWait, 0.0, StopProfile(x, d, lim));
  }
}

// target speeds spread over [lo, hi], the nearest one snapped to the current speed
std::vector<double> ProceedTargets(int p, double lo, double hi, double v0) {
  std::vector<double> targets;
  for (int k = 0; k < p; ++k) targets.push_back(p == 1 ? std::clamp(v0, lo, hi) : lo + (hi - lo) * k / (p - 1));
  if (p > 1 && v0 >= lo && v0 <= hi) {
    size_t nearest = 0;
    for (size_t k = 1; k < targets.size(); ++k)
      if (std::abs(targets[k] - v0) < std::abs(targets[nearest] - v0)) nearest = k;
    targets[nearest] = v0;
  }
  return targets;
}

// proceed: each target, lowered to the curve speed ahead when the lateral limit forbids it
void AddProceeds(TrajectorySet& set) {
  const TrajectoryRequest& rq = set.rq;
  const VehicleState& x = rq.state;
  const KinematicLimits& lim = rq.limits;
  const double lo = std::max(0.0, rq.proceed_speeds.min_mps);
  const double hi = std::min(rq.proceed_speeds.max_mps, lim.max_speed_mps);
  if (hi < lo) return;
  std::vector<double> tried;
  for (double vt : ProceedTargets(rq.counts.proceed, lo, hi, x.v_mps)) {
    ++set.rep.candidates;
    tried.push_back(vt);
    Trajectory t;
    if (set.RealiseProceed(vt, &t)) {
      set.Keep(std::move(t));
      continue;
    }
    // too fast for a curve ahead: slow for it, as a driver does, rather than drop the target
    const SpeedProfile normal = SpeedProfile::ToSpeed(x.v_mps, x.a_mps2, vt, lim.normal_accel_mps2, lim.normal_jerk_mps3);
    const double cap = CurveSpeedCap(*rq.path, x.s_m, x.s_m + CheckedDistance(rq, normal), lim.max_lat_accel_mps2);
    if (!(cap < vt) || cap < lo || !set.RealiseProceed(cap, &t)) {
      ++set.rep.dropped_infeasible;
      continue;
    }
    bool repeated = false;
    for (double v : tried) repeated |= std::abs(v - cap) < 1e-6;
    if (repeated) {
      ++set.rep.dropped_merged;
      continue;
    }
    tried.push_back(cap);
    t.capped_for_curve = true;
    ++set.rep.capped_for_curve;
    set.Keep(std::move(t));
  }
}

}  // namespace

std::vector<Trajectory> GenerateTrajectories(const TrajectoryRequest& rq, GenerationReport* report) {
  GenerationReport local;
  TrajectorySet set{rq, report ? *report : local, {}};
  if (rq.counts.wait > 0) AddWaits(set);
  if (rq.counts.proceed > 0) AddProceeds(set);
  return std::move(set.out);
}

}  // namespace gdch
