#include "core/data/commonroad_format.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/base/input_error.h"
#include "core/data/xml_place.h"

namespace gdch {

namespace {

// [SECTION] obstacles

RecordedSample ReadState(const XmlPlace& at, const pugi::xml_node& state, double dt_s, bool* has_accel) {
  RecordedSample s;
  const pugi::xml_node position = XmlChild(at, state, "position");
  const pugi::xml_node point = position.child("point");
  if (!point) throw InputError(at.Of(position), "expected an exact <point>; a position given as a shape is not supported");
  s.x_m = XmlNumberIn(at, XmlChild(at, point, "x"));
  s.y_m = XmlNumberIn(at, XmlChild(at, point, "y"));
  s.heading_rad = XmlExactIn(at, XmlChild(at, state, "orientation"));
  const double step = XmlExactIn(at, XmlChild(at, state, "time"));
  if (step != std::floor(step) || step < 0)
    throw InputError(at.Of(state.child("time")), "expected a whole time step >= 0, found " + std::to_string(step));
  s.t_s = step * dt_s;
  s.speed_mps = XmlExactIn(at, XmlChild(at, state, "velocity"));
  if (const pugi::xml_node a = state.child("acceleration"))
    s.accel_mps2 = XmlExactIn(at, a);
  else
    *has_accel = false;
  return s;
}

RecordedTrack ReadVehicle(const XmlPlace& at, const pugi::xml_node& obstacle, double dt_s, bool* has_accel) {
  RecordedTrack track;
  track.id = XmlWholeAttribute(at, obstacle, "id");
  track.agent_class = XmlChild(at, obstacle, "type").text().get();
  const pugi::xml_node shape = XmlChild(at, obstacle, "shape");
  const pugi::xml_node rect = shape.child("rectangle");
  if (!rect || std::distance(shape.children().begin(), shape.children().end()) != 1)
    throw InputError(at.Of(shape), "expected one <rectangle>; other shapes cannot be a vehicle's footprint");
  track.length_m = XmlNumberIn(at, XmlChild(at, rect, "length"));
  track.width_m = XmlNumberIn(at, XmlChild(at, rect, "width"));
  if (!(track.length_m > 0) || !(track.width_m > 0))
    throw InputError(at.Of(rect), "expected a positive length and width");
  track.samples.push_back(ReadState(at, XmlChild(at, obstacle, "initialState"), dt_s, has_accel));
  if (const pugi::xml_node trajectory = obstacle.child("trajectory"))
    for (const pugi::xml_node& state : trajectory.children("state"))
      track.samples.push_back(ReadState(at, state, dt_s, has_accel));
  return track;
}

}  // namespace

bool IsCommonRoadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(4096, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  return head.find("<commonRoad") != std::string::npos;
}

Recording ReadCommonRoadRecording(const std::string& text, const std::string& name) {
  const XmlPlace at(text, name);
  pugi::xml_document doc;
  const CommonRoadRoot cr = ReadCommonRoadRoot(at, text, &doc);
  const pugi::xml_node root = cr.node;
  const double dt_s = cr.time_step_s;
  Recording rec;
  rec.dataset = "commonroad";
  rec.id = root.attribute("benchmarkID") ? root.attribute("benchmarkID").value() : FileStem(name);
  if (rec.id.empty()) rec.id = FileStem(name);
  rec.frame_rate_hz = 1.0 / dt_s;
  bool has_accel = true;
  for (const pugi::xml_node& o : root.children()) {
    if (!IsCommonRoadDynamicObstacle(o)) continue;
    const std::string type = XmlChild(at, o, "type").text().get();
    if (!IsCommonRoadVehicleType(type)) {
      // (a pedestrian or bicycle: counted, as every reader counts what it skips)
      ++rec.skipped_tracks;
      rec.skipped_rows_by_class[type] += 1 + static_cast<int64_t>(std::distance(
                                                 o.child("trajectory").children("state").begin(),
                                                 o.child("trajectory").children("state").end()));
      continue;
    }
    rec.tracks.push_back(ReadVehicle(at, o, dt_s, &has_accel));
  }
  rec.records_accel = has_accel;
  FinalizeRecording(&rec, name);
  return rec;
}

Recording ReadCommonRoadRecordingFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return ReadCommonRoadRecording(text.str(), path);
}

}  // namespace gdch
