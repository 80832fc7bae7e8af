// A scenario's road as ASAM OpenDRIVE 1.6: the road network OpenSCENARIO files reference and
// simulators (esmini, CARLA) drive on.
#pragma once

#include <string>

#include "core/road/road.h"

namespace gdch {

/// Lines and arcs follow each lane's centreline within this distance [m].
inline constexpr double kOpenDriveFitTolerance_m = 0.02;

/// The OpenDRIVE 1.6 document of `road`. Every lane becomes a road (id = its index + 1, name =
/// the lane's id) whose reference line is the lane's centreline, fitted by lines and arcs
/// within kOpenDriveFitTolerance_m, carrying one right-hand driving lane (id -1) of the lane's
/// width centred on the reference line (a laneOffset of half the width). Lanes that start
/// where lanes fork or end where they merge (LaneGraph connectors) are connecting roads of a
/// junction (id 1000 + its index; named after the intersection box that holds it, if any),
/// with a connection from each incoming road; every other continuation is a road-to-road link.
/// `name` and `date` go to the header. Throws std::invalid_argument for a lane of fewer than
/// two distinct points.
std::string OpenDriveXml(const Road& road, const std::string& name, const std::string& date);

}  // namespace gdch
