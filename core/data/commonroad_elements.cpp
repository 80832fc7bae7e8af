#include "core/data/commonroad_elements.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "core/base/input_error.h"
#include "core/geom/path.h"

namespace gdch {

namespace {

RecordedSample ReadState(const XmlPlace& at, const pugi::xml_node& state, double dt_s, bool* has_accel, int64_t* step_out) {
  RecordedSample s;
  const pugi::xml_node position = XmlChild(at, state, "position");
  const pugi::xml_node point = position.child("point");
  if (!point) throw InputError(at.Of(position), "expected an exact <point>; a position given as a shape is not supported");
  const Vec2 p = ReadCommonRoadPoint(at, point);
  s.x_m = p.x(), s.y_m = p.y();
  s.heading_rad = XmlExactIn(at, XmlChild(at, state, "orientation"));
  const pugi::xml_node time = XmlChild(at, state, "time");
  const double step = XmlExactIn(at, time);
  if (step != std::floor(step) || step < 0 || step > 1e9)
    throw InputError(at.Of(time), "expected a whole time step >= 0, found " + std::to_string(step));
  *step_out = static_cast<int64_t>(step);
  s.t_s = step * dt_s;
  const pugi::xml_node velocity = XmlChild(at, state, "velocity");
  s.speed_mps = XmlExactIn(at, velocity);
  if (s.speed_mps < 0) throw InputError(at.Of(velocity), "expected a speed >= 0");
  if (const pugi::xml_node a = state.child("acceleration"))
    s.accel_mps2 = XmlExactIn(at, a);
  else
    *has_accel = false;
  return s;
}

}  // namespace

CommonRoadRoot ReadCommonRoadRoot(const XmlPlace& at, const std::string& text, pugi::xml_document* doc) {
  ParseXml(at, text, doc);
  CommonRoadRoot root;
  root.node = doc->child("commonRoad");
  if (!root.node) throw InputError(at.name() + ": line 1", "not a CommonRoad file: expected the root element <commonRoad>");
  root.version = root.node.attribute("commonRoadVersion").value();
  if (root.version != "2020a" && root.version != "2018b")
    throw InputError(at.Of(root.node), "commonRoadVersion \"" + root.version + "\": gdch reads 2020a and 2018b");
  const pugi::xml_attribute step = root.node.attribute("timeStepSize");
  char* end = nullptr;
  root.time_step_s = std::strtod(step.value(), &end);
  if (!step || end == step.value() || *end || !(root.time_step_s > 0) || !std::isfinite(root.time_step_s))
    throw InputError(at.Of(root.node), "expected a positive timeStepSize, found \"" + std::string(step.value()) + "\"");
  return root;
}

bool IsCommonRoadVehicleType(const std::string& type) {
  return type == "car" || type == "truck" || type == "bus" || type == "taxi" || type == "priorityVehicle";
}

bool IsCommonRoadDynamicObstacle(const pugi::xml_node& node) {
  const std::string tag = node.name();
  return tag == "dynamicObstacle" || (tag == "obstacle" && std::string(node.child("role").text().get()) == "dynamic");
}

Vec2 ReadCommonRoadPoint(const XmlPlace& at, const pugi::xml_node& point) {
  const Vec2 p(XmlNumberIn(at, XmlChild(at, point, "x")), XmlNumberIn(at, XmlChild(at, point, "y")));
  if (std::abs(p.x()) > kMaxCoordinate_m || std::abs(p.y()) > kMaxCoordinate_m)
    throw InputError(at.Of(point), "a coordinate beyond 1000 km from the origin");
  return p;
}

RecordedTrack ReadCommonRoadVehicle(const XmlPlace& at, const pugi::xml_node& obstacle, double dt_s, bool* has_accel) {
  RecordedTrack track;
  track.id = XmlWholeAttribute(at, obstacle, "id");
  track.agent_class = XmlChild(at, obstacle, "type").text().get();
  const pugi::xml_node shape = XmlChild(at, obstacle, "shape");
  const pugi::xml_node rect = shape.child("rectangle");
  if (!rect || std::distance(shape.children().begin(), shape.children().end()) != 1)
    throw InputError(at.Of(shape), "expected one <rectangle>; other shapes cannot be a vehicle's footprint");
  track.length_m = XmlNumberIn(at, XmlChild(at, rect, "length"));
  track.width_m = XmlNumberIn(at, XmlChild(at, rect, "width"));
  if (!(track.length_m > 0) || !(track.width_m > 0)) throw InputError(at.Of(rect), "expected a positive length and width");
  std::set<int64_t> steps;
  const auto read = [&](const pugi::xml_node& state) {
    int64_t step = 0;
    track.samples.push_back(ReadState(at, state, dt_s, has_accel, &step));
    if (!steps.insert(step).second)
      throw InputError(at.Of(state), "a second state at time step " + std::to_string(step));
  };
  read(XmlChild(at, obstacle, "initialState"));
  for (const pugi::xml_node& state : obstacle.child("trajectory").children("state")) read(state);
  return track;
}

std::string ReadCommonRoadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace gdch
