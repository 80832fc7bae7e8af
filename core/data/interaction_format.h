// The INTERACTION dataset's track files (vehicle_tracks_NNN.csv): track_id, frame_id,
// timestamp_ms, agent_type, x, y, vx, vy, psi_rad, length, width. Metres, m/s, radians,
// milliseconds; recorded at 10 Hz.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "core/data/recording.h"

namespace gdch {

/// The agent types the reader keeps (lower case; matched without case).
const std::vector<std::string>& InteractionVehicleTypes();

/// Reads one track file; `name` is used in messages and its stem as the recording id.
/// Only motor vehicles are kept (agent_type car, truck, bus, motorcycle, any case); the
/// rows of other types are counted by type. Every row is checked (row_checks.h): the
/// footprint, positions, velocities, heading, and frame_id against timestamp_ms on one
/// 10 Hz grid. Throws InputError naming file, line and column.
Recording ReadInteractionRecording(std::istream& in, const std::string& name);
Recording ReadInteractionRecording(const std::string& path);

/// The track file's contents for a recording (frames from 1 at 10 Hz).
std::string InteractionFile(const Recording& recording);

}  // namespace gdch
