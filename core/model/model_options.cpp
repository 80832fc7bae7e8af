#include "core/model/model_options.h"

#include <cmath>
#include <cstdio>

#include "core/base/input_error.h"

namespace gdch {
namespace {

std::string Choices(const std::vector<std::string>& c) {
  std::string s;
  for (size_t i = 0; i < c.size(); ++i) s += (i ? ", " : "") + c[i];
  return s;
}

}  // namespace

void RequireKnownOption(const std::string& model, const std::string& key,
                        const std::string& pointer, const std::vector<std::string>& names) {
  for (const std::string& n : names)
    if (n == key) return;
  throw InputError(
      pointer + "/" + key,
      "model " + model + " takes no option \"" + key + "\"" +
          (names.empty() ? " (it has no options)" : " (its options: " + Choices(names) + ")"));
}

int OptionChoice(const OptionValue& v, const std::vector<std::string>& choices,
                 const std::string& where) {
  if (std::holds_alternative<std::string>(v)) {
    for (size_t i = 0; i < choices.size(); ++i)
      if (std::get<std::string>(v) == choices[i]) return static_cast<int>(i);
  }
  std::string got = std::holds_alternative<std::string>(v) ? "\"" + std::get<std::string>(v) + "\""
                    : std::holds_alternative<bool>(v)      ? (std::get<bool>(v) ? "true" : "false")
                                                           : "a number";
  throw InputError(where, "expected one of " + Choices(choices) + ", got " + got);
}

double OptionNumber(const OptionValue& v, const std::string& where, double lo, double hi,
                    bool integer) {
  char expected[96];
  std::snprintf(expected, sizeof expected, "expected %s in [%g, %g]",
                integer ? "an integer" : "a number", lo, hi);
  if (!std::holds_alternative<double>(v))
    throw InputError(where, std::string(expected) + ", got a non-number");
  const double d = std::get<double>(v);
  if (d < lo || d > hi || (integer && d != std::floor(d))) {
    char got[48];
    std::snprintf(got, sizeof got, ", got %g", d);
    throw InputError(where, std::string(expected) + got);
  }
  return d;
}

StepSafetyReference ParseStepSafety(const OptionValue& value, const std::string& where) {
  return static_cast<StepSafetyReference>(
      OptionChoice(value, {"best", "worst", "constant_velocity"}, where));
}

BeliefRule ParseBeliefRule(const OptionValue& value, const std::string& where) {
  return static_cast<BeliefRule>(OptionChoice(value, {"trajectory", "maneuver"}, where));
}

}  // namespace gdch
