// The smallest gap between two vehicles over paired trajectory samples.
#pragma once

#include <vector>

#include "core/scenario/scenario.h"
#include "core/traj/trajectory.h"

namespace gdch {

/// Smallest footprint gap [m] and centre distance [m] over paired samples.
struct SampleGap {
  double gap = 0.0;
  double centre = 0.0;
};

/// Exact minimum over the paired samples of a and b (the shorter length). The exact
/// rectangle distance is evaluated at the sample of least centre distance first, then only
/// where the circle bound (centre distance minus both circumradii) could beat the best so far.
SampleGap MinGapOverSamples(const std::vector<TrajectorySample>& a, const VehicleDef& va,
                            const std::vector<TrajectorySample>& b, const VehicleDef& vb);

/// Axis-aligned boxes around a trajectory's centre positions, one per chunk of
/// kSampleChunk consecutive samples [m], world frame. Two trajectories' boxes of the same
/// chunk bound from below the centre distance of every sample pair in it.
struct SampleBounds {
  static constexpr int kSampleChunk = 5;
  std::vector<double> min_x, min_y, max_x, max_y;
  size_t samples = 0;
};
SampleBounds BoundSamples(const std::vector<TrajectorySample>& samples);

/// What the bounded kernel found for a pair.
struct BoundedGap {
  /// True when the centre-distance lower bound alone shows the pair beyond `far_m` (then
  /// `gap` and `centre` are not computed).
  bool far = false;
  /// When not far: the exact gap, the same value as MinGapOverSamples bit for bit; the
  /// centre distance is exact too for `centre_kind` (otherwise only an upper bound).
  SampleGap exact;
};

/// MinGapOverSamples with chunk bounds: chunks whose boxes are too far apart to hold the
/// minimum are skipped, and the pair is reported `far` without exact distances when its
/// lower bound (centre distance for `centre_kind`, else centre distance minus both
/// circumradii) is at least `far_m`. Falls back to MinGapOverSamples when a and b differ in
/// length or the bounds do not belong to them.
BoundedGap MinGapWithBounds(const std::vector<TrajectorySample>& a, const VehicleDef& va,
                            const SampleBounds& ba, const std::vector<TrajectorySample>& b,
                            const VehicleDef& vb, const SampleBounds& bb, double far_m,
                            bool centre_kind);
/// MinGapWithBounds with the two footprints' circumradii summed beforehand (CircumRadii), for
/// callers that evaluate many pairs of the same two vehicles.
BoundedGap MinGapWithBounds(const std::vector<TrajectorySample>& a, const VehicleDef& va,
                            const SampleBounds& ba, const std::vector<TrajectorySample>& b,
                            const VehicleDef& vb, const SampleBounds& bb, double far_m,
                            bool centre_kind, double radii_m);
/// The sum of both footprints' circumradii [m].
double CircumRadii(const VehicleDef& va, const VehicleDef& vb);

}  // namespace gdch
