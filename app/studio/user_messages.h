// What the studio says when it refuses something, in the user's terms: a field as the
// Inspector labels it with its range, a vehicle by its id and name rather than by a JSON
// pointer, and where a vehicle about to be deleted is still named. No ImGui here.
#pragma once

#include <string>
#include <vector>

#include "core/scenario/scenario.h"

namespace gdch::studio {

/// "" when lo <= value <= hi; else "speed [m/s] must be from 0 to 60, and 75 is above it:
/// type a value in that range".
std::string NumberFieldRefusal(const std::string& field, double value, double lo, double hi);

/// A checker's message with its leading JSON pointer put in words: "/vehicles/0/speed_mps:
/// expected ..." becomes "V1 (left-turner), speed [m/s]: expected ...", "/success/...: " the
/// success condition, "/sweep/2...: " sweep axis 3, "/game/...: " the game settings,
/// "/road/...: " the road. A message without a pointer is returned as it is.
std::string InUserTerms(const Scenario& scenario, const std::string& message);

/// The index N of a JSON pointer "/vehicles/N/..." (-1 when it is not one); `rest` (when
/// given) receives what follows "/vehicles/N/" ("speed_mps", "" for "/vehicles/N").
int VehicleIndexOf(const std::string& pointer, std::string* rest);

/// Where vehicle `index` is named besides its own entry: the success condition's roles and
/// the sweep axes whose field is one of its ("the success condition (turning vehicle)",
/// "sweep axis 2 (/vehicles/0/s0_m)").
std::vector<std::string> VehicleReferences(const Scenario& scenario, int index);

}  // namespace gdch::studio
