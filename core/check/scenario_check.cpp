#include "core/check/scenario_check.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "core/base/input_error.h"
#include "core/geom/footprint.h"
#include "core/model/solve_play.h"
#include "core/scenario/scenario_fields.h"
#include "core/scenario/world.h"
#include "core/traj/trajectory_generator.h"

namespace gdch {
namespace {

std::string Fmt(const char* format, double a, double b = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

// the first repeated id of a list, reported with both places
template <typename T, typename GetId>
void CheckUnique(const std::vector<T>& items, const std::string& base, const char* what,
                 GetId get_id) {
  std::map<std::string, size_t> seen;
  for (size_t k = 0; k < items.size(); ++k) {
    const std::string id = get_id(items[k]);
    auto [it, inserted] = seen.emplace(id, k);
    if (!inserted)
      throw InputError(base + "/" + std::to_string(k) + "/id",
                       std::string("duplicate ") + what + " id \"" + id + "\" (also at " + base +
                           "/" + std::to_string(it->second) + ")");
  }
}

bool Divides(double small, double large) {
  const double ratio = large / small;
  return std::abs(ratio - std::round(ratio)) < 1e-6 && std::round(ratio) >= 1.0;
}

int VehicleIndex(const Scenario& s, int id) {
  for (size_t k = 0; k < s.vehicles.size(); ++k)
    if (s.vehicles[k].id == id) return static_cast<int>(k);
  return -1;
}

void CheckVehicleRef(const Scenario& s, int id, const std::string& ptr) {
  if (VehicleIndex(s, id) < 0) throw InputError(ptr, "no vehicle with id " + std::to_string(id));
}

// ids unique within each list
void CheckIds(const Scenario& s) {
  CheckUnique(s.road.lanes, "/road/lanes", "lane", [](const Lane& l) { return l.id; });
  CheckUnique(s.road.paths, "/road/paths", "path", [](const PathDef& p) { return p.id; });
  CheckUnique(s.road.stop_lines, "/road/stop_lines", "stop line",
              [](const StopLine& l) { return l.id; });
  CheckUnique(s.road.boxes, "/road/intersection_boxes", "intersection box",
              [](const IntersectionBox& b) { return b.id; });
  CheckUnique(s.vehicles, "/vehicles", "vehicle",
              [](const VehicleDef& v) { return std::to_string(v.id); });
}

// timing: the periods divide each other, the limits are ordered
void CheckTiming(const Scenario& s) {
  const GameSettings& g = s.game;
  if (!Divides(g.dt_p_s, g.dt_h_s))
    throw InputError("/game/dt_p_s",
                     Fmt("the decision period %g s does not divide the horizon dt_h_s %g s",
                         g.dt_p_s, g.dt_h_s));
  if (!Divides(g.sample_dt_s, g.dt_p_s))
    throw InputError("/game/sample_dt_s",
                     Fmt("the sample step %g s does not divide the decision period dt_p_s %g s",
                         g.sample_dt_s, g.dt_p_s));
  if (std::round(g.dt_h_s / g.dt_p_s) > kMaxDecisionLevels)
    throw InputError("/game/dt_p_s",
                     Fmt("the game has %g decision levels; at most 12 are supported",
                         std::round(g.dt_h_s / g.dt_p_s)));
  if (std::round(g.dt_p_s / g.sample_dt_s) > 1000)
    throw InputError("/game/sample_dt_s",
                     Fmt("%g samples per decision period; at most 1000 are supported",
                         std::round(g.dt_p_s / g.sample_dt_s)));
  const KinematicLimits& k = g.limits;
  if (k.normal_accel_mps2 > k.max_accel_mps2)
    throw InputError(
        "/game/limits/normal_accel_mps2",
        Fmt("expected at most max_accel_mps2 (%g), got %g", k.max_accel_mps2, k.normal_accel_mps2));
  if (k.normal_jerk_mps3 > k.max_jerk_mps3)
    throw InputError(
        "/game/limits/normal_jerk_mps3",
        Fmt("expected at most max_jerk_mps3 (%g), got %g", k.max_jerk_mps3, k.normal_jerk_mps3));
  if (k.normal_lat_accel_mps2 > k.max_lat_accel_mps2)
    throw InputError("/game/limits/normal_lat_accel_mps2",
                     Fmt("expected at most max_lat_accel_mps2 (%g), got %g", k.max_lat_accel_mps2,
                         k.normal_lat_accel_mps2));
}

// vehicles on known paths, within the speed and acceleration limits
void CheckVehiclesOnPaths(const Scenario& s, const World& world) {
  const KinematicLimits& k = s.game.limits;
  for (size_t i = 0; i < s.vehicles.size(); ++i) {
    const VehicleDef& v = s.vehicles[i];
    const std::string ptr = "/vehicles/" + std::to_string(i);
    const int p = world.PathIndex(v.path);
    if (p < 0) {
      std::string known;
      for (const PathDef& d : s.road.paths) known += (known.empty() ? "" : ", ") + d.id;
      throw InputError(ptr + "/path",
                       "unknown path \"" + v.path + "\" (known paths: " + known + ")");
    }
    if (v.s0_m > world.path(p).length())
      throw InputError(ptr + "/s0_m", Fmt("expected a position on the path, in [0, %.2f] m, got %g",
                                          world.path(p).length(), v.s0_m));
    if (v.speed_mps > k.max_speed_mps)
      throw InputError(ptr + "/speed_mps",
                       Fmt("expected at most the speed limit max_speed_mps (%g), got %g",
                           k.max_speed_mps, v.speed_mps));
    if (std::abs(v.accel_mps2) > k.max_accel_mps2)
      throw InputError(ptr + "/accel_mps2",
                       Fmt("expected |accel| at most max_accel_mps2 (%g), got %g", k.max_accel_mps2,
                           v.accel_mps2));
  }
}

// no two vehicles may start in contact
void CheckNoOverlapAtStart(const Scenario& s, const World& world) {
  const GameSettings& g = s.game;
  for (size_t i = 0; i < s.vehicles.size(); ++i) {
    for (size_t j = i + 1; j < s.vehicles.size(); ++j) {
      const VehicleDef& a = s.vehicles[i];
      const VehicleDef& b = s.vehicles[j];
      const Footprint fa =
          world.FootprintAt(world.PathIndex(a.path), a.s0_m, a.length_m, a.width_m);
      const Footprint fb =
          world.FootprintAt(world.PathIndex(b.path), b.s0_m, b.length_m, b.width_m);
      const double gap = FootprintGap(fa, fb);
      if (gap <= g.crash_gap_m) {
        char buf[200];
        std::snprintf(
            buf, sizeof buf,
            "vehicle %d overlaps vehicle %d at the start (footprint gap %.2f m, crash gap %g m)",
            b.id, a.id, gap, g.crash_gap_m);
        throw InputError("/vehicles/" + std::to_string(j) + "/s0_m", buf);
      }
    }
  }
}

// every vehicle needs at least one feasible trajectory at the root
void CheckFeasibleAtRoot(const Scenario& s, const World& world) {
  const GameSettings& g = s.game;
  for (size_t i = 0; i < s.vehicles.size(); ++i) {
    const VehicleDef& v = s.vehicles[i];
    const TrajectoryRequest rq =
        TrajectoryRequestFor(world, v, g, VehicleState{v.s0_m, v.speed_mps, v.accel_mps2});
    GenerationReport report;
    if (GenerateTrajectories(rq, &report).empty()) {
      char buf[300];
      std::snprintf(buf, sizeof buf,
                    "vehicle %d has no feasible trajectory at the start: all %d candidates violate "
                    "the kinematic limits "
                    "(game.limits); lower its speed or acceleration, or relax the limits",
                    v.id, report.candidates);
      throw InputError("/vehicles/" + std::to_string(i), buf);
    }
  }
}

// the success predicate names vehicles, boxes and lanes of the scenario
void CheckSuccessPredicate(const Scenario& s) {
  const SuccessPredicate& sp = s.success;
  switch (sp.kind) {
    case SuccessKind::kIntersectionClearance:
      CheckVehicleRef(s, sp.turning_vehicle, "/success/turning_vehicle");
      if (!s.road.FindBox(sp.box))
        throw InputError("/success/box", "no intersection box with id \"" + sp.box + "\"");
      break;
    case SuccessKind::kMergeBeforeIntersection:
      CheckVehicleRef(s, sp.merging_vehicle, "/success/merging_vehicle");
      CheckVehicleRef(s, sp.on_lane_vehicle, "/success/on_lane_vehicle");
      if (sp.merging_vehicle == sp.on_lane_vehicle)
        throw InputError("/success/on_lane_vehicle",
                         "expected a vehicle other than the merging vehicle");
      if (!s.road.FindLane(sp.lane))
        throw InputError("/success/lane", "no lane with id \"" + sp.lane + "\"");
      break;
    case SuccessKind::kParkingPullout:
      CheckVehicleRef(s, sp.parked_vehicle, "/success/parked_vehicle");
      CheckVehicleRef(s, sp.approaching_vehicle, "/success/approaching_vehicle");
      if (sp.parked_vehicle == sp.approaching_vehicle)
        throw InputError("/success/approaching_vehicle",
                         "expected a vehicle other than the parked vehicle");
      break;
    case SuccessKind::kNone:
      break;
  }
}

// sweep fields must be settable, with every value in range
void CheckSweep(const Scenario& s) {
  for (size_t a = 0; a < s.sweep.size(); ++a) {
    const std::string ptr = "/sweep/" + std::to_string(a);
    Scenario probe = s;
    for (double value : s.sweep[a].values) {
      std::string error;
      if (!SetNumericField(probe, s.sweep[a].field, value, &error))
        throw InputError(ptr + (s.sweep[a].from_range ? "/range" : "/values"), error);
    }
  }
}

// observed tracks belong to vehicles of the scenario
void CheckObserved(const Scenario& s) {
  if (s.observed) {
    for (size_t t = 0; t < s.observed->tracks.size(); ++t)
      CheckVehicleRef(s, s.observed->tracks[t].vehicle,
                      "/observed/tracks/" + std::to_string(t) + "/vehicle");
    for (size_t m = 0; m < s.observed->maneuvers.size(); ++m)
      CheckVehicleRef(s, s.observed->maneuvers[m].vehicle,
                      "/observed/maneuvers/" + std::to_string(m) + "/vehicle");
  }
}

}  // namespace

void CheckScenario(const Scenario& s) {
  CheckScenario(s, BuiltinModels());
}

void CheckScenario(const Scenario& s, const ModelRegistry& registry) {
  if (s.vehicles.size() > kMaxVehicles)
    throw InputError("/vehicles", "at most " + std::to_string(kMaxVehicles) +
                                      " vehicles are supported, got " +
                                      std::to_string(s.vehicles.size()));
  CheckIds(s);
  CheckTiming(s);
  const World world(s.road);  // the road's geometry: degenerate lanes and paths throw here
  CheckVehiclesOnPaths(s, world);
  // models the registry holds, with options they take
  ScenarioAssignment(s, registry);
  CheckNoOverlapAtStart(s, world);
  CheckFeasibleAtRoot(s, world);
  CheckSuccessPredicate(s);
  CheckSweep(s);
  CheckObserved(s);
}

}  // namespace gdch
