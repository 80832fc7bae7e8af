// gdch export: a scenario in another tool's format: its played game as OpenSCENARIO 1.2 (with
// its road as OpenDRIVE 1.6 beside it) or as CommonRoad 2020a, or its road alone as OpenDRIVE.
#include <cstdio>

#include "app/cli/output_folder.h"
#include "app/cli/scenario_loading.h"
#include "app/cli/verbs.h"
#include "core/api/gdch.h"
#include "core/io/exchange_files.h"

namespace gdch::cli {

VerbSpec ExportSpec() {
  VerbSpec s;
  s.name = "export";
  s.usage = "gdch export FILE --format xosc|xodr|commonroad --out OUT [--model NAME] [--types LIST] [--outcome K]";
  s.summary = "the played game as OpenSCENARIO 1.2 with an OpenDRIVE 1.6 road (esmini, CARLA), or as CommonRoad 2020a";
  s.options = {{"format", true, "FORMAT",
                "xosc: OpenSCENARIO 1.2 and the road beside it; xodr: the road as OpenDRIVE 1.6; commonroad: CommonRoad 2020a"},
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
      "storyboard stops at the horizon. The road goes beside it as OUT with the extension .xodr,\n"
      "which the OpenSCENARIO file references. With xodr, only the road is written: every lane a\n"
      "road whose reference line is its centreline (lines and arcs within 2 cm), the lanes that\n"
      "fork or merge a junction's connecting roads. With commonroad: every lane a lanelet, every\n"
      "vehicle a dynamic obstacle following the outcome at the scenario's sample step, and the\n"
      "planning problem the format requires (the first vehicle's start). What the formats do not\n"
      "carry (models, types, the success predicate, sweeps) is not written (docs/interop.md).\n";
  return s;
}

int RunExport(const Arguments& args) {
  if (!args.Has("format")) throw UsageError("--format xosc, xodr or commonroad is required");
  ExchangeFormat format;
  if (!ParseExchangeFormat(args.Value("format"), &format))
    throw UsageError("--format: expected xosc, xodr or commonroad, got \"" + args.Value("format") + "\"");
  if (!args.Has("out")) throw UsageError("--out OUT is required");
  const std::string file = args.positional[0], out = args.Value("out");
  if (format == ExchangeFormat::kOpenDrive) {
    for (const char* game_option : {"model", "types", "outcome"})
      if (args.Has(game_option))
        throw UsageError(std::string("--") + game_option + " applies to --format xosc and commonroad only");
    const Scenario scenario = LoadScenarioForCli(file);
    CreateParentFolder(out);
    WriteRoadFile(scenario.road, scenario.name, out);
    std::fprintf(stderr, "wrote %s (%zu lanes)\n", out.c_str(), scenario.road.lanes.size());
    return kExitOk;
  }
  if (format == ExchangeFormat::kOpenScenario && WithExtension(out, ".xodr") == out)
    throw UsageError("--out: the OpenSCENARIO file must not end in .xodr");
  Game game(LoadScenarioForCli(file), file);
  const SimulationResult sim =
      Simulate(game.session(), AssignmentFromArgs(args, game.scenario()), TypesFromArgs(args, game.scenario()), RolloutOptions{});
  if (sim.outcomes.empty()) throw std::runtime_error(file + ": the game has no outcome to export");
  size_t outcome = sim.most_probable;
  if (args.Has("outcome")) {
    const double k = args.Number("outcome", 0);
    if (!(k >= 0) || k != static_cast<double>(static_cast<size_t>(k)) || k >= static_cast<double>(sim.outcomes.size()))
      throw UsageError("--outcome: expected 0 to " + std::to_string(sim.outcomes.size() - 1));
    outcome = static_cast<size_t>(k);
  }
  CreateParentFolder(out);
  const std::vector<std::string> files = WritePlayedGame(game.tree(), sim, outcome, format, out, file);
  std::fprintf(stderr, "wrote %s (outcome %zu of %zu, weight %.4f: %s)%s%s\n", out.c_str(), outcome, sim.outcomes.size(),
               sim.outcomes[outcome].weight, ManeuverText(game.scenario(), sim.outcomes[outcome]).c_str(),
               files.size() > 1 ? " and its road " : "", files.size() > 1 ? files[1].c_str() : "");
  return kExitOk;
}

}  // namespace gdch::cli
