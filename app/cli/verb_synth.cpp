// gdch synth: synthetic intersection traffic with known drivers, in a dataset's format.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/cli/data_arguments.h"
#include "app/cli/interrupt.h"
#include "app/cli/scenario_loading.h"
#include "app/cli/verbs.h"
#include "core/base/input_error.h"
#include "core/data/dataset_format.h"
#include "core/data/synthetic_traffic.h"
#include "core/base/atomic_file.h"
#include "core/base/version.h"
#include "core/data/text_table.h"
#include "core/io/commonroad_export.h"
#include "core/io/scenario_json.h"

namespace gdch::cli {

VerbSpec SynthSpec() {
  VerbSpec s;
  s.name = "synth";
  s.usage =
      "gdch synth --format ind|interaction|ngsim|commonroad --games N --seed S --out DIR [--models LIST | --population FILE] "
      "[--kinds lt,rt]";
  s.summary =
      "write a recording of simulated intersection traffic whose drivers follow known models and "
      "types";
  s.options = {
      {"format", true, "FORMAT",
       "ind (25 Hz), interaction (10 Hz), ngsim (10 Hz, feet) or commonroad (10 Hz, 2020a, one file per game)"},
      {"games", true, "N", "number of games (default 100)"},
      {"seed", true, "S", "seed of the generator (default 1)"},
      {"out", true, "DIR", "folder for the recording and ground_truth.csv (created)"},
      {"models", true, "LIST", "drivers' models, each drawn uniformly per vehicle (default ac)"},
      {"population", true, "FILE",
       "instead of --models: a CSV of drivers (model, gamma, weight), each vehicle drawing one "
       "with probability weight / sum"},
      {"kinds", true, "LIST", "lt, rt or lt,rt (default)"}};
  s.details =
      "Every game is instantiated by gdch extract's rule, so extracting the recording finds the\n"
      "same games; ground_truth.csv names each game's tracks, models, types and maneuvers.\n"
      "The scenario each game was played on is in truth/game_NNNN.json.\n"
      "Ctrl-C stops after the game in hand and writes the games done (exit 1).\n";
  return s;
}

namespace {

// one CommonRoad 2020a file per game (the format starts every obstacle at step 0): the game's
// two tracks from the later of their first samples to the earlier of their last, on the game's
// road; games.csv gives each file's game and the recording time of its step 0
std::vector<std::string> WriteCommonRoadGames(const SynthResult& result, const std::string& out) {
  std::filesystem::create_directories(out);
  std::vector<std::string> files;
  TextTable index({"game", "file", "from_s", "to_s"});
  for (size_t g = 0; g < result.truth.size(); ++g) {
    const SynthTruth& t = result.truth[g];
    double from = -INFINITY, to = INFINITY;
    for (const RecordedTrack& track : result.recording.tracks)
      if (track.id == t.turner_track || track.id == t.other_track) {
        from = std::max(from, track.samples.front().t_s);
        to = std::min(to, track.samples.back().t_s);
      }
    CommonRoadHeader header;
    char id[64];
    std::snprintf(id, sizeof id, "ZAM_Synth-1_%zu_T-1", g + 1);
    header.benchmark_id = id;
    header.author = header.affiliation = "gdch " GDCH_VERSION_STRING;
    header.source = "gdch synth, game " + std::to_string(t.game);
    header.time_step_s = 1.0 / result.recording.frame_rate_hz;
    const std::string file = out + "/" + id + ".xml";
    WriteFileAtomic(file, CommonRoadXml(result.road,
                                        RecordedObstacles(result.recording, {t.turner_track, t.other_track}, from, to),
                                        header));
    index.Row({std::to_string(t.game), std::string(id) + ".xml", TextTable::Num(from), TextTable::Num(to)});
    files.push_back(file);
  }
  WriteFileAtomic(out + "/games.csv", index.str());
  files.push_back(out + "/games.csv");
  return files;
}

}  // namespace

int RunSynth(const Arguments& args) {
  InstallInterruptHandler();
  const DatasetFormat format = FormatFromArgs(args);
  if (!args.Has("out")) throw UsageError("--out DIR is required");
  SynthOptions o;
  const double games = args.Number("games", o.games), seed = args.Number("seed", 1);
  if (games < 0 || games > 100000 || games != static_cast<int>(games))
    throw UsageError("--games: expected a whole number in [0, 100000]");
  if (seed < 0 || seed != static_cast<double>(static_cast<uint64_t>(seed)))
    throw UsageError("--seed: expected a whole number >= 0");
  o.games = static_cast<int>(games);
  o.seed = static_cast<uint64_t>(seed);
  if (args.Has("models")) o.models = ParseModelList(args.Value("models"), "--models");
  if (args.Has("population")) {
    if (args.Has("models")) throw UsageError("--population and --models exclude each other");
    const std::string file = args.Value("population");
    std::ifstream in(file);
    if (!in) throw InputError(file, "cannot be opened");
    o.population = ReadSynthPopulation(in, file);
  }
  if (args.Has("kinds")) {
    o.kinds.clear();
    std::stringstream ss(args.Value("kinds"));
    std::string k;
    while (std::getline(ss, k, ',')) {
      if (k == "lt")
        o.kinds.push_back(GameKind::kLeftTurn);
      else if (k == "rt")
        o.kinds.push_back(GameKind::kRightTurn);
      else
        throw UsageError("--kinds: expected lt, rt or lt,rt, got \"" + args.Value("kinds") + "\"");
    }
    if (o.kinds.empty()) throw UsageError("--kinds: expected lt, rt or lt,rt");
  }
  const double rate = format == DatasetFormat::kInd ? 25.0 : 10.0;
  std::atomic<bool> cancel{false};
  SynthResult result;
  {
    CancelOnInterrupt watcher(&cancel);
    Progress progress("synth", o.games);
    result = SynthesizeTraffic(
        o, rate, [&](int done) { progress.Step(done); }, &cancel);
    progress.Finish();
  }
  result.recording.dataset = DatasetFormatName(format);
  result.recording.id = format == DatasetFormat::kInd           ? "01"
                        : format == DatasetFormat::kInteraction ? "vehicle_tracks_000"
                                                                : "trajectories-synthetic";
  const std::string out = args.Value("out");
  const std::vector<std::string> files = format == DatasetFormat::kCommonRoad ? WriteCommonRoadGames(result, out)
                                                                             : WriteRecording(result.recording, format, out);
  WriteFileAtomic(out + "/ground_truth.csv", SynthTruthCsv(result.truth));
  std::filesystem::create_directories(out + "/truth");
  for (size_t g = 0; g < result.scenarios.size(); ++g) {
    char name[48];
    std::snprintf(name, sizeof name, "/truth/game_%04zu.json", g);
    SaveScenarioFile(result.scenarios[g], out + name);
  }
  const bool interrupted = cancel.load();
  std::fprintf(stderr, "%s%zu games, %zu tracks written to %s (%s, ground_truth.csv)\n",
               interrupted ? "interrupted: " : "", result.truth.size(),
               result.recording.tracks.size(), out.c_str(), files.back().c_str());
  return interrupted ? kExitRuntime : kExitOk;
}

}  // namespace gdch::cli
