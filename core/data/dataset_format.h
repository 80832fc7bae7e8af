// The recorded-traffic formats gdch reads and writes, and where their files are found.
#pragma once

#include <string>
#include <vector>

#include "core/data/recording.h"

namespace gdch {

/// levelX drone data (inD, rounD, exiD), the INTERACTION dataset, NGSIM arterials, CommonRoad
/// scenarios with recorded obstacles (read only).
enum class DatasetFormat { kInd, kInteraction, kNgsim, kCommonRoad };

/// "ind", "interaction", "ngsim", "commonroad".
const char* DatasetFormatName(DatasetFormat format);
/// Parses a format name; false when unknown.
bool ParseDatasetFormat(const std::string& name, DatasetFormat* format);

/// The files of one recording: for inD its tracks file (the two meta files sit beside it
/// as XX_tracksMeta.csv and XX_recordingMeta.csv); for the others the one track file.
struct RecordingSource {
  DatasetFormat format = DatasetFormat::kInd;
  std::string tracks_path;
  /// Where it was recorded: for inD the recording meta file's locationId; for the others
  /// the folder holding the file, relative to the folder searched and less the leading
  /// folders every recording found shares ("DR_USA_Intersection_EP0" from INTERACTION's root,
  /// whose recordings all lie in recorded_trackfiles/<location>/), or the holding folder's
  /// own name when nothing else is left (a file given itself, or alone in the root).
  std::string location;
};

/// The recordings under `path`: a track file itself, or a folder searched recursively (hidden
/// folders skipped) for XX_tracks.csv (inD, as in its data/ folder), vehicle_tracks_*.csv
/// (INTERACTION, as in recorded_trackfiles/<location>/), *.csv and *.txt with a Vehicle_ID
/// column (NGSIM, per-location files) or *.xml whose root is <commonRoad>, in path order. Throws InputError when there is none or
/// `path` is missing.
std::vector<RecordingSource> FindRecordings(const std::string& path, DatasetFormat format);

/// The sources whose location is one of `locations` (a location's name or its FlatName);
/// throws InputError naming the locations found when one of `locations` is none of them.
std::vector<RecordingSource> SelectLocations(const std::vector<RecordingSource>& sources,
                                             const std::vector<std::string>& locations);

/// `text` as one file-name-safe word: every character other than a letter, digit, '.', '_'
/// or '-' becomes '-' ("Lankershim/0830am" -> "Lankershim-0830am").
std::string FlatName(const std::string& text);

/// Reads one recording (the readers of ind_format.h, interaction_format.h, ngsim_format.h,
/// commonroad_format.h);
/// its location is the source's unless the reader found one in the files.
Recording ReadRecording(const RecordingSource& source);

/// Writes `recording` in `format` into folder `dir` (created if missing), every file
/// atomically; returns the paths written. Samples must lie on the frame grid of
/// recording.frame_rate_hz (t = frame / rate); NGSIM always writes 10 Hz. CommonRoad is not
/// written (InputError).
std::vector<std::string> WriteRecording(const Recording& recording, DatasetFormat format,
                                        const std::string& dir);

}  // namespace gdch
