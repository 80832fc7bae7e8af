// gdch tree: build a scenario's game tree and report its size.
#include <cstdio>
#include <memory>

#include "app/cli/scenario_loading.h"
#include "app/cli/output_folder.h"
#include "app/cli/verbs.h"
#include "core/base/input_error.h"
#include "core/base/atomic_file.h"
#include "core/io/tree_summary_json.h"
#include "core/tree/game_tree.h"
#include "core/tree/tree_summary.h"

namespace gdch::cli {

VerbSpec TreeSpec() {
  VerbSpec s;
  s.name = "tree";
  s.usage = "gdch tree FILE [--json] [--out OUT] [--budget-mib N]";
  s.summary = "build the game tree: joint nodes and actions per level, trajectories per vehicle and maneuver, time, memory";
  s.options = {{"json", false, "", "print the summary as JSON (docs/tree-format.md)"},
               {"out", true, "OUT", "write the summary to OUT instead of standard output"},
               {"budget-mib", true, "N", "memory budget for the tree [MiB] (default: the scenario's game.memory_budget_mib)"}};
  s.min_positional = 1;
  s.max_positional = 1;
  s.details = "A tree whose estimated size exceeds the budget is refused before it is expanded (exit 1).\n";
  return s;
}

int RunTree(const Arguments& args) {
  const std::string file = args.positional[0];
  Scenario scenario = LoadScenarioForCli(file);
  if (args.Has("budget-mib")) {
    const double budget = args.Number("budget-mib", 0.0);
    if (!(budget > 0.0)) throw UsageError("--budget-mib: expected a number > 0");
    scenario.game.memory_budget_mib = budget;
  }
  const std::unique_ptr<GameTree> tree = BuildTreeForCli(file, scenario);
  const TreeSummary summary = SummarizeTree(*tree);
  const std::string text = args.Has("json") ? TreeSummaryToJson(summary) : TreeSummaryText(summary);
  if (args.Has("out")) {
    CreateParentFolder(args.Value("out"));
    WriteFileAtomic(args.Value("out"), text);
  } else {
    std::fputs(text.c_str(), stdout);
  }
  return kExitOk;
}

}  // namespace gdch::cli
