// Generation of wait and proceed trajectory sets at a node (docs/paper-notes.md, "The game").
#pragma once

#include <optional>
#include <vector>

#include "core/geom/path.h"
#include "core/scenario/scenario.h"
#include "core/scenario/world.h"
#include "core/traj/trajectory.h"

namespace gdch {

/// A vehicle's longitudinal state at a node: arc position [m], speed [m/s], acceleration
/// [m/s^2].
struct VehicleState {
  double s_m = 0.0;
  double v_mps = 0.0;
  double a_mps2 = 0.0;
};

/// What the generator needs to know about the vehicle and the game.
struct TrajectoryRequest {
  const Path* path = nullptr;
  VehicleState state;
  /// Centre position where wait trajectories must be at rest, if a stop point lies ahead [m].
  std::optional<double> stop_centre_s_m;
  SpeedRange proceed_speeds;
  TrajectoryCounts counts;
  KinematicLimits limits;
  double dt_p_s = 2.0;
  double dt_h_s = 6.0;
  double sample_dt_s = 0.1;
  double stop_window_m = 10.0;
  double merge_tolerance_m = 0.0;
};

/// The request for `vehicle`'s trajectories from `state` on its path in `world`, with the
/// game's counts, limits, steps and tolerances and the stop point ahead of the state: what
/// the lattice asks at every node and the scenario check at the root.
TrajectoryRequest TrajectoryRequestFor(const World& world, const VehicleDef& vehicle,
                                       const GameSettings& game, const VehicleState& state);

/// Why candidates were dropped, for diagnostics (`gdch tree`).
struct GenerationReport {
  int candidates = 0;
  int dropped_infeasible = 0;
  int dropped_merged = 0;
  /// Proceed targets lowered to the curve speed of the path ahead (kept, not dropped).
  int capped_for_curve = 0;
  /// Adds another generation's counts (a lattice sums its nodes').
  GenerationReport& operator+=(const GenerationReport& o) {
    candidates += o.candidates;
    dropped_infeasible += o.dropped_infeasible;
    dropped_merged += o.dropped_merged;
    capped_for_curve += o.capped_for_curve;
    return *this;
  }
};

/// The trajectory set T_i(X) of a vehicle at a node: up to counts.wait wait trajectories
/// (stops spread over the stop window, the gentlest stopping at the stop point) followed by up
/// to counts.proceed proceed trajectories (target speeds spread over the proceed range, the
/// nearest snapped to the current speed). Every kinematic limit is checked over the profile
/// until max(transient end, dt_h); infeasible candidates are dropped, never clipped. A
/// proceed target that the lateral limit forbids on the path ahead slows for the curve
/// instead: it is lowered to the curve speed sqrt(max_lat_accel / |kappa|max) of the
/// stretch the original profile covers (CurveSpeedCap), kept if that profile is feasible,
/// and dropped as a duplicate when an earlier target already has that speed. A vehicle at
/// rest has a single wait trajectory (it stays at rest).
std::vector<Trajectory> GenerateTrajectories(const TrajectoryRequest& request, GenerationReport* report = nullptr);

/// The speed [m/s] that keeps v^2 |kappa| within `max_lat_accel_mps2` over arc positions
/// [s0_m, s1_m] of `path`; infinity on a straight stretch.
double CurveSpeedCap(const Path& path, double s0_m, double s1_m, double max_lat_accel_mps2);

/// Samples `trajectory` at t = t0 + k * sample_dt for k = 1..count (positions from the path;
/// beyond the profile's transient the final speed holds).
std::vector<TrajectorySample> SampleTrajectory(const Path& path, const SpeedProfile& profile, double s_start_m,
                                               double t0_s, double sample_dt_s, int count);

}  // namespace gdch
