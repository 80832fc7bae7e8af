#include "app/cli/scenario_loading.h"

#include "core/base/input_error.h"
#include "core/io/scenario_json.h"

namespace gdch::cli {

Scenario LoadScenarioForCli(const std::string& path) {
  try {
    return LoadScenarioFile(path);
  } catch (const InputError& e) {
    // prefix the file so the message reads "FILE: /pointer: message"
    throw InputError(path + (e.location().empty() ? "" : ": " + e.location()), e.message());
  }
}

}  // namespace gdch::cli
