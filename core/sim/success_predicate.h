// The success predicates of critical scenarios, evaluated on a played path.
#pragma once

#include <vector>

#include "core/scenario/world.h"
#include "core/traj/trajectory.h"

namespace gdch {

/// Where every vehicle was: samples at t = sample_dt, ..., dt_h (absolute time since the
/// start), per vehicle index, plus the initial state at t = 0.
struct PlayedMotion {
  std::vector<std::vector<TrajectorySample>> samples;
};

/// Success of `scenario`'s predicate on a played path (docs/scenario-format.md):
/// - intersection_clearance: no crash; at the end the turning vehicle's footprint lies wholly
///   outside the box; no vehicle is at rest (below 0.5 m/s) with its centre inside the box;
/// - merge_before_intersection: no crash; at the end the merging vehicle is in the turn lane
///   (within half the lane's width of the on-lane vehicle's path) and ahead of the on-lane
///   vehicle along that path;
/// - parking_pullout: no crash; at no sample before the approaching vehicle has passed (its
///   rear beyond the parked vehicle's front along its path) does the parked vehicle's footprint
///   reach into the travel lane (centre within lane_width/2 + width/2 of the approaching
///   vehicle's path).
/// With no predicate, success means no crash.
bool EvaluateSuccess(const Scenario& scenario, const World& world, const PlayedMotion& motion, bool crash);

}  // namespace gdch
