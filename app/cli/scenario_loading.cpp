#include "app/cli/scenario_loading.h"

#include <sstream>

#include "app/cli/arguments.h"
#include "core/api/gdch.h"
#include "core/base/input_error.h"
#include "core/io/scenario_json.h"
#include "core/model/model_spec.h"

namespace gdch::cli {

Scenario LoadScenarioForCli(const std::string& path) { return LoadScenario(path); }

std::unique_ptr<GameTree> BuildTreeForCli(const std::string& path, const Scenario& scenario) {
  try {
    return std::make_unique<GameTree>(scenario);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.location(), e.message());
  } catch (const ResourceError& e) {
    throw ResourceError(path + ": " + e.what());
  }
}

std::vector<double> ParseTypeList(const std::string& text, int vehicles) {
  std::vector<double> types;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double v = 0.0;
    if (!ParseNumber(item, &v) || v < -1.0 || v > 1.0)
      throw UsageError("--types: expected numbers in [-1, 1] separated by commas, got \"" + text +
                       "\"");
    types.push_back(v);
  }
  if (static_cast<int>(types.size()) != vehicles)
    throw UsageError("--types: expected " + std::to_string(vehicles) +
                     " types (one per vehicle), got " + std::to_string(types.size()));
  return types;
}

std::vector<VehicleModel> AssignmentFromArgs(const Arguments& args, const Scenario& scenario) {
  if (!args.Has("model")) return ScenarioAssignment(scenario);
  return SpecAssignment(scenario, args.Value("model"), "--model");
}

std::vector<VehicleModel> SpecAssignment(const Scenario& scenario, const std::string& text,
                                         const std::string& option, const char* also) {
  const ModelRegistry registry = BuiltinModels();
  RequireModel(registry, text.substr(0, text.find(':')), option, also);
  ModelSpec spec;
  try {
    spec = ParseModelSpec(text, registry, option);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  return std::vector<VehicleModel>(scenario.vehicles.size(), VehicleModel{spec.model, spec.options});
}

std::vector<double> TypesFromArgs(const Arguments& args, const Scenario& scenario) {
  if (args.Has("types"))
    return ParseTypeList(args.Value("types"), static_cast<int>(scenario.vehicles.size()));
  std::vector<double> types;
  for (const VehicleDef& v : scenario.vehicles) types.push_back(v.gamma);
  return types;
}

PlayRule PlayFromArgs(const Arguments& args) {
  const std::string play = args.Value("play", "uniform");
  if (play != "uniform" && play != "selected")
    throw UsageError("--play: expected uniform or selected, got \"" + play + "\"");
  return play == "uniform" ? PlayRule::kUniform : PlayRule::kSelected;
}

void RequireModel(const ModelRegistry& registry, const std::string& name, const std::string& option,
                  const char* also) {
  if (!registry.Find(name))
    throw UsageError(option + ": unknown model \"" + name + "\" (models: " + registry.NameList() +
                     (also ? std::string(", ") + also : std::string()) + ")");
}

std::vector<std::string> ParseModelList(const std::string& text, const std::string& option) {
  const ModelRegistry registry = BuiltinModels();
  if (text == "all") return registry.Names();
  std::vector<std::string> models;
  std::stringstream ss(text);
  std::string m;
  while (std::getline(ss, m, ',')) {
    RequireModel(registry, m.substr(0, m.find(':')), option, "or all");
    try {
      ParseModelSpec(m, registry, option);  // options, as in "qlk:lambda=0.5"
    } catch (const InputError& e) {
      throw UsageError(e.what());
    }
    models.push_back(m);
  }
  if (models.empty()) throw UsageError(option + ": expected at least one model");
  return models;
}

}  // namespace gdch::cli
