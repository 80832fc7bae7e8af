// libFuzzer target: the scenario loader must accept a file or reject it with InputError;
// anything else (another exception, a crash, a sanitizer report, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/base/input_error.h"
#include "core/io/scenario_json.h"
#include "core/check/scenario_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    gdch::Scenario s = gdch::ParseScenarioJson(text);
    gdch::CheckScenario(s);
    // what was accepted must save and load back to the same file
    const std::string saved = gdch::ScenarioToJson(s);
    if (gdch::ScenarioToJson(gdch::ParseScenarioJson(saved)) != saved) __builtin_trap();
  } catch (const gdch::InputError&) {
  }
  return 0;
}
