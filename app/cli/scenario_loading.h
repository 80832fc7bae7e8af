// Loading a scenario file for a verb, with errors reported as "FILE: location: message".
#pragma once

#include <string>

#include "core/scenario/scenario.h"

namespace gdch::cli {

/// Loads and checks a scenario. Throws FileInputError (an InputError whose text starts with
/// the file name) on any problem with the file.
Scenario LoadScenarioForCli(const std::string& path);

}  // namespace gdch::cli
