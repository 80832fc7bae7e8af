// Reading and writing scenario files (JSON, docs/scenario-format.md).
#pragma once

#include <string>

#include "core/scenario/scenario.h"

namespace gdch {

/// Parses a scenario from JSON text. Throws InputError whose location is the JSON pointer of
/// the offending value, or "line L, column C" for malformed JSON. Checks the structure and
/// each value's type and range; cross references and geometry are checked by
/// CheckScenario (scenario_check.h), which LoadScenarioFile also runs.
Scenario ParseScenarioJson(const std::string& text);

/// Reads, parses and checks a scenario file. Throws InputError (location as above; an
/// unreadable file has an empty location).
Scenario LoadScenarioFile(const std::string& path);

/// The scenario as JSON text (2-space indented, every field written with its value), such
/// that ParseScenarioJson(ScenarioToJson(s)) equals s.
std::string ScenarioToJson(const Scenario& scenario);

/// Writes the scenario atomically (see WriteFileAtomic).
void SaveScenarioFile(const Scenario& scenario, const std::string& path);

}  // namespace gdch
