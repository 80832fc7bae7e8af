#include "core/api/gdch.h"

#include <algorithm>
#include <filesystem>

#include "core/base/atomic_file.h"
#include "core/check/scenario_check.h"
#include "core/data/csv_stream.h"
#include "core/data/recording.h"
#include "core/io/scenario_json.h"
#include "core/io/sweep_files.h"
#include "core/model/model_spec.h"

namespace gdch {

namespace fs = std::filesystem;

namespace {

// an error of `source`'s content, located in it: "SOURCE: /pointer: message"
InputError Located(const std::string& source, const InputError& e) {
  return InputError(source + (e.location().empty() ? "" : ": " + e.location()), e.message());
}

}  // namespace

// [SECTION] scenarios

Scenario LoadScenario(const std::string& path) {
  try {
    return LoadScenarioFile(path);
  } catch (const InputError& e) {
    throw Located(path, e);
  }
}

Scenario ParseScenario(const std::string& json_text, const std::string& source) {
  try {
    return ParseScenarioJson(json_text);
  } catch (const InputError& e) {
    throw Located(source, e);
  }
}

void ValidateScenario(const Scenario& scenario, const std::string& source) {
  try {
    CheckScenario(scenario);
  } catch (const InputError& e) {
    throw Located(source, e);
  }
}

std::string ScenarioJson(const Scenario& scenario) { return ScenarioToJson(scenario); }

void SaveScenario(const Scenario& scenario, const std::string& path) { SaveScenarioFile(scenario, path); }

// [SECTION] models and types

std::vector<std::string> ModelNames() { return BuiltinModels().Names(); }

std::vector<VehicleModel> AssignModels(const Scenario& scenario, const std::string& model) {
  if (model.empty()) return ScenarioAssignment(scenario);
  const ModelRegistry registry = BuiltinModels();
  const ModelSpec spec = ParseModelSpec(model, registry, "model");
  std::vector<VehicleModel> out = HomogeneousAssignment(scenario, spec.model, registry);
  if (!spec.options.empty())
    for (VehicleModel& v : out) v.options = spec.options;
  return out;
}

std::vector<double> TypesFor(const Scenario& scenario, const std::vector<double>& types) {
  if (types.empty()) {
    std::vector<double> own;
    for (const VehicleDef& v : scenario.vehicles) own.push_back(v.gamma);
    return own;
  }
  if (types.size() != scenario.vehicles.size())
    throw InputError("types", "expected " + std::to_string(scenario.vehicles.size()) +
                                  " types (one per vehicle), got " + std::to_string(types.size()));
  for (double t : types)
    if (!(t >= -1.0 && t <= 1.0))
      throw InputError("types", "expected types in [-1, 1], got " + std::to_string(t));
  return types;
}

// [SECTION] one scenario's game

Game::Game(const Scenario& scenario, const std::string& source, int threads,
           const std::function<void(double)>& progress) {
  ValidateScenario(scenario, source);
  try {
    tree_ = std::make_unique<GameTree>(scenario, threads, GameTree::LikeNodes::kFind, progress);
  } catch (const InputError& e) {
    throw Located(source, e);
  } catch (const ResourceError& e) {
    throw ResourceError(source + ": " + e.what());
  }
  session_ = std::make_unique<SolveSession>(*tree_);
}

Game::~Game() = default;

PlayResult Game::Solve(const std::string& model, const std::vector<double>& types, size_t max_nodes) {
  return SolvePlay(*session_, AssignModels(scenario(), model), TypesFor(scenario(), types), max_nodes);
}

SimulationResult Game::Simulate(const std::string& model, const std::vector<double>& types,
                                const RolloutOptions& options) {
  return gdch::Simulate(*session_, AssignModels(scenario(), model), TypesFor(scenario(), types), options);
}

// [SECTION] sweeps

std::vector<SweepRow> Sweep(const std::vector<std::pair<std::string, Scenario>>& named_scenarios,
                            const SweepOptions& options, const std::function<void(int64_t, int64_t)>& progress,
                            const std::atomic<bool>* cancel) {
  const std::vector<SweepUnit> units = PlanSweep(named_scenarios, options);
  return RunSweep(units, options, progress ? progress : [](int64_t, int64_t) {}, cancel);
}

std::vector<SweepRow> MergeSweeps(const std::vector<std::string>& folders) {
  std::vector<SweepRow> rows;
  bool with_motion = false;
  for (const std::string& dir : folders) {
    const auto read = [&](const std::string& name) {
      const std::string file = dir + "/" + name;
      try {
        return ReadFile(file);
      } catch (const std::exception& e) {
        throw InputError(file, e.what());
      }
    };
    const std::string runs = read("runs.csv"), vehicles = read("runs_vehicles.csv"), values = read("state_values.csv");
    std::vector<SweepRow> shard = ParseRunTables(runs, vehicles, values, dir);
    // the motion too, when the shards kept it (all of them, or none)
    std::error_code ec;
    const bool motion = std::filesystem::exists(dir + "/trajectories.csv", ec);
    if (dir != folders.front() && motion != with_motion)
      throw InputError(dir, std::string(motion ? "has" : "has no") + " trajectories.csv, unlike " + folders.front() +
                                "; run every shard with or without --trajectories");
    with_motion = motion;
    if (motion) ParseSweepTrajectories(read("trajectories.csv"), dir, &shard);
    for (SweepRow& r : shard) rows.push_back(std::move(r));
  }
  SortRows(rows);
  for (size_t k = 1; k < rows.size(); ++k) {
    const SweepRow& a = rows[k - 1];
    const SweepRow& b = rows[k];
    if (a.scenario == b.scenario && a.state == b.state && a.population == b.population && a.types == b.types)
      throw InputError("", "the same rollout (" + a.scenario + " state " + std::to_string(a.state) + ", " +
                               a.population + ") appears twice; were the shards run twice?");
  }
  return rows;
}

void WriteSweep(const std::string& folder, const std::vector<SweepRow>& rows) { WriteSweepFiles(folder, rows); }

// [SECTION] recorded traffic

std::vector<ExtractedGame> ExtractGamesFrom(const std::string& path, DatasetFormat format,
                                           const ExtractionOptions& options, int threads) {
  // every recording read and checked before any is extracted (a bad one refuses the whole
  // input), one at a time, so that only one is held in memory
  const std::vector<RecordingSource> sources = FindRecordings(path, format);
  for (const RecordingSource& source : sources) ReadRecording(source);
  std::vector<ExtractedGame> games;
  for (const RecordingSource& source : sources)
    for (ExtractedGame& g : ExtractGames(ReadRecording(source), options, threads).games) games.push_back(std::move(g));
  return games;
}

std::vector<Scenario> LoadGames(const std::string& folder) {
  // the game files: those index.csv lists, else every *.json
  std::vector<std::string> files;
  std::error_code ec;
  if (!fs::exists(folder, ec)) throw InputError(folder, "no such file or folder");
  const std::string index = (fs::path(folder) / "index.csv").string();
  if (!fs::is_directory(folder, ec)) {
    files.push_back(folder);  // one game file
  } else if (fs::exists(index, ec)) {
    const auto csv = CsvStream::Open(index);
    const int c_file = csv->Require("file");
    while (csv->Next()) files.push_back((fs::path(folder) / std::string(csv->Text(c_file))).string());
  } else {
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec))
      if (e.path().extension() == ".json") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
  }
  if (files.empty())
    throw InputError(folder, "no games here (expected index.csv from gdch extract, or *.json game files)");
  std::vector<Scenario> games;
  for (const std::string& file : files) {
    Scenario s = LoadScenario(file);
    if (!s.observed) throw InputError(file + ": /observed", "not a naturalistic game: no observed block");
    if (!GameKindOf(s))
      throw InputError(file + ": /vehicles",
                       "not a turn game: expected two vehicles, the first on a left_turn or right_turn path");
    s.name = fs::path(file).stem().string();
    games.push_back(std::move(s));
  }
  return games;
}

MatchRun Match(const std::vector<Scenario>& games, const MatchOptions& options, int threads,
               const std::function<void(size_t)>& progress, const std::atomic<bool>* cancel) {
  return MatchGames(games, options, threads, progress ? progress : [](size_t) {}, cancel);
}

}  // namespace gdch
