// Longitudinal motion along a path: a cubic spline in time (piecewise-constant jerk).
#pragma once

#include <vector>

namespace gdch {

/// Longitudinal state along the path, relative to the profile start: distance [m], speed
/// [m/s], acceleration [m/s^2], jerk [m/s^3].
struct LongitudinalState {
  double s_m = 0.0;
  double v_mps = 0.0;
  double a_mps2 = 0.0;
  double jerk_mps3 = 0.0;
};

/// One constant-jerk phase of a profile.
struct JerkSegment {
  double duration_s = 0.0;
  double jerk_mps3 = 0.0;
};

/// A speed profile: constant-jerk segments from an initial speed and acceleration, then a
/// constant final speed forever (acceleration 0). Position is a C2 piecewise cubic of time.
class SpeedProfile {
 public:
  SpeedProfile() = default;
  SpeedProfile(double v0_mps, double a0_mps2, std::vector<JerkSegment> segments, bool stop_at_zero = false);

  /// Jerk-limited change of speed from (v0, a0) to (v_target, 0) with jerk magnitude
  /// `jerk_mps3` and acceleration magnitude at most `accel_peak_mps2` (time-optimal for those
  /// limits: ramp, optional plateau, ramp). When v_target is 0 and the jerk limit cannot
  /// bring the acceleration to 0 before the speed reaches 0, the vehicle stops the instant
  /// its speed reaches 0 (brake hold).
  static SpeedProfile ToSpeed(double v0_mps, double a0_mps2, double v_target_mps, double accel_peak_mps2,
                              double jerk_mps3);

  /// ToSpeed(...).transient_distance_m(), the same number, without building the profile (the
  /// trajectory generator's stop search asks for many) [m].
  static double TransientDistance(double v0_mps, double a0_mps2, double v_target_mps,
                                  double accel_peak_mps2, double jerk_mps3);
  /// State at time t >= 0 after the profile start.
  LongitudinalState At(double t_s) const;
  /// Duration of the transient part; the final speed holds after it [s].
  double transient_duration_s() const;
  /// Speed after the transient [m/s].
  double final_speed_mps() const { return final_.v_mps; }
  /// Distance covered by the end of the transient [m].
  double transient_distance_m() const { return final_.s_m; }
  /// Extremes over the transient (absolute values).
  double peak_abs_accel_mps2() const { return peak_accel_; }
  double peak_abs_jerk_mps3() const { return peak_jerk_; }
  /// Smallest speed reached (negative means the profile would reverse) [m/s].
  double min_speed_mps() const { return min_speed_; }
  double max_speed_mps() const { return max_speed_; }
  const std::vector<JerkSegment>& segments() const { return segments_; }

 private:
  double v0_ = 0.0, a0_ = 0.0;
  std::vector<JerkSegment> segments_;
  std::vector<LongitudinalState> starts_;  // state at the start of each segment
  LongitudinalState final_;
  bool stop_at_zero_ = false;
  double peak_accel_ = 0.0, peak_jerk_ = 0.0, min_speed_ = 0.0, max_speed_ = 0.0;
};

}  // namespace gdch
