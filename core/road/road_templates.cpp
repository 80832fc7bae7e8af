#include "core/road/road_templates.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace gdch {
namespace {

// [SECTION] polyline helpers

std::vector<Vec2> Line(const Vec2& a, const Vec2& b) { return {a, b}; }

// arc from `start` with heading `heading` turning by `turn` radians (left > 0) at `radius`
std::vector<Vec2> Arc(const Vec2& start, double heading, double turn, double radius, double step_m = 1.0) {
  const double side = turn > 0 ? 1.0 : -1.0;
  const Vec2 left(-std::sin(heading), std::cos(heading));
  const Vec2 centre = start + side * radius * left;
  const int n = std::max(4, static_cast<int>(std::ceil(std::abs(turn) * radius / step_m)));
  std::vector<Vec2> pts;
  const Vec2 r0 = start - centre;
  for (int k = 0; k <= n; ++k) {
    const double a = turn * k / n;
    pts.push_back(centre + Vec2(r0.x() * std::cos(a) - r0.y() * std::sin(a), r0.x() * std::sin(a) + r0.y() * std::cos(a)));
  }
  return pts;
}

// smooth lateral shift from x0 to x1 while going north from y0 over `length`
std::vector<Vec2> LaneChange(double x0, double x1, double y0, double length, double step_m = 1.0) {
  std::vector<Vec2> pts;
  const int n = std::max(4, static_cast<int>(std::ceil(length / step_m)));
  for (int k = 0; k <= n; ++k) {
    const double u = static_cast<double>(k) / n;
    const double blend = 0.5 - 0.5 * std::cos(M_PI * u);
    pts.emplace_back(x0 + (x1 - x0) * blend, y0 + length * u);
  }
  return pts;
}

void Append(std::vector<Vec2>& to, const std::vector<Vec2>& more) {
  for (const Vec2& p : more)
    if (to.empty() || (p - to.back()).norm() > 1e-9) to.push_back(p);
}

Vec2 Rotate(const Vec2& p, int quarter_turns) {
  Vec2 q = p;
  for (int k = 0; k < quarter_turns; ++k) q = Vec2(-q.y(), q.x());
  return q;
}

std::vector<Vec2> Rotate(const std::vector<Vec2>& pts, int quarter_turns) {
  std::vector<Vec2> out;
  for (const Vec2& p : pts) out.push_back(Rotate(p, quarter_turns));
  return out;
}

// approach directions in counter-clockwise order from the south approach; a quarter turn
// counter-clockwise maps each onto the next
const char* const kDirections[4] = {"nb", "wb", "sb", "eb"};

}  // namespace

// [SECTION] four-way intersection

Road FourWayIntersection(const FourWayParams& p) {
  Road road;
  const int lanes = std::max(1, p.lanes_per_direction);
  const double w = p.lane_width_m;
  const double H = std::max(lanes * w + 2.0, p.left_turn_radius_m - 0.5 * w);
  auto x_of = [&](int l) { return 0.5 * w + l * w; };  // northbound lane centre

  for (int d = 0; d < 4; ++d) {
    const std::string dir = kDirections[d];
    const std::string left_dir = kDirections[(d + 1) % 4];   // a left turn heads where the next approach heads
    const std::string right_dir = kDirections[(d + 3) % 4];
    // the geometry is built for the northbound approach and rotated into place
    for (int l = 0; l < lanes; ++l) {
      const double x = x_of(l);
      const std::string ls = std::to_string(l);
      road.lanes.push_back({dir + "_in_" + ls, Rotate(Line({x, -H - p.approach_length_m}, {x, -H}), d), w});
      road.lanes.push_back({dir + "_thru_" + ls + "_conn", Rotate(Line({x, -H}, {x, H}), d), w});
      road.lanes.push_back({dir + "_out_" + ls, Rotate(Line({x, H}, {x, H + p.exit_length_m}), d), w});
    }
    // left turn: innermost lane into the innermost lane of the road to the left, radius R
    {
      const double x = x_of(0), R = p.left_turn_radius_m;
      const double y_exit = x_of(0);           // westbound innermost lane centre
      const double y_turn = y_exit - R;        // where the arc starts
      std::vector<Vec2> pts;
      Append(pts, Line({x, -H}, {x, y_turn}));
      Append(pts, Arc({x, y_turn}, M_PI / 2, M_PI / 2, R));
      Append(pts, Line({x - R, y_exit}, {-H, y_exit}));
      road.lanes.push_back({dir + "_left_conn", Rotate(pts, d), w});
    }
    // right turn: outermost lane into the outermost lane of the road to the right, radius r
    {
      // the radius is capped so that the arc starts at or after the stop line
      const double x = x_of(lanes - 1), r = std::min(p.right_turn_radius_m, H - x);
      const double y_exit = -x_of(lanes - 1);  // eastbound outermost lane centre
      const double y_turn = y_exit - r;
      std::vector<Vec2> pts;
      Append(pts, Line({x, -H}, {x, y_turn}));
      Append(pts, Arc({x, y_turn}, M_PI / 2, -M_PI / 2, r));
      Append(pts, Line({x + r, y_exit}, {H, y_exit}));
      road.lanes.push_back({dir + "_right_conn", Rotate(pts, d), w});
    }
    road.stop_lines.push_back({dir + "_stop", Rotate(Vec2(0.0, -H), d), Rotate(Vec2(lanes * w, -H), d)});

    for (int l = 0; l < lanes; ++l) {
      const std::string ls = std::to_string(l);
      PathDef thru;
      thru.id = dir + "_thru_" + ls;
      thru.lanes = {dir + "_in_" + ls, dir + "_thru_" + ls + "_conn", dir + "_out_" + ls};
      thru.kind = PathKind::kThrough;
      road.paths.push_back(thru);
    }
    PathDef left;
    left.id = dir + "_left";
    left.lanes = {dir + "_in_0", dir + "_left_conn", left_dir + "_out_0"};
    left.kind = PathKind::kLeftTurn;
    road.paths.push_back(left);
    PathDef right;
    right.id = dir + "_right";
    right.lanes = {dir + "_in_" + std::to_string(lanes - 1), dir + "_right_conn", right_dir + "_out_" + std::to_string(lanes - 1)};
    right.kind = PathKind::kRightTurn;
    road.paths.push_back(right);
  }
  road.boxes.push_back({"box", {{-H, -H}, {H, -H}, {H, H}, {-H, H}}});
  return road;
}

// [SECTION] T-junction

Road TJunction(const FourWayParams& p) {
  Road full = FourWayIntersection(p);
  // drop the north arm: everything that arrives from it or leaves into it
  // (southbound lanes start in the north arm except their exits "sb_out_*", which lie south)
  auto starts_with = [](const std::string& id, const char* prefix) { return id.rfind(prefix, 0) == 0; };
  auto uses_north = [&](const std::string& id) {
    return (starts_with(id, "sb_") && !starts_with(id, "sb_out_")) || starts_with(id, "nb_out_") ||
           starts_with(id, "nb_thru_") || starts_with(id, "wb_right") || starts_with(id, "eb_left");
  };
  Road road;
  for (const Lane& l : full.lanes)
    if (!uses_north(l.id)) road.lanes.push_back(l);
  for (const PathDef& path : full.paths)
    if (!uses_north(path.id)) road.paths.push_back(path);
  for (const StopLine& s : full.stop_lines)
    if (!uses_north(s.id)) road.stop_lines.push_back(s);
  road.boxes = full.boxes;
  return road;
}

// [SECTION] merge ahead of a turn lane

Road MergeTurnLane(const MergeTurnLaneParams& p) {
  Road road;
  const double w = p.lane_width_m;
  const double x_turn = 0.5 * w, x_thru = 1.5 * w;
  const double R = p.left_turn_radius_m;
  const double y_exit = R;  // the turn ends heading west at y = R
  road.lanes.push_back({"turn", Line({x_turn, -p.approach_length_m}, {x_turn, 0.0}), w});
  road.lanes.push_back({"through", Line({x_thru, -p.approach_length_m}, {x_thru, 0.0}), w});
  std::vector<Vec2> turn_conn = Arc({x_turn, 0.0}, M_PI / 2, M_PI / 2, R);
  road.lanes.push_back({"turn_conn", turn_conn, w});
  road.lanes.push_back({"exit_west", Line({x_turn - R, y_exit}, {x_turn - R - p.exit_length_m, y_exit}), w});
  road.lanes.push_back({"exit_north", Line({x_thru, 0.0}, {x_thru, 2.0 * R + p.exit_length_m}), w});

  PathDef turn;
  turn.id = "turn_left";
  turn.lanes = {"turn", "turn_conn", "exit_west"};
  turn.kind = PathKind::kLeftTurn;
  road.paths.push_back(turn);

  PathDef merge;
  merge.id = "merge";
  const double y0 = -p.merge_start_m;
  Append(merge.points, Line({x_thru, -p.approach_length_m}, {x_thru, y0}));
  Append(merge.points, LaneChange(x_thru, x_turn, y0, p.merge_length_m));
  Append(merge.points, Line({x_turn, y0 + p.merge_length_m}, {x_turn, 0.0}));
  Append(merge.points, turn_conn);
  Append(merge.points, Line({x_turn - R, y_exit}, {x_turn - R - p.exit_length_m, y_exit}));
  merge.kind = PathKind::kLeftTurn;
  // waiting means holding back in the through lane, before the lane change: the merging
  // vehicle lets the on-lane one pass and can merge behind it later
  merge.stop_s_m = p.approach_length_m - p.merge_start_m;
  road.paths.push_back(merge);

  PathDef through;
  through.id = "through";
  through.lanes = {"through", "exit_north"};
  through.kind = PathKind::kThrough;
  road.paths.push_back(through);

  road.stop_lines.push_back({"stop", {0.0, 0.0}, {2.0 * w, 0.0}});
  road.boxes.push_back({"box", {{-R - w, 0.0}, {2.0 * w, 0.0}, {2.0 * w, R + w}, {-R - w, R + w}}});
  return road;
}

// [SECTION] parking strip

Road ParkingStrip(const ParkingStripParams& p) {
  Road road;
  const double w = p.lane_width_m;
  const double x_park = 0.5 * w + 0.5 * p.parking_width_m;
  road.lanes.push_back({"travel", Line({0.0, -p.approach_length_m}, {0.0, p.strip_length_m + p.beyond_length_m}), w});
  road.lanes.push_back({"parking", Line({x_park, 0.0}, {x_park, p.strip_length_m}), p.parking_width_m});

  PathDef travel;
  travel.id = "travel";
  travel.lanes = {"travel"};
  travel.kind = PathKind::kThrough;
  road.paths.push_back(travel);

  PathDef pullout;
  pullout.id = "pullout";
  Append(pullout.points, LaneChange(x_park, 0.0, 0.0, p.pullout_length_m));
  Append(pullout.points, Line({0.0, p.pullout_length_m}, {0.0, p.strip_length_m + p.beyond_length_m}));
  pullout.kind = PathKind::kMerge;
  road.paths.push_back(pullout);
  return road;
}

}  // namespace gdch
