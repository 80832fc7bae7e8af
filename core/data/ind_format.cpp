#include "core/data/ind_format.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include "core/base/input_error.h"
#include "core/data/csv_stream.h"
#include "core/data/row_checks.h"
#include "core/data/text_table.h"

namespace gdch {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Sibling(const std::string& tracks_path, const std::string& suffix) {
  const std::string tail = "tracks.csv";
  if (tracks_path.size() < tail.size() ||
      tracks_path.compare(tracks_path.size() - tail.size(), tail.size(), tail) != 0)
    throw InputError(tracks_path, "an inD tracks file is named XX_tracks.csv");
  return tracks_path.substr(0, tracks_path.size() - tail.size()) + suffix;
}

struct TrackMeta {
  std::string agent_class;
  double length_m = 0.0, width_m = 0.0;
};

}  // namespace

const std::vector<std::string>& IndVehicleClasses() {
  static const std::vector<std::string> classes = {"car",       "van",     "truck",     "bus",
                                                   "truck_bus", "trailer", "motorcycle"};
  return classes;
}

bool IsIndVehicleClass(const std::string& name) { return IsKnownClass(name, IndVehicleClasses()); }

namespace {

// the recording meta file: one row with the id, the location and the frame rate
void ReadRecordingMeta(std::istream& stream, const std::string& name, Recording* rec) {
  CsvStream meta(stream, name);
  const int c_id = meta.Require("recordingId"), c_rate = meta.Require("frameRate");
  const int c_location = meta.Find("locationId");
  if (!meta.Next()) throw InputError(name, "no recording row after the header");
  rec->id = std::string(meta.Text(c_id));
  if (c_location >= 0) rec->location = std::string(meta.Text(c_location));
  rec->frame_rate_hz = meta.Number(c_rate);
  if (!(rec->frame_rate_hz > 0.0 && rec->frame_rate_hz <= 1000.0))
    meta.Fail(c_rate,
              "expected a frame rate in (0, 1000] Hz, found " + std::string(meta.Text(c_rate)));
  if (meta.Next()) meta.FailRow("expected one recording row, found another");
}

// the tracks meta file: class and footprint of every track
std::unordered_map<int64_t, TrackMeta> ReadTracksMeta(std::istream& stream,
                                                      const std::string& name, Recording& rec) {
  std::unordered_map<int64_t, TrackMeta> metas;
  CsvStream meta(stream, name);
  const int c_track = meta.Require("trackId"), c_class = meta.Require("class");
  const int c_w = meta.Require("width"), c_l = meta.Require("length");
  const RowChecks check(meta, rec);
  while (meta.Next()) {
    const int64_t id = meta.Integer(c_track);
    TrackMeta m;
    m.agent_class = std::string(meta.Text(c_class));
    // (pedestrians and cyclists have no footprint in the format: read for vehicles only)
    if (IsIndVehicleClass(m.agent_class)) {
      m.width_m = check.Width(c_w);
      m.length_m = check.Length(c_l);
    }
    if (!metas.emplace(id, m).second)
      meta.Fail(c_track, "track " + std::to_string(id) + " is listed twice");
  }
  return metas;
}

}  // namespace

Recording ReadIndRecording(std::istream& recording_meta, const std::string& recording_meta_name,
                           std::istream& tracks_meta, const std::string& tracks_meta_name,
                           std::istream& tracks, const std::string& tracks_name) {
  Recording rec;
  rec.dataset = "ind";
  ReadRecordingMeta(recording_meta, recording_meta_name, &rec);
  const std::unordered_map<int64_t, TrackMeta> metas =
      ReadTracksMeta(tracks_meta, tracks_meta_name, rec);
  // tracks: one row per track and frame
  CsvStream in(tracks, tracks_name);
  const int c_track = in.Require("trackId"), c_frame = in.Require("frame");
  const int c_x = in.Require("xCenter"), c_y = in.Require("yCenter"), c_h = in.Require("heading");
  const int c_vx = in.Require("xVelocity"), c_vy = in.Require("yVelocity");
  const int c_lon_a = in.Find("lonAcceleration");
  const RowChecks check(in, rec);
  std::unordered_map<int64_t, size_t> index;
  std::unordered_map<int64_t, bool> skipped;
  while (in.Next()) {
    const int64_t id = in.Integer(c_track);
    const auto meta = metas.find(id);
    if (meta == metas.end())
      in.Fail(c_track, "track " + std::to_string(id) + " is not in " + tracks_meta_name);
    const int64_t frame = check.Frame(c_frame);
    if (!IsIndVehicleClass(meta->second.agent_class)) {
      skipped[id] = true;
      ++rec.skipped_rows_by_class[meta->second.agent_class];
      continue;
    }
    auto [it, added] = index.emplace(id, rec.tracks.size());
    if (added) {
      RecordedTrack t;
      t.id = id;
      t.agent_class = meta->second.agent_class;
      t.length_m = meta->second.length_m;
      t.width_m = meta->second.width_m;
      rec.tracks.push_back(std::move(t));
    }
    RecordedSample s;
    s.t_s = static_cast<double>(frame) / rec.frame_rate_hz;
    s.x_m = check.Coordinate(c_x);
    s.y_m = check.Coordinate(c_y);
    s.heading_rad = check.Heading(c_h, 360.0) * kPi / 180.0;
    s.speed_mps = check.CheckSpeed(std::hypot(check.Velocity(c_vx), check.Velocity(c_vy)), c_vx);
    s.accel_mps2 = c_lon_a >= 0 ? check.Acceleration(c_lon_a) : 0.0;
    rec.tracks[it->second].samples.push_back(s);
  }
  RequireRows(in);
  rec.skipped_tracks = static_cast<int64_t>(skipped.size());
  FinalizeRecording(&rec, tracks_name);
  return rec;
}

Recording ReadIndRecording(const std::string& tracks_path) {
  const std::string rec_meta = Sibling(tracks_path, "recordingMeta.csv");
  const std::string tracks_meta = Sibling(tracks_path, "tracksMeta.csv");
  std::ifstream a(rec_meta, std::ios::binary), b(tracks_meta, std::ios::binary),
      c(tracks_path, std::ios::binary);
  if (!a)
    throw InputError(rec_meta,
                     "cannot open file (inD needs XX_recordingMeta.csv beside XX_tracks.csv)");
  if (!b)
    throw InputError(tracks_meta,
                     "cannot open file (inD needs XX_tracksMeta.csv beside XX_tracks.csv)");
  if (!c) throw InputError(tracks_path, "cannot open file");
  return ReadIndRecording(a, rec_meta, b, tracks_meta, c, tracks_path);
}

std::string IndLocationOf(const std::string& tracks_path) {
  try {
    std::ifstream file(Sibling(tracks_path, "recordingMeta.csv"), std::ios::binary);
    if (!file) return "";
    CsvStream meta(file, tracks_path);
    const int c_location = meta.Find("locationId");
    if (c_location < 0 || !meta.Next()) return "";
    return std::string(meta.Text(c_location));
  } catch (const InputError&) {
    return "";  // (reading the recording reports what is wrong with the file)
  }
}

std::vector<std::string> IndFiles(const Recording& rec) {
  const double rate = rec.frame_rate_hz;
  TextTable meta({"recordingId", "locationId", "frameRate", "speedLimit", "weekday", "startTime",
                  "duration", "numTracks", "numVehicles", "numVRUs", "latLocation", "lonLocation",
                  "xUtmOrigin", "yUtmOrigin", "orthoPxToMeter"});
  double duration = 0.0;
  for (const RecordedTrack& t : rec.tracks)
    if (!t.samples.empty()) duration = std::max(duration, t.samples.back().t_s);
  const std::string n = std::to_string(rec.tracks.size());
  meta.Row({rec.id, "0", TextTable::Num(rate), "13.89", "monday", "8", TextTable::Num(duration), n,
            n, "0", "50.78", "6.07", "0", "0", "0.0127"});
  TextTable tracks_meta({"recordingId", "trackId", "initialFrame", "finalFrame", "numFrames",
                         "width", "length", "class"});
  TextTable tracks({"recordingId", "trackId", "frame", "trackLifetime", "xCenter", "yCenter",
                    "heading", "width", "length", "xVelocity", "yVelocity", "xAcceleration",
                    "yAcceleration", "lonVelocity", "latVelocity", "lonAcceleration",
                    "latAcceleration"});
  for (const RecordedTrack& t : rec.tracks) {
    if (t.samples.empty()) continue;
    const int64_t first = std::llround(t.samples.front().t_s * rate),
                  last = std::llround(t.samples.back().t_s * rate);
    tracks_meta.Row({rec.id, std::to_string(t.id), std::to_string(first), std::to_string(last),
                     std::to_string(t.samples.size()), TextTable::Num(t.width_m),
                     TextTable::Num(t.length_m), t.agent_class.empty() ? "car" : t.agent_class});
    for (const RecordedSample& s : t.samples) {
      const int64_t frame = std::llround(s.t_s * rate);
      const double c = std::cos(s.heading_rad), sn = std::sin(s.heading_rad);
      double heading_deg = s.heading_rad * 180.0 / kPi;
      heading_deg = std::fmod(heading_deg, 360.0);
      if (heading_deg < 0.0) heading_deg += 360.0;
      tracks.Row({rec.id, std::to_string(t.id), std::to_string(frame),
                  std::to_string(frame - first), TextTable::Num(s.x_m), TextTable::Num(s.y_m),
                  TextTable::Num(heading_deg), TextTable::Num(t.width_m),
                  TextTable::Num(t.length_m), TextTable::Num(s.speed_mps * c),
                  TextTable::Num(s.speed_mps * sn), TextTable::Num(s.accel_mps2 * c),
                  TextTable::Num(s.accel_mps2 * sn), TextTable::Num(s.speed_mps), "0",
                  TextTable::Num(s.accel_mps2), "0"});
    }
  }
  return {meta.str(), tracks_meta.str(), tracks.str()};
}

}  // namespace gdch
