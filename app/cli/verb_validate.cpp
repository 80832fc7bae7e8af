// gdch validate: check scenario files.
#include <cmath>
#include <cstdio>

#include "app/cli/scenario_loading.h"
#include "app/cli/verbs.h"
#include "core/base/input_error.h"
#include "core/base/printable_text.h"

namespace gdch::cli {

VerbSpec ValidateSpec() {
  VerbSpec s;
  s.name = "validate";
  s.usage = "gdch validate FILE... [--quiet]";
  s.summary = "check scenario files: structure, types, ranges, references, geometry, feasibility at the start";
  s.options = {{"quiet", false, "", "print nothing for valid files"}};
  s.min_positional = 1;
  s.max_positional = -1;
  s.details = "Each problem is printed as FILE: LOCATION: MESSAGE, LOCATION being the JSON pointer of the\n"
              "offending value (or line and column for malformed JSON). Exit 2 when any file is invalid.\n";
  return s;
}

int RunValidate(const Arguments& args) {
  int status = kExitOk;
  for (const std::string& file : args.positional) {
    try {
      const Scenario s = LoadScenarioForCli(file);
      if (!args.Has("quiet"))
        std::printf("%s: ok (%zu vehicles, %zu paths, %ld decision levels)\n", file.c_str(), s.vehicles.size(),
                    s.road.paths.size(), std::lround(s.game.dt_h_s / s.game.dt_p_s));
    } catch (const InputError& e) {
      std::fprintf(stderr, "%s\n", PrintableText(e.what()).c_str());
      status = kExitBadInput;
    }
  }
  return status;
}

}  // namespace gdch::cli
