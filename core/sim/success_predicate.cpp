#include "core/sim/success_predicate.h"

#include <cmath>

#include "core/geom/footprint.h"
#include "core/geom/polyline.h"

namespace gdch {
namespace {

int IndexOf(const Scenario& s, int id) {
  for (size_t k = 0; k < s.vehicles.size(); ++k)
    if (s.vehicles[k].id == id) return static_cast<int>(k);
  return -1;
}

Footprint At(const Scenario& s, int i, const TrajectorySample& x) {
  return Footprint{Vec2(x.x_m, x.y_m), x.heading_rad, s.vehicles[i].length_m, s.vehicles[i].width_m};
}

// true when the footprint overlaps the polygon (a corner inside, or an edge of the polygon
// crossing the footprint)
bool TouchesPolygon(const Footprint& f, const std::vector<Vec2>& polygon) {
  const auto c = f.Corners();
  const std::vector<Vec2> rect(c.begin(), c.end());
  for (const Vec2& p : rect)
    if (PointInPolygon(p, polygon)) return true;
  for (const Vec2& p : polygon)
    if (PointInPolygon(p, rect)) return true;
  for (size_t i = 0; i < 4; ++i)
    for (size_t j = 0; j < polygon.size(); ++j)
      if (SegmentIntersection(rect[i], rect[(i + 1) % 4], polygon[j], polygon[(j + 1) % polygon.size()], nullptr)) return true;
  return false;
}

// signed distance-free lateral offset of a point from a path, and its arc position
void Locate(const Path& path, const Vec2& p, double* s, double* lateral) {
  *s = path.Project(p);
  *lateral = (path.PoseAt(*s).position - p).norm();
}

double LaneWidthOfPath(const Road& road, const PathDef& path) {
  for (const std::string& id : path.lanes)
    if (const Lane* l = road.FindLane(id)) return l->width_m;
  return 3.5;
}

}  // namespace

bool EvaluateSuccess(const Scenario& s, const World& world, const PlayedMotion& m, bool crash) {
  if (crash) return false;
  const SuccessPredicate& p = s.success;
  switch (p.kind) {
    case SuccessKind::kNone: return true;
    case SuccessKind::kIntersectionClearance: {
      const IntersectionBox* box = s.road.FindBox(p.box);
      const int turner = IndexOf(s, p.turning_vehicle);
      if (!box || turner < 0) return false;
      if (TouchesPolygon(At(s, turner, m.samples[turner].back()), box->polygon)) return false;
      for (size_t i = 0; i < m.samples.size(); ++i) {
        const TrajectorySample& end = m.samples[i].back();
        if (end.v_mps < 0.5 && PointInPolygon(Vec2(end.x_m, end.y_m), box->polygon)) return false;
      }
      return true;
    }
    case SuccessKind::kMergeBeforeIntersection: {
      const int merging = IndexOf(s, p.merging_vehicle), on_lane = IndexOf(s, p.on_lane_vehicle);
      const Lane* lane = s.road.FindLane(p.lane);
      if (merging < 0 || on_lane < 0 || !lane) return false;
      const Path& ref = world.path(world.PathIndex(s.vehicles[on_lane].path));
      const TrajectorySample& a = m.samples[merging].back();
      const TrajectorySample& b = m.samples[on_lane].back();
      double sa, la, sb, lb;
      Locate(ref, Vec2(a.x_m, a.y_m), &sa, &la);
      Locate(ref, Vec2(b.x_m, b.y_m), &sb, &lb);
      return la <= 0.5 * lane->width_m && sa > sb;
    }
    case SuccessKind::kParkingPullout: {
      const int parked = IndexOf(s, p.parked_vehicle), approaching = IndexOf(s, p.approaching_vehicle);
      if (parked < 0 || approaching < 0) return false;
      const PathDef& def = s.road.paths[world.PathIndex(s.vehicles[approaching].path)];
      const Path& ref = world.path(world.PathIndex(def.id));
      const double intrusion = 0.5 * LaneWidthOfPath(s.road, def) + 0.5 * s.vehicles[parked].width_m;
      const double half_lengths = 0.5 * (s.vehicles[parked].length_m + s.vehicles[approaching].length_m);
      // the approaching vehicle's arc position is its own; the parked one is tracked along the lane
      const bool own_path = s.vehicles[parked].path == def.id;
      double hint = -1.0;
      for (size_t k = 0; k < m.samples[parked].size(); ++k) {
        const TrajectorySample& x = m.samples[parked][k];
        const TrajectorySample& y = m.samples[approaching][k];
        const Vec2 px(x.x_m, x.y_m);
        const double sp = own_path ? x.s_m : (hint < 0 ? ref.Project(px) : ref.ProjectNear(px, hint, 10.0));
        hint = sp;
        const double lp = own_path ? 0.0 : (ref.PoseAt(sp).position - px).norm();
        const bool passed = y.s_m - sp > half_lengths;
        if (!passed && lp < intrusion) return false;
      }
      return true;
    }
  }
  return false;
}

}  // namespace gdch
