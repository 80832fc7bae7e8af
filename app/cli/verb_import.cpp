// gdch import: a scenario from another tool's format (CommonRoad 2020a or 2018b).
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/cli/output_folder.h"
#include "app/cli/verbs.h"
#include "core/api/gdch.h"
#include "core/data/commonroad_import.h"

namespace gdch::cli {

VerbSpec ImportSpec() {
  VerbSpec s;
  s.name = "import";
  s.usage = "gdch import FILE.xml --format commonroad --out SCENARIO.json [--vehicles IDS] [--time-s T] [--near X,Y --radius-m R]";
  s.summary = "a scenario from a CommonRoad file: lanelets as lanes, chosen obstacles as vehicles";
  s.options = {{"format", true, "FORMAT", "commonroad (2020a, 2018b)"},
               {"out", true, "OUT", "the scenario file to write"},
               {"vehicles", true, "IDS", "the obstacles to keep, by id: 12,40 (default: every vehicle present at the time)"},
               {"time-s", true, "T", "the moment whose states start the game [s from the file's step 0] (default 0)"},
               {"near", true, "X,Y", "keep only obstacles within --radius-m of this point [m] at the time"},
               {"radius-m", true, "R", "the radius around --near [m]"},
               {"force", false, "", "overwrite OUT if it exists"}};
  s.min_positional = 1;
  s.max_positional = 1;
  s.details =
      "Every lanelet becomes a lane l<id> (its centreline the midpoints of its bounds, its width\n"
      "their mean distance), its stop line a stop line. Each obstacle kept (car, truck, bus, taxi,\n"
      "priorityVehicle, a rectangle) becomes the vehicle <id> with its size, speed and acceleration\n"
      "at the time, on a path v<id> from the nearest lanelet running its way along successors (at a\n"
      "fork, the one its later positions follow), placed by projecting its position onto the path.\n"
      "Models and types are gdch's defaults. A chosen obstacle that is not a vehicle, has another\n"
      "shape, has no state at the time or no lanelet its way is refused with its element (exit 2).\n"
      "What CommonRoad does not carry is in docs/interop.md.\n";
  return s;
}

namespace {

std::vector<double> NumberList(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    double v = 0.0;
    if (!ParseNumber(item, &v)) throw UsageError("--" + option + ": expected numbers separated by commas, got \"" + text + "\"");
    out.push_back(v);
  }
  return out;
}

CommonRoadImportOptions OptionsFromArgs(const Arguments& args) {
  CommonRoadImportOptions o;
  if (args.Has("vehicles"))
    for (double id : NumberList("vehicles", args.Value("vehicles"))) {
      if (!(id >= 1) || id != std::floor(id) || id > 9.2e18) throw UsageError("--vehicles: expected whole ids >= 1");
      o.vehicles.push_back(static_cast<int64_t>(id));
    }
  if (args.Has("time-s")) {
    o.time_s = args.Number("time-s", 0.0);
    if (!(o.time_s >= 0) || !std::isfinite(o.time_s)) throw UsageError("--time-s: expected a time >= 0");
  }
  if (args.Has("near") != args.Has("radius-m")) throw UsageError("--near and --radius-m go together");
  if (args.Has("near")) {
    const std::vector<double> xy = NumberList("near", args.Value("near"));
    if (xy.size() != 2) throw UsageError("--near: expected X,Y");
    o.near = Vec2(xy[0], xy[1]);
    o.radius_m = args.Number("radius-m", 0.0);
    if (!(o.radius_m > 0) || !std::isfinite(o.radius_m)) throw UsageError("--radius-m: expected a radius > 0");
  }
  if (!o.vehicles.empty() && o.near) throw UsageError("--vehicles chooses the obstacles; --near and --radius-m go without it");
  return o;
}

}  // namespace

int RunImport(const Arguments& args) {
  if (!args.Has("format")) throw UsageError("--format commonroad is required");
  if (args.Value("format") != "commonroad")
    throw UsageError("--format: expected commonroad, got \"" + args.Value("format") + "\"");
  if (!args.Has("out")) throw UsageError("--out SCENARIO.json is required");
  const std::string file = args.positional[0], out = args.Value("out");
  const CommonRoadImportOptions options = OptionsFromArgs(args);
  struct stat st;
  if (!args.Has("force") && ::stat(out.c_str(), &st) == 0) throw UsageError(out + " exists; pass --force to overwrite it");
  CommonRoadImportReport report;
  const Scenario scenario = ImportCommonRoadFile(file, options, &report);
  CreateParentFolder(out);
  SaveScenario(scenario, out);
  std::fprintf(stderr, "wrote %s (%zu lanes, %zu vehicles; left out: %d not vehicles, %d without a state at the time, %d too far; "
               "largest offset from a path %.2f m)\n",
               out.c_str(), scenario.road.lanes.size(), scenario.vehicles.size(), report.not_vehicles, report.absent,
               report.too_far, report.largest_offset_m);
  return kExitOk;
}

}  // namespace gdch::cli
