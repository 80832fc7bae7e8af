// The smallest gap between two vehicles over paired trajectory samples.
#pragma once

#include <vector>

#include "core/scenario/scenario.h"
#include "core/traj/trajectory.h"
#include "core/tree/packed_samples.h"

namespace gdch {

/// Smallest footprint gap [m] and centre distance [m] over paired samples.
struct SampleGap {
  double gap = 0.0;
  double centre = 0.0;
};

/// Exact minimum over the paired samples of a and b (the shorter length). The exact
/// rectangle distance is evaluated at the sample of least centre distance first, then only
/// where the circle bound (centre distance minus both circumradii) could beat the best so far.
/// The reference kernel: MinGapPacked returns the same values bit for bit.
SampleGap MinGapOverSamples(const std::vector<TrajectorySample>& a, const VehicleDef& va,
                            const std::vector<TrajectorySample>& b, const VehicleDef& vb);

/// What the packed kernel found for a pair.
struct BoundedGap {
  /// True when the chunk boxes alone show the pair beyond `far_m` (then `exact` is not
  /// computed).
  bool far = false;
  /// When not far: the gap and the centre distance, the values MinGapOverSamples returns,
  /// bit for bit.
  SampleGap exact;
};

/// MinGapOverSamples on packed sequences: sequence qa of `a` (vehicle va) against qb of `b`
/// (vehicle vb), over the shorter length. The pair is reported `far`, without exact
/// distances, when the nearest pair of same-chunk boxes shows every sample beyond `far_m`:
/// the boxes' distance for `centre_kind`, else that distance less `radii_m`
/// (CircumRadii(va, vb)). Otherwise every sample's centre distance is taken, and the exact
/// rectangle distance only where neither the circle bound nor ProjectedGapBound shows that
/// the sample cannot beat the best gap so far.
BoundedGap MinGapPacked(const PackedSamples& a, int qa, const VehicleDef& va,
                        const PackedSamples& b, int qb, const VehicleDef& vb, double far_m,
                        bool centre_kind, double radii_m);

/// The sum of both footprints' circumradii [m].
double CircumRadii(const VehicleDef& va, const VehicleDef& vb);

}  // namespace gdch
