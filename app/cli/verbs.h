// The gdch verbs: each has a spec (for parsing and --help) and a run function.
#pragma once

#include <string>
#include <vector>

#include "app/cli/arguments.h"

namespace gdch::cli {

/// A verb of the gdch command line.
struct Verb {
  VerbSpec (*spec)();
  int (*run)(const Arguments& args);
};

VerbSpec NewSpec();
int RunNew(const Arguments& args);
VerbSpec ValidateSpec();
int RunValidate(const Arguments& args);
VerbSpec TreeSpec();
int RunTree(const Arguments& args);
VerbSpec SolveSpec();
int RunSolve(const Arguments& args);
VerbSpec SimulateSpec();
int RunSimulate(const Arguments& args);
VerbSpec SweepSpec();
int RunSweep(const Arguments& args);
VerbSpec MergeSpec();
int RunMerge(const Arguments& args);
VerbSpec ExtractSpec();
int RunExtract(const Arguments& args);
VerbSpec MatchSpec();
int RunMatch(const Arguments& args);
VerbSpec EstimateSpec();
int RunEstimate(const Arguments& args);
VerbSpec SynthSpec();
int RunSynth(const Arguments& args);
VerbSpec RenderSpec();
int RunRender(const Arguments& args);
VerbSpec ExportSpec();
int RunExport(const Arguments& args);
VerbSpec ImportSpec();
int RunImport(const Arguments& args);

/// Every verb, in the order `gdch --help` lists them (registered explicitly here).
const std::vector<Verb>& Verbs();

/// Prints "PREFIX: message" to stderr and returns the exit code for an exception thrown
/// while running a verb: 2 for input and usage errors, 1 otherwise.
int ReportError(const std::string& prefix, const std::exception& e);

}  // namespace gdch::cli
