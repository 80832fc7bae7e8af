#include "app/cli/data_arguments.h"

#include <cmath>

namespace gdch::cli {

DatasetFormat FormatFromArgs(const Arguments& args) {
  if (!args.Has("format")) throw UsageError("--format ind|interaction|ngsim is required");
  DatasetFormat f;
  if (!ParseDatasetFormat(args.Value("format"), &f))
    throw UsageError("--format: expected ind, interaction or ngsim, got \"" + args.Value("format") +
                     "\"");
  return f;
}

ExtractionOptions ExtractionFromArgs(const Arguments& args) {
  ExtractionOptions o;
  o.approach_m = args.Number("approach", o.approach_m);
  o.dt_p_s = args.Number("dt-p", o.dt_p_s);
  o.dt_h_s = args.Number("dt-h", o.dt_h_s);
  const double wait = args.Number("wait", o.wait_trajectories),
               proceed = args.Number("proceed", o.proceed_trajectories);
  if (!(o.approach_m > 0.0 && o.approach_m <= 500.0))
    throw UsageError("--approach: expected metres in (0, 500]");
  if (!(o.dt_p_s > 0.0) || !(o.dt_h_s >= o.dt_p_s) || o.dt_h_s > 60.0)
    throw UsageError("--dt-p, --dt-h: expected 0 < dt-p <= dt-h <= 60 s");
  const double levels = o.dt_h_s / o.dt_p_s;
  if (std::fabs(levels - std::round(levels)) > 1e-9)
    throw UsageError("--dt-p, --dt-h: the decision period must divide the horizon, got " +
                     args.Value("dt-p", "2") + " and " + args.Value("dt-h", "6"));
  if (wait < 1 || wait > 16 || wait != static_cast<int>(wait) || proceed < 1 || proceed > 16 ||
      proceed != static_cast<int>(proceed))
    throw UsageError("--wait, --proceed: expected whole numbers in [1, 16]");
  if (args.Has("nearest") && !ParseNearestRule(args.Value("nearest"), &o.nearest))
    throw UsageError("--nearest: expected rms or length, got \"" + args.Value("nearest") + "\"");
  o.wait_trajectories = static_cast<int>(wait);
  o.proceed_trajectories = static_cast<int>(proceed);
  return o;
}

std::vector<OptionSpec> ExtractionOptionSpecs() {
  return {
      {"approach", true, "M",
       "a game starts when both vehicles are within M metres of the conflict point (default 40)"},
      {"dt-p", true, "S", "decision period of the games [s] (default 2)"},
      {"dt-h", true, "S", "horizon of the games [s] (default 6)"},
      {"wait", true, "N", "wait trajectories per node (default 4)"},
      {"proceed", true, "N", "proceed trajectories per node (default 4)"},
      {"nearest", true, "RULE",
       "observed step to trajectory: rms (default: position over the step) or length (the "
       "authors')"}};
}

}  // namespace gdch::cli
