// The recorded-traffic formats gdch reads and writes, and where their files are found.
#pragma once

#include <string>
#include <vector>

#include "core/data/recording.h"

namespace gdch {

/// levelX drone data (inD, rounD, exiD), the INTERACTION dataset, NGSIM arterials.
enum class DatasetFormat { kInd, kInteraction, kNgsim };

/// "ind", "interaction", "ngsim".
const char* DatasetFormatName(DatasetFormat format);
/// Parses a format name; false when unknown.
bool ParseDatasetFormat(const std::string& name, DatasetFormat* format);

/// The files of one recording: for inD its tracks file (the two meta files sit beside it
/// as XX_tracksMeta.csv and XX_recordingMeta.csv); for the others the one track file.
struct RecordingSource {
  DatasetFormat format = DatasetFormat::kInd;
  std::string tracks_path;
};

/// The recordings under `path`: a track file itself, or a folder searched (not
/// recursively) for XX_tracks.csv (inD), vehicle_tracks_*.csv (INTERACTION) or *.csv and
/// *.txt (NGSIM), in name order. Throws InputError when there is none or `path` is missing.
std::vector<RecordingSource> FindRecordings(const std::string& path, DatasetFormat format);

/// Reads one recording (the readers of ind_format.h, interaction_format.h, ngsim_format.h).
Recording ReadRecording(const RecordingSource& source);

/// Writes `recording` in `format` into folder `dir` (created if missing), every file
/// atomically; returns the paths written. Samples must lie on the frame grid of
/// recording.frame_rate_hz (t = frame / rate); NGSIM always writes 10 Hz.
std::vector<std::string> WriteRecording(const Recording& recording, DatasetFormat format,
                                        const std::string& dir);

}  // namespace gdch
