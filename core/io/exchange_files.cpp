#include "core/io/exchange_files.h"

#include <ctime>
#include <stdexcept>

#include "core/base/atomic_file.h"
#include "core/base/version.h"
#include "core/io/commonroad_export.h"
#include "core/io/opendrive_export.h"
#include "core/io/openscenario_export.h"
#include "core/road/lane_graph.h"

namespace gdch {

namespace {

// now as an ISO 8601 date-time in UTC
std::string NowUtc() {
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%S", &utc);
  return date;
}

std::string BaseName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

bool ParseExchangeFormat(const std::string& name, ExchangeFormat* format) {
  if (name == "xosc") *format = ExchangeFormat::kOpenScenario;
  else if (name == "xodr") *format = ExchangeFormat::kOpenDrive;
  else if (name == "commonroad") *format = ExchangeFormat::kCommonRoad;
  else return false;
  return true;
}

bool ExchangeFormatOfPath(const std::string& path, ExchangeFormat* format) {
  if (EndsWith(path, ".xosc")) *format = ExchangeFormat::kOpenScenario;
  else if (EndsWith(path, ".xodr")) *format = ExchangeFormat::kOpenDrive;
  else if (EndsWith(path, ".xml")) *format = ExchangeFormat::kCommonRoad;
  else return false;
  return true;
}

std::string WithExtension(const std::string& path, const std::string& extension) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  const bool has = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
  return (has ? path.substr(0, dot) : path) + extension;
}

std::vector<std::string> WritePlayedGame(const GameTree& tree, const SimulationResult& sim, size_t outcome,
                                         ExchangeFormat format, const std::string& out, const std::string& source) {
  const Scenario& s = tree.scenario();
  const std::string date = NowUtc();
  if (format == ExchangeFormat::kCommonRoad) {
    CommonRoadHeader header;
    header.benchmark_id = CommonRoadBenchmarkId(s.name);
    header.date = date.substr(0, 10);
    header.author = header.affiliation = "gdch " GDCH_VERSION_STRING;
    header.source = "gdch export of " + source + ", outcome " + std::to_string(outcome);
    header.time_step_s = s.game.sample_dt_s;
    WriteFileAtomic(out, CommonRoadXml(WithPathLanes(s.road), PlayedObstacles(tree, sim, outcome), header));
    return {out};
  }
  if (format != ExchangeFormat::kOpenScenario) throw std::invalid_argument("a played game is written as xosc or commonroad");
  const std::string road_out = WithExtension(out, ".xodr");
  if (road_out == out) throw std::invalid_argument("the OpenSCENARIO file must not end in .xodr");
  const std::string xosc = OpenScenarioXml(tree, sim, outcome, date, BaseName(road_out));
  WriteFileAtomic(road_out, OpenDriveXml(WithPathLanes(s.road), s.name, date));
  WriteFileAtomic(out, xosc);
  return {out, road_out};
}

void WriteRoadFile(const Road& road, const std::string& name, const std::string& out) {
  WriteFileAtomic(out, OpenDriveXml(WithPathLanes(road), name, NowUtc()));
}

}  // namespace gdch
