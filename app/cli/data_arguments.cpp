#include "app/cli/data_arguments.h"

#include <cmath>
#include <cstdio>

#include "app/cli/scenario_loading.h"
#include "core/api/gdch.h"
#include "core/base/input_error.h"
#include "core/base/printable_text.h"
#include "core/data/match_rate.h"
#include "core/data/ind_format.h"
#include "core/data/interaction_format.h"
#include "core/data/row_checks.h"

namespace gdch::cli {

DatasetFormat FormatFromArgs(const Arguments& args) {
  if (!args.Has("format")) throw UsageError("--format ind|interaction|ngsim|commonroad is required");
  DatasetFormat f;
  if (!ParseDatasetFormat(args.Value("format"), &f))
    throw UsageError("--format: expected ind, interaction, ngsim or commonroad, got \"" + args.Value("format") +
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
  if (std::round(levels) > kMaxDecisionLevels)
    throw UsageError("--dt-p, --dt-h: the games would have " +
                     std::to_string(static_cast<int>(std::round(levels))) +
                     " decision levels; at most " + std::to_string(kMaxDecisionLevels) +
                     " are supported");
  if (wait < 1 || wait > 16 || wait != static_cast<int>(wait) || proceed < 1 || proceed > 16 ||
      proceed != static_cast<int>(proceed))
    throw UsageError("--wait, --proceed: expected whole numbers in [1, 16]");
  if (args.Has("nearest") && !ParseNearestRule(args.Value("nearest"), &o.nearest))
    throw UsageError("--nearest: expected rms or length, got \"" + args.Value("nearest") + "\"");
  o.wait_trajectories = static_cast<int>(wait);
  o.proceed_trajectories = static_cast<int>(proceed);
  return o;
}

void ReadingTally::Add(const Recording& rec) {
  for (const auto& [name, rows] : rec.skipped_rows_by_class) skipped_rows_by_class[name] += rows;
  for (const auto& [kind, count] : rec.warnings) warnings[kind] += count;
}

namespace {

std::string Thousands(int64_t n) {
  std::string digits = std::to_string(n), out;
  for (size_t k = 0; k < digits.size(); ++k) {
    if (k > 0 && (digits.size() - k) % 3 == 0) out += ',';
    out += digits[k];
  }
  return out;
}

const std::vector<std::string>& KnownClasses(DatasetFormat format) {
  static const std::vector<std::string> ngsim = {"motorcycle", "auto", "truck"};
  return format == DatasetFormat::kInd           ? IndVehicleClasses()
         : format == DatasetFormat::kInteraction ? InteractionVehicleTypes()
                                                 : ngsim;
}

}  // namespace

void ReadingTally::Print(DatasetFormat format) const {
  const char* column = format == DatasetFormat::kInteraction ? "agent_type" : "class";
  for (const auto& [name, rows] : skipped_rows_by_class)
    std::fprintf(stderr, "skipped %s rows of %s '%s' (known: %s)\n", Thousands(rows).c_str(),
                 column, PrintableText(name).c_str(), ClassList(KnownClasses(format)).c_str());
  for (const auto& [kind, count] : warnings)
    std::fprintf(stderr, "warning: %s rows with %s\n", Thousands(count).c_str(), kind.c_str());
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

std::vector<Scenario> GamesFromArgs(const Arguments& args, int threads) {
  // extracted now from a recording, or read from files
  std::vector<Scenario> games;
  if (args.Has("format")) {
    const DatasetFormat format = FormatFromArgs(args);
    const ExtractionOptions extraction = ExtractionFromArgs(args);
    ReadingTally tally;
    for (const RecordingSource& src : FindRecordings(args.positional[0], format)) {
      const Recording rec = ReadRecording(src);
      tally.Add(rec);
      for (ExtractedGame& g : ExtractGames(rec, extraction, threads).games)
        games.push_back(std::move(g.scenario));
    }
    tally.Print(format);
  } else {
    games = LoadGames(args.positional[0]);
  }
  if (games.empty()) throw InputError(args.positional[0], "no games found");
  if (args.Has("one-game-per-vehicle")) {
    std::vector<Scenario> kept;
    for (size_t k : OneGamePerTurner(games)) kept.push_back(std::move(games[k]));
    std::fprintf(stderr, "one game per turner: %zu of %zu games kept\n", kept.size(),
                 games.size());
    games = std::move(kept);
  }
  return games;
}

std::vector<OptionSpec> GameInputOptionSpecs() {
  std::vector<OptionSpec> specs = {
      {"format", true, "FORMAT",
       "read DATA as a recording (ind, interaction, ngsim) and extract its games first"},
      {"one-game-per-vehicle", false, "",
       "keep one game per turner, its first (a turner meets up to several vehicles)"}};
  for (const OptionSpec& o : ExtractionOptionSpecs()) specs.push_back(o);
  return specs;
}

}  // namespace gdch::cli
