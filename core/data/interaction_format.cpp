#include "core/data/interaction_format.h"

#include <cmath>
#include <fstream>
#include <unordered_map>
#include <unordered_set>

#include "core/base/input_error.h"
#include "core/data/csv_stream.h"
#include "core/data/text_table.h"

namespace gdch {

namespace {

bool IsVehicleType(std::string_view t) {
  return t == "car" || t == "truck" || t == "bus" || t == "motorcycle";
}

}  // namespace

Recording ReadInteractionRecording(std::istream& stream, const std::string& name) {
  Recording rec;
  rec.dataset = "interaction";
  rec.id = FileStem(name);
  rec.frame_rate_hz = 10.0;
  rec.records_accel = false;
  CsvStream in(stream, name);
  const int c_track = in.Require("track_id"), c_time = in.Require("timestamp_ms"),
            c_type = in.Require("agent_type");
  const int c_x = in.Require("x"), c_y = in.Require("y"), c_vx = in.Require("vx"),
            c_vy = in.Require("vy");
  const int c_psi = in.Require("psi_rad"), c_l = in.Require("length"), c_w = in.Require("width");
  std::unordered_map<int64_t, size_t> index;
  std::unordered_set<int64_t> skipped;
  while (in.Next()) {
    const int64_t id = in.Integer(c_track);
    const std::string_view type = in.Text(c_type);
    if (!IsVehicleType(type)) {
      skipped.insert(id);
      continue;
    }
    auto [it, added] = index.emplace(id, rec.tracks.size());
    if (added) {
      RecordedTrack t;
      t.id = id;
      t.agent_class = std::string(type);
      t.length_m = in.Number(c_l);
      t.width_m = in.Number(c_w);
      if (!(t.length_m > 0.0))
        in.Fail(c_l, "expected a positive vehicle length [m], found " + std::string(in.Text(c_l)));
      if (!(t.width_m > 0.0))
        in.Fail(c_w, "expected a positive vehicle width [m], found " + std::string(in.Text(c_w)));
      rec.tracks.push_back(std::move(t));
    }
    RecordedSample s;
    s.t_s = in.Number(c_time) / 1000.0;
    s.x_m = in.Number(c_x);
    s.y_m = in.Number(c_y);
    s.speed_mps = std::hypot(in.Number(c_vx), in.Number(c_vy));
    s.heading_rad = in.Number(c_psi);
    rec.tracks[it->second].samples.push_back(s);
  }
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
