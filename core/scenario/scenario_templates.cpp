#include "core/scenario/scenario_templates.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/base/input_error.h"
#include "core/road/road_templates.h"

namespace gdch {
namespace {

// [SECTION] parameter tables

std::vector<TemplateParam> FourWayParamList() {
  const FourWayParams d;
  return {{"lanes_per_direction", double(d.lanes_per_direction), 1, 3, true, "lanes in each direction"},
          {"lane_width_m", d.lane_width_m, 2.5, 5.0, false, "lane width [m]"},
          {"left_turn_radius_m", d.left_turn_radius_m, 12, 20, false, "left-turn arc radius [m]"},
          {"right_turn_radius_m", d.right_turn_radius_m, 6, 10, false, "right-turn arc radius [m]"},
          {"approach_length_m", d.approach_length_m, 20, 300, false, "approach length before each stop line [m]"},
          {"exit_length_m", d.exit_length_m, 20, 300, false, "exit length after the box [m]"}};
}

std::vector<TemplateParam> MergeParamList() {
  const MergeTurnLaneParams d;
  return {{"lane_width_m", d.lane_width_m, 2.5, 5.0, false, "lane width [m]"},
          {"approach_length_m", d.approach_length_m, 40, 300, false, "approach length before the stop line [m]"},
          {"merge_start_m", d.merge_start_m, 10, 200, false, "lane change starts this far before the stop line [m]"},
          {"merge_length_m", d.merge_length_m, 15, 100, false, "length of the lane change [m]"},
          {"left_turn_radius_m", d.left_turn_radius_m, 8, 25, false, "left-turn arc radius [m]"},
          {"exit_length_m", d.exit_length_m, 10, 300, false, "exit length [m]"}};
}

std::vector<TemplateParam> ParkingParamList() {
  const ParkingStripParams d;
  return {{"lane_width_m", d.lane_width_m, 2.5, 5.0, false, "travel lane width [m]"},
          {"parking_width_m", d.parking_width_m, 1.8, 4.0, false, "parking strip width [m]"},
          {"strip_length_m", d.strip_length_m, 10, 200, false, "parking strip length [m]"},
          {"pullout_length_m", d.pullout_length_m, 5, 60, false, "length of the pull-out S-curve [m]"},
          {"approach_length_m", d.approach_length_m, 20, 300, false, "travel lane before the strip [m]"},
          {"beyond_length_m", d.beyond_length_m, 20, 400, false, "travel lane after the strip [m]"}};
}

std::vector<TemplateParam> With(std::vector<TemplateParam> base, const std::vector<TemplateParam>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

// the list with one parameter's default changed
std::vector<TemplateParam> Defaulting(std::vector<TemplateParam> list, const std::string& name, double value) {
  for (TemplateParam& p : list)
    if (p.name == name) p.default_value = value;
  return list;
}

// [SECTION] template list

const std::vector<ScenarioTemplate>& Templates() {
  static const std::vector<ScenarioTemplate> list = [] {
    std::vector<ScenarioTemplate> t;
    t.push_back({"four_way", "four-way intersection; a left-turner and an oncoming through vehicle", FourWayParamList()});
    t.push_back({"t_junction", "T-junction; a left-turner from the stem and a through vehicle from the east", FourWayParamList()});
    t.push_back({"merge_turn_lane", "two-lane approach with a left-turn lane; a merging and an on-lane vehicle", MergeParamList()});
    t.push_back({"parking_strip", "travel lane with a parking strip; a parked and an approaching vehicle", ParkingParamList()});
    t.push_back({"lt", "unprotected left turn (LT) with an oncoming vehicle",
                 With(FourWayParamList(), {{"turner_distance_m", 10, 0, 20, false, "left-turner's centre before its stop line [m]"},
                                           {"turner_speed_mps", 5, 0, 8, false, "left-turner's initial speed [m/s]"},
                                           {"oncoming_distance_m", 30, 5, 45, false, "oncoming vehicle's centre before its stop line [m]"},
                                           {"oncoming_speed_mps", 10, 0, 20, false, "oncoming vehicle's initial speed [m/s]"}})});
    t.push_back({"rt", "right turn (RT) with an oncoming left-turner into the same exit lane",
                 With(FourWayParamList(), {{"turner_distance_m", 8, 0, 20, false, "right-turner's centre before its stop line [m]"},
                                           {"turner_speed_mps", 4, 0, 6, false, "right-turner's initial speed [m/s]"},
                                           {"oncoming_distance_m", 20, 5, 45, false, "oncoming left-turner's centre before its stop line [m]"},
                                           {"oncoming_speed_mps", 7, 0, 10, false, "oncoming left-turner's initial speed [m/s]"}})});
    std::vector<TemplateParam> ic_road = FourWayParamList();
    ic_road[0].default_value = 2;  // two oncoming lanes side by side
    ic_road[0].lo = 2;
    t.push_back({"ic", "intersection clearance (IC): a left-turner inside the box at yellow, two oncoming vehicles",
                 With(ic_road, {{"turner_inside_m", 8, 0, 20, false, "left-turner's centre past its stop line [m]"},
                                           {"turner_speed_mps", 3, 0, 7, false, "left-turner's initial speed [m/s]"},
                                           {"oncoming1_distance_m", 30, 5, 45, false, "first oncoming vehicle before its stop line [m]"},
                                           {"oncoming1_speed_mps", 10, 0, 20, false, "first oncoming vehicle's speed [m/s]"},
                                           {"oncoming2_distance_m", 38, 5, 45, false, "second oncoming vehicle before its stop line [m]"},
                                           {"oncoming2_speed_mps", 11, 0, 20, false, "second oncoming vehicle's speed [m/s]"}})});
    t.push_back({"mbi", "merge before intersection (MBI): a left-turner in the wrong lane merges ahead of the on-lane vehicle",
                 // the lane change 25 m ahead of the merging vehicle: room to stop before it
                 With(Defaulting(MergeParamList(), "merge_start_m", 35),
                      {{"merging_distance_m", 60, 20, 75, false, "merging vehicle's centre before the stop line [m]"},
                                         {"merging_speed_mps", 7, 0, 12, false, "merging vehicle's speed [m/s]"},
                                         {"on_lane_behind_m", 5, 0, 30, false, "on-lane vehicle's centre behind the merging one's [m]"},
                                         {"on_lane_speed_mps", 8, 0, 15, false, "on-lane vehicle's speed [m/s]"}})});
    t.push_back({"pp", "parking pullout (PP): a parked vehicle pulls out while another approaches from behind",
                 With(ParkingParamList(), {{"parked_position_m", 2, 0, 10, false, "parked vehicle's centre from the start of the strip [m]"},
                                           {"approaching_behind_m", 30, 8, 75, false, "approaching vehicle's centre behind the parked one's [m]"},
                                           {"approaching_speed_mps", 10, 0, 20, false, "approaching vehicle's speed [m/s]"}})});
    return t;
  }();
  return list;
}

// [SECTION] builders

using Values = std::map<std::string, double>;

FourWayParams FourWayFrom(const Values& v) {
  FourWayParams p;
  p.lanes_per_direction = static_cast<int>(v.at("lanes_per_direction"));
  p.lane_width_m = v.at("lane_width_m");
  p.left_turn_radius_m = v.at("left_turn_radius_m");
  p.right_turn_radius_m = v.at("right_turn_radius_m");
  p.approach_length_m = v.at("approach_length_m");
  p.exit_length_m = v.at("exit_length_m");
  return p;
}

MergeTurnLaneParams MergeFrom(const Values& v) {
  MergeTurnLaneParams p;
  p.lane_width_m = v.at("lane_width_m");
  p.approach_length_m = v.at("approach_length_m");
  p.merge_start_m = v.at("merge_start_m");
  p.merge_length_m = v.at("merge_length_m");
  p.left_turn_radius_m = v.at("left_turn_radius_m");
  p.exit_length_m = v.at("exit_length_m");
  return p;
}

ParkingStripParams ParkingFrom(const Values& v) {
  ParkingStripParams p;
  p.lane_width_m = v.at("lane_width_m");
  p.parking_width_m = v.at("parking_width_m");
  p.strip_length_m = v.at("strip_length_m");
  p.pullout_length_m = v.at("pullout_length_m");
  p.approach_length_m = v.at("approach_length_m");
  p.beyond_length_m = v.at("beyond_length_m");
  return p;
}

VehicleDef Vehicle(int id, const std::string& name, const std::string& path, double s0, double speed,
                   const std::string& model, double gamma) {
  VehicleDef v;
  v.id = id;
  v.name = name;
  v.path = path;
  v.s0_m = s0;
  v.speed_mps = speed;
  v.model = model;
  v.gamma = gamma;
  return v;
}

std::string Fmt(const char* format, double a) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a);
  return buf;
}

// the four_way and t_junction templates and the paper's LT, RT and IC scenarios
void BuildIntersection(const std::string& name, const Values& v, Scenario& s) {
  const FourWayParams p = FourWayFrom(v);
  s.road = name == "t_junction" ? TJunction(p) : FourWayIntersection(p);
  const double a = p.approach_length_m;
  if (name == "four_way") {
    s.description = "Four-way intersection from the four_way template.";
    s.vehicles = {Vehicle(1, "left-turner", "nb_left", a - 10, 5, "l1", 0.0),
                  Vehicle(2, "oncoming", "sb_thru_0", a - 30, 10, "ac", 0.0)};
  } else if (name == "t_junction") {
    s.description = "T-junction from the t_junction template.";
    s.vehicles = {Vehicle(1, "stem left-turner", "nb_left", a - 10, 4, "l1", 0.0),
                  Vehicle(2, "through from the east", "wb_thru_0", a - 30, 10, "ac", 0.0)};
  } else if (name == "lt") {
    s.description = "Unprotected left turn (LT): the left-turner approaches its stop line while an oncoming vehicle "
                    "drives straight through (the paper's unprotected left turn). Distances are from each vehicle's centre to its stop line.";
    s.vehicles = {Vehicle(1, "left-turner", "nb_left", a - v.at("turner_distance_m"), v.at("turner_speed_mps"), "l1", 0.0),
                  Vehicle(2, "oncoming", "sb_thru_0", a - v.at("oncoming_distance_m"), v.at("oncoming_speed_mps"), "ac", 0.0)};
  } else if (name == "rt") {
    s.description = "Right turn (RT): the right-turner and an oncoming left-turner both enter the eastbound exit lane.";
    s.vehicles = {Vehicle(1, "right-turner", "nb_right", a - v.at("turner_distance_m"), v.at("turner_speed_mps"), "l1", 0.0),
                  Vehicle(2, "oncoming left-turner", "sb_left", a - v.at("oncoming_distance_m"), v.at("oncoming_speed_mps"), "ac", 0.0)};
  } else {
    s.description = "Intersection clearance (IC): the light has just turned yellow; the left-turner is already inside the "
                    "box and must clear it while two oncoming vehicles, in adjacent lanes, speed through or stop.";
    s.vehicles = {Vehicle(1, "left-turner", "nb_left", a + v.at("turner_inside_m"), v.at("turner_speed_mps"), "l1", 0.0),
                  Vehicle(2, "oncoming inner", "sb_thru_0", a - v.at("oncoming1_distance_m"), v.at("oncoming1_speed_mps"), "l1", 0.0),
                  Vehicle(3, "oncoming outer", "sb_thru_1", a - v.at("oncoming2_distance_m"), v.at("oncoming2_speed_mps"), "l1", 0.0)};
    s.success.kind = SuccessKind::kIntersectionClearance;
    s.success.turning_vehicle = 1;
    s.success.box = "box";
    const double v1 = v.at("oncoming1_speed_mps"), v2 = v.at("oncoming2_speed_mps");
    s.sweep = {RangeAxis("/vehicles/1/speed_mps", std::max(0.0, v1 - 2), v1 + 2, 3),
               RangeAxis("/vehicles/2/speed_mps", std::max(0.0, v2 - 2), v2 + 2, 3)};
  }
}

// the merge_turn_lane template and the paper's MBI scenario
void BuildMerge(const std::string& name, const Values& v, Scenario& s) {
  const MergeTurnLaneParams p = MergeFrom(v);
  s.road = MergeTurnLane(p);
  const double a = p.approach_length_m;
  // the generic template places the pair just before the lane change, within the approach
  const double dist = name == "mbi" ? v.at("merging_distance_m") : std::min(p.merge_start_m + 5.0, a - 7.0);
  const double behind = name == "mbi" ? v.at("on_lane_behind_m") : 5.0;
  const double v_merge = name == "mbi" ? v.at("merging_speed_mps") : 7.0;
  const double v_on = name == "mbi" ? v.at("on_lane_speed_mps") : 8.0;
  if (dist + 1.0 > a) throw InputError("--merging_distance_m", Fmt("must be less than approach_length_m - 1 (%g)", a - 1.0));
  if (dist + behind + 1.0 > a) throw InputError("--on_lane_behind_m", Fmt("puts the on-lane vehicle before the start of its lane (at most %g)", a - dist - 1.0));
  s.description = name == "mbi"
                      ? "Merge before intersection (MBI): a left-turner in the through lane merges into the turn lane ahead "
                        "of the on-lane vehicle. Success: the on-lane vehicle lets it merge."
                      : "Merge ahead of a turn lane from the merge_turn_lane template.";
  s.vehicles = {Vehicle(1, "merging", "merge", a - dist, v_merge, "l1", 0.0),
                Vehicle(2, "on-lane", "turn_left", a - dist - behind, v_on, "l1", 0.0)};
  if (name == "mbi") {
    s.success.kind = SuccessKind::kMergeBeforeIntersection;
    s.success.merging_vehicle = 1;
    s.success.on_lane_vehicle = 2;
    s.success.lane = "turn";
    s.sweep = {RangeAxis("/vehicles/0/speed_mps", std::max(0.0, v_merge - 2), v_merge + 2, 3),
               RangeAxis("/vehicles/1/speed_mps", std::max(0.0, v_on - 2), v_on + 2, 3)};
  }
}

// the parking_strip template and the paper's PP scenario
void BuildParking(const std::string& name, const Values& v, Scenario& s) {
  const ParkingStripParams p = ParkingFrom(v);
  s.road = ParkingStrip(p);
  const double pos = name == "pp" ? v.at("parked_position_m") : 2.0;
  const double behind = name == "pp" ? v.at("approaching_behind_m") : std::min(30.0, p.approach_length_m + pos);
  const double speed = name == "pp" ? v.at("approaching_speed_mps") : 10.0;
  if (behind > p.approach_length_m + pos)
    throw InputError("--approaching_behind_m", Fmt("puts the approaching vehicle before the start of the travel lane (at most %g)", p.approach_length_m + pos));
  s.description = name == "pp"
                      ? "Parking pullout (PP): a parked vehicle pulls out of the strip while a vehicle approaches from "
                        "behind in the same direction. Success: the parked vehicle waits for it to pass."
                      : "Travel lane with a parking strip from the parking_strip template.";
  s.vehicles = {Vehicle(1, "parked", "pullout", pos, 0.0, "l1", 0.0),
                Vehicle(2, "approaching", "travel", p.approach_length_m + pos - behind, speed, "l1", 0.0)};
  if (name == "pp") {
    s.success.kind = SuccessKind::kParkingPullout;
    s.success.parked_vehicle = 1;
    s.success.approaching_vehicle = 2;
    s.sweep = {RangeAxis("/vehicles/1/speed_mps", std::max(0.0, speed - 4), speed + 4, 5)};
  }
}

Scenario Build(const std::string& name, const Values& v) {
  Scenario s;
  s.name = name;
  if (name == "four_way" || name == "t_junction" || name == "lt" || name == "rt" || name == "ic")
    BuildIntersection(name, v, s);
  else if (name == "merge_turn_lane" || name == "mbi")
    BuildMerge(name, v, s);
  else if (name == "parking_strip" || name == "pp")
    BuildParking(name, v, s);
  s.game.trajectories = DefaultTrajectoryCounts(static_cast<int>(s.vehicles.size()));
  return s;
}

}  // namespace

const std::vector<ScenarioTemplate>& ScenarioTemplates() { return Templates(); }

Scenario BuildScenarioFromTemplate(const std::string& name, const std::map<std::string, double>& values) {
  const ScenarioTemplate* found = nullptr;
  std::string names;
  for (const ScenarioTemplate& t : Templates()) {
    names += (names.empty() ? "" : ", ") + t.name;
    if (t.name == name) found = &t;
  }
  if (!found) throw InputError("--template", "unknown template \"" + name + "\" (templates: " + names + ")");
  Values v;
  for (const TemplateParam& p : found->params) v[p.name] = p.default_value;
  for (const auto& [key, value] : values) {
    const TemplateParam* param = nullptr;
    std::string known;
    for (const TemplateParam& p : found->params) {
      known += (known.empty() ? "" : ", ") + p.name;
      if (p.name == key) param = &p;
    }
    if (!param) throw InputError("--" + key, "unknown parameter of template " + name + " (parameters: " + known + ")");
    char range[96];
    std::snprintf(range, sizeof range, "expected %s in [%g, %g], got %g", param->integer ? "an integer" : "a number",
                  param->lo, param->hi, value);
    if (!std::isfinite(value) || value < param->lo || value > param->hi ||
        (param->integer && value != std::floor(value)))
      throw InputError("--" + key, range);
    v[key] = value;
  }
  return Build(name, v);
}

}  // namespace gdch
