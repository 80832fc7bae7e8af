// Helpers shared by the core tests.
#pragma once

#include <random>
#include <string>

#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/io/scenario_json.h"

namespace gdch::test {

/// Absolute path of a file in the source tree.
inline std::string SourcePath(const std::string& relative) { return std::string(GDCH_SOURCE_DIR) + "/" + relative; }

/// A shipped scenario, loaded and checked.
inline Scenario Shipped(const std::string& name) { return LoadScenarioFile(SourcePath("scenarios/" + name + ".json")); }

/// The deterministic generator every randomised test uses.
inline std::mt19937_64 Rng(uint64_t seed = 20221) { return std::mt19937_64(seed); }

inline double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// The message of the InputError `f` throws ("" when it throws none).
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace gdch::test
