// gdch sweep and gdch merge: critical-scenario studies, sharded if need be.

#include <cstdio>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "app/cli/interrupt.h"
#include "app/cli/scenario_loading.h"
#include "app/cli/verbs.h"
#include "core/api/gdch.h"
#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/io/sweep_files.h"
#include "core/model/behaviour_model.h"
#include "core/sim/sweep.h"

namespace gdch::cli {

VerbSpec SweepSpec() {
  VerbSpec s;
  s.name = "sweep";
  s.usage =
      "gdch sweep FILE... --out DIR [--speeds LO:HI:N] [--models LIST] [--types all|LIST] "
      "[--threads N] [--shard K/N] [--trajectories]";
  s.summary = "every initial state x type combination x model: runs.csv, summary.csv, summary.json, states.csv";
  s.options = {
      {"out", true, "DIR", "folder for runs.csv, summary.csv, summary.json and states.csv (created)"},
      {"speeds", true, "LO:HI:N",
       "replace every speed axis of the scenarios' sweeps by N speeds from LO to HI"},
      {"models", true, "LIST",
       "models played by every vehicle, comma separated (default l1,sspe,mspe,qlk,robust)"},
      {"population", true, "KIND",
       "homogeneous (default), mixed (each vehicle its own model) or both"},
      {"types", true, "all|LIST", "every combination of the type grid (default) or one, 0.5,-1"},
      {"threads", true, "N", "worker threads (default: all cores)"},
      {"shard", true, "K/N", "run only shard K of N (1 <= K <= N); combine shards with gdch merge"},
      {"seed", true, "S", "seed for sampled rollouts (default 1)"},
      {"choice", true, "MODE", "enumerate (default) or sample"},
      {"play", true, "RULE", "uniform (default: every member of a solution with its probability) or selected (each model's one representative choice)"},
      {"samples", true, "N", "outcomes drawn when sampling (default 200)"},
      {"max-outcomes", true, "N",
       "enumeration falls back to sampling past N outcomes (default 20000)"},
      {"trajectories", false, "",
       "also write trajectories.csv: each rollout's most probable outcome, every vehicle's samples"}};
  s.min_positional = 1;
  s.max_positional = -1;
  s.details =
      "Ctrl-C stops the sweep and writes the rows finished so far (exit 1).\n"
      "The output is the same for any --threads; shards merged with gdch merge equal one unsharded "
      "run.\n";
  return s;
}

VerbSpec MergeSpec() {
  VerbSpec s;
  s.name = "merge";
  s.usage = "gdch merge DIR... --out DIR";
  s.summary =
      "combine the runs.csv of sweep shards into one runs.csv and summary, as one unsharded sweep "
      "writes them";
  s.options = {{"out", true, "DIR", "folder for the merged files"}};
  s.min_positional = 1;
  s.max_positional = -1;
  return s;
}

namespace {

std::string BaseName(const std::string& path) {
  std::string b = path.substr(path.find_last_of('/') + 1);
  const size_t dot = b.rfind(".json");
  if (dot != std::string::npos && dot + 5 == b.size()) b = b.substr(0, dot);
  return b;
}

int ParsePositive(const Arguments& args, const char* name, int fallback) {
  const double v = args.Number(name, fallback);
  if (!(v >= 1) || v != static_cast<int>(v))
    throw UsageError(std::string("--") + name + ": expected a whole number >= 1");
  return static_cast<int>(v);
}

// --types: all (every combination) or one type per vehicle of every scenario
void ParseSweepTypes(const Arguments& args,
                     const std::vector<std::pair<std::string, Scenario>>& scenarios,
                     SweepOptions& o) {
  const std::string types = args.Value("types", "all");
  if (types != "all") {
    o.all_types = false;
    std::stringstream ss(types);
    std::string t;
    while (std::getline(ss, t, ',')) {
      double v = 0;
      if (!ParseNumber(t, &v) || v < -1 || v > 1)
        throw UsageError("--types: expected all or numbers in [-1, 1], got \"" + types + "\"");
      o.types.push_back(v);
    }
    for (const auto& [name, s] : scenarios)
      if (s.vehicles.size() != o.types.size())
        throw UsageError("--types: " + name + " has " + std::to_string(s.vehicles.size()) +
                         " vehicles, got " + std::to_string(o.types.size()) + " types");
  }
}

// --speeds LO:HI:N: the approach speeds every scenario is swept over instead of its own
void ParseSweepSpeeds(const Arguments& args, SweepOptions& o) {
  if (args.Has("speeds")) {
    const std::string text = args.Value("speeds");
    double lo = 0, hi = 0, n = 0;
    const size_t a = text.find(':'), b = text.rfind(':');
    if (a == std::string::npos || a == b || !ParseNumber(text.substr(0, a), &lo) ||
        !ParseNumber(text.substr(a + 1, b - a - 1), &hi) || !ParseNumber(text.substr(b + 1), &n) ||
        n < 1 || n != static_cast<int>(n) || hi < lo || lo < 0)
      throw UsageError("--speeds: expected LO:HI:N with 0 <= LO <= HI and N >= 1, got \"" + text +
                       "\"");
    o.speeds = RangeAxis("", lo, hi, static_cast<int>(n));  // (PlanSweep puts it on each speed field)
  }
}

// --shard K/N: this run's share of the units
void ParseSweepShard(const Arguments& args, SweepOptions& o) {
  if (args.Has("shard")) {
    const std::string text = args.Value("shard");
    const size_t slash = text.find('/');
    double k = 0, n = 0;
    if (slash == std::string::npos || !ParseNumber(text.substr(0, slash), &k) ||
        !ParseNumber(text.substr(slash + 1), &n) || n < 1 || k < 1 || k > n ||
        k != static_cast<int>(k) || n != static_cast<int>(n))
      throw UsageError("--shard: expected K/N with 1 <= K <= N, got \"" + text + "\"");
    o.shard_index = static_cast<int>(k) - 1;
    o.shard_count = static_cast<int>(n);
  }
}

}  // namespace

int RunSweep(const Arguments& args) {
  InstallInterruptHandler();
  if (!args.Has("out")) throw UsageError("--out DIR is required");
  SweepOptions o;
  std::vector<std::pair<std::string, Scenario>> scenarios;
  for (const std::string& file : args.positional)
    scenarios.push_back({BaseName(file), LoadScenarioForCli(file)});
  if (args.Has("models")) o.models = ParseModelList(args.Value("models"), "--models");
  const std::string population = args.Value("population", "homogeneous");
  if (population != "homogeneous" && population != "mixed" && population != "both")
    throw UsageError("--population: expected homogeneous, mixed or both, got \"" + population +
                     "\"");
  o.homogeneous = population != "mixed";
  o.mixed = population != "homogeneous";
  ParseSweepTypes(args, scenarios, o);
  ParseSweepSpeeds(args, o);
  ParseSweepShard(args, o);
  o.threads = ParsePositive(args, "threads", std::max(1u, std::thread::hardware_concurrency()));
  const double seed = args.Number("seed", 1);
  if (!(seed >= 0)) throw UsageError("--seed: expected a whole number >= 0");
  o.rollout.seed = static_cast<uint64_t>(seed);
  const std::string choice = args.Value("choice", "enumerate");
  if (choice != "enumerate" && choice != "sample")
    throw UsageError("--choice: expected enumerate or sample, got \"" + choice + "\"");
  o.rollout.mode = choice == "enumerate" ? ChoiceMode::kEnumerate : ChoiceMode::kSample;
  o.rollout.play = PlayFromArgs(args);
  o.rollout.samples = ParsePositive(args, "samples", 200);
  o.rollout.max_outcomes = ParsePositive(args, "max-outcomes", 20000);
  o.trajectories = args.Has("trajectories");

  const std::vector<SweepUnit> units = PlanSweep(scenarios, o);
  std::atomic<bool> cancel{false};
  std::optional<CancelOnInterrupt> watcher(&cancel);
  int64_t total = 0;
  for (size_t k = 0; k < units.size(); ++k)
    if (static_cast<int>(k % o.shard_count) == o.shard_index) total += RolloutsPerUnit(units[k], o);
  Progress progress("sweep", static_cast<long>(total));
  std::mutex print;
  std::vector<SweepRow> rows;
  std::string failure;
  try {
    rows = RunSweep(
        units, o,
        [&](int64_t done, int64_t) {
          std::lock_guard<std::mutex> g(print);
          progress.Step(static_cast<long>(done));
        },
        &cancel);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  const bool interrupted = Interrupted();
  watcher.reset();
  progress.Finish();
  if (!failure.empty()) throw std::runtime_error(failure);
  WriteSweepFiles(args.Value("out"), rows);
  if (interrupted) {
    std::fprintf(stderr, "gdch sweep: interrupted; %zu finished rows written to %s\n", rows.size(),
                 args.Value("out").c_str());
    return kExitRuntime;
  }
  std::fprintf(stderr, "wrote %zu rows to %s/runs.csv, runs_vehicles.csv, state_values.csv, summary.csv, summary.json, states.csv%s\n",
               rows.size(), args.Value("out").c_str(), o.trajectories ? ", trajectories.csv" : "");
  return kExitOk;
}

int RunMerge(const Arguments& args) {
  if (!args.Has("out")) throw UsageError("--out DIR is required");
  const std::vector<SweepRow> rows = MergeSweeps(args.positional);
  WriteSweep(args.Value("out"), rows);
  std::fprintf(stderr, "merged %zu rows into %s\n", rows.size(), args.Value("out").c_str());
  return kExitOk;
}

}  // namespace gdch::cli
