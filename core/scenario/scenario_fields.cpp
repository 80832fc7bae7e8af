#include "core/scenario/scenario_fields.h"

#include <cstdio>
#include <cstdlib>

namespace gdch {
namespace {

// a field's storage and its valid range
struct FieldRef {
  double* value = nullptr;
  double lo = -1e300, hi = 1e300;
  bool lo_open = false;
};

bool SplitIndex(const std::string& text, size_t* index) {
  if (text.empty() || text.size() > 9) return false;
  for (char c : text)
    if (c < '0' || c > '9') return false;
  *index = std::strtoul(text.c_str(), nullptr, 10);
  return true;
}

bool Resolve(Scenario& s, const std::string& pointer, FieldRef* ref, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  const std::string veh = "/vehicles/";
  if (pointer.rfind(veh, 0) == 0) {
    const size_t slash = pointer.find('/', veh.size());
    size_t index = 0;
    if (slash == std::string::npos || !SplitIndex(pointer.substr(veh.size(), slash - veh.size()), &index))
      return fail("expected /vehicles/INDEX/FIELD");
    if (index >= s.vehicles.size())
      return fail("no vehicle at index " + std::to_string(index) + " (the scenario has " + std::to_string(s.vehicles.size()) + ")");
    VehicleDef& v = s.vehicles[index];
    const std::string f = pointer.substr(slash + 1);
    if (f == "s0_m") *ref = {&v.s0_m, 0.0, 1e300};
    else if (f == "speed_mps") *ref = {&v.speed_mps, 0.0, 60.0};
    else if (f == "accel_mps2") *ref = {&v.accel_mps2, -10.0, 10.0};
    else if (f == "length_m") *ref = {&v.length_m, 0.0, 30.0, true};
    else if (f == "width_m") *ref = {&v.width_m, 0.0, 10.0, true};
    else if (f == "gamma") *ref = {&v.gamma, -1.0, 1.0};
    else return fail("vehicle field \"" + f + "\" is not a settable number (settable: s0_m, speed_mps, accel_mps2, length_m, width_m, gamma)");
    return true;
  }
  GameSettings& g = s.game;
  if (pointer == "/game/discount") *ref = {&g.discount, 0.0, 1.0, true};
  else if (pointer == "/game/crash_gap_m") *ref = {&g.crash_gap_m, 0.0, 1e300};
  else if (pointer == "/game/safety/logistic_midpoint_m") *ref = {&g.safety.logistic_midpoint_m, 0.0, 200.0, true};
  else if (pointer == "/game/safety/logistic_steepness_per_m") *ref = {&g.safety.logistic_steepness_per_m, 0.0, 100.0, true};
  else if (pointer == "/game/progress/turning_length_m") *ref = {&g.progress.turning_length_m, 0.0, 1e300, true};
  else if (pointer == "/game/progress/through_length_m") *ref = {&g.progress.through_length_m, 0.0, 1e300, true};
  else return fail("\"" + pointer + "\" is not a settable numeric field (see docs/scenario-format.md, sweep)");
  return true;
}

}  // namespace

bool SetNumericField(Scenario& scenario, const std::string& pointer, double value, std::string* error) {
  FieldRef ref;
  if (!Resolve(scenario, pointer, &ref, error)) return false;
  const bool below = ref.lo_open ? !(value > ref.lo) : !(value >= ref.lo);
  if (below || !(value <= ref.hi)) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%g is out of range for %s: expected %s%g, %g]", value, pointer.c_str(),
                  ref.lo_open ? "(" : "[", ref.lo, ref.hi);
    if (error) *error = buf;
    return false;
  }
  *ref.value = value;
  return true;
}

bool GetNumericField(const Scenario& scenario, const std::string& pointer, double* value, std::string* error) {
  FieldRef ref;
  if (!Resolve(const_cast<Scenario&>(scenario), pointer, &ref, error)) return false;
  *value = *ref.value;
  return true;
}

const std::vector<std::string>& SettableVehicleFields() {
  static const std::vector<std::string> f = {"s0_m", "speed_mps", "accel_mps2", "length_m", "width_m", "gamma"};
  return f;
}

const std::vector<std::string>& SettableGameFields() {
  static const std::vector<std::string> f = {"discount", "crash_gap_m", "safety/logistic_midpoint_m",
                                             "safety/logistic_steepness_per_m", "progress/turning_length_m",
                                             "progress/through_length_m"};
  return f;
}

}  // namespace gdch
