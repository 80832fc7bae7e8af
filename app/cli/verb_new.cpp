// gdch new: write a scenario from a template.
#include <sys/stat.h>

#include <cstdio>
#include <map>

#include "app/cli/output_folder.h"
#include "app/cli/verbs.h"
#include "core/base/input_error.h"
#include "core/base/atomic_file.h"
#include "core/io/scenario_json.h"
#include "core/check/scenario_check.h"
#include "core/scenario/scenario_templates.h"

namespace gdch::cli {

VerbSpec NewSpec() {
  VerbSpec s;
  s.name = "new";
  s.usage = "gdch new --template NAME [--PARAM VALUE ...] --out FILE | gdch new --list";
  s.summary = "write a scenario from a road template (gdch new --list shows templates and their parameters)";
  s.options = {{"template", true, "NAME", "template name (four_way, t_junction, merge_turn_lane, parking_strip, lt, rt, ic, mbi, pp)"},
               {"out", true, "FILE", "scenario file to write (- for standard output)"},
               {"force", false, "", "overwrite FILE if it exists"},
               {"list", false, "", "list the templates and their parameters"}};
  s.allow_extra_options = true;
  s.details = "Any other --NAME VALUE sets the template parameter NAME, for example --left_turn_radius_m 18.\n";
  return s;
}

int RunNew(const Arguments& args) {
  if (args.Has("list")) {
    for (const ScenarioTemplate& t : ScenarioTemplates()) {
      std::printf("%s\n  %s\n", t.name.c_str(), t.description.c_str());
      for (const TemplateParam& p : t.params)
        std::printf("    --%-24s %-8g [%g, %g]  %s\n", p.name.c_str(), p.default_value, p.lo, p.hi, p.help.c_str());
    }
    return kExitOk;
  }
  if (!args.Has("template")) throw UsageError("--template NAME is required (gdch new --list shows the templates)");
  if (!args.Has("out")) throw UsageError("--out FILE is required");
  std::map<std::string, double> values;
  for (const auto& [name, text] : args.extra) {
    double v = 0.0;
    if (!ParseNumber(text, &v)) throw UsageError("--" + name + ": expected a number, got \"" + text + "\"");
    values[name] = v;
  }
  const Scenario scenario = BuildScenarioFromTemplate(args.Value("template"), values);
  CheckScenario(scenario);
  const std::string out = args.Value("out");
  if (out == "-") {
    std::fputs(ScenarioToJson(scenario).c_str(), stdout);
    return kExitOk;
  }
  struct stat st;
  if (!args.Has("force") && ::stat(out.c_str(), &st) == 0)
    throw UsageError(out + " exists; pass --force to overwrite it");
  CreateParentFolder(out);
  SaveScenarioFile(scenario, out);
  std::fprintf(stderr, "wrote %s (template %s, %zu vehicles)\n", out.c_str(), args.Value("template").c_str(),
               scenario.vehicles.size());
  return kExitOk;
}

}  // namespace gdch::cli
