// Scenario helpers shared by the verbs: loading, building the tree, parsing type lists,
// with every error reported as "FILE: location: message".
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/scenario/scenario.h"
#include "core/tree/game_tree.h"

namespace gdch::cli {

/// Loads and checks a scenario; an InputError's location is prefixed with the file.
Scenario LoadScenarioForCli(const std::string& path);

/// Builds the scenario's game tree; input and resource errors are prefixed with the file.
std::unique_ptr<GameTree> BuildTreeForCli(const std::string& path, const Scenario& scenario);

/// "0.5,-1": one type in [-1, 1] per vehicle; UsageError (naming --types) otherwise.
std::vector<double> ParseTypeList(const std::string& text, int vehicles);

}  // namespace gdch::cli
