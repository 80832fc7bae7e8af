// gdch solve: every model's solutions (and beliefs) at the nodes reached, per type combination.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli/interrupt.h"
#include "app/cli/scenario_loading.h"
#include "app/cli/output_folder.h"
#include "app/cli/verbs.h"
#include "core/base/atomic_file.h"
#include "core/traj/trajectory_name.h"
#include "core/base/input_error.h"
#include "core/io/solve_json.h"
#include "core/io/tree_dump.h"
#include "core/model/solve_play.h"
#include "core/tree/game_tree.h"

namespace gdch::cli {

VerbSpec SolveSpec() {
  VerbSpec s;
  s.name = "solve";
  s.usage =
      "gdch solve FILE [--model NAME|all] [--types all|LIST] [--json OUT] [--dump-tree OUT.json "
      "[--depth K]]";
  s.summary =
      "each vehicle's solution set (or distribution) and beliefs at every node reached, per model "
      "and type combination";
  s.options = {
      {"model", true, "NAME|all",
       "every vehicle plays NAME (all: each model in turn); default: each vehicle's own model"},
      {"types", true, "all|LIST",
       "all combinations of the type grid, or one type per vehicle (0.5,-1); default: the file's"},
      {"json", true, "OUT", "write the full result as JSON to OUT (- for standard output)"},
      {"dump-tree", true, "OUT.json",
       "write the game tree with raw utilities and solution sets (docs/tree-format.md); OUT.jsonl: as JSON Lines, "
       "the head then one node per line"},
      {"depth", true, "K", "with --dump-tree: only the first K levels"},
      {"max-dump-mib", true, "N", "with --dump-tree: stop past N MiB (default 512)"},
      {"max-nodes", true, "N", "explore at most N reached nodes per run (default 10000)"},
      {"verbose", false, "", "print every reached node, not only the root"},
      {"budget-mib", true, "N", "memory budget for the tree [MiB]"}};
  s.min_positional = 1;
  s.max_positional = 1;
  s.details =
      "Models: maxmax maxmin ac nac l1 qlk spne sspe mspe robust (docs/models.md).\n"
      "Ctrl-C stops after the runs in hand (one per core); the runs finished so far are kept in "
      "the JSON output, in order.\n";
  return s;
}

namespace {

// "W#3 W#4 P5.5#7" (TrajectoryName) or, for a distribution, "P(wait)=0.42, mode P5.5#7"
std::string Describe(const GameTree& tree, int vehicle, const Solution& s) {
  const VehicleLattice& lat = tree.lattice(vehicle);
  std::string out;
  if (s.mixed) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "P(wait)=%.3f, mode", s.ManeuverProbability(lat, Maneuver::kWait));
    out = buf;
  }
  for (Maneuver m : {Maneuver::kWait, Maneuver::kProceed})
    for (int t : s.mixed ? PlayedTrajectories(s) : s.trajectories)
      if (lat.trajectories()[t].maneuver == m) out += (out.empty() ? "" : " ") + TrajectoryName(lat.trajectories()[t], t);
  return out.empty() ? "(none)" : out;
}

std::string TypesText(const std::vector<double>& types) {
  std::string out = "(";
  char buf[32];
  for (size_t i = 0; i < types.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%g", i ? ", " : "", types[i]);
    out += buf;
  }
  return out + ")";
}

void PrintRun(const GameTree& tree, const SolveRun& run, bool verbose) {
  const Scenario& s = tree.scenario();
  std::printf("%s, types %s: %zu nodes reached%s\n", run.label.c_str(),
              TypesText(run.types).c_str(), run.play.nodes.size(),
              run.play.truncated ? " (truncated)" : "");
  for (const ReachedNode& node : run.play.nodes) {
    if (!verbose && node.level > 0) break;
    std::printf("  t=%-4g node %lld\n", node.level * s.game.dt_p_s,
                static_cast<long long>(node.node));
    for (size_t i = 0; i < node.solutions.size(); ++i) {
      std::printf("    V%-3d %-7s %s\n", s.vehicles[i].id, run.assignment[i].model.c_str(),
                  Describe(tree, static_cast<int>(i), node.solutions[i]).c_str());
      for (const VehicleBelief& b : node.beliefs[i].about) {
        std::string cells;
        for (size_t m = 0; m < b.models.size(); ++m) {
          std::string types;
          for (double t : MaskTypes(b.masks[m], s.game.type_grid)) {
            char buf[16];
            std::snprintf(buf, sizeof buf, "%s%g", types.empty() ? "" : " ", t);
            types += buf;
          }
          cells += " " + b.models[m] + "{" + types + "}";
        }
        std::printf("         believes V%d:%s%s\n", s.vehicles[b.vehicle].id, cells.c_str(),
                    b.reset ? " (reset)" : "");
      }
    }
  }
}

// --model: the scenario's own assignment, every model (all) or one, each with its label
std::vector<std::pair<std::string, std::vector<VehicleModel>>> AssignmentsFromArgs(
    const Arguments& args, const Scenario& scenario) {
  std::vector<std::pair<std::string, std::vector<VehicleModel>>> assignments;
  const std::string model = args.Value("model", "");
  if (model.empty() || model == "scenario") {
    assignments.push_back({"scenario", ScenarioAssignment(scenario)});
  } else if (model == "all") {
    for (const std::string& m : BuiltinModels().Names())
      assignments.push_back({m, HomogeneousAssignment(scenario, m)});
  } else {
    assignments.push_back({model, SpecAssignment(scenario, model, "--model", "all")});
  }
  return assignments;
}

// --types: every combination of the grid (all), one list, or the file's types
std::vector<std::vector<double>> CombinationsFromArgs(const Arguments& args,
                                                      const Scenario& scenario) {
  const int n = static_cast<int>(scenario.vehicles.size());
  const std::string types = args.Value("types", "");
  if (types == "all") return AllTypeCombinations(scenario.game.type_grid, n);
  if (!types.empty()) return {ParseTypeList(types, n)};
  std::vector<double> own;
  for (const VehicleDef& v : scenario.vehicles) own.push_back(v.gamma);
  return {own};
}

// --json OUT: standard output for "-", else a temporary beside OUT renamed over it when
// complete (Finish); null stream without --json
class JsonTarget {
 public:
  explicit JsonTarget(const std::string& path) : path_(path), tmp_(path + ".partial") {
    if (path_ == "-") {
      out_ = &std::cout;
    } else if (!path_.empty()) {
      CreateParentFolder(path_);
      file_ = std::make_unique<std::ofstream>(tmp_);
      if (!*file_) throw std::runtime_error("cannot write " + path_);
      out_ = file_.get();
    }
  }
  std::ostream* stream() const { return out_; }
  void Finish() {
    if (!file_) return;
    file_->close();
    if (!*file_ || std::rename(tmp_.c_str(), path_.c_str()) != 0)
      throw std::runtime_error("cannot write " + path_);
  }

 private:
  const std::string path_, tmp_;
  std::unique_ptr<std::ofstream> file_;
  std::ostream* out_ = nullptr;
};

// --dump-tree OUT: the tree with the runs' solutions, its first `depth` levels (0: all)
void DumpTreeOfRuns(const Arguments& args, const GameTree& tree, const std::vector<SolveRun>& runs,
                    double depth) {
  TreeDumpOptions opts;
  opts.depth = static_cast<int>(depth);
  opts.max_bytes = static_cast<size_t>(args.Number("max-dump-mib", 512) * 1024 * 1024);
  const std::string path = args.Value("dump-tree");
  opts.json_lines = path.size() > 6 && path.compare(path.size() - 6, 6, ".jsonl") == 0;
  DumpTree(tree, runs, opts, path);
}

}  // namespace

int RunSolve(const Arguments& args) {
  InstallInterruptHandler();
  const std::string file = args.positional[0];
  Scenario scenario = LoadScenarioForCli(file);
  if (args.Has("budget-mib")) scenario.game.memory_budget_mib = args.Number("budget-mib", 0.0);
  const int n = static_cast<int>(scenario.vehicles.size());

  // which assignments and which type combinations
  const std::vector<std::pair<std::string, std::vector<VehicleModel>>> assignments =
      AssignmentsFromArgs(args, scenario);
  const std::vector<std::vector<double>> combos = CombinationsFromArgs(args, scenario);
  const double max_nodes = args.Number("max-nodes", 10000);
  if (!(max_nodes >= 1)) throw UsageError("--max-nodes: expected a number >= 1");
  const bool dumping = args.Has("dump-tree");
  if (args.Has("depth") && !dumping) throw UsageError("--depth goes with --dump-tree");
  const double depth = args.Number("depth", 0);
  if (dumping && args.Has("depth") && !(depth >= 1 && depth == std::floor(depth)))
    throw UsageError("--depth: expected an integer >= 1");

  const std::unique_ptr<GameTree> tree = BuildTreeForCli(file, scenario);
  SolveSession session(*tree);

  const std::string json_path = args.Value("json", "");
  JsonTarget json(json_path);
  std::unique_ptr<SolveJsonWriter> writer;
  if (json.stream()) writer = std::make_unique<SolveJsonWriter>(*json.stream(), *tree);

  const long total = static_cast<long>(assignments.size() * combos.size());
  Progress progress("solving", total);
  const bool text = json_path != "-";
  const bool quiet_runs = total > 20 && !args.Has("verbose");
  if (text)
    std::printf("%s: %d vehicles, %d levels, %.0f joint actions, tree built in %.2f s\n",
                file.c_str(), n, tree->levels(), tree->estimate().total_edges,
                tree->build_seconds());
  // what many runs share and both cores can solve ahead (the combinations' equilibria)
  if (total > 1) {
    std::vector<std::vector<VehicleModel>> plain;
    for (const auto& entry : assignments) plain.push_back(entry.second);
    PrepareRuns(session, plain, combos, 0, [] { return Interrupted(); });
  }
  std::vector<SolveRun> kept;  // for the tree dump
  long done = 0;
  // the runs on both cores, handed over in order (written and printed as they come)
  std::vector<PlayRequest> requests;
  for (const auto& entry : assignments)
    for (const std::vector<double>& t : combos) requests.push_back({entry.second, t});
  SolvePlays(
      session, requests, static_cast<size_t>(max_nodes), 0,
      [&](size_t k, PlayResult&& play) {
        SolveRun run{assignments[k / combos.size()].first, requests[k].assignment,
                     requests[k].types, std::move(play)};
        if (writer) writer->WriteRun(run);
        if (text && !quiet_runs) PrintRun(*tree, run, args.Has("verbose"));
        if (dumping) kept.push_back(std::move(run));
        if (quiet_runs)
          progress.Step(++done);
        else
          ++done;
      },
      [] { return Interrupted(); });
  if (quiet_runs) progress.Finish();
  if (text && quiet_runs)
    std::printf("%ld runs solved; use --json OUT for the solutions or --verbose to print them\n",
                done);
  if (writer) writer->Finish();
  json.Finish();
  if (Interrupted()) {
    std::fprintf(stderr,
                 "gdch solve: interrupted after %ld of %ld runs; the finished runs were written\n",
                 done, total);
    return kExitRuntime;
  }
  if (dumping) DumpTreeOfRuns(args, *tree, kept, depth);
  return kExitOk;
}

}  // namespace gdch::cli
