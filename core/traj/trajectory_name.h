// One name per trajectory, the same in every panel, tooltip, export and CLI line: its
// maneuver's letter, a proceed's target speed, and its lattice-wide index (the number tree
// dumps, solve JSON and the tree panel's joint actions use).
#pragma once

#include <string>

#include "core/traj/trajectory.h"

namespace gdch {

/// "P5.5#403" (proceed to 5.5 m/s, trajectory 403 of the vehicle's lattice) or "W#401" (a
/// wait). Target speeds print with one decimal, ".0" dropped ("P8#182").
std::string TrajectoryName(const Trajectory& trajectory, int lattice_index);

/// The name with what the trajectory does: "P5.5#403: proceed to 5.5 m/s" (", capped for a
/// curve" or ", aggressive" when so) or "W#401: stop at s = 21.3 m".
std::string TrajectoryDescription(const Trajectory& trajectory, int lattice_index);

}  // namespace gdch
