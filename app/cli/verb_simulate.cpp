// gdch simulate: play a scenario forward and report its outcomes.
#include <cstdio>
#include <memory>
#include <sstream>

#include "app/cli/scenario_loading.h"
#include "app/cli/output_folder.h"
#include "app/cli/verbs.h"
#include "core/base/input_error.h"
#include "core/base/atomic_file.h"
#include "core/io/simulation_json.h"
#include "core/io/trajectories_csv.h"
#include "core/sim/rollout.h"
#include "core/tree/game_tree.h"

namespace gdch::cli {

VerbSpec SimulateSpec() {
  VerbSpec s;
  s.name = "simulate";
  s.usage = "gdch simulate FILE [--seed S] [--json OUT] [--trajectories OUT.csv [--all-outcomes]] [--choice enumerate|sample] [--play uniform|selected] [--model NAME] [--types LIST]";
  s.summary = "play the game forward: outcomes with crash, minimum gap, maneuvers per level and the success predicate";
  s.options = {{"seed", true, "S", "seed of the sampling generator (default 1)"},
               {"json", true, "OUT", "write every outcome as JSON to OUT (- for standard output)"},
               {"choice", true, "MODE", "enumerate (default: every outcome with its weight) or sample"},
               {"play", true, "RULE", "uniform (default: every member of a solution with its probability) or selected (each model's one representative choice)"},
               {"samples", true, "N", "outcomes drawn when sampling (default 200)"},
               {"max-outcomes", true, "N", "enumeration falls back to sampling past N outcomes (default 20000)"},
               {"model", true, "NAME", "every vehicle plays NAME (default: each vehicle's own model)"},
               {"types", true, "LIST", "one type per vehicle, 0.5,-1 (default: the file's)"},
               {"budget-mib", true, "N", "memory budget for the tree [MiB]"},
               {"trajectories", true, "OUT.csv",
                "write the most probable outcome's motion, one row per vehicle and 0.1 s sample (docs/sweep-format.md)"},
               {"all-outcomes", false, "", "with --trajectories: every outcome's motion, each with its weight"}};
  s.min_positional = 1;
  s.max_positional = 1;
  return s;
}

int RunSimulate(const Arguments& args) {
  const std::string file = args.positional[0];
  Scenario scenario = LoadScenarioForCli(file);
  if (args.Has("budget-mib")) scenario.game.memory_budget_mib = args.Number("budget-mib", 0.0);
  RolloutOptions ro;
  const double seed = args.Number("seed", 1);
  if (!(seed >= 0) || seed != static_cast<double>(static_cast<uint64_t>(seed))) throw UsageError("--seed: expected a whole number >= 0");
  ro.seed = static_cast<uint64_t>(seed);
  const std::string choice = args.Value("choice", "enumerate");
  if (choice != "enumerate" && choice != "sample") throw UsageError("--choice: expected enumerate or sample, got \"" + choice + "\"");
  ro.mode = choice == "enumerate" ? ChoiceMode::kEnumerate : ChoiceMode::kSample;
  ro.play = PlayFromArgs(args);
  ro.samples = static_cast<int>(args.Number("samples", 200));
  ro.max_outcomes = static_cast<int64_t>(args.Number("max-outcomes", 20000));
  if (ro.samples < 1 || ro.max_outcomes < 1) throw UsageError("--samples and --max-outcomes take numbers >= 1");
  const std::string trajectories_path = args.Value("trajectories", "");
  if (args.Has("all-outcomes") && trajectories_path.empty()) throw UsageError("--all-outcomes goes with --trajectories OUT.csv");
  if (!trajectories_path.empty() &&
      (trajectories_path.size() < 5 || trajectories_path.compare(trajectories_path.size() - 4, 4, ".csv") != 0))
    throw UsageError("--trajectories: expected a file ending in .csv, got \"" + trajectories_path + "\"");
  const std::vector<VehicleModel> assignment = AssignmentFromArgs(args, scenario);
  const std::vector<double> types = TypesFromArgs(args, scenario);
  const std::unique_ptr<GameTree> tree = BuildTreeForCli(file, scenario);
  SolveSession session(*tree);
  const SimulationResult r = Simulate(session, assignment, types, ro);
  const std::string json_path = args.Value("json", "");
  if (json_path == "-") {
    std::fputs(SimulationToJson(*tree, assignment, types, r, ro.seed).c_str(), stdout);
    return kExitOk;
  }
  if (!json_path.empty()) CreateParentFolder(json_path);
  if (!json_path.empty()) WriteFileAtomic(json_path, SimulationToJson(*tree, assignment, types, r, ro.seed));
  if (!trajectories_path.empty()) {
    CreateParentFolder(trajectories_path);
    const std::string label = scenario.name.empty() ? file : scenario.name;
    WriteFileAtomic(trajectories_path,
                    TrajectoriesCsv(*tree, r, args.Has("all-outcomes") ? OutcomeSelection::kAll : OutcomeSelection::kMostProbable,
                                    label));
  }
  std::printf("%s: %s, %zu outcomes%s\n", file.c_str(), r.mode == ChoiceMode::kEnumerate ? "enumerated" : "sampled",
              r.outcomes.size(), r.fell_back ? " (enumeration exceeded --max-outcomes)" : "");
  std::printf("success probability %.4f, crash probability %.4f, minimum gap %.2f m (expected %.2f m)\n", r.success_probability,
              r.crash_probability, r.min_gap_m, r.expected_min_gap_m);
  if (!r.outcomes.empty()) {
    const RolloutOutcome& o = r.outcomes[r.most_probable];
    std::printf("most probable outcome (weight %.4f): %s, %s%s\n", o.weight, ManeuverText(scenario, o).c_str(),
                o.success ? "success" : "no success", o.crash ? ", crash" : "");
    for (const RolloutOutcome& c : r.outcomes) {
      if (!c.crash) continue;
      std::printf("first crashing outcome: vehicles %d and %d at t = %.1f s (%s)\n", scenario.vehicles[c.crash_a].id,
                  scenario.vehicles[c.crash_b].id, c.crash_time_s, ManeuverText(scenario, c).c_str());
      break;
    }
  }
  return kExitOk;
}

}  // namespace gdch::cli
