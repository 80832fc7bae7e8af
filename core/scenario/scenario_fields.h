// Numeric scenario fields addressed by JSON pointer: what sweeps and editors may set.
#pragma once

#include <string>
#include <vector>

#include "core/scenario/scenario.h"

namespace gdch {

/// Sets the numeric field at `pointer` ("/vehicles/0/speed_mps", "/game/discount", ...).
/// Returns false and fills `error` when the pointer names no settable numeric field or the
/// value is out of the field's range.
bool SetNumericField(Scenario& scenario, const std::string& pointer, double value, std::string* error);

/// Reads the numeric field at `pointer`; false (with `error`) as above.
bool GetNumericField(const Scenario& scenario, const std::string& pointer, double* value, std::string* error);

/// The settable fields of one vehicle and of the game, by name.
const std::vector<std::string>& SettableVehicleFields();
const std::vector<std::string>& SettableGameFields();

}  // namespace gdch
