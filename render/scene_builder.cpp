#include "render/scene_builder.h"

#include <algorithm>
#include <cmath>

#include "core/geom/footprint.h"
#include "core/geom/polyline.h"
#include "render/palette.h"

namespace gdch::render {
namespace {

// a vehicle's arc position at the shown node
double StateS(const Scenario& s, const SceneViewOptions& o, int i) {
  if (!o.tree) return s.vehicles[i].s0_m;
  std::vector<int> members(o.tree->vehicle_count());
  o.tree->NodeMembers(o.level, o.node, members.data());
  return o.tree->lattice(i).nodes()[members[i]].state.s_m;
}

}  // namespace

Vec2 VehicleCentre(const Scenario& s, const World& w, const SceneViewOptions& o, int i) {
  if (i < static_cast<int>(o.poses.size())) return o.poses[i].position;
  return w.path(w.PathIndex(s.vehicles[i].path)).PoseAt(StateS(s, o, i)).position;
}

namespace {

// [road] lane surfaces as wide strokes along the centrelines, then their edges, stop lines,
// boxes and the paths without lanes
void AddRoad(const Scenario& s, const World& w, const Palette& colors, Scene& scene) {
  for (const Lane& lane : s.road.lanes) {
    Primitive p;
    p.kind = PrimitiveKind::kPolyline;
    p.points = lane.centreline;
    p.color = colors.lane_surface;
    p.width_m = lane.width_m;
    p.tag = "lane:" + lane.id;
    scene.Add(p);
  }
  // lane edges as thin white markings, sampled every metre along the smoothed centreline;
  // connectors through an intersection box are not marked, as on real roads
  for (const Lane& lane : s.road.lanes) {
    const Path centre(lane.centreline);
    bool in_box = false;
    for (const IntersectionBox& box : s.road.boxes)
      in_box |= PointInPolygon(centre.PoseAt(0.5 * centre.length()).position, box.polygon);
    if (in_box) continue;
    for (double side : {-0.5, 0.5}) {
      Primitive p;
      for (double x = 0.0;; x = std::min(x + 1.0, centre.length())) {
        const PathPose pose = centre.PoseAt(x);
        p.points.push_back(pose.position +
                           side * lane.width_m *
                               Vec2(-std::sin(pose.heading_rad), std::cos(pose.heading_rad)));
        if (x >= centre.length()) break;
      }
      p.color = colors.lane_marking;
      p.width_px = 1.0;
      p.tag = "marking:" + lane.id;
      scene.Add(p);
    }
  }
  for (const StopLine& line : s.road.stop_lines) {
    Primitive p;
    p.points = {line.from, line.to};
    p.color = colors.stop_line;
    p.width_px = 3.0;
    p.tag = "stop:" + line.id;
    scene.Add(p);
  }
  for (const IntersectionBox& box : s.road.boxes) {
    Primitive p;
    p.points = box.polygon;
    p.closed = true;
    p.color = colors.box_outline;
    p.width_px = 1.5;
    p.tag = "box:" + box.id;
    scene.Add(p);  // in the focus when the vehicles are near it (AddNearBoxesToFocus)
  }
  // paths without lanes (explicit polylines) are drawn as thin guides
  for (const PathDef& def : s.road.paths) {
    if (def.points.empty()) continue;
    Primitive p;
    p.points = w.path(w.PathIndex(def.id)).points();
    p.color = colors.path_guide;
    p.width_px = 1.0;
    p.tag = "path:" + def.id;
    scene.Add(p);
  }
}

// [trails] of a rollout frame
void AddTrails(const Scenario& s, const SceneViewOptions& o, Scene& scene) {
  for (size_t i = 0; i < o.trails.size(); ++i) {
    if (o.trails[i].size() < 2) continue;
    Primitive p;
    p.points = o.trails[i];
    p.color = o.palette.Vehicle(static_cast<int>(i));
    p.width_px = 2.0;
    p.tag = "trail:" + std::to_string(s.vehicles[i].id);
    scene.AddFocus(p);
  }
}

// [trajectories] at the node shown, proceed first, waits on top; chosen ones wider
void AddTrajectories(const Scenario& s, const World& w, const SceneViewOptions& o, Scene& scene) {
  if (!o.tree || !o.poses.empty()) return;
  std::vector<int> members(o.tree->vehicle_count());
  o.tree->NodeMembers(o.level, o.node, members.data());
  for (Maneuver pass : {Maneuver::kProceed, Maneuver::kWait}) {
    for (int i = 0; i < o.tree->vehicle_count(); ++i) {
      const VehicleLattice& lat = o.tree->lattice(i);
      const LatticeNode& ln = lat.nodes()[members[i]];
      const Path& path = w.path(lat.path_index());
      for (int t = ln.first_trajectory; t < ln.first_trajectory + ln.trajectory_count; ++t) {
        const Trajectory& tr = lat.trajectories()[t];
        if (tr.maneuver != pass) continue;
        const bool has_chosen = i < static_cast<int>(o.chosen.size()) && !o.chosen[i].empty();
        const bool chosen =
            has_chosen && std::find(o.chosen[i].begin(), o.chosen[i].end(), t) != o.chosen[i].end();
        Primitive p;
        p.points.push_back(path.PoseAt(ln.state.s_m).position);
        for (const TrajectorySample& x : tr.step) p.points.emplace_back(x.x_m, x.y_m);
        p.color = pass == Maneuver::kWait ? o.palette.wait : o.palette.proceed;
        // the chosen bold, the other candidates faint beside them
        if (has_chosen && !chosen) p.color.a = o.palette.faint_alpha;
        p.width_px = chosen ? 4.0 : 1.5;
        p.tag = "trajectory:" + std::to_string(s.vehicles[i].id) + ":" + std::to_string(t) + ":" +
                ManeuverName(pass);
        scene.AddFocus(p);
        Primitive end;
        end.kind = PrimitiveKind::kDisc;
        end.points = {p.points.back()};
        end.color = p.color;
        end.width_px = chosen ? 4.5 : 2.0;
        end.tag = "trajectory-end:" + std::to_string(s.vehicles[i].id) + ":" + std::to_string(t);
        scene.Add(end);
      }
    }
  }
}

// whether vehicle i's label goes on its left: it reads rightwards from the vehicle unless
// another vehicle beside it (level with it, within the length of a label) is closer on the
// right than any on the left, where the text would run over that vehicle
bool LabelOnLeft(const Scenario& s, const std::vector<PathPose>& poses, size_t i) {
  constexpr double kLabelReach_m = 14.0;  // a label's width at the default fit, about
  double right = 1e300, left = 1e300;
  for (size_t j = 0; j < poses.size(); ++j) {
    if (j == i) continue;
    const Vec2 d = poses[j].position - poses[i].position;
    if (std::abs(d.y()) > 0.5 * (s.vehicles[i].length_m + s.vehicles[j].length_m) + 2.0) continue;
    (d.x() > 0 ? right : left) = std::min(d.x() > 0 ? right : left, std::abs(d.x()));
  }
  return right < kLabelReach_m && left > right;
}

// [vehicles] footprints (last, so that nothing covers them), labels and crashes
void AddVehicles(const Scenario& s, const World& w, const SceneViewOptions& o, Scene& scene) {
  std::vector<PathPose> poses;
  for (size_t i = 0; i < s.vehicles.size(); ++i)
    poses.push_back(i < o.poses.size()
                        ? o.poses[i]
                        : w.path(w.PathIndex(s.vehicles[i].path)).PoseAt(StateS(s, o, static_cast<int>(i))));
  for (size_t i = 0; i < s.vehicles.size(); ++i) {
    const VehicleDef& v = s.vehicles[i];
    const PathPose& pose = poses[i];
    const Footprint f{pose.position, pose.heading_rad, v.length_m, v.width_m};
    const auto c = f.Corners();
    Primitive p;
    p.kind = PrimitiveKind::kPolygon;
    p.points.assign(c.begin(), c.end());
    p.color = o.palette.Vehicle(static_cast<int>(i));
    p.tag = "vehicle:" + std::to_string(v.id);
    scene.AddFocus(p);
    if (o.labels) {
      Primitive label;
      label.kind = PrimitiveKind::kText;
      const double off = 0.5 * v.length_m + 0.5;
      label.align_right = LabelOnLeft(s, poses, i);
      label.points = {pose.position + Vec2(label.align_right ? -off : off, off)};
      label.text = "V" + std::to_string(v.id) + (v.name.empty() ? "" : " " + v.name);
      label.color = o.palette.text;
      label.tag = "label:" + std::to_string(v.id);
      scene.Add(label);
    }
  }
  for (const Vec2& c : o.crashes) {
    Primitive p;
    p.kind = PrimitiveKind::kDisc;
    p.points = {c};
    p.color = o.palette.crash;
    p.width_px = 7.0;
    p.tag = "crash";
    scene.AddFocus(p);
  }
}

// the intersection boxes near what matters join the focus: a box that a vehicle, a candidate
// trajectory or a trail reaches into or comes within kNearBox_m of is the conflict area the
// figure is about; a box farther on (the next intersection down the road) is not
constexpr double kNearBox_m = 10.0;

double DistanceToPolygon(const Vec2& p, const std::vector<Vec2>& polygon) {
  if (PointInPolygon(p, polygon)) return 0.0;
  double d = 1e300;
  for (size_t k = 0; k < polygon.size(); ++k)
    d = std::min(d, PointSegmentDistance(p, polygon[k], polygon[(k + 1) % polygon.size()]));
  return d;
}

void AddNearBoxesToFocus(const Scenario& s, Scene& scene) {
  std::vector<const Primitive*> matters;
  for (const Primitive& p : scene.items)
    for (const char* prefix : {"vehicle:", "trajectory:", "trail:", "crash"})
      if (p.tag.rfind(prefix, 0) == 0) matters.push_back(&p);
  for (const IntersectionBox& box : s.road.boxes) {
    bool near = false;
    for (const Primitive* p : matters)
      for (size_t k = 0; k < p->points.size() && !near; ++k)
        near = DistanceToPolygon(p->points[k], box.polygon) <= kNearBox_m;
    if (near)
      for (const Vec2& q : box.polygon) scene.IncludeFocus(q);
  }
}

}  // namespace

const char* FitTargetName(FitTarget fit) { return fit == FitTarget::kRoad ? "road" : "vehicles"; }

bool ParseFitTarget(const std::string& name, FitTarget* fit) {
  for (FitTarget f : {FitTarget::kRoad, FitTarget::kVehicles})
    if (name == FitTargetName(f)) {
      *fit = f;
      return true;
    }
  return false;
}

ViewTransform FitView(const Scene& scene, FitTarget fit, int width_px, int height_px, double margin_m, double left_px) {
  if (fit == FitTarget::kRoad || !scene.has_focus())
    return ViewTransform::FitRightOf(scene.min, scene.max, width_px, height_px, left_px);
  const Vec2 margin(margin_m, margin_m);
  return ViewTransform::FitRightOf(scene.focus_min - margin, scene.focus_max + margin, width_px, height_px, left_px);
}

Scene BuildScenarioScene(const Scenario& s, const World& w, const SceneViewOptions& o) {
  Scene scene;
  AddRoad(s, w, o.palette, scene);
  AddTrails(s, o, scene);
  AddTrajectories(s, w, o, scene);
  AddVehicles(s, w, o, scene);
  AddNearBoxesToFocus(s, scene);
  return scene;
}

}  // namespace gdch::render
