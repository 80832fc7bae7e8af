#include "core/data/commonroad_import.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <map>
#include <set>

#include "core/base/input_error.h"
#include "core/check/scenario_check.h"
#include "core/data/commonroad_elements.h"
#include "core/geom/path.h"
#include "core/geom/polyline.h"

namespace gdch {

namespace {

// a path follows successors at most this far ahead of the vehicle [m]
constexpr double kPathAhead_m = 300.0;
// a lanelet runs the vehicle's way when its direction is within this of the heading [rad]
constexpr double kHeadingMatch_rad = M_PI / 4;
// and the vehicle lies within this of its edge [m]
constexpr double kLaneMargin_m = 2.0;

// [SECTION] lanelets

struct RawLanelet {
  int64_t id = 0;
  pugi::xml_node node;
  Lane lane;
  std::vector<std::pair<int64_t, pugi::xml_node>> successors, predecessors;
};

std::vector<Vec2> BoundPoints(const XmlPlace& at, const pugi::xml_node& lanelet, const char* element) {
  const pugi::xml_node bound = XmlChild(at, lanelet, element);
  std::vector<Vec2> pts;
  for (const pugi::xml_node& p : bound.children("point")) pts.push_back(ReadCommonRoadPoint(at, p));
  pts = RemoveNearDuplicatePoints(pts, 1e-6);
  if (pts.size() < 2) throw InputError(at.Of(bound), "expected at least two distinct points");
  return pts;
}

RawLanelet ReadLanelet(const XmlPlace& at, const pugi::xml_node& node) {
  RawLanelet l;
  l.id = XmlWholeAttribute(at, node, "id");
  l.node = node;
  std::vector<Vec2> left = BoundPoints(at, node, "leftBound"), right = BoundPoints(at, node, "rightBound");
  const size_t n = std::max(left.size(), right.size());
  left = ResampleCount(left, n), right = ResampleCount(right, n);
  double width = 0.0;
  for (size_t i = 0; i < n; ++i) {
    l.lane.centreline.push_back(0.5 * (left[i] + right[i]));
    width += (left[i] - right[i]).norm();
  }
  l.lane.centreline = RemoveNearDuplicatePoints(l.lane.centreline, 1e-6);
  l.lane.width_m = width / static_cast<double>(n);
  l.lane.id = "l" + std::to_string(l.id);
  if (l.lane.centreline.size() < 2 || !(l.lane.width_m > 0))
    throw InputError(at.Of(node), "the bounds meet: no centreline or no width");
  for (const pugi::xml_node& r : node.children("successor")) l.successors.push_back({XmlWholeAttribute(at, r, "ref"), r});
  for (const pugi::xml_node& r : node.children("predecessor"))
    l.predecessors.push_back({XmlWholeAttribute(at, r, "ref"), r});
  return l;
}

// [SECTION] obstacles

struct RawObstacle {
  int64_t id = 0;
  pugi::xml_node node;
  std::string type;
  // read (ReadCommonRoadVehicle) only for the vehicles considered
  RecordedTrack track;
};

RawObstacle ReadObstacle(const XmlPlace& at, const pugi::xml_node& node) {
  RawObstacle o;
  o.id = XmlWholeAttribute(at, node, "id");
  o.node = node;
  o.type = XmlChild(at, node, "type").text().get();
  return o;
}

// the sample at time step `step`, or null
const RecordedSample* SampleAt(const RecordedTrack& track, int64_t step, double dt_s) {
  for (const RecordedSample& r : track.samples)
    if (std::llround(r.t_s / dt_s) == step) return &r;
  return nullptr;
}

// [SECTION] paths

// distance from p to the lane's centreline and the centreline's direction there
double NearestOnLane(const Lane& lane, const Vec2& p, double* direction_rad) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < lane.centreline.size(); ++i) {
    const double d = PointSegmentDistance(p, lane.centreline[i], lane.centreline[i + 1]);
    if (d < best) {
      best = d;
      const Vec2 t = lane.centreline[i + 1] - lane.centreline[i];
      *direction_rad = std::atan2(t.y(), t.x());
    }
  }
  return best;
}

double AngleBetween(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * M_PI)); }

// the lanelets a vehicle's path runs through: the nearest running its way, then successors
std::vector<int> PathLanes(const std::vector<RawLanelet>& lanelets, const std::map<int64_t, int>& index,
                           const RecordedSample& start, const std::vector<Vec2>& later, const XmlPlace& at,
                           const RawObstacle& o) {
  int first = -1;
  double first_d = INFINITY;
  for (size_t i = 0; i < lanelets.size(); ++i) {
    double direction = 0.0;
    const double d = NearestOnLane(lanelets[i].lane, Vec2(start.x_m, start.y_m), &direction);
    if (d <= 0.5 * lanelets[i].lane.width_m + kLaneMargin_m && AngleBetween(direction, start.heading_rad) <= kHeadingMatch_rad &&
        d < first_d)
      first = static_cast<int>(i), first_d = d;
  }
  if (first < 0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "obstacle %lld at (%.2f, %.2f), heading %.0f deg: no lanelet within %.0f m runs its way",
                  static_cast<long long>(o.id), start.x_m, start.y_m, start.heading_rad * 180 / M_PI,
                  kLaneMargin_m);
    throw InputError(at.Of(o.node), buf);
  }
  std::vector<int> lanes = {first};
  std::set<int> seen = {first};
  double ahead = PolylineLength(lanelets[first].lane.centreline);
  while (ahead < kPathAhead_m) {
    const RawLanelet& last = lanelets[lanes.back()];
    int next = -1;
    double next_d = INFINITY;
    for (const auto& [ref, node] : last.successors) {
      const int i = index.at(ref);
      const double gap = (lanelets[i].lane.centreline.front() - last.lane.centreline.back()).norm();
      if (seen.count(i) || gap > 1.0) continue;
      // the successor nearest the vehicle's later positions (the first when it has none)
      double d = later.empty() ? 0.0 : INFINITY;
      for (const Vec2& p : later) d = std::min(d, PointPolylineDistance(p, lanelets[i].lane.centreline));
      if (next < 0 || d < next_d) next = i, next_d = d;
    }
    if (next < 0) break;
    lanes.push_back(next);
    seen.insert(next);
    ahead += PolylineLength(lanelets[next].lane.centreline);
  }
  return lanes;
}

PathKind KindOf(double s0_m, const Path& path) {
  const double turn = std::remainder(path.PoseAt(path.length()).heading_rad - path.PoseAt(s0_m).heading_rad, 2.0 * M_PI);
  if (turn > M_PI / 4) return PathKind::kLeftTurn;
  if (turn < -M_PI / 4) return PathKind::kRightTurn;
  return PathKind::kThrough;
}

// [SECTION] choosing the obstacles

std::vector<RawObstacle*> Choose(std::vector<RawObstacle>& all, const CommonRoadImportOptions& options, int64_t step,
                                 double dt_s, const XmlPlace& at, CommonRoadImportReport* report) {
  bool has_accel = true;  // (unused: a missing acceleration imports as 0)
  std::vector<RawObstacle*> kept;
  if (!options.vehicles.empty()) {
    for (int64_t id : options.vehicles) {
      auto it = std::find_if(all.begin(), all.end(), [&](const RawObstacle& o) { return o.id == id; });
      if (it == all.end()) throw InputError(at.name(), "--vehicles: no dynamic obstacle has the id " + std::to_string(id));
      if (!IsCommonRoadVehicleType(it->type))
        throw InputError(at.Of(it->node), "obstacle " + std::to_string(id) + " is a " + it->type +
                                              "; gdch's vehicles are cars, trucks and buses");
      it->track = ReadCommonRoadVehicle(at, it->node, dt_s, &has_accel);
      if (!SampleAt(it->track, step, dt_s)) {
        const auto [first, last] = std::minmax_element(
            it->track.samples.begin(), it->track.samples.end(),
            [](const RecordedSample& a, const RecordedSample& b) { return a.t_s < b.t_s; });
        throw InputError(at.Of(it->node), "obstacle " + std::to_string(id) + " has no state at time step " +
                                              std::to_string(step) + "; its states run from step " +
                                              std::to_string(std::llround(first->t_s / dt_s)) + " to " +
                                              std::to_string(std::llround(last->t_s / dt_s)));
      }
      kept.push_back(&*it);
    }
    return kept;
  }
  for (RawObstacle& o : all) {
    if (!IsCommonRoadVehicleType(o.type)) {
      ++report->not_vehicles;
      continue;
    }
    o.track = ReadCommonRoadVehicle(at, o.node, dt_s, &has_accel);
    const RecordedSample* here = SampleAt(o.track, step, dt_s);
    if (!here) {
      ++report->absent;
      continue;
    }
    if (options.near && (Vec2(here->x_m, here->y_m) - *options.near).norm() > options.radius_m) {
      ++report->too_far;
      continue;
    }
    kept.push_back(&o);
  }
  return kept;
}

}  // namespace

Scenario ImportCommonRoad(const std::string& text, const std::string& name, const CommonRoadImportOptions& options,
                          CommonRoadImportReport* report_out) {
  CommonRoadImportReport local;
  CommonRoadImportReport* report = report_out ? report_out : &local;
  *report = {};
  const XmlPlace at(text, name);
  pugi::xml_document doc;
  const CommonRoadRoot cr = ReadCommonRoadRoot(at, text, &doc);
  const pugi::xml_node root = cr.node;
  const std::string& version = cr.version;
  const double dt_s = cr.time_step_s;
  const double steps = options.time_s / dt_s;
  if (!(options.time_s >= 0) || std::abs(steps - std::round(steps)) > 1e-6)
    throw InputError(name, "--time-s " + std::to_string(options.time_s) + " is not a time step of " + std::to_string(dt_s) + " s");
  const int64_t step = static_cast<int64_t>(std::llround(steps));

  // lanelets, and their references checked
  std::vector<RawLanelet> lanelets;
  std::map<int64_t, int> index;
  for (const pugi::xml_node& node : root.children("lanelet")) {
    lanelets.push_back(ReadLanelet(at, node));
    if (!index.emplace(lanelets.back().id, static_cast<int>(lanelets.size()) - 1).second)
      throw InputError(at.Of(node), "a second lanelet with the id " + std::to_string(lanelets.back().id));
  }
  if (lanelets.empty()) throw InputError(at.Of(root), "no <lanelet>: gdch needs a road");
  for (const RawLanelet& l : lanelets)
    for (const auto* refs : {&l.successors, &l.predecessors})
      for (const auto& [ref, node] : *refs)
        if (!index.count(ref)) throw InputError(at.Of(node), "refers to lanelet " + std::to_string(ref) + ", which the file does not have");

  // obstacles
  std::vector<RawObstacle> all;
  for (const pugi::xml_node& o : root.children())
    if (IsCommonRoadDynamicObstacle(o)) all.push_back(ReadObstacle(at, o));
  const std::vector<RawObstacle*> kept = Choose(all, options, step, dt_s, at, report);
  if (kept.empty()) throw InputError(name, "no vehicle obstacle has a state at the time chosen (and lies within the radius)");
  if (kept.size() > static_cast<size_t>(kMaxVehicles))
    throw InputError(name, std::to_string(kept.size()) + " vehicles chosen; gdch plays at most " +
                               std::to_string(kMaxVehicles) + ": choose with --vehicles or a smaller --radius-m");

  Scenario s;
  s.name = root.attribute("benchmarkID").value();
  if (s.name.empty()) s.name = FileStem(name);
  s.description = "Imported from " + name + " (CommonRoad " + version + ") at t = " + std::to_string(options.time_s) + " s.";
  for (const RawLanelet& l : lanelets) s.road.lanes.push_back(l.lane);
  // stop lines, each once
  for (const RawLanelet& l : lanelets) {
    const pugi::xml_node stop = l.node.child("stopLine");
    if (!stop) continue;
    std::vector<Vec2> pts;
    for (const pugi::xml_node& p : stop.children("point")) pts.push_back(ReadCommonRoadPoint(at, p));
    if (pts.size() != 2) continue;  // (a stop line given by the lanelet's end alone)
    const bool known = std::any_of(s.road.stop_lines.begin(), s.road.stop_lines.end(), [&](const StopLine& x) {
      return (x.from - pts[0]).norm() < 1e-9 && (x.to - pts[1]).norm() < 1e-9;
    });
    if (!known) s.road.stop_lines.push_back({"stop_" + std::to_string(l.id), pts[0], pts[1]});
  }
  for (const RawObstacle* o : kept) {
    VehicleDef v;
    if (o->id <= 0 || o->id > INT_MAX) throw InputError(at.Of(o->node), "expected an id from 1 to 2147483647 for a vehicle");
    v.id = static_cast<int>(o->id);
    v.length_m = o->track.length_m;
    v.width_m = o->track.width_m;
    const RecordedSample& start = *SampleAt(o->track, step, dt_s);
    std::vector<Vec2> later;
    for (const RecordedSample& r : o->track.samples)
      if (r.t_s > start.t_s) later.emplace_back(r.x_m, r.y_m);
    PathDef def;
    def.id = "v" + std::to_string(o->id);
    for (int i : PathLanes(lanelets, index, start, later, at, *o)) def.lanes.push_back(lanelets[i].lane.id);
    const std::vector<Vec2> polyline = PathPolyline(s.road, def, "/road/paths/" + std::to_string(s.road.paths.size()));
    // (a path the engine cannot take, too short or too long, is refused with the obstacle)
    Path path;
    try {
      path = Path(polyline);
    } catch (const std::invalid_argument& e) {
      throw InputError(at.Of(o->node), "obstacle " + std::to_string(o->id) + ": its path " + e.what());
    }
    const Vec2 position(start.x_m, start.y_m);
    v.s0_m = path.Project(position);
    const PathPose pose = path.PoseAt(v.s0_m);
    report->largest_offset_m = std::max(report->largest_offset_m, (pose.position - position).norm());
    if (AngleBetween(pose.heading_rad, start.heading_rad) > kHeadingMatch_rad)
      throw InputError(at.Of(o->node), "obstacle " + std::to_string(o->id) + ": its heading differs from its path's by more than 45 degrees");
    def.kind = KindOf(v.s0_m, path);
    v.path = def.id;
    v.speed_mps = start.speed_mps;
    v.accel_mps2 = start.accel_mps2;
    v.name = o->type;
    s.road.paths.push_back(def);
    s.vehicles.push_back(v);
  }
  s.game.trajectories = DefaultTrajectoryCounts(static_cast<int>(s.vehicles.size()));
  try {
    CheckScenario(s);
  } catch (const InputError& e) {
    throw InputError(name, std::string("the imported scenario cannot be played: ") + e.what());
  }
  return s;
}

Scenario ImportCommonRoadFile(const std::string& path, const CommonRoadImportOptions& options,
                              CommonRoadImportReport* report) {
  return ImportCommonRoad(ReadCommonRoadText(path), path, options, report);
}

}  // namespace gdch
