#include "core/io/commonroad_export.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <stdexcept>

#include "core/base/version.h"
#include "core/geom/polyline.h"
#include "core/io/xml_text.h"
#include "core/road/lane_graph.h"

namespace gdch {

namespace {

std::string Point(const Vec2& p) {
  return "<point><x>" + XmlDecimal(p.x()) + "</x><y>" + XmlDecimal(p.y()) + "</y></point>";
}

std::string Exact(const char* element, double v) {
  return std::string("<") + element + "><exact>" + XmlDecimal(v) + "</exact></" + element + ">";
}

// [SECTION] lanelets

// the unit normal to the left at vertex i: the mean of the adjacent segments' normals
Vec2 LeftNormal(const std::vector<Vec2>& c, size_t i) {
  Vec2 dir = Vec2::Zero();
  if (i > 0) dir += (c[i] - c[i - 1]).normalized();
  if (i + 1 < c.size()) dir += (c[i + 1] - c[i]).normalized();
  if (dir.norm() < 1e-12) dir = (c[std::min(i + 1, c.size() - 1)] - c[i > 0 ? i - 1 : 0]).normalized();
  dir.normalize();
  return Vec2(-dir.y(), dir.x());
}

std::string Bound(const char* element, const Lane& lane, double side) {
  std::string out = std::string("    <") + element + ">\n";
  for (size_t i = 0; i < lane.centreline.size(); ++i)
    out += "      " + Point(lane.centreline[i] + side * 0.5 * lane.width_m * LeftNormal(lane.centreline, i)) + "\n";
  return out + "    </" + element + ">\n";
}

// the road's stop line across the lane's end, if any
const StopLine* StopLineAtEnd(const Road& road, const Lane& lane) {
  for (const StopLine& line : road.stop_lines)
    if (PointSegmentDistance(lane.centreline.back(), line.from, line.to) < 0.5 * lane.width_m) return &line;
  return nullptr;
}

std::string Lanelet(const Road& road, const LaneGraph& g, size_t i, int64_t first_id) {
  const Lane& lane = road.lanes[i];
  std::string out = "  <lanelet id=\"" + std::to_string(first_id + static_cast<int64_t>(i)) + "\">\n";
  out += Bound("leftBound", lane, 1.0) + Bound("rightBound", lane, -1.0);
  for (int p : g.predecessors[i]) out += "    <predecessor ref=\"" + std::to_string(first_id + p) + "\"/>\n";
  for (int s : g.successors[i]) out += "    <successor ref=\"" + std::to_string(first_id + s) + "\"/>\n";
  if (const StopLine* stop = StopLineAtEnd(road, lane))
    out += "    <stopLine>" + Point(stop->from) + Point(stop->to) + "<lineMarking>solid</lineMarking></stopLine>\n";
  out += "    <laneletType>urban</laneletType>\n";
  if (g.connector[i]) out += "    <laneletType>intersection</laneletType>\n";
  return out + "  </lanelet>\n";
}

// [SECTION] obstacles and the planning problem

std::string State(const char* element, const TrackSample& s, int step, const std::string& indent) {
  return indent + "<" + element + "><position>" + Point(Vec2(s.x_m, s.y_m)) + "</position>" +
         Exact("orientation", s.heading_rad) + "<time><exact>" + std::to_string(step) + "</exact></time>" +
         Exact("velocity", s.speed_mps) + "</" + element + ">\n";
}

std::string Obstacle(const CommonRoadObstacle& o) {
  std::string out = "  <dynamicObstacle id=\"" + std::to_string(o.id) + "\">\n    <type>" + XmlEscaped(o.type) +
                    "</type>\n    <shape><rectangle><length>" + XmlDecimal(o.length_m) + "</length><width>" +
                    XmlDecimal(o.width_m) + "</width></rectangle></shape>\n";
  out += State("initialState", o.states.front(), 0, "    ");
  out += "    <trajectory>\n";
  if (o.states.size() == 1) out += State("state", o.states.front(), 1, "      ");
  for (size_t k = 1; k < o.states.size(); ++k) out += State("state", o.states[k], static_cast<int>(k), "      ");
  return out + "    </trajectory>\n  </dynamicObstacle>\n";
}

std::string PlanningProblem(const CommonRoadObstacle& o, int64_t id, size_t last_step) {
  const TrackSample& s = o.states.front();
  return "  <planningProblem id=\"" + std::to_string(id) + "\">\n    <initialState><position>" +
         Point(Vec2(s.x_m, s.y_m)) + "</position>" + Exact("velocity", s.speed_mps) +
         Exact("orientation", s.heading_rad) + Exact("yawRate", 0.0) + Exact("slipAngle", 0.0) +
         "<time><exact>0</exact></time></initialState>\n    <goalState><time><intervalStart>" +
         std::to_string(std::max<size_t>(1, last_step)) + "</intervalStart><intervalEnd>" +
         std::to_string(std::max<size_t>(1, last_step)) + "</intervalEnd></time></goalState>\n  </planningProblem>\n";
}

}  // namespace

std::string CommonRoadBenchmarkId(const std::string& name) {
  std::string scene;
  for (char c : name)
    if (std::isalnum(static_cast<unsigned char>(c)) && scene.size() < 40) scene += c;
  if (scene.empty()) scene = "Gdch";
  scene[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(scene[0])));
  return "ZAM_" + scene + "-1_1_T-1";
}

std::string CommonRoadXml(const Road& road, const std::vector<CommonRoadObstacle>& obstacles,
                          const CommonRoadHeader& header) {
  if (road.lanes.empty()) throw std::invalid_argument("CommonRoad needs at least one lanelet: the road has no lanes");
  if (obstacles.empty()) throw std::invalid_argument("CommonRoad needs a planning problem: there is no vehicle");
  std::set<int64_t> ids;
  int64_t largest = 0;
  size_t last_step = 1;
  for (const CommonRoadObstacle& o : obstacles) {
    if (o.id <= 0 || !ids.insert(o.id).second)
      throw std::invalid_argument("obstacle id " + std::to_string(o.id) + " is not positive or not unique");
    if (o.states.empty()) throw std::invalid_argument("obstacle " + std::to_string(o.id) + " has no state");
    largest = std::max(largest, o.id);
    last_step = std::max(last_step, o.states.size() - 1);
  }
  for (const Lane& l : road.lanes)
    if (l.centreline.size() < 2) throw std::invalid_argument("lane \"" + l.id + "\" has fewer than two points");
  const int64_t first_lanelet = largest + 1;
  const LaneGraph g = BuildLaneGraph(road);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<commonRoad commonRoadVersion=\"2020a\" benchmarkID=\"" + XmlEscaped(header.benchmark_id) + "\" date=\"" +
         XmlEscaped(header.date) + "\" author=\"" + XmlEscaped(header.author) + "\" affiliation=\"" +
         XmlEscaped(header.affiliation) + "\" source=\"" + XmlEscaped(header.source) + "\" timeStepSize=\"" +
         XmlDecimal(header.time_step_s) + "\">\n";
  out += "  <location><geoNameId>-999</geoNameId><gpsLatitude>999</gpsLatitude><gpsLongitude>999</gpsLongitude></location>\n";
  out += "  <scenarioTags><urban/></scenarioTags>\n";
  for (size_t i = 0; i < road.lanes.size(); ++i) out += Lanelet(road, g, i, first_lanelet);
  for (const CommonRoadObstacle& o : obstacles) out += Obstacle(o);
  out += PlanningProblem(obstacles.front(), first_lanelet + static_cast<int64_t>(road.lanes.size()), last_step);
  return out + "</commonRoad>\n";
}

std::vector<CommonRoadObstacle> PlayedObstacles(const GameTree& tree, const SimulationResult& result, size_t outcome) {
  if (outcome >= result.outcomes.size())
    throw std::out_of_range("outcome " + std::to_string(outcome) + " of " + std::to_string(result.outcomes.size()));
  const Scenario& s = tree.scenario();
  bool own_ids = true;
  for (const VehicleDef& v : s.vehicles) own_ids = own_ids && v.id > 0;
  std::vector<CommonRoadObstacle> out;
  for (int i = 0; i < tree.vehicle_count(); ++i) {
    const VehicleDef& v = s.vehicles[i];
    CommonRoadObstacle o;
    o.id = own_ids ? v.id : i + 1;
    o.length_m = v.length_m;
    o.width_m = v.width_m;
    o.states = OutcomeMotion(tree, result.outcomes[outcome], i);
    out.push_back(std::move(o));
  }
  return out;
}

std::vector<CommonRoadObstacle> RecordedObstacles(const Recording& recording, const std::vector<int64_t>& track_ids,
                                                  double from_s, double to_s) {
  const double dt_s = 1.0 / recording.frame_rate_hz;
  std::vector<CommonRoadObstacle> out;
  for (int64_t id : track_ids) {
    const auto track = std::find_if(recording.tracks.begin(), recording.tracks.end(),
                                    [&](const RecordedTrack& t) { return t.id == id; });
    if (track == recording.tracks.end()) throw std::invalid_argument("no track " + std::to_string(id));
    CommonRoadObstacle o;
    o.id = id;
    const std::string& c = track->agent_class;
    o.type = c == "truck" || c == "bus" ? c : "car";
    o.length_m = track->length_m;
    o.width_m = track->width_m;
    for (const RecordedSample& r : track->samples) {
      if (r.t_s < from_s - 1e-9 || r.t_s > to_s + 1e-9) continue;
      const double step = (r.t_s - from_s) / dt_s;
      if (std::abs(step - std::round(step)) > 1e-6 || std::llround(step) != static_cast<long long>(o.states.size()))
        throw std::invalid_argument("track " + std::to_string(id) + ": a sample off the frame grid or missing at " +
                                    std::to_string(r.t_s) + " s");
      o.states.push_back({r.t_s - from_s, r.x_m, r.y_m, r.heading_rad, r.speed_mps});
    }
    if (o.states.empty()) throw std::invalid_argument("track " + std::to_string(id) + " has no sample at " + std::to_string(from_s) + " s");
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace gdch
