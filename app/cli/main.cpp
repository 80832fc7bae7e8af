// gdch: the command-line tool. `gdch VERB [ARGS]`; `gdch --help` lists the verbs.
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli/verbs.h"
#include "core/base/input_error.h"
#include "core/base/printable_text.h"
#include "core/base/version.h"
#include "render/assets.h"

namespace gdch::cli {

const std::vector<Verb>& Verbs() {
  static const std::vector<Verb> verbs = {
      {NewSpec, RunNew},     {ValidateSpec, RunValidate}, {TreeSpec, RunTree},
      {SolveSpec, RunSolve}, {SimulateSpec, RunSimulate}, {SweepSpec, RunSweep},
      {MergeSpec, RunMerge}, {ExtractSpec, RunExtract},   {MatchSpec, RunMatch},
      {EstimateSpec, RunEstimate},
      {SynthSpec, RunSynth}, {RenderSpec, RunRender},   {ExportSpec, RunExport}, {ImportSpec, RunImport},
  };
  return verbs;
}

int ReportError(const std::string& prefix, const std::exception& e) {
  // (a message may quote bytes of a file that is not text: never raw to the terminal)
  std::fprintf(stderr, "%s: %s\n", prefix.c_str(), PrintableText(e.what()).c_str());
  if (dynamic_cast<const InputError*>(&e) || dynamic_cast<const UsageError*>(&e))
    return kExitBadInput;
  return kExitRuntime;
}

namespace {

void PrintOverview(FILE* out) {
  std::fprintf(out,
               "usage: gdch VERB [ARGS]   (gdch VERB --help for each verb)\n\n"
               "Generalized dynamic cognitive hierarchy models of driving: scenarios, game trees, "
               "models.\n\nverbs:\n");
  for (const Verb& v : Verbs()) {
    const VerbSpec s = v.spec();
    std::fprintf(out, "  %-10s %s\n", s.name.c_str(), s.summary.c_str());
  }
  std::fprintf(out, "\nexit codes: 0 success, 1 runtime failure, 2 bad input or usage\n");
}

}  // namespace
}  // namespace gdch::cli

int main(int argc, char** argv) {
  using namespace gdch::cli;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    PrintOverview(stderr);
    return kExitBadInput;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    if (args.size() > 1)
      args = {args[1], "--help"};
    else {
      PrintOverview(stdout);
      return kExitOk;
    }
  }
  if (args[0] == "--version") {
    std::printf("gdch %s\nassets: %s\n", GDCH_VERSION_STRING, gdch::render::AssetsDir().c_str());
    return kExitOk;
  }
  for (const Verb& v : Verbs()) {
    const VerbSpec spec = v.spec();
    if (spec.name != args[0]) continue;
    try {
      const Arguments parsed = Parse(spec, std::vector<std::string>(args.begin() + 1, args.end()));
      if (parsed.help) {
        std::fputs(HelpText(spec).c_str(), stdout);
        return kExitOk;
      }
      return v.run(parsed);
    } catch (const std::exception& e) {
      return ReportError("gdch " + spec.name, e);
    }
  }
  std::fprintf(stderr, "gdch: unknown verb \"%s\" (gdch --help lists the verbs)\n",
               args[0].c_str());
  return kExitBadInput;
}
