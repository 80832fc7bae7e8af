// gdch export: a scenario in another tool's format: its played game as OpenSCENARIO 1.2 (with
// its road as OpenDRIVE 1.6 beside it) or as CommonRoad 2020a, or its road alone as OpenDRIVE.
#include <cstdio>
#include <ctime>

#include "app/cli/output_folder.h"
#include "app/cli/scenario_loading.h"
#include "app/cli/verbs.h"
#include "core/api/gdch.h"
#include "core/base/atomic_file.h"
#include "core/base/version.h"
#include "core/io/commonroad_export.h"
#include "core/io/opendrive_export.h"
#include "core/io/openscenario_export.h"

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

namespace {

// now as an ISO 8601 date-time in UTC (the files' header date)
std::string NowUtc() {
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
  return date;
}

// OUT with its extension (if any) replaced by `extension`
std::string WithExtension(const std::string& path, const std::string& extension) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  const bool has = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
  return (has ? path.substr(0, dot) : path) + extension;
}

std::string BaseName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

int ExportRoad(const std::string& file, const std::string& out) {
  const Scenario scenario = LoadScenarioForCli(file);
  CreateParentFolder(out);
  WriteFileAtomic(out, OpenDriveXml(scenario.road, scenario.name, NowUtc()));
  std::fprintf(stderr, "wrote %s (%zu lanes)\n", out.c_str(), scenario.road.lanes.size());
  return kExitOk;
}

// today's date, YYYY-MM-DD, in UTC
std::string TodayUtc() { return NowUtc().substr(0, 10); }

int ExportGame(const Arguments& args, const std::string& file, const std::string& out, const std::string& format) {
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
  if (format == "commonroad") {
    CommonRoadHeader header;
    header.benchmark_id = CommonRoadBenchmarkId(game.scenario().name);
    header.date = TodayUtc();
    header.author = header.affiliation = "gdch " GDCH_VERSION_STRING;
    header.source = "gdch export of " + file + ", outcome " + std::to_string(outcome);
    header.time_step_s = game.scenario().game.sample_dt_s;
    CreateParentFolder(out);
    WriteFileAtomic(out, CommonRoadXml(game.scenario().road, PlayedObstacles(game.tree(), sim, outcome), header));
    std::fprintf(stderr, "wrote %s (outcome %zu of %zu, weight %.4f: %s)\n", out.c_str(), outcome, sim.outcomes.size(),
                 sim.outcomes[outcome].weight, ManeuverText(game.scenario(), sim.outcomes[outcome]).c_str());
    return kExitOk;
  }
  const std::string date = NowUtc();
  const std::string road_out = WithExtension(out, ".xodr");
  if (road_out == out) throw UsageError("--out: the OpenSCENARIO file must not end in .xodr");
  CreateParentFolder(out);
  WriteFileAtomic(road_out, OpenDriveXml(game.scenario().road, game.scenario().name, date));
  WriteFileAtomic(out, OpenScenarioXml(game.tree(), sim, outcome, date, BaseName(road_out)));
  std::fprintf(stderr, "wrote %s (outcome %zu of %zu, weight %.4f: %s) and its road %s\n", out.c_str(), outcome,
               sim.outcomes.size(), sim.outcomes[outcome].weight,
               ManeuverText(game.scenario(), sim.outcomes[outcome]).c_str(), road_out.c_str());
  return kExitOk;
}

}  // namespace

int RunExport(const Arguments& args) {
  if (!args.Has("format")) throw UsageError("--format xosc, xodr or commonroad is required");
  const std::string format = args.Value("format");
  if (format != "xosc" && format != "xodr" && format != "commonroad")
    throw UsageError("--format: expected xosc, xodr or commonroad, got \"" + format + "\"");
  if (!args.Has("out")) throw UsageError("--out OUT is required");
  const std::string file = args.positional[0], out = args.Value("out");
  if (format == "xodr") {
    for (const char* game_option : {"model", "types", "outcome"})
      if (args.Has(game_option))
        throw UsageError(std::string("--") + game_option + " applies to --format xosc and commonroad only");
    return ExportRoad(file, out);
  }
  return ExportGame(args, file, out, format);
}

}  // namespace gdch::cli
