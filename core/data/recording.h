// A recording of road traffic in dataset-neutral form: tracks of poses over time, in SI
// units and one right-handed world frame, whatever the source dataset's conventions.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace gdch {

/// One observation of a road user.
struct RecordedSample {
  /// Time since the recording's start [s].
  double t_s = 0.0;
  /// Position of the footprint centre [m, world frame].
  double x_m = 0.0;
  double y_m = 0.0;
  /// Heading [rad, counter-clockwise from +x]; derived from the motion for datasets that do
  /// not record it (NGSIM).
  double heading_rad = 0.0;
  /// Speed over ground [m/s], >= 0.
  double speed_mps = 0.0;
  /// Longitudinal acceleration [m/s^2] (as recorded, or from the speed's change).
  double accel_mps2 = 0.0;
};

/// The whole observed life of one road user, samples in increasing time.
struct RecordedTrack {
  int64_t id = 0;
  /// The dataset's class name ("car", "truck_bus", "auto", ...).
  std::string agent_class;
  /// Footprint [m].
  double length_m = 4.5;
  double width_m = 1.8;
  std::vector<RecordedSample> samples;
};

/// One recording: the tracks of one file set of a dataset.
struct Recording {
  /// "ind", "interaction", "ngsim" or "commonroad".
  std::string dataset;
  /// The dataset's recording id or file stem.
  std::string id;
  /// Where it was recorded: inD's locationId, else the folder the file lies in (see
  /// RecordingSource::location). Empty when unknown.
  std::string location;
  /// Frames per second of the source [Hz].
  double frame_rate_hz = 0.0;
  /// False when the format records no acceleration (INTERACTION): the samples' accel_mps2
  /// is then a finite difference and extraction estimates it by a local fit instead.
  bool records_accel = true;
  /// Motor vehicles only: the readers skip pedestrians, cyclists and any class they do not
  /// know, counting the tracks and, by class as written, the rows.
  std::vector<RecordedTrack> tracks;
  int64_t skipped_tracks = 0;
  std::map<std::string, int64_t> skipped_rows_by_class;
  /// Values possible but implausible at an intersection, counted by kind (row_checks.h).
  std::map<std::string, int64_t> warnings;
};

/// Puts every track's samples in time order and checks them: two samples of one track at
/// the same time, a negative speed or a non-positive footprint are InputErrors naming
/// `source` and the track. Tracks are sorted by id.
void FinalizeRecording(Recording* recording, const std::string& source);

/// Fills each sample's heading from the direction of motion (central differences over
/// samples at least `min_step_m` apart; held while the vehicle stands still), for datasets
/// that record none.
void DeriveHeadingFromMotion(RecordedTrack* track, double min_step_m = 0.5);

/// Fills each sample's acceleration from the speeds (central differences; one-sided at the
/// ends), for datasets that record none.
void DeriveAccelerationFromSpeed(RecordedTrack* track);

/// The file name of a path without folders and extension ("vehicle_tracks_000").
std::string FileStem(const std::string& path);

/// Bytes held by a recording's samples (for the bounded-memory claim in docs/data.md).
size_t RecordingBytes(const Recording& recording);

}  // namespace gdch
