#include "core/model/model_options.h"

#include <cmath>
#include <cstdio>

#include "core/base/input_error.h"

namespace gdch {
namespace {

const std::map<std::string, std::vector<std::string>>& OptionTable() {
  static const std::map<std::string, std::vector<std::string>> table = {
      {"maxmax", {}},
      {"maxmin", {}},
      {"ac", {"step_safety"}},
      {"nac", {"step_safety"}},
      {"l1", {"level", "response", "belief_rule", "step_safety"}},
      {"qlk", {"lambda"}},
      {"spne", {"spne_set"}},
      {"sspe", {}},
      {"mspe", {}},
      {"robust", {"robust_inner", "belief_rule", "step_safety"}},
  };
  return table;
}

std::string Choices(const std::vector<std::string>& c) {
  std::string s;
  for (size_t i = 0; i < c.size(); ++i) s += (i ? ", " : "") + c[i];
  return s;
}

// a named choice; throws listing the choices
int Pick(const OptionValue& v, const std::vector<std::string>& choices, const std::string& where) {
  if (std::holds_alternative<std::string>(v)) {
    for (size_t i = 0; i < choices.size(); ++i)
      if (std::get<std::string>(v) == choices[i]) return static_cast<int>(i);
  }
  std::string got = std::holds_alternative<std::string>(v) ? "\"" + std::get<std::string>(v) + "\""
                    : std::holds_alternative<bool>(v)      ? (std::get<bool>(v) ? "true" : "false")
                                                           : "a number";
  throw InputError(where, "expected one of " + Choices(choices) + ", got " + got);
}

double Number(const OptionValue& v, const std::string& where, double lo, double hi, bool integer) {
  char expected[96];
  std::snprintf(expected, sizeof expected, "expected %s in [%g, %g]", integer ? "an integer" : "a number", lo, hi);
  if (!std::holds_alternative<double>(v)) throw InputError(where, std::string(expected) + ", got a non-number");
  const double d = std::get<double>(v);
  if (d < lo || d > hi || (integer && d != std::floor(d))) {
    char got[48];
    std::snprintf(got, sizeof got, ", got %g", d);
    throw InputError(where, std::string(expected) + got);
  }
  return d;
}

}  // namespace

std::string ModelOptions::Key() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "ss=%d,br=%d,resp=%d,level=%d,lambda=%.17g,spne=%d,inner=%d", static_cast<int>(step_safety),
                static_cast<int>(belief_rule), static_cast<int>(response), level, lambda, static_cast<int>(spne_set),
                static_cast<int>(robust_inner));
  return buf;
}

const std::vector<std::string>& ModelOptionNames(const std::string& model) {
  static const std::vector<std::string> none;
  auto it = OptionTable().find(model);
  return it == OptionTable().end() ? none : it->second;
}

ModelOptions ParseModelOptions(const std::string& model, const std::map<std::string, OptionValue>& options,
                               const std::string& pointer) {
  ModelOptions o;
  const std::vector<std::string>& allowed = ModelOptionNames(model);
  for (const auto& [key, value] : options) {
    const std::string where = pointer + "/" + key;
    bool known = false;
    for (const std::string& a : allowed) known |= a == key;
    if (!known)
      throw InputError(where, "model " + model + " takes no option \"" + key + "\"" +
                                  (allowed.empty() ? " (it has no options)" : " (its options: " + Choices(allowed) + ")"));
    if (key == "step_safety")
      o.step_safety = static_cast<StepSafetyReference>(Pick(value, {"best", "worst", "constant_velocity"}, where));
    else if (key == "belief_rule")
      o.belief_rule = static_cast<BeliefRule>(Pick(value, {"trajectory", "maneuver"}, where));
    else if (key == "response")
      o.response = static_cast<LevelKResponse>(Pick(value, {"pairs", "expected", "union"}, where));
    else if (key == "level")
      o.level = static_cast<int>(Number(value, where, 1, 3, true));
    else if (key == "lambda")
      o.lambda = Number(value, where, 0.0, 1000.0, false);
    else if (key == "spne_set")
      o.spne_set = static_cast<SpneSet>(Pick(value, {"selected", "all"}, where));
    else if (key == "robust_inner")
      o.robust_inner = static_cast<RobustInner>(Pick(value, {"max", "min", "mean"}, where));
  }
  return o;
}

}  // namespace gdch
