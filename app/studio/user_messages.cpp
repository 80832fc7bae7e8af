#include "app/studio/user_messages.h"

#include <cstdio>
#include <cstdlib>
#include <map>

namespace gdch::studio {

namespace {

// the Inspector's label of a vehicle field
std::string FieldWords(const std::string& key) {
  static const std::map<std::string, std::string> words = {
      {"s0_m", "s0 [m]"},         {"speed_mps", "speed [m/s]"}, {"accel_mps2", "accel [m/s2]"},
      {"length_m", "length [m]"}, {"width_m", "width [m]"},     {"gamma", "gamma (type)"},
      {"model", "model"},         {"path", "path"},             {"name", "name"},
      {"id", "id"},               {"options", "model options"}};
  const auto it = words.find(key);
  return it == words.end() ? key : it->second;
}

std::string VehicleWords(const Scenario& s, size_t index) {
  if (index >= s.vehicles.size()) return "vehicle " + std::to_string(index + 1);
  const VehicleDef& v = s.vehicles[index];
  return "V" + std::to_string(v.id) + (v.name.empty() ? "" : " (" + v.name + ")");
}

}  // namespace

int VehicleIndexOf(const std::string& pointer, std::string* rest) {
  const std::string prefix = "/vehicles/";
  if (pointer.rfind(prefix, 0) != 0) return -1;
  char* end = nullptr;
  const long n = std::strtol(pointer.c_str() + prefix.size(), &end, 10);
  if (end == pointer.c_str() + prefix.size() || n < 0) return -1;
  if (rest) *rest = *end == '/' ? std::string(end + 1) : std::string();
  return static_cast<int>(n);
}

std::string NumberFieldRefusal(const std::string& field, double value, double lo, double hi) {
  if (value >= lo && value <= hi) return "";
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s must be from %g to %g, and %g is %s it: type a value in that range",
                field.c_str(), lo, hi, value, value < lo ? "below" : "above");
  return buf;
}

std::string InUserTerms(const Scenario& s, const std::string& message) {
  if (message.empty() || message[0] != '/') return message;
  const size_t colon = message.find(": ");
  if (colon == std::string::npos) return message;
  const std::string pointer = message.substr(0, colon), rest = message.substr(colon);
  std::string field;
  const int v = VehicleIndexOf(pointer, &field);
  if (v >= 0) {
    const std::string key = field.substr(0, field.find('/'));
    return VehicleWords(s, static_cast<size_t>(v)) + (key.empty() ? "" : ", " + FieldWords(key)) + rest;
  }
  if (pointer.rfind("/success", 0) == 0) {
    const std::string role = pointer.size() > 9 ? pointer.substr(9) : "";
    return "the success condition" + (role.empty() ? "" : " (" + role + ")") + rest;
  }
  if (pointer.rfind("/sweep/", 0) == 0) {
    const int k = std::atoi(pointer.c_str() + 7);
    return "sweep axis " + std::to_string(k + 1) + rest;
  }
  if (pointer.rfind("/game", 0) == 0)
    return "the game settings" + (pointer.size() > 6 ? " (" + pointer.substr(6) + ")" : std::string()) + rest;
  if (pointer.rfind("/road", 0) == 0) return "the road (" + pointer + ")" + rest;
  return message;
}

std::vector<std::string> VehicleReferences(const Scenario& s, int index) {
  std::vector<std::string> out;
  if (index < 0 || index >= static_cast<int>(s.vehicles.size())) return out;
  const int id = s.vehicles[static_cast<size_t>(index)].id;
  const SuccessPredicate& p = s.success;
  const std::pair<int, const char*> roles[] = {{p.turning_vehicle, "turning vehicle"},
                                               {p.merging_vehicle, "merging vehicle"},
                                               {p.on_lane_vehicle, "on-lane vehicle"},
                                               {p.parked_vehicle, "parked vehicle"},
                                               {p.approaching_vehicle, "approaching vehicle"}};
  for (const auto& [who, role] : roles)
    if (p.kind != SuccessKind::kNone && who == id) out.push_back(std::string("the success condition (") + role + ")");
  for (size_t k = 0; k < s.sweep.size(); ++k)
    if (VehicleIndexOf(s.sweep[k].field, nullptr) == index)
      out.push_back("sweep axis " + std::to_string(k + 1) + " (" + s.sweep[k].field + ")");
  return out;
}

}  // namespace gdch::studio
