// The levelX drone format (inD, rounD, exiD): XX_recordingMeta.csv, XX_tracksMeta.csv and
// XX_tracks.csv. Positions in metres in the recording's local frame, heading in degrees
// counter-clockwise from +x, velocities in m/s, time as frame / frameRate.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "core/data/recording.h"

namespace gdch {

/// Reads a recording from its three files (streams, so fuzzers and tests can feed text);
/// the names are used in messages. Only motor vehicles are kept (classes car, van, truck,
/// bus, truck_bus, trailer, motorcycle). Throws InputError naming file, line and column.
Recording ReadIndRecording(std::istream& recording_meta, const std::string& recording_meta_name,
                           std::istream& tracks_meta, const std::string& tracks_meta_name,
                           std::istream& tracks, const std::string& tracks_name);

/// Reads the recording whose tracks file is `tracks_path` (XX_tracks.csv); the meta files
/// are the XX_tracksMeta.csv and XX_recordingMeta.csv beside it.
Recording ReadIndRecording(const std::string& tracks_path);

/// The locationId of the recording meta file beside `tracks_path`; "" when the file or the
/// column is missing or unreadable (reading the recording then says why).
std::string IndLocationOf(const std::string& tracks_path);

/// The three files' contents for a recording: [recordingMeta, tracksMeta, tracks].
std::vector<std::string> IndFiles(const Recording& recording);

/// The classes the reader keeps (lower case; matched without case).
const std::vector<std::string>& IndVehicleClasses();
/// True for the class names the reader keeps (any case).
bool IsIndVehicleClass(const std::string& name);

}  // namespace gdch
