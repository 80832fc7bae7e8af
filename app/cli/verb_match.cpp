// gdch match: match rate of behaviour models on naturalistic games (paper Table 1).
#include <cstdio>

#include "app/cli/data_arguments.h"
#include "app/cli/interrupt.h"
#include "app/cli/scenario_loading.h"
#include "app/cli/verbs.h"
#include "core/api/gdch.h"
#include "core/base/input_error.h"
#include "core/data/match_rate.h"
#include "core/io/match_files.h"

namespace gdch::cli {

VerbSpec MatchSpec() {
  VerbSpec s;
  s.name = "match";
  s.usage =
      "gdch match GAMES-DIR|DATA [--format FORMAT] [--models LIST] "
      "[--counting game|vehicle|decision] [--ambiguous lenient|strict|drop] [--out DIR]";
  s.summary = "how often observed maneuvers lie in each model's solution (per model, LT and RT)";
  s.options = {
      {"models", true, "LIST",
       "models to evaluate (default ac,nac,maxmax,l1,sspe,mspe,qlk,robust)"},
      {"counting", true, "HOW",
       "game (default: one type combination must fit both vehicles), vehicle (the authors': each "
       "vehicle half a game) or decision (each level of each vehicle an observation)"},
      {"ambiguous", true, "RULE",
       "a level whose nearest trajectories hold both maneuvers: lenient (default: either "
       "matches), strict (only the one taken as observed) or drop (no observation)"},
      {"threads", true, "N", "worker threads (default: all cores)"},
      {"out", true, "DIR", "write match.csv, match.json, match.md and games.csv here (created)"}};
  for (const OptionSpec& o : GameInputOptionSpecs()) s.options.push_back(o);
  s.min_positional = 1;
  s.max_positional = 1;
  s.details =
      "GAMES-DIR is what gdch extract wrote (its index.csv lists the games), a folder of game\n"
      "scenario files or one such file. The table is printed on stdout (Markdown). Ctrl-C stops\n"
      "after the games under way; the table then covers the finished games (exit 1).\n";
  return s;
}

int RunMatch(const Arguments& args) {
  InstallInterruptHandler();
  MatchOptions o;
  if (args.Has("models")) o.models = ParseModelList(args.Value("models"), "--models");
  if (args.Has("counting") && !ParseMatchCounting(args.Value("counting"), &o.counting))
    throw UsageError("--counting: expected game, vehicle or decision, got \"" +
                     args.Value("counting") + "\"");
  if (args.Has("ambiguous") && !ParseAmbiguityRule(args.Value("ambiguous"), &o.ambiguity))
    throw UsageError("--ambiguous: expected lenient, strict or drop, got \"" +
                     args.Value("ambiguous") + "\"");
  if (args.Has("nearest") && !ParseNearestRule(args.Value("nearest"), &o.nearest))
    throw UsageError("--nearest: expected rms or length, got \"" + args.Value("nearest") + "\"");
  const int threads = args.Threads();
  const std::vector<Scenario> games = GamesFromArgs(args, threads);
  std::atomic<bool> cancel{false};
  MatchRun run;
  {
    CancelOnInterrupt watcher(&cancel);
    Progress progress("match", static_cast<long>(games.size()));
    run = MatchGames(
        games, o, threads,
        [&](size_t done) { progress.Step(static_cast<long>(done)); }, &cancel);
    progress.Finish();
  }
  for (const std::string& e : run.errors)
    std::fprintf(stderr, "gdch match: skipped %s\n", e.c_str());
  const std::vector<MatchTableRow> rows = SummarizeMatches(run.results, o.models);
  std::fputs(MatchMarkdown(rows).c_str(), stdout);
  if (args.Has("out")) WriteMatchFiles(args.Value("out"), run.results, o);
  const AmbiguityShares shares = AmbiguityOf(run.results);
  std::fprintf(stderr, "ambiguous: %.1f %% of games, %.1f %% of levels (%s rule)%s\n",
               100.0 * shares.games, 100.0 * shares.levels, AmbiguityRuleName(o.ambiguity),
               shares.dropped ? (", " + std::to_string(shares.dropped) +
                                 " games dropped: a vehicle with no unambiguous level")
                                    .c_str()
                              : "");
  // (processed: every model solved on the game and compared with the observed play)
  std::fprintf(stderr, "%sprocessed %zu of %zu games, %zu failed (%s counting)%s\n",
               run.cancelled ? "interrupted: " : "", run.results.size(), games.size(),
               run.errors.size(), MatchCountingName(o.counting),
               args.Has("out") ? (", files in " + args.Value("out")).c_str() : "");
  if (run.cancelled) return kExitRuntime;
  return run.errors.empty() ? kExitOk : kExitRuntime;
}

}  // namespace gdch::cli
