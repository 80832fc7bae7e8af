#include "core/data/commonroad_format.h"

#include <pugixml.hpp>

#include <fstream>

#include "core/base/input_error.h"
#include "core/data/commonroad_elements.h"

namespace gdch {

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
    rec.tracks.push_back(ReadCommonRoadVehicle(at, o, dt_s, &has_accel));
  }
  rec.records_accel = has_accel;
  FinalizeRecording(&rec, name);
  return rec;
}

Recording ReadCommonRoadRecordingFile(const std::string& path) {
  return ReadCommonRoadRecording(ReadCommonRoadText(path), path);
}

}  // namespace gdch
