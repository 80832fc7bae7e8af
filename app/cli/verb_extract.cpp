// gdch extract: LT and RT games from recorded traffic, as scenario files plus an index.
#include <cstdio>
#include <filesystem>

#include "app/cli/data_arguments.h"
#include "app/cli/interrupt.h"
#include "app/cli/verbs.h"
#include "core/base/input_error.h"
#include "core/data/dataset_format.h"
#include "core/data/game_extraction.h"
#include "core/data/observed_play.h"
#include "core/data/text_table.h"
#include "core/base/atomic_file.h"
#include "core/io/scenario_json.h"

namespace gdch::cli {

VerbSpec ExtractSpec() {
  VerbSpec s;
  s.name = "extract";
  s.usage =
      "gdch extract DATA --format ind|interaction|ngsim --out DIR [--approach M] [--dt-p S] "
      "[--dt-h S]";
  s.summary =
      "find unprotected left-turn and right-turn games in recorded traffic; one scenario file per "
      "game";
  s.options = {{"format", true, "FORMAT", "ind (levelX: inD, rounD, exiD), interaction or ngsim"},
               {"out", true, "DIR", "folder for games/*.json and index.csv (created)"}};
  for (const OptionSpec& o : ExtractionOptionSpecs()) s.options.push_back(o);
  s.min_positional = 1;
  s.max_positional = 1;
  s.details =
      "DATA is a track file or a folder of them (XX_tracks.csv with its meta files for ind,\n"
      "vehicle_tracks_*.csv for interaction, *.csv or *.txt for ngsim). The rule that decides\n"
      "turning, oncoming and the start of a game is in docs/data.md. Ctrl-C stops after the\n"
      "recording in hand; the games written so far stay, with their index (exit 1).\n";
  return s;
}

int RunExtract(const Arguments& args) {
  InstallInterruptHandler();
  const DatasetFormat format = FormatFromArgs(args);
  if (!args.Has("out")) throw UsageError("--out DIR is required");
  const ExtractionOptions options = ExtractionFromArgs(args);
  const std::string out = args.Value("out");
  const std::vector<RecordingSource> sources = FindRecordings(args.positional[0], format);
  std::filesystem::create_directories(out + "/games");
  TextTable index({"game", "file", "dataset", "recording", "kind", "turner_track", "other_track",
                   "t0_s", "levels", "turner_maneuvers", "other_maneuvers"});
  size_t games = 0, skipped = 0;
  Progress progress("extract", static_cast<long>(sources.size()));
  bool interrupted = false;
  for (size_t r = 0; r < sources.size(); ++r) {
    if (Interrupted()) {
      interrupted = true;
      break;
    }
    const Recording rec = ReadRecording(sources[r]);
    const ExtractionReport report = ExtractGames(rec, options);
    skipped += report.skipped.size();
    for (const ExtractedGame& g : report.games) {
      const std::string stem = rec.id + "_" + GameKindName(g.kind) + "_T" +
                               std::to_string(g.turner_track) + "_O" +
                               std::to_string(g.other_track);
      const std::string file = "games/" + stem + ".json";
      SaveScenarioFile(g.scenario, out + "/" + file);
      const Observed& obs = *g.scenario.observed;
      char t0[32];
      std::snprintf(t0, sizeof t0, "%.3f", g.t0_s);
      index.Row(
          {stem, file, rec.dataset, rec.id, GameKindName(g.kind), std::to_string(g.turner_track),
           std::to_string(g.other_track), t0,
           std::to_string(std::min(obs.maneuvers[0].levels.size(), obs.maneuvers[1].levels.size())),
           ManeuverLetters(g.plays[0]), ManeuverLetters(g.plays[1])});
      ++games;
    }
    progress.Step(static_cast<long>(r + 1));
  }
  progress.Finish();
  WriteFileAtomic(out + "/index.csv", index.str());
  std::fprintf(
      stderr,
      "%s%zu games from %zu recording(s) written to %s (index.csv); %zu candidate pairs skipped\n",
      interrupted ? "interrupted: " : "", games, sources.size(), out.c_str(), skipped);
  return interrupted ? kExitRuntime : kExitOk;
}

}  // namespace gdch::cli
