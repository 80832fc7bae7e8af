#include "core/traj/speed_profile.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace gdch {
namespace {

LongitudinalState Advance(const LongitudinalState& x, double jerk, double tau) {
  LongitudinalState y;
  y.s_m = x.s_m + x.v_mps * tau + 0.5 * x.a_mps2 * tau * tau + jerk * tau * tau * tau / 6.0;
  y.v_mps = x.v_mps + x.a_mps2 * tau + 0.5 * jerk * tau * tau;
  y.a_mps2 = x.a_mps2 + jerk * tau;
  y.jerk_mps3 = jerk;
  return y;
}

double Sign(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

}  // namespace

SpeedProfile::SpeedProfile(double v0_mps, double a0_mps2, std::vector<JerkSegment> segments, bool stop_at_zero)
    : v0_(v0_mps), a0_(a0_mps2), segments_(std::move(segments)), stop_at_zero_(stop_at_zero) {
  LongitudinalState x{0.0, v0_, a0_, 0.0};
  peak_accel_ = std::abs(a0_);
  min_speed_ = max_speed_ = v0_;
  starts_.reserve(segments_.size());
  for (const JerkSegment& seg : segments_) {
    starts_.push_back(x);
    peak_jerk_ = std::max(peak_jerk_, std::abs(seg.jerk_mps3));
    // speed extremes inside the segment where the acceleration crosses zero
    if (seg.jerk_mps3 != 0.0) {
      const double tz = -x.a_mps2 / seg.jerk_mps3;
      if (tz > 0.0 && tz < seg.duration_s) {
        const double vz = Advance(x, seg.jerk_mps3, tz).v_mps;
        min_speed_ = std::min(min_speed_, vz);
        max_speed_ = std::max(max_speed_, vz);
      }
    }
    x = Advance(x, seg.jerk_mps3, seg.duration_s);
    peak_accel_ = std::max(peak_accel_, std::abs(x.a_mps2));
    min_speed_ = std::min(min_speed_, x.v_mps);
    max_speed_ = std::max(max_speed_, x.v_mps);
  }
  final_ = x;
  final_.a_mps2 = 0.0;
  final_.jerk_mps3 = 0.0;
  if (stop_at_zero_) final_.v_mps = 0.0;
}

namespace {

// ToSpeed's phases: at most three segments, and whether the profile stops at zero
struct SpeedChange {
  std::array<JerkSegment, 3> segments{};
  size_t count = 0;
  bool stop_at_zero = false;
  void Add(double duration_s, double jerk_mps3) { segments[count++] = {duration_s, jerk_mps3}; }
};

SpeedChange SpeedChangeOf(double v0, double a0, double vt, double accel_peak, double jerk) {
  const double J = std::max(jerk, 1e-6);
  const double A = std::max(accel_peak, 1e-6);
  SpeedChange out;
  out.stop_at_zero = vt <= 0.0;

  // speed reached by bringing the acceleration straight to zero
  const double v_zero = v0 + a0 * std::abs(a0) / (2.0 * J);

  // a stop that the jerk limit cannot finish before v = 0: brake until v = 0, then hold
  if (vt <= 0.0 && v_zero < 0.0 && a0 < 0.0) {
    const double j = J;  // easing the braking as fast as allowed
    // v(t) = v0 + a0 t + j t^2 / 2 = 0, first positive root
    const double disc = a0 * a0 - 2.0 * j * v0;
    const double t = disc >= 0.0 ? (-a0 - std::sqrt(disc)) / j : -v0 / a0;
    out.Add(std::max(t, 0.0), j);
    return out;
  }

  const double gap = vt - v_zero;
  if (std::abs(gap) < 1e-9) {
    if (a0 != 0.0) out.Add(std::abs(a0) / J, -Sign(a0) * J);
    return out;
  }
  const double d = Sign(gap);
  const double delta = vt - v0;

  // ramp to the peak d*A, hold, ramp back to zero
  double peak = d * A;
  const double j1 = Sign(peak - a0) * J;
  const double dv1 = j1 != 0.0 ? (peak * peak - a0 * a0) / (2.0 * j1) : 0.0;
  const double dv3 = d * peak * peak / (2.0 * J);
  double plateau = (delta - dv1 - dv3) / peak;
  if (plateau < 0.0) {
    // no plateau: the peak that lands exactly on the target speed
    plateau = 0.0;
    peak = d * std::sqrt(std::max(0.0, (2.0 * J * d * delta + a0 * a0) / 2.0));
  }
  const double t1 = std::abs(peak - a0) / J;
  const double t3 = std::abs(peak) / J;
  if (t1 > 0.0) out.Add(t1, Sign(peak - a0) * J);
  if (plateau > 0.0) out.Add(plateau, 0.0);
  if (t3 > 0.0) out.Add(t3, -d * J);
  return out;
}

}  // namespace

SpeedProfile SpeedProfile::ToSpeed(double v0, double a0, double vt, double accel_peak,
                                   double jerk) {
  const SpeedChange change = SpeedChangeOf(v0, a0, vt, accel_peak, jerk);
  return SpeedProfile(
      v0, a0,
      std::vector<JerkSegment>(change.segments.begin(), change.segments.begin() + change.count),
      change.stop_at_zero);
}

double SpeedProfile::TransientDistance(double v0, double a0, double vt, double accel_peak,
                                       double jerk) {
  // the constructor's advance over the segments, without keeping them
  const SpeedChange change = SpeedChangeOf(v0, a0, vt, accel_peak, jerk);
  LongitudinalState x{0.0, v0, a0, 0.0};
  for (size_t k = 0; k < change.count; ++k)
    x = Advance(x, change.segments[k].jerk_mps3, change.segments[k].duration_s);
  return x.s_m;
}

LongitudinalState SpeedProfile::At(double t_s) const {
  double t0 = 0.0;
  for (size_t k = 0; k < segments_.size(); ++k) {
    if (t_s < t0 + segments_[k].duration_s) return Advance(starts_[k], segments_[k].jerk_mps3, t_s - t0);
    t0 += segments_[k].duration_s;
  }
  LongitudinalState x = final_;
  x.s_m += final_.v_mps * (t_s - t0);
  return x;
}

double SpeedProfile::transient_duration_s() const {
  double t = 0.0;
  for (const JerkSegment& s : segments_) t += s.duration_s;
  return t;
}

}  // namespace gdch
