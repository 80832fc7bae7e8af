// Scenario helpers shared by the verbs: loading, building the tree, parsing type lists,
// with every error reported as "FILE: location: message".
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/cli/arguments.h"
#include "core/sim/rollout.h"
#include "core/model/solve_play.h"
#include "core/scenario/scenario.h"
#include "core/tree/game_tree.h"

namespace gdch::cli {

/// Loads and checks a scenario; an InputError's location is prefixed with the file.
Scenario LoadScenarioForCli(const std::string& path);

/// Builds the scenario's game tree; input and resource errors are prefixed with the file.
std::unique_ptr<GameTree> BuildTreeForCli(const std::string& path, const Scenario& scenario);

/// "0.5,-1": one type in [-1, 1] per vehicle; UsageError (naming --types) otherwise.
std::vector<double> ParseTypeList(const std::string& text, int vehicles);

/// --model NAME[:OPTION=VALUE...]: every vehicle plays that model; without it, each vehicle
/// its own model.
std::vector<VehicleModel> AssignmentFromArgs(const Arguments& args, const Scenario& scenario);
/// --types LIST, or the file's types.
std::vector<double> TypesFromArgs(const Arguments& args, const Scenario& scenario);

/// --play uniform|selected (default uniform); UsageError for another value.
PlayRule PlayFromArgs(const Arguments& args);

/// UsageError naming `option` and listing the registry's models (and `also`, when given, as
/// one more choice) when `name` is not one of them.
/// Every vehicle playing the model `text` names, with its options ("l1:level0=switching",
/// ParseModelSpec); UsageError naming `option` for an unknown model or a bad option.
std::vector<VehicleModel> SpecAssignment(const Scenario& scenario, const std::string& text,
                                         const std::string& option, const char* also = nullptr);
void RequireModel(const ModelRegistry& registry, const std::string& name, const std::string& option,
                  const char* also = nullptr);

/// A comma-separated list of models (for `option`, e.g. "--models"), each a name with
/// optional options ("qlk:lambda=0.5", ParseModelSpec), or "all" for every built-in model;
/// UsageError for an unknown name or option, or an empty list.
std::vector<std::string> ParseModelList(const std::string& text, const std::string& option);

}  // namespace gdch::cli
