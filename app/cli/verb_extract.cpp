// gdch extract: LT and RT games from recorded traffic, as scenario files plus an index and
// the candidate pairs that are not games, with their reasons.
#include <cstdio>
#include <sstream>

#include "app/cli/data_arguments.h"
#include "app/cli/interrupt.h"
#include "app/cli/output_folder.h"
#include "app/cli/verbs.h"
#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/data/dataset_format.h"
#include "core/data/game_extraction.h"
#include "core/io/extraction_files.h"
#include "core/io/scenario_json.h"

namespace gdch::cli {

VerbSpec ExtractSpec() {
  VerbSpec s;
  s.name = "extract";
  s.usage =
      "gdch extract DATA --format ind|interaction|ngsim|commonroad --out DIR [--locations LIST] "
      "[--threads N] [--approach M] [--dt-p S] [--dt-h S]";
  s.summary =
      "find unprotected left-turn and right-turn games in recorded traffic; one scenario file per "
      "game";
  s.options = {
      {"format", true, "FORMAT", "ind (levelX: inD, rounD, exiD), interaction, ngsim or commonroad (2020a, 2018b)"},
      {"out", true, "DIR", "folder for games/*.json, index.csv and skipped.csv (created)"},
      {"locations", true, "LIST",
       "only the recordings of these locations (comma-separated; the location column)"},
      {"threads", true, "N", "threads (default: one per core)"}};
  for (const OptionSpec& o : ExtractionOptionSpecs()) s.options.push_back(o);
  s.min_positional = 1;
  s.max_positional = 1;
  s.details =
      "DATA is a track file or a folder searched with its subfolders, laid out as the datasets\n"
      "publish them: XX_tracks.csv with its meta files (ind, the data/ folder),\n"
      "vehicle_tracks_*.csv (interaction, recorded_trackfiles/<location>/), *.csv or *.txt with a\n"
      "Vehicle_ID column (ngsim), *.xml CommonRoad scenarios (commonroad: each dynamic obstacle of a\n"
      "vehicle type with its trajectory is a track). Every recording is read and checked before anything is\n"
      "written: a bad file refuses the run (exit 2) and leaves no output folder. The rule that\n"
      "decides turning, oncoming and the start of a game, and the files written, are in\n"
      "docs/data.md. Ctrl-C stops after the recording in hand; the games written so far stay,\n"
      "with their index (exit 1).\n";
  return s;
}

namespace {

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  if (out.empty()) throw UsageError("--locations: expected a comma-separated list of locations");
  return out;
}

// the recordings to extract from, each read and checked once: a bad one refuses the run.
// False when Ctrl-C stopped the check (nothing is written then)
bool CheckSources(const Arguments& args, DatasetFormat format,
                  std::vector<RecordingSource>* sources, ReadingTally* tally) {
  *sources = FindRecordings(args.positional[0], format);
  if (args.Has("locations"))
    *sources = SelectLocations(*sources, SplitList(args.Value("locations")));
  Progress progress("check", static_cast<long>(sources->size()));
  for (size_t r = 0; r < sources->size(); ++r) {
    if (Interrupted()) return false;
    tally->Add(ReadRecording((*sources)[r]));
    progress.Step(static_cast<long>(r + 1));
  }
  progress.Finish();
  return true;
}

}  // namespace

int RunExtract(const Arguments& args) {
  InstallInterruptHandler();
  const DatasetFormat format = FormatFromArgs(args);
  if (!args.Has("out")) throw UsageError("--out DIR is required");
  const ExtractionOptions options = ExtractionFromArgs(args);
  const int threads = args.Threads();
  ReadingTally tally;
  std::vector<RecordingSource> sources;
  if (!CheckSources(args, format, &sources, &tally)) {
    std::fprintf(stderr, "interrupted while checking the recordings: nothing written\n");
    return kExitRuntime;
  }
  OutputFolder out(args.Value("out"));
  out.Create("games");
  AtomicFileWriter skipped(out.path() + "/skipped.csv");
  ExtractionTables tables(skipped.stream());
  Progress progress("extract", static_cast<long>(sources.size()));
  bool interrupted = false;
  try {
    for (size_t r = 0; r < sources.size(); ++r) {
      if (Interrupted()) {
        interrupted = true;
        break;
      }
      const Recording rec = ReadRecording(sources[r]);
      const ExtractionReport report = ExtractGames(
          rec, options, threads, [&](const ExtractionReport& part) { tables.AddSkipped(rec, part); });
      for (const ExtractedGame& g : report.games) {
        const std::string file = "games/" + GameId(rec, g) + ".json";
        SaveScenarioFile(g.scenario, out.path() + "/" + file);
        tables.AddGame(rec, g, file);
      }
      tables.AddCandidates(report);
      progress.Step(static_cast<long>(r + 1));
    }
  } catch (const InputError&) {
    out.RemoveCreated();  // (a file changed since it was checked: refused all the same)
    throw;
  }
  progress.Finish();
  WriteFileAtomic(out.path() + "/index.csv", tables.IndexCsv());
  skipped.Commit();
  tally.Print(format);
  std::fprintf(stderr,
               "%s%zu games from %zu recording(s) written to %s (index.csv); %lld of %lld "
               "candidate pairs skipped (skipped.csv): %s\n",
               interrupted ? "interrupted: " : "", tables.games(), sources.size(),
               out.path().c_str(),
               static_cast<long long>(tables.candidate_pairs()) -
                   static_cast<long long>(tables.games()),
               static_cast<long long>(tables.candidate_pairs()), tables.SkippedSummary().c_str());
  return interrupted ? kExitRuntime : kExitOk;
}

}  // namespace gdch::cli
