#include "core/data/interaction_format.h"

#include <cmath>
#include <fstream>
#include <unordered_map>
#include <unordered_set>

#include "core/base/input_error.h"
#include "core/data/csv_stream.h"
#include "core/data/row_checks.h"
#include "core/data/text_table.h"

namespace gdch {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

const std::vector<std::string>& InteractionVehicleTypes() {
  static const std::vector<std::string> types = {"car", "truck", "bus", "motorcycle"};
  return types;
}

Recording ReadInteractionRecording(std::istream& stream, const std::string& name) {
  Recording rec;
  rec.dataset = "interaction";
  rec.id = FileStem(name);
  rec.frame_rate_hz = 10.0;
  rec.records_accel = false;
  CsvStream in(stream, name);
  const int c_track = in.Require("track_id"), c_frame = in.Require("frame_id"),
            c_time = in.Require("timestamp_ms"), c_type = in.Require("agent_type");
  const int c_x = in.Require("x"), c_y = in.Require("y"), c_vx = in.Require("vx"),
            c_vy = in.Require("vy");
  const int c_psi = in.Require("psi_rad"), c_l = in.Require("length"), c_w = in.Require("width");
  const RowChecks check(in, rec);
  std::unordered_map<int64_t, size_t> index;
  std::unordered_set<int64_t> skipped;
  FrameGrid grid(100.0);  // 10 Hz
  while (in.Next()) {
    const int64_t id = in.Integer(c_track);
    const int64_t frame = check.Frame(c_frame);
    const int64_t ms = in.Integer(c_time);
    if (ms < 0) in.Fail(c_time, "expected a time >= 0 ms, found " + std::to_string(ms));
    grid.Check(in, c_frame, frame, static_cast<double>(ms));
    const std::string_view type = in.Text(c_type);
    if (!IsKnownClass(type, InteractionVehicleTypes())) {
      skipped.insert(id);
      ++rec.skipped_rows_by_class[std::string(type)];
      continue;
    }
    // every row's footprint is checked; the track keeps its first row's
    const double length_m = check.Length(c_l), width_m = check.Width(c_w);
    auto [it, added] = index.emplace(id, rec.tracks.size());
    if (added) {
      RecordedTrack t;
      t.id = id;
      t.agent_class = std::string(type);
      t.length_m = length_m;
      t.width_m = width_m;
      rec.tracks.push_back(std::move(t));
    } else {
      const RecordedTrack& t = rec.tracks[it->second];
      if (length_m != t.length_m || width_m != t.width_m)
        check.Warn("footprint changes within a track");
      if (!EqualsIgnoringCase(type, t.agent_class))
        in.Fail(c_type, "track " + std::to_string(id) + " was '" + t.agent_class +
                            "' on an earlier row, found " + std::string(type));
    }
    RecordedSample s;
    s.t_s = static_cast<double>(ms) / 1000.0;
    s.x_m = check.Coordinate(c_x);
    s.y_m = check.Coordinate(c_y);
    s.speed_mps = check.CheckSpeed(std::hypot(check.Velocity(c_vx), check.Velocity(c_vy)), c_vx);
    s.heading_rad = check.Heading(c_psi, 2.0 * kPi);
    rec.tracks[it->second].samples.push_back(s);
  }
  RequireRows(in);
  rec.skipped_tracks = static_cast<int64_t>(skipped.size());
  FinalizeRecording(&rec, name);
  // the format records no acceleration: from the speeds
  for (RecordedTrack& t : rec.tracks) DeriveAccelerationFromSpeed(&t);
  return rec;
}

Recording ReadInteractionRecording(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  return ReadInteractionRecording(in, path);
}

std::string InteractionFile(const Recording& rec) {
  TextTable out({"track_id", "frame_id", "timestamp_ms", "agent_type", "x", "y", "vx", "vy",
                 "psi_rad", "length", "width"});
  for (const RecordedTrack& t : rec.tracks)
    for (const RecordedSample& s : t.samples) {
      const int64_t ms = std::llround(s.t_s * 1000.0);
      out.Row({std::to_string(t.id), std::to_string(ms / 100 + 1), std::to_string(ms),
               t.agent_class.empty() ? "car" : t.agent_class, TextTable::Num(s.x_m),
               TextTable::Num(s.y_m), TextTable::Num(s.speed_mps * std::cos(s.heading_rad)),
               TextTable::Num(s.speed_mps * std::sin(s.heading_rad)), TextTable::Num(s.heading_rad),
               TextTable::Num(t.length_m), TextTable::Num(t.width_m)});
    }
  return out.str();
}

}  // namespace gdch
