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

}  // namespace gdch
