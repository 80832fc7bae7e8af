// gdch export: a scenario's played game in another tool's format (OpenSCENARIO 1.2).
#include <cstdio>
#include <ctime>

#include "app/cli/output_folder.h"
#include "app/cli/scenario_loading.h"
#include "app/cli/verbs.h"
#include "core/api/gdch.h"
#include "core/base/atomic_file.h"
#include "core/io/openscenario_export.h"

namespace gdch::cli {

VerbSpec ExportSpec() {
  VerbSpec s;
  s.name = "export";
  s.usage = "gdch export FILE --format xosc --out OUT.xosc [--model NAME] [--types LIST] [--outcome K]";
  s.summary = "the played game as ASAM OpenSCENARIO 1.2 (esmini, CARLA ScenarioRunner)";
  s.options = {{"format", true, "FORMAT", "xosc: OpenSCENARIO 1.2"},
               {"out", true, "OUT", "the file to write"},
               {"model", true, "NAME", "every vehicle plays NAME (default: each vehicle's own model)"},
               {"types", true, "LIST", "one type per vehicle, 0.5,-1 (default: the file's)"},
               {"outcome", true, "K", "the outcome played, by its index in gdch simulate's order (default: the most probable)"}};
  s.min_positional = 1;
  s.max_positional = 1;
  s.details =
      "Every vehicle is an entity (its footprint as the bounding box, the scenario's limits as its\n"
      "performance), placed at its initial state and following the outcome's motion: a polyline of\n"
      "its 0.1 s samples in world coordinates, absolute timing, position following mode; the\n"
      "storyboard stops at the horizon. What OpenSCENARIO does not carry (models, types, the\n"
      "success predicate, sweeps) and the road are not written (docs/interop.md).\n";
  return s;
}

int RunExport(const Arguments& args) {
  if (!args.Has("format")) throw UsageError("--format xosc is required");
  if (args.Value("format") != "xosc")
    throw UsageError("--format: expected xosc, got \"" + args.Value("format") + "\"");
  if (!args.Has("out")) throw UsageError("--out OUT.xosc is required");
  const std::string file = args.positional[0], out = args.Value("out");
  Game game(LoadScenarioForCli(file), file);
  const std::vector<VehicleModel> assignment = AssignmentFromArgs(args, game.scenario());
  const std::vector<double> types = TypesFromArgs(args, game.scenario());
  const SimulationResult sim = Simulate(game.session(), assignment, types, RolloutOptions{});
  if (sim.outcomes.empty()) throw std::runtime_error(file + ": the game has no outcome to export");
  size_t outcome = sim.most_probable;
  if (args.Has("outcome")) {
    const double k = args.Number("outcome", 0);
    if (!(k >= 0) || k != static_cast<double>(static_cast<size_t>(k)) || k >= static_cast<double>(sim.outcomes.size()))
      throw UsageError("--outcome: expected 0 to " + std::to_string(sim.outcomes.size() - 1));
    outcome = static_cast<size_t>(k);
  }
  // the header's date: now, in UTC
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
  CreateParentFolder(out);
  WriteFileAtomic(out, OpenScenarioXml(game.tree(), sim, outcome, date));
  std::fprintf(stderr, "wrote %s (outcome %zu of %zu, weight %.4f: %s)\n", out.c_str(), outcome, sim.outcomes.size(),
               sim.outcomes[outcome].weight, ManeuverText(game.scenario(), sim.outcomes[outcome]).c_str());
  return kExitOk;
}

}  // namespace gdch::cli
