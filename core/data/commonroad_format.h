// CommonRoad scenarios (commonroad.in.tum.de) as recordings: each dynamic obstacle of a
// vehicle type with its trajectory becomes a track. Reads the 2020a format (dynamicObstacle
// elements) and 2018b (obstacle elements whose role is dynamic). Positions in metres in the
// scenario's frame, orientation in radians, time in integer steps of the root's timeStepSize.
#pragma once

#include <string>

#include "core/data/recording.h"

namespace gdch {

/// True when the file's root element is <commonRoad> (read from its first 4 KiB).
bool IsCommonRoadFile(const std::string& path);

/// Reads one CommonRoad file; `name` is used in messages. The recording's id is the
/// benchmarkID (else the file's stem), its frame rate 1 / timeStepSize. Obstacles of type car,
/// truck, bus, taxi and priorityVehicle are vehicles (class as written); other types
/// (pedestrian, bicycle, motorcycle, static ones, ...) are skipped and counted. A vehicle's
/// states need an exact position point, orientation, time and velocity (acceleration when
/// given) and a rectangle shape. Malformed XML, a missing element, a value that is not a
/// finite number, a non-positive size or an interval where an exact value is needed are
/// InputErrors located "NAME: line L: /commonRoad/dynamicObstacle[@id='7']/...".
Recording ReadCommonRoadRecording(const std::string& text, const std::string& name);
Recording ReadCommonRoadRecordingFile(const std::string& path);

}  // namespace gdch
