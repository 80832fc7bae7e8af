// Named scenario templates: a road template with vehicles, and the paper's critical
// scenarios (LT, RT, IC, MBI, PP) with their success predicates and sweep ranges.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/scenario/scenario.h"

namespace gdch {

/// One numeric template parameter with its default and valid range.
struct TemplateParam {
  std::string name;
  double default_value = 0.0;
  double lo = 0.0;
  double hi = 0.0;
  bool integer = false;
  std::string help;
};

/// A scenario template: name, one-line description and parameters.
struct ScenarioTemplate {
  std::string name;
  std::string description;
  std::vector<TemplateParam> params;
};

/// Every template, in the order `gdch new --list` shows them.
const std::vector<ScenarioTemplate>& ScenarioTemplates();

/// Builds a scenario from a template; `values` overrides parameters by name. Throws
/// InputError (location "--NAME") for an unknown template or parameter or a value out of range.
Scenario BuildScenarioFromTemplate(const std::string& name, const std::map<std::string, double>& values);

}  // namespace gdch
