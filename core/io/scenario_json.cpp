// [SECTION] index
// - parse errors: line and column
// - road
// - vehicles
// - game
// - success, sweep, observed
// - root
// - writing
#include "core/io/scenario_json.h"

#include <algorithm>
#include <cmath>

#include "core/base/atomic_file.h"
#include "core/io/json_duplicate_keys.h"
#include "core/io/json_reader.h"
#include "core/check/scenario_check.h"

namespace gdch {
namespace {

using io::Bounds;
using io::Json;
using io::JoinPointer;
using io::ObjectReader;

// [SECTION] parse errors: line and column

std::string LineColumn(const std::string& text, size_t byte) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// nlohmann's message without its "[json.exception...] parse error at line L, column C: " prefix
std::string ParseErrorReason(const std::string& what) {
  std::string reason = what;
  const size_t colon = reason.find(": ");
  if (reason.rfind("[json.exception", 0) == 0 && colon != std::string::npos) reason = reason.substr(colon + 2);
  return reason;
}

// [SECTION] road

Lane ReadLane(const Json& j, const std::string& ptr) {
  ObjectReader r(j, ptr);
  Lane lane;
  lane.id = io::ExpectString(r.Require("id"), r.PointerOf("id"));
  lane.centreline = io::ExpectPoints(r.Require("centreline"), r.PointerOf("centreline"), 2);
  lane.width_m = r.Number("width_m", lane.width_m, Bounds{0.5, 20.0, false, false});
  r.Finish();
  return lane;
}

SpeedRange ReadSpeedRange(const Json& j, const std::string& ptr) {
  if (!j.is_array() || j.size() != 2)
    throw InputError(ptr, "expected [min, max] in m/s, got " + io::Describe(j));
  SpeedRange range;
  range.min_mps = io::ExpectNumber(j[0], JoinPointer(ptr, size_t{0}), Bounds::Closed(0.0, 60.0));
  range.max_mps = io::ExpectNumber(j[1], JoinPointer(ptr, size_t{1}), Bounds::Closed(0.0, 60.0));
  if (range.max_mps < range.min_mps)
    throw InputError(ptr, "expected min <= max, got [" + io::Describe(j[0]) + ", " + io::Describe(j[1]) + "]");
  return range;
}

PathDef ReadPath(const Json& j, const std::string& ptr) {
  ObjectReader r(j, ptr);
  PathDef path;
  path.id = io::ExpectString(r.Require("id"), r.PointerOf("id"));
  const Json* lanes = r.Get("lanes");
  const Json* points = r.Get("points");
  if ((lanes != nullptr) == (points != nullptr))
    throw InputError(ptr, "expected exactly one of \"lanes\" (lane ids) and \"points\" (a polyline)");
  if (lanes) {
    io::ExpectArray(*lanes, r.PointerOf("lanes"));
    if (lanes->empty()) throw InputError(r.PointerOf("lanes"), "expected at least one lane id, got an empty array");
    for (size_t k = 0; k < lanes->size(); ++k)
      path.lanes.push_back(io::ExpectString((*lanes)[k], JoinPointer(r.PointerOf("lanes"), k)));
  } else {
    path.points = io::ExpectPoints(*points, r.PointerOf("points"), 2);
  }
  const std::string kind = r.Choice("kind", PathKindName(path.kind),
                                    {"through", "left_turn", "right_turn", "merge", "exit"});
  ParsePathKind(kind, &path.kind);
  if (const Json* v = r.Get("proceed_speed_mps")) path.proceed_speed_mps = ReadSpeedRange(*v, r.PointerOf("proceed_speed_mps"));
  if (const Json* v = r.Get("progress_length_m"))
    path.progress_length_m = io::ExpectNumber(*v, r.PointerOf("progress_length_m"), Bounds::Positive());
  if (const Json* v = r.Get("stop_s_m"))
    path.stop_s_m = io::ExpectNumber(*v, r.PointerOf("stop_s_m"), Bounds::NonNegative());
  r.Finish();
  return path;
}

Road ReadRoad(const Json& j, const std::string& ptr) {
  ObjectReader r(j, ptr);
  Road road;
  if (const Json* lanes = r.Get("lanes")) {
    io::ExpectArray(*lanes, r.PointerOf("lanes"));
    for (size_t k = 0; k < lanes->size(); ++k) road.lanes.push_back(ReadLane((*lanes)[k], JoinPointer(r.PointerOf("lanes"), k)));
  }
  const Json& paths = io::ExpectArray(r.Require("paths"), r.PointerOf("paths"));
  if (paths.empty()) throw InputError(r.PointerOf("paths"), "expected at least one path, got an empty array");
  for (size_t k = 0; k < paths.size(); ++k) road.paths.push_back(ReadPath(paths[k], JoinPointer(r.PointerOf("paths"), k)));
  if (const Json* lines = r.Get("stop_lines")) {
    io::ExpectArray(*lines, r.PointerOf("stop_lines"));
    for (size_t k = 0; k < lines->size(); ++k) {
      const std::string p = JoinPointer(r.PointerOf("stop_lines"), k);
      ObjectReader lr((*lines)[k], p);
      StopLine line;
      line.id = io::ExpectString(lr.Require("id"), lr.PointerOf("id"));
      const auto pts = io::ExpectPoints(lr.Require("points"), lr.PointerOf("points"), 2);
      if (pts.size() != 2) throw InputError(lr.PointerOf("points"), "expected exactly 2 points, got " + std::to_string(pts.size()));
      if ((pts[0] - pts[1]).norm() < 0.1) throw InputError(lr.PointerOf("points"), "stop line is shorter than 0.1 m");
      line.from = pts[0];
      line.to = pts[1];
      lr.Finish();
      road.stop_lines.push_back(line);
    }
  }
  if (const Json* boxes = r.Get("intersection_boxes")) {
    io::ExpectArray(*boxes, r.PointerOf("intersection_boxes"));
    for (size_t k = 0; k < boxes->size(); ++k) {
      const std::string p = JoinPointer(r.PointerOf("intersection_boxes"), k);
      ObjectReader br((*boxes)[k], p);
      IntersectionBox box;
      box.id = io::ExpectString(br.Require("id"), br.PointerOf("id"));
      box.polygon = io::ExpectPoints(br.Require("polygon"), br.PointerOf("polygon"), 3);
      br.Finish();
      road.boxes.push_back(box);
    }
  }
  r.Finish();
  return road;
}

// [SECTION] vehicles

OptionValue ReadOption(const Json& j, const std::string& ptr) {
  if (j.is_boolean()) return j.get<bool>();
  if (j.is_number()) return io::ExpectNumber(j, ptr, Bounds::Any());
  if (j.is_string()) return j.get<std::string>();
  throw InputError(ptr, "expected a number, true/false or a string, got " + io::Describe(j));
}

VehicleDef ReadVehicle(const Json& j, const std::string& ptr) {
  ObjectReader r(j, ptr);
  VehicleDef v;
  v.id = io::ExpectInteger(r.Require("id"), r.PointerOf("id"), 0, 1000000);
  v.name = r.String("name", "V" + std::to_string(v.id));
  v.path = io::ExpectString(r.Require("path"), r.PointerOf("path"));
  v.s0_m = r.Number("s0_m", v.s0_m, Bounds::NonNegative());
  v.speed_mps = r.Number("speed_mps", v.speed_mps, Bounds::Closed(0.0, 60.0));
  v.accel_mps2 = r.Number("accel_mps2", v.accel_mps2, Bounds::Closed(-10.0, 10.0));
  v.length_m = r.Number("length_m", v.length_m, Bounds{0.0, 30.0, true, false});
  v.width_m = r.Number("width_m", v.width_m, Bounds{0.0, 10.0, true, false});
  // (the model is resolved when the scenario is checked, against the caller's models)
  v.model = r.String("model", v.model);
  v.gamma = r.Number("gamma", v.gamma, Bounds::Closed(-1.0, 1.0));
  if (const Json* opts = r.Get("options")) {
    ObjectReader orr(*opts, r.PointerOf("options"));
    for (auto it = opts->begin(); it != opts->end(); ++it) {
      orr.Get(it.key());
      v.options[it.key()] = ReadOption(it.value(), orr.PointerOf(it.key()));
    }
  }
  r.Finish();
  return v;
}

// [SECTION] game

GameSettings ReadGame(const Json* j, const std::string& ptr, int vehicle_count) {
  GameSettings g;
  g.trajectories = DefaultTrajectoryCounts(vehicle_count);
  if (!j) return g;
  ObjectReader r(*j, ptr);
  g.dt_p_s = r.Number("dt_p_s", g.dt_p_s, Bounds{0.0, 60.0, true, false});
  g.dt_h_s = r.Number("dt_h_s", g.dt_h_s, Bounds{0.0, 120.0, true, false});
  g.sample_dt_s = r.Number("sample_dt_s", g.sample_dt_s, Bounds{0.0, 10.0, true, false});
  g.discount = r.Number("discount", g.discount, Bounds{0.0, 1.0, true, false});
  if (const Json* grid = r.Get("type_grid")) {
    const std::string p = r.PointerOf("type_grid");
    io::ExpectArray(*grid, p);
    if (grid->empty()) throw InputError(p, "expected at least one type, got an empty array");
    if (grid->size() > 32) throw InputError(p, "expected at most 32 types, got " + std::to_string(grid->size()));
    g.type_grid.clear();
    for (size_t k = 0; k < grid->size(); ++k) {
      const double t = io::ExpectNumber((*grid)[k], JoinPointer(p, k), Bounds::Closed(-1.0, 1.0));
      if (!g.type_grid.empty() && t <= g.type_grid.back())
        throw InputError(JoinPointer(p, k), "expected types in increasing order, got " + io::Describe((*grid)[k]) +
                                                " after " + io::Describe((*grid)[k - 1]));
      g.type_grid.push_back(t);
    }
  }
  if (const Json* t = r.Get("trajectories")) {
    ObjectReader tr(*t, r.PointerOf("trajectories"));
    g.trajectories.wait = tr.Integer("wait", g.trajectories.wait, 0, 64);
    g.trajectories.proceed = tr.Integer("proceed", g.trajectories.proceed, 0, 64);
    tr.Finish();
    if (g.trajectories.wait + g.trajectories.proceed == 0)
      throw InputError(r.PointerOf("trajectories"), "expected at least one trajectory per node, got wait 0 and proceed 0");
  }
  if (const Json* l = r.Get("limits")) {
    ObjectReader lr(*l, r.PointerOf("limits"));
    KinematicLimits& k = g.limits;
    k.max_speed_mps = lr.Number("max_speed_mps", k.max_speed_mps, Bounds{0.0, 100.0, true, false});
    k.max_accel_mps2 = lr.Number("max_accel_mps2", k.max_accel_mps2, Bounds{0.0, 30.0, true, false});
    k.max_jerk_mps3 = lr.Number("max_jerk_mps3", k.max_jerk_mps3, Bounds{0.0, 100.0, true, false});
    k.max_lat_accel_mps2 = lr.Number("max_lat_accel_mps2", k.max_lat_accel_mps2, Bounds{0.0, 30.0, true, false});
    k.normal_accel_mps2 = lr.Number("normal_accel_mps2", k.normal_accel_mps2, Bounds{0.0, 30.0, true, false});
    k.normal_jerk_mps3 = lr.Number("normal_jerk_mps3", k.normal_jerk_mps3, Bounds{0.0, 100.0, true, false});
    k.normal_lat_accel_mps2 = lr.Number("normal_lat_accel_mps2", k.normal_lat_accel_mps2, Bounds{0.0, 30.0, true, false});
    lr.Finish();
  }
  if (const Json* s = r.Get("safety")) {
    ObjectReader sr(*s, r.PointerOf("safety"));
    SafetyCurveConfig& c = g.safety;
    c.preset = sr.Choice("preset", "logistic", {"logistic", "authors_erf"}) == "logistic" ? SafetyPreset::kLogistic
                                                                                        : SafetyPreset::kAuthorsErf;
    c.logistic_midpoint_m = sr.Number("logistic_midpoint_m", c.logistic_midpoint_m, Bounds{0.0, 200.0, true, false});
    c.logistic_steepness_per_m = sr.Number("logistic_steepness_per_m", c.logistic_steepness_per_m, Bounds{0.0, 100.0, true, false});
    c.erf_centre_m = sr.Number("erf_centre_m", c.erf_centre_m, Bounds{0.0, 200.0, true, false});
    c.erf_scale_m = sr.Number("erf_scale_m", c.erf_scale_m, Bounds{0.0, 100.0, true, false});
    c.erf_knee_m = sr.Number("erf_knee_m", c.erf_knee_m, Bounds{0.0, 200.0, true, false});
    sr.Finish();
  }
  if (const Json* p = r.Get("progress")) {
    ObjectReader pr(*p, r.PointerOf("progress"));
    g.progress.turning_length_m = pr.Number("turning_length_m", g.progress.turning_length_m, Bounds::Positive());
    g.progress.through_length_m = pr.Number("through_length_m", g.progress.through_length_m, Bounds::Positive());
    pr.Finish();
  }
  g.aggregation = r.Choice("aggregation", "lexicographic", {"lexicographic", "threshold_scalar"}) == "lexicographic"
                      ? Aggregation::kLexicographic
                      : Aggregation::kThresholdScalar;
  {
    const std::string value = r.Choice("value", "combine_steps", {"combine_steps", "combine_means", "authors_recursive"});
    g.value_mode = value == "combine_steps"   ? GameSettings::ValueMode::kCombineSteps
                   : value == "combine_means" ? GameSettings::ValueMode::kCombineMeans
                                              : GameSettings::ValueMode::kAuthorsRecursive;
  }
  g.crash_gap_m = r.Number("crash_gap_m", g.crash_gap_m, Bounds::NonNegative());
  g.merge_tolerance_m = r.Number("merge_tolerance_m", g.merge_tolerance_m, Bounds::Closed(0.0, 10.0));
  g.stop_window_m = r.Number("stop_window_m", g.stop_window_m, Bounds{0.0, 500.0, true, false});
  g.memory_budget_mib = r.Number("memory_budget_mib", g.memory_budget_mib, Bounds{0.0, 1 << 20, true, false});
  r.Finish();
  return g;
}

// [SECTION] success, sweep, observed

SuccessPredicate ReadSuccess(const Json& j, const std::string& ptr) {
  ObjectReader r(j, ptr);
  SuccessPredicate s;
  const std::string kind = r.Choice("kind", "none", {"none", "intersection_clearance", "merge_before_intersection", "parking_pullout"});
  if (kind == "intersection_clearance") {
    s.kind = SuccessKind::kIntersectionClearance;
    s.turning_vehicle = io::ExpectInteger(r.Require("turning_vehicle"), r.PointerOf("turning_vehicle"), 0, 1000000);
    s.box = io::ExpectString(r.Require("box"), r.PointerOf("box"));
  } else if (kind == "merge_before_intersection") {
    s.kind = SuccessKind::kMergeBeforeIntersection;
    s.merging_vehicle = io::ExpectInteger(r.Require("merging_vehicle"), r.PointerOf("merging_vehicle"), 0, 1000000);
    s.on_lane_vehicle = io::ExpectInteger(r.Require("on_lane_vehicle"), r.PointerOf("on_lane_vehicle"), 0, 1000000);
    s.lane = io::ExpectString(r.Require("lane"), r.PointerOf("lane"));
  } else if (kind == "parking_pullout") {
    s.kind = SuccessKind::kParkingPullout;
    s.parked_vehicle = io::ExpectInteger(r.Require("parked_vehicle"), r.PointerOf("parked_vehicle"), 0, 1000000);
    s.approaching_vehicle = io::ExpectInteger(r.Require("approaching_vehicle"), r.PointerOf("approaching_vehicle"), 0, 1000000);
  }
  r.Finish();
  return s;
}

SweepAxis ReadSweepAxis(const Json& j, const std::string& ptr) {
  ObjectReader r(j, ptr);
  SweepAxis axis;
  axis.field = io::ExpectString(r.Require("field"), r.PointerOf("field"));
  const Json* range = r.Get("range");
  const Json* values = r.Get("values");
  if ((range != nullptr) == (values != nullptr))
    throw InputError(ptr, "expected exactly one of \"range\" ([lo, hi, n]) and \"values\" (a list)");
  if (range) {
    const std::string p = r.PointerOf("range");
    if (!range->is_array() || range->size() != 3) throw InputError(p, "expected [lo, hi, n], got " + io::Describe(*range));
    const double lo = io::ExpectNumber((*range)[0], JoinPointer(p, size_t{0}), Bounds::Any());
    const double hi = io::ExpectNumber((*range)[1], JoinPointer(p, size_t{1}), Bounds::Any());
    const int n = static_cast<int>(io::ExpectInteger((*range)[2], JoinPointer(p, size_t{2}), 1, 10000));
    if (hi < lo) throw InputError(p, "expected lo <= hi, got " + io::Describe(*range));
    const std::string field = axis.field;
    axis = RangeAxis(field, lo, hi, n);
  } else {
    const std::string p = r.PointerOf("values");
    io::ExpectArray(*values, p);
    if (values->empty()) throw InputError(p, "expected at least one value, got an empty array");
    for (size_t k = 0; k < values->size(); ++k) axis.values.push_back(io::ExpectNumber((*values)[k], JoinPointer(p, k), Bounds::Any()));
  }
  r.Finish();
  return axis;
}

Maneuver ReadManeuver(const Json& j, const std::string& ptr) {
  if (j.is_string() && j.get<std::string>() == "wait") return Maneuver::kWait;
  if (j.is_string() && j.get<std::string>() == "proceed") return Maneuver::kProceed;
  throw InputError(ptr, "expected \"wait\" or \"proceed\", got " + io::Describe(j));
}

Observed ReadObserved(const Json& j, const std::string& ptr) {
  ObjectReader r(j, ptr);
  Observed obs;
  obs.source = r.String("source", "");
  if (const Json* tracks = r.Get("tracks")) {
    io::ExpectArray(*tracks, r.PointerOf("tracks"));
    for (size_t k = 0; k < tracks->size(); ++k) {
      const std::string p = JoinPointer(r.PointerOf("tracks"), k);
      ObjectReader tr((*tracks)[k], p);
      ObservedTrack track;
      track.vehicle = io::ExpectInteger(tr.Require("vehicle"), tr.PointerOf("vehicle"), 0, 1000000);
      const Json& samples = io::ExpectArray(tr.Require("samples"), tr.PointerOf("samples"));
      for (size_t i = 0; i < samples.size(); ++i) {
        const std::string sp = JoinPointer(tr.PointerOf("samples"), i);
        const Json& s = samples[i];
        if (!s.is_array() || s.size() != 5)
          throw InputError(sp, "expected [t_s, x_m, y_m, heading_rad, speed_mps], got " + io::Describe(s));
        TrackSample ts;
        ts.t_s = io::ExpectNumber(s[0], JoinPointer(sp, size_t{0}), Bounds::Any());
        ts.x_m = io::ExpectNumber(s[1], JoinPointer(sp, size_t{1}), Bounds::Any());
        ts.y_m = io::ExpectNumber(s[2], JoinPointer(sp, size_t{2}), Bounds::Any());
        ts.heading_rad = io::ExpectNumber(s[3], JoinPointer(sp, size_t{3}), Bounds::Any());
        ts.speed_mps = io::ExpectNumber(s[4], JoinPointer(sp, size_t{4}), Bounds::NonNegative());
        if (!track.samples.empty() && ts.t_s <= track.samples.back().t_s)
          throw InputError(JoinPointer(sp, size_t{0}), "expected increasing sample times, got " + io::Describe(s[0]));
        track.samples.push_back(ts);
      }
      tr.Finish();
      obs.tracks.push_back(std::move(track));
    }
  }
  if (const Json* mans = r.Get("maneuvers")) {
    io::ExpectArray(*mans, r.PointerOf("maneuvers"));
    for (size_t k = 0; k < mans->size(); ++k) {
      const std::string p = JoinPointer(r.PointerOf("maneuvers"), k);
      ObjectReader mr((*mans)[k], p);
      ObservedManeuvers m;
      m.vehicle = io::ExpectInteger(mr.Require("vehicle"), mr.PointerOf("vehicle"), 0, 1000000);
      const Json& levels = io::ExpectArray(mr.Require("levels"), mr.PointerOf("levels"));
      for (size_t i = 0; i < levels.size(); ++i) m.levels.push_back(ReadManeuver(levels[i], JoinPointer(mr.PointerOf("levels"), i)));
      mr.Finish();
      obs.maneuvers.push_back(std::move(m));
    }
  }
  r.Finish();
  return obs;
}

// [SECTION] writing

Json PointsJson(const std::vector<Vec2>& pts) {
  Json a = Json::array();
  for (const Vec2& p : pts) a.push_back({p.x(), p.y()});
  return a;
}

Json OptionJson(const OptionValue& v) {
  if (std::holds_alternative<double>(v)) return std::get<double>(v);
  if (std::holds_alternative<bool>(v)) return std::get<bool>(v);
  return std::get<std::string>(v);
}

Json RoadJson(const Road& road) {
  Json j = Json::object();
  Json lanes = Json::array();
  for (const Lane& l : road.lanes) lanes.push_back({{"id", l.id}, {"centreline", PointsJson(l.centreline)}, {"width_m", l.width_m}});
  j["lanes"] = lanes;
  Json paths = Json::array();
  for (const PathDef& p : road.paths) {
    Json pj = {{"id", p.id}};
    if (!p.lanes.empty())
      pj["lanes"] = p.lanes;
    else
      pj["points"] = PointsJson(p.points);
    pj["kind"] = PathKindName(p.kind);
    if (p.proceed_speed_mps) pj["proceed_speed_mps"] = {p.proceed_speed_mps->min_mps, p.proceed_speed_mps->max_mps};
    if (p.progress_length_m) pj["progress_length_m"] = *p.progress_length_m;
    if (p.stop_s_m) pj["stop_s_m"] = *p.stop_s_m;
    paths.push_back(pj);
  }
  j["paths"] = paths;
  Json lines = Json::array();
  for (const StopLine& s : road.stop_lines) lines.push_back({{"id", s.id}, {"points", PointsJson({s.from, s.to})}});
  j["stop_lines"] = lines;
  Json boxes = Json::array();
  for (const IntersectionBox& b : road.boxes) boxes.push_back({{"id", b.id}, {"polygon", PointsJson(b.polygon)}});
  j["intersection_boxes"] = boxes;
  return j;
}

Json GameJson(const GameSettings& g) {
  const KinematicLimits& k = g.limits;
  const SafetyCurveConfig& c = g.safety;
  return Json{{"dt_p_s", g.dt_p_s},
              {"dt_h_s", g.dt_h_s},
              {"sample_dt_s", g.sample_dt_s},
              {"discount", g.discount},
              {"type_grid", g.type_grid},
              {"trajectories", {{"wait", g.trajectories.wait}, {"proceed", g.trajectories.proceed}}},
              {"limits",
               {{"max_speed_mps", k.max_speed_mps},
                {"max_accel_mps2", k.max_accel_mps2},
                {"max_jerk_mps3", k.max_jerk_mps3},
                {"max_lat_accel_mps2", k.max_lat_accel_mps2},
                {"normal_accel_mps2", k.normal_accel_mps2},
                {"normal_jerk_mps3", k.normal_jerk_mps3},
                {"normal_lat_accel_mps2", k.normal_lat_accel_mps2}}},
              {"safety",
               {{"preset", SafetyPresetName(c.preset)},
                {"logistic_midpoint_m", c.logistic_midpoint_m},
                {"logistic_steepness_per_m", c.logistic_steepness_per_m},
                {"erf_centre_m", c.erf_centre_m},
                {"erf_scale_m", c.erf_scale_m},
                {"erf_knee_m", c.erf_knee_m}}},
              {"progress", {{"turning_length_m", g.progress.turning_length_m}, {"through_length_m", g.progress.through_length_m}}},
              {"aggregation", AggregationName(g.aggregation)},
              {"value", ValueModeName(g.value_mode)},
              {"crash_gap_m", g.crash_gap_m},
              {"merge_tolerance_m", g.merge_tolerance_m},
              {"stop_window_m", g.stop_window_m},
              {"memory_budget_mib", g.memory_budget_mib}};
}

Json SuccessJson(const SuccessPredicate& s) {
  Json j = {{"kind", SuccessKindName(s.kind)}};
  switch (s.kind) {
    case SuccessKind::kIntersectionClearance:
      j["turning_vehicle"] = s.turning_vehicle;
      j["box"] = s.box;
      break;
    case SuccessKind::kMergeBeforeIntersection:
      j["merging_vehicle"] = s.merging_vehicle;
      j["on_lane_vehicle"] = s.on_lane_vehicle;
      j["lane"] = s.lane;
      break;
    case SuccessKind::kParkingPullout:
      j["parked_vehicle"] = s.parked_vehicle;
      j["approaching_vehicle"] = s.approaching_vehicle;
      break;
    case SuccessKind::kNone: break;
  }
  return j;
}

Json ObservedJson(const Observed& o) {
  Json tracks = Json::array();
  for (const ObservedTrack& t : o.tracks) {
    Json samples = Json::array();
    for (const TrackSample& s : t.samples) samples.push_back({s.t_s, s.x_m, s.y_m, s.heading_rad, s.speed_mps});
    tracks.push_back({{"vehicle", t.vehicle}, {"samples", samples}});
  }
  Json mans = Json::array();
  for (const ObservedManeuvers& m : o.maneuvers) {
    Json levels = Json::array();
    for (Maneuver x : m.levels) levels.push_back(ManeuverName(x));
    mans.push_back({{"vehicle", m.vehicle}, {"levels", levels}});
  }
  return Json{{"source", o.source}, {"tracks", tracks}, {"maneuvers", mans}};
}

}  // namespace

// [SECTION] root

Scenario ParseScenarioJson(const std::string& text) {
  // the parser takes a NUL byte for the end of the text: what follows would pass unread
  const size_t nul = text.find('\0');
  if (nul != std::string::npos)
    throw InputError(LineColumn(text, nul), "malformed JSON: a NUL byte (not a text file?)");
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw InputError(LineColumn(text, e.byte == 0 ? 0 : e.byte - 1), "malformed JSON: " + ParseErrorReason(e.what()));
  } catch (const Json::out_of_range& e) {
    // a number too large for a double: the library names the literal but not its place
    const std::string what = e.what();
    const size_t open = what.find('\''), close = what.rfind('\'');
    const std::string literal = open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
    const size_t at = literal.empty() ? std::string::npos : text.find(literal);
    throw InputError(at == std::string::npos ? "" : LineColumn(text, at),
                     "malformed JSON: number out of range" + (literal.empty() ? std::string() : ": " + literal));
  } catch (const Json::exception& e) {
    throw InputError("", std::string("malformed JSON: ") + e.what());
  }
  io::RejectDuplicateKeys(text);
  ObjectReader r(root, "");
  Scenario s;
  s.schema_version = io::ExpectInteger(r.Require("schema_version"), "/schema_version", 1, 1000000);
  if (s.schema_version != kScenarioSchemaVersion)
    throw InputError("/schema_version", "unsupported schema version " + std::to_string(s.schema_version) +
                                            " (this gdch reads version " + std::to_string(kScenarioSchemaVersion) + ")");
  s.name = r.String("name", "");
  s.description = r.String("description", "");
  s.road = ReadRoad(r.Require("road"), "/road");
  const Json& vehicles = io::ExpectArray(r.Require("vehicles"), "/vehicles");
  if (vehicles.empty()) throw InputError("/vehicles", "expected at least one vehicle, got an empty array");
  for (size_t k = 0; k < vehicles.size(); ++k) s.vehicles.push_back(ReadVehicle(vehicles[k], JoinPointer("/vehicles", k)));
  s.game = ReadGame(r.Get("game"), "/game", static_cast<int>(s.vehicles.size()));
  if (const Json* j = r.Get("success")) s.success = ReadSuccess(*j, "/success");
  if (const Json* j = r.Get("sweep")) {
    io::ExpectArray(*j, "/sweep");
    for (size_t k = 0; k < j->size(); ++k) s.sweep.push_back(ReadSweepAxis((*j)[k], JoinPointer("/sweep", k)));
  }
  if (const Json* j = r.Get("observed")) s.observed = ReadObserved(*j, "/observed");
  r.Finish();
  return s;
}

Scenario LoadScenarioFile(const std::string& path) {
  std::string text;
  try {
    text = ReadFile(path);
  } catch (const std::exception& e) {
    throw InputError("", e.what());
  }
  Scenario s = ParseScenarioJson(text);
  CheckScenario(s);
  return s;
}

std::string ScenarioToJson(const Scenario& s) {
  Json root = Json::object();
  root["schema_version"] = s.schema_version;
  root["name"] = s.name;
  root["description"] = s.description;
  root["road"] = RoadJson(s.road);
  Json vehicles = Json::array();
  for (const VehicleDef& v : s.vehicles) {
    Json opts = Json::object();
    for (const auto& [k, val] : v.options) opts[k] = OptionJson(val);
    vehicles.push_back({{"id", v.id},
                        {"name", v.name},
                        {"path", v.path},
                        {"s0_m", v.s0_m},
                        {"speed_mps", v.speed_mps},
                        {"accel_mps2", v.accel_mps2},
                        {"length_m", v.length_m},
                        {"width_m", v.width_m},
                        {"model", v.model},
                        {"gamma", v.gamma},
                        {"options", opts}});
  }
  root["vehicles"] = vehicles;
  root["game"] = GameJson(s.game);
  if (s.success.kind != SuccessKind::kNone) root["success"] = SuccessJson(s.success);
  if (!s.sweep.empty()) {
    Json sweep = Json::array();
    for (const SweepAxis& a : s.sweep) {
      if (a.from_range)
        sweep.push_back({{"field", a.field}, {"range", {a.range_lo, a.range_hi, a.range_n}}});
      else
        sweep.push_back({{"field", a.field}, {"values", a.values}});
    }
    root["sweep"] = sweep;
  }
  if (s.observed) root["observed"] = ObservedJson(*s.observed);
  return root.dump(2) + "\n";
}

void SaveScenarioFile(const Scenario& scenario, const std::string& path) {
  WriteFileAtomic(path, ScenarioToJson(scenario));
}

}  // namespace gdch
