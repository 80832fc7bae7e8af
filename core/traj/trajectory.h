// A candidate trajectory of one vehicle from one node of the game tree.
#pragma once

#include <vector>

#include "core/scenario/scenario.h"
#include "core/traj/speed_profile.h"

namespace gdch {

/// One sample of a trajectory: time since the node [s], arc position [m], speed [m/s],
/// acceleration [m/s^2], pose [m, rad].
struct TrajectorySample {
  double t_s = 0.0;
  double s_m = 0.0;
  double v_mps = 0.0;
  double a_mps2 = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  /// cos and sin of the heading, for the gap kernel.
  double cos_heading = 1.0;
  double sin_heading = 0.0;
};

/// A trajectory: a speed profile along the vehicle's path from its state at a node. The
/// profile may last longer than a decision period; a step plays its first dt_p.
struct Trajectory {
  Maneuver maneuver = Maneuver::kProceed;
  /// False when it stays within the normal accel/jerk/lateral limits.
  bool aggressive = false;
  /// Proceed: the target was lowered to the curve speed of the path ahead.
  bool capped_for_curve = false;
  /// Proceed: the target speed; wait: 0 [m/s].
  double target_speed_mps = 0.0;
  /// Arc position of the node's state and where the transient ends [m]; for a wait
  /// trajectory the latter is where it comes to rest.
  double s_start_m = 0.0;
  double s_transient_end_m = 0.0;
  SpeedProfile profile;
  /// Samples at t = sample_dt, 2 sample_dt, ..., dt_p (the step; t = 0 is the node itself).
  std::vector<TrajectorySample> step;
  /// Peak |lateral acceleration| over the checked span [m/s^2].
  double peak_lat_accel_mps2 = 0.0;

  /// The state at the end of the step, where the child node starts.
  const TrajectorySample& end() const { return step.back(); }
  /// Distance covered during the step [m].
  double step_length_m() const { return step.back().s_m - s_start_m; }
};

}  // namespace gdch
