#include "core/data/ngsim_format.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <unordered_map>

#include "core/base/input_error.h"
#include "core/data/csv_stream.h"
#include "core/data/row_checks.h"
#include "core/data/text_table.h"
#include "core/data/track_geometry.h"

namespace gdch {

namespace {

constexpr double kPi = 3.14159265358979323846;
// an arbitrary epoch for written files: 2005-06-15 (the Lankershim collection day) [ms]
constexpr int64_t kWrittenEpochMs = 1118846979200;

const char* ClassName(int64_t v_class) {
  switch (v_class) {
    case 1:
      return "motorcycle";
    case 2:
      return "auto";
    case 3:
      return "truck";
    default:
      return nullptr;
  }
}

}  // namespace

Recording ReadNgsimRecording(std::istream& stream, const std::string& name) {
  Recording rec;
  rec.dataset = "ngsim";
  rec.id = FileStem(name);
  rec.frame_rate_hz = 10.0;
  CsvStream in(stream, name);
  const int c_id = in.Require("Vehicle_ID"), c_frame = in.Require("Frame_ID"),
            c_time = in.Require("Global_Time");
  const int c_x = in.Require("Local_X"), c_y = in.Require("Local_Y");
  const int c_l = in.Require("v_Length"), c_w = in.Require("v_Width"),
            c_class = in.Require("v_Class");
  const int c_v = in.Require("v_Vel"), c_a = in.Require("v_Acc");
  const RowChecks check(in, rec);
  std::unordered_map<int64_t, size_t> index;
  int64_t earliest_ms = std::numeric_limits<int64_t>::max();
  std::vector<std::vector<int64_t>> times_ms;  // per track, kept exact until the epoch is known
  FrameGrid grid(100.0);  // 10 Hz
  while (in.Next()) {
    const int64_t id = in.Integer(c_id);
    const int64_t frame = check.Frame(c_frame);
    const int64_t ms = in.Integer(c_time);
    grid.Check(in, c_frame, frame, static_cast<double>(ms));
    const int64_t v_class = in.Integer(c_class);
    const char* class_name = ClassName(v_class);
    if (!class_name)
      in.Fail(c_class, "expected v_Class 1 (motorcycle), 2 (auto) or 3 (truck), found " +
                           std::to_string(v_class));
    // every row's footprint is checked; the track keeps its first row's
    const double length_m = check.Length(c_l, kMetresPerFoot),
                 width_m = check.Width(c_w, kMetresPerFoot);
    auto [it, added] = index.emplace(id, rec.tracks.size());
    if (added) {
      RecordedTrack t;
      t.id = id;
      t.agent_class = class_name;
      t.length_m = length_m;
      t.width_m = width_m;
      rec.tracks.push_back(std::move(t));
      times_ms.emplace_back();
    } else if (length_m != rec.tracks[it->second].length_m ||
               width_m != rec.tracks[it->second].width_m) {
      check.Warn("footprint changes within a track");
    }
    earliest_ms = std::min(earliest_ms, ms);
    RecordedSample s;
    s.x_m = check.Coordinate(c_x, kMetresPerFoot);
    s.y_m = check.Coordinate(c_y, kMetresPerFoot);
    s.speed_mps = check.Speed(c_v, kMetresPerFoot);
    s.accel_mps2 = check.Acceleration(c_a, kMetresPerFoot);
    rec.tracks[it->second].samples.push_back(s);
    times_ms[it->second].push_back(ms);
  }
  RequireRows(in);
  for (size_t k = 0; k < rec.tracks.size(); ++k)
    for (size_t i = 0; i < rec.tracks[k].samples.size(); ++i)
      rec.tracks[k].samples[i].t_s = static_cast<double>(times_ms[k][i] - earliest_ms) / 1000.0;
  FinalizeRecording(&rec, name);
  // NGSIM has no heading: from the motion (v_Acc is kept as recorded)
  for (RecordedTrack& t : rec.tracks) DeriveHeadingFromMotion(&t);
  return rec;
}

Recording ReadNgsimRecording(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  return ReadNgsimRecording(in, path);
}

std::string NgsimFile(const Recording& rec) {
  TextTable out({"Vehicle_ID", "Frame_ID",  "Total_Frames",  "Global_Time", "Local_X",
                 "Local_Y",    "Global_X",  "Global_Y",      "v_Length",    "v_Width",
                 "v_Class",    "v_Vel",     "v_Acc",         "Lane_ID",     "O_Zone",
                 "D_Zone",     "Int_ID",    "Section_ID",    "Direction",   "Movement",
                 "Preceding",  "Following", "Space_Headway", "Time_Headway"});
  const double ft = 1.0 / kMetresPerFoot;
  for (const RecordedTrack& t : rec.tracks) {
    if (t.samples.empty()) continue;
    // direction from the initial heading, movement from the turn
    const double h = t.samples.front().heading_rad;
    const int direction =
        1 + static_cast<int>(std::lround(std::fmod(h / (kPi / 2) + 8.0, 4.0))) % 4;
    const TrackShape shape = ClassifyTrack(t);
    const int movement = shape.turn == TurnKind::kLeft ? 2 : shape.turn == TurnKind::kRight ? 3 : 1;
    const int v_class = t.agent_class == "motorcycle" ? 1 : t.agent_class == "truck" ? 3 : 2;
    for (const RecordedSample& s : t.samples) {
      const int64_t ms = std::llround(s.t_s * 1000.0);
      out.Row({std::to_string(t.id),
               std::to_string(ms / 100 + 1),
               std::to_string(t.samples.size()),
               std::to_string(kWrittenEpochMs + ms),
               TextTable::Num(s.x_m * ft),
               TextTable::Num(s.y_m * ft),
               TextTable::Num(6451000.0 + s.x_m * ft),
               TextTable::Num(1873000.0 + s.y_m * ft),
               TextTable::Num(t.length_m * ft),
               TextTable::Num(t.width_m * ft),
               std::to_string(v_class),
               TextTable::Num(s.speed_mps * ft),
               TextTable::Num(s.accel_mps2 * ft),
               "0",
               "0",
               "0",
               "0",
               "0",
               std::to_string(direction),
               std::to_string(movement),
               "0",
               "0",
               "0",
               "0"});
    }
  }
  return out.str();
}

}  // namespace gdch
