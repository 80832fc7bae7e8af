#include "core/io/sweep_files.h"

#include <filesystem>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <set>
#include <map>

#include "core/base/input_error.h"
#include "core/base/atomic_file.h"

namespace gdch {
namespace {

const char* kRunsHeader =
    "run,scenario,state,population,mode,outcomes,success,crash,expected_min_gap_m,min_gap_m,avoidable,"
    "best_min_gap_m";
const char* kRunVehiclesHeader = "run,vehicle,model,type,maneuvers";
const char* kStateValuesHeader = "scenario,state,field,value";
const char* kTrajectoriesHeader = "run,outcome,weight,vehicle,t_s,x_m,y_m,heading_rad,speed_mps";
const char* kSummaryHeader =
    "scenario,population,mean_success,sd_success,crash_rate,count,success_ci_low,success_ci_high,"
    "crash_ci_low,crash_ci_high,states,unavoidable_states,success_avoidable,crash_rate_avoidable,"
    "crash_avoidable_ci_low,crash_avoidable_ci_high";
const char* kStatesHeader = "scenario,state,population,avoidable,best_min_gap_m,mean_success,crash_rate,count";

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// a value that may be missing (NaN): an empty cell
std::string OptionalNum(double v) { return std::isnan(v) ? std::string() : Num(v); }

std::string Quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? "\"\"" : std::string(1, c);
  return out + "\"";
}

std::vector<std::string> SplitCsvLine(const std::string& line, bool* ok) {
  std::vector<std::string> fields;
  std::string cur;
  bool quoted = false;
  *ok = true;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (quoted) *ok = false;
  fields.push_back(cur);
  return fields;
}

double ParseDouble(const std::string& s, const std::string& where) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) throw InputError(where, "expected a number, got \"" + s + "\"");
  return v;
}

double ParseOptionalDouble(const std::string& s, const std::string& where) {
  return s.empty() ? std::nan("") : ParseDouble(s, where);
}

bool ParseFlag(const std::string& s, const std::string& where) {
  if (s != "0" && s != "1") throw InputError(where, "expected 0 or 1, got \"" + s + "\"");
  return s == "1";
}

// the data rows of a CSV text with a fixed header, each split into exactly `fields` fields;
// `row(fields, where)` receives them with the location "FILE: line L"
void ReadCsv(const std::string& text, const std::string& file, const std::string& header, size_t fields,
             const std::function<void(const std::vector<std::string>&, const std::string&)>& row) {
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = file + ": line " + std::to_string(number);
    if (number == 1) {
      if (line != header) throw InputError(where, "expected the header \"" + header + "\"");
      continue;
    }
    if (line.empty()) continue;
    bool ok = true;
    const std::vector<std::string> f = SplitCsvLine(line, &ok);
    if (!ok) throw InputError(where, "unterminated quoted field");
    if (f.size() != fields) throw InputError(where, "expected " + std::to_string(fields) + " fields, got " + std::to_string(f.size()));
    row(f, where);
  }
  if (number == 0) throw InputError(file + ": line 1", "empty file; expected the header \"" + header + "\"");
}

}  // namespace

std::string RunsCsv(const std::vector<SweepRow>& rows) {
  std::string out = std::string(kRunsHeader) + "\n";
  for (size_t k = 0; k < rows.size(); ++k) {
    const SweepRow& r = rows[k];
    out += std::to_string(k) + "," + Quote(r.scenario) + "," + std::to_string(r.state) + "," + Quote(r.population) + "," +
           r.mode + "," + std::to_string(r.outcomes) + "," + Num(r.success) + "," + Num(r.crash) + "," +
           Num(r.expected_min_gap_m) + "," + Num(r.min_gap_m) + "," + (r.avoidable ? "1" : "0") + "," +
           Num(r.best_min_gap_m) + "\n";
  }
  return out;
}

std::string RunVehiclesCsv(const std::vector<SweepRow>& rows) {
  std::string out = std::string(kRunVehiclesHeader) + "\n";
  for (size_t k = 0; k < rows.size(); ++k) {
    const SweepRow& r = rows[k];
    for (size_t i = 0; i < r.types.size(); ++i)
      out += std::to_string(k) + "," + (i < r.vehicle_ids.size() ? std::to_string(r.vehicle_ids[i]) : "") + "," +
             Quote(i < r.models.size() ? r.models[i] : "") + "," + Num(r.types[i]) + "," +
             (i < r.maneuvers.size() ? r.maneuvers[i] : "") + "\n";
  }
  return out;
}

std::string StateValuesCsv(const std::vector<SweepRow>& rows) {
  std::string out = std::string(kStateValuesHeader) + "\n";
  std::set<std::pair<std::string, int>> seen;
  for (const SweepRow& r : rows) {
    if (!seen.insert({r.scenario, r.state}).second) continue;
    // "FIELD=VALUE;..." -> a row per field, the value as the sweep wrote it
    std::stringstream in(r.state_values);
    std::string item;
    while (std::getline(in, item, ';')) {
      const size_t eq = item.rfind('=');
      if (eq == std::string::npos) continue;
      out += Quote(r.scenario) + "," + std::to_string(r.state) + "," + Quote(item.substr(0, eq)) + "," + item.substr(eq + 1) +
             "\n";
    }
  }
  return out;
}

std::vector<SweepRow> ParseRunTables(const std::string& runs, const std::string& vehicles, const std::string& state_values,
                                     const std::string& dir) {
  const std::string runs_file = dir + "/runs.csv", vehicles_file = dir + "/runs_vehicles.csv",
                    values_file = dir + "/state_values.csv";
  std::vector<SweepRow> rows;
  ReadCsv(runs, runs_file, kRunsHeader, 12, [&](const std::vector<std::string>& f, const std::string& where) {
    if (ParseDouble(f[0], where + ", column 1") != static_cast<double>(rows.size()))
      throw InputError(where + ", column 1", "expected run " + std::to_string(rows.size()) + " (runs are numbered in order)");
    SweepRow r;
    r.scenario = f[1];
    r.state = static_cast<int>(ParseDouble(f[2], where + ", column 3"));
    r.population = f[3];
    r.mode = f[4];
    if (r.mode != "enumerated" && r.mode != "sampled")
      throw InputError(where + ", column 5", "expected enumerated or sampled, got \"" + r.mode + "\"");
    r.outcomes = static_cast<int64_t>(ParseDouble(f[5], where + ", column 6"));
    r.success = ParseDouble(f[6], where + ", column 7");
    r.crash = ParseDouble(f[7], where + ", column 8");
    r.expected_min_gap_m = ParseDouble(f[8], where + ", column 9");
    r.min_gap_m = ParseDouble(f[9], where + ", column 10");
    r.avoidable = ParseFlag(f[10], where + ", column 11");
    r.best_min_gap_m = ParseDouble(f[11], where + ", column 12");
    rows.push_back(std::move(r));
  });
  ReadCsv(vehicles, vehicles_file, kRunVehiclesHeader, 5, [&](const std::vector<std::string>& f, const std::string& where) {
    const double run = ParseDouble(f[0], where + ", column 1");
    if (!(run >= 0 && run < static_cast<double>(rows.size())) || run != std::floor(run))
      throw InputError(where + ", column 1", "no run " + f[0] + " in " + runs_file);
    SweepRow& r = rows[static_cast<size_t>(run)];
    r.vehicle_ids.push_back(static_cast<int>(ParseDouble(f[1], where + ", column 2")));
    r.models.push_back(f[2]);
    r.types.push_back(ParseDouble(f[3], where + ", column 4"));
    r.maneuvers.push_back(f[4]);
  });
  std::map<std::pair<std::string, int>, std::string> values;
  ReadCsv(state_values, values_file, kStateValuesHeader, 4, [&](const std::vector<std::string>& f, const std::string& where) {
    std::string& v = values[{f[0], static_cast<int>(ParseDouble(f[1], where + ", column 2"))}];
    ParseDouble(f[3], where + ", column 4");
    v += (v.empty() ? "" : ";") + f[2] + "=" + f[3];
  });
  for (SweepRow& r : rows) {
    if (r.types.empty()) throw InputError(vehicles_file, "run of " + r.scenario + " state " + std::to_string(r.state) + " has no vehicles");
    const auto it = values.find({r.scenario, r.state});
    if (it != values.end()) r.state_values = it->second;
  }
  return rows;
}

std::string SweepTrajectoriesCsv(const std::vector<SweepRow>& rows) {
  std::string out = std::string(kTrajectoriesHeader) + "\n";
  for (size_t k = 0; k < rows.size(); ++k) {
    const SweepRow& r = rows[k];
    for (size_t i = 0; i < r.motion.size(); ++i)
      for (const TrackSample& x : r.motion[i])
        out += std::to_string(k) + "," + std::to_string(r.motion_outcome) + "," + Num(r.motion_weight) + "," +
               std::to_string(r.vehicle_ids[i]) + "," + Num(x.t_s) + "," + Num(x.x_m) + "," + Num(x.y_m) + "," +
               Num(x.heading_rad) + "," + Num(x.speed_mps) + "\n";
  }
  return out;
}

void ParseSweepTrajectories(const std::string& text, const std::string& dir, std::vector<SweepRow>* rows) {
  const std::string file = dir + "/trajectories.csv";
  ReadCsv(text, file, kTrajectoriesHeader, 9, [&](const std::vector<std::string>& f, const std::string& where) {
    const double run = ParseDouble(f[0], where + ", column 1");
    if (!(run >= 0 && run < static_cast<double>(rows->size())) || run != std::floor(run))
      throw InputError(where + ", column 1", "no run " + f[0] + " in " + dir + "/runs.csv");
    SweepRow& r = (*rows)[static_cast<size_t>(run)];
    const int vehicle = static_cast<int>(ParseDouble(f[3], where + ", column 4"));
    const auto id = std::find(r.vehicle_ids.begin(), r.vehicle_ids.end(), vehicle);
    if (id == r.vehicle_ids.end())
      throw InputError(where + ", column 4", "run " + f[0] + " has no vehicle " + f[3]);
    const size_t i = static_cast<size_t>(id - r.vehicle_ids.begin());
    // a vehicle's samples come together, in scenario order: a new vehicle starts its list
    if (r.motion.size() <= i) r.motion.resize(i + 1);
    r.motion_outcome = static_cast<int64_t>(ParseDouble(f[1], where + ", column 2"));
    r.motion_weight = ParseDouble(f[2], where + ", column 3");
    r.motion[i].push_back({ParseDouble(f[4], where + ", column 5"), ParseDouble(f[5], where + ", column 6"),
                           ParseDouble(f[6], where + ", column 7"), ParseDouble(f[7], where + ", column 8"),
                           ParseDouble(f[8], where + ", column 9")});
  });
}

std::string SummaryCsv(const std::vector<SummaryRow>& summary) {
  std::string out = std::string(kSummaryHeader) + "\n";
  for (const SummaryRow& s : summary)
    out += Quote(s.scenario) + "," + Quote(s.population) + "," + Num(s.mean_success) + "," + Num(s.sd_success) + "," +
           Num(s.crash_rate) + "," + std::to_string(s.count) + "," + Num(s.success_ci_low) + "," +
           Num(s.success_ci_high) + "," + Num(s.crash_ci_low) + "," + Num(s.crash_ci_high) + "," +
           std::to_string(s.states) + "," + std::to_string(s.unavoidable_states) + "," + OptionalNum(s.success_avoidable) +
           "," + OptionalNum(s.crash_rate_avoidable) + "," + OptionalNum(s.crash_avoidable_ci_low) + "," +
           OptionalNum(s.crash_avoidable_ci_high) + "\n";
  return out;
}

std::vector<SummaryRow> ParseSummaryCsv(const std::string& text, const std::string& file) {
  std::vector<SummaryRow> rows;
  ReadCsv(text, file, kSummaryHeader, 16, [&](const std::vector<std::string>& f, const std::string& where) {
    SummaryRow r;
    r.scenario = f[0];
    r.population = f[1];
    r.mean_success = ParseDouble(f[2], where + ", column 3");
    r.sd_success = ParseDouble(f[3], where + ", column 4");
    r.crash_rate = ParseDouble(f[4], where + ", column 5");
    r.count = static_cast<int64_t>(ParseDouble(f[5], where + ", column 6"));
    r.success_ci_low = ParseDouble(f[6], where + ", column 7");
    r.success_ci_high = ParseDouble(f[7], where + ", column 8");
    r.crash_ci_low = ParseDouble(f[8], where + ", column 9");
    r.crash_ci_high = ParseDouble(f[9], where + ", column 10");
    r.states = static_cast<int>(ParseDouble(f[10], where + ", column 11"));
    r.unavoidable_states = static_cast<int>(ParseDouble(f[11], where + ", column 12"));
    r.success_avoidable = ParseOptionalDouble(f[12], where + ", column 13");
    r.crash_rate_avoidable = ParseOptionalDouble(f[13], where + ", column 14");
    r.crash_avoidable_ci_low = ParseOptionalDouble(f[14], where + ", column 15");
    r.crash_avoidable_ci_high = ParseOptionalDouble(f[15], where + ", column 16");
    rows.push_back(r);
  });
  return rows;
}

namespace {
// NaN as JSON null
nlohmann::ordered_json Optional(double v) { return std::isnan(v) ? nlohmann::ordered_json() : nlohmann::ordered_json(v); }
}  // namespace

std::string SummaryJson(const std::vector<SummaryRow>& summary) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const SummaryRow& s : summary)
    j.push_back({{"scenario", s.scenario},
                 {"population", s.population},
                 {"mean_success", s.mean_success},
                 {"sd_success", s.sd_success},
                 {"crash_rate", s.crash_rate},
                 {"count", s.count},
                 {"success_ci", {s.success_ci_low, s.success_ci_high}},
                 {"crash_ci", {s.crash_ci_low, s.crash_ci_high}},
                 {"states", s.states},
                 {"unavoidable_states", s.unavoidable_states},
                 {"success_avoidable", Optional(s.success_avoidable)},
                 {"crash_rate_avoidable", Optional(s.crash_rate_avoidable)},
                 {"crash_avoidable_ci", {Optional(s.crash_avoidable_ci_low), Optional(s.crash_avoidable_ci_high)}}});
  return j.dump(2) + "\n";
}

std::string StatesCsv(const std::vector<StateSummaryRow>& states) {
  std::string out = std::string(kStatesHeader) + "\n";
  for (const StateSummaryRow& s : states)
    out += Quote(s.scenario) + "," + std::to_string(s.state) + "," + Quote(s.population) +
           "," + (s.avoidable ? "1" : "0") + "," + Num(s.best_min_gap_m) + "," + Num(s.mean_success) + "," +
           Num(s.crash_rate) + "," + std::to_string(s.count) + "\n";
  return out;
}

void WriteSweepFiles(const std::string& dir, const std::vector<SweepRow>& rows) {
  // (with its parents, as `mkdir -p`)
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw std::runtime_error("cannot create " + dir + ": " + (ec ? ec.message() : "a file of that name is in the way"));
  const std::vector<SummaryRow> summary = Summarize(rows);
  WriteFileAtomic(dir + "/runs.csv", RunsCsv(rows));
  WriteFileAtomic(dir + "/runs_vehicles.csv", RunVehiclesCsv(rows));
  WriteFileAtomic(dir + "/state_values.csv", StateValuesCsv(rows));
  WriteFileAtomic(dir + "/summary.csv", SummaryCsv(summary));
  WriteFileAtomic(dir + "/summary.json", SummaryJson(summary));
  WriteFileAtomic(dir + "/states.csv", StatesCsv(SummarizeStates(rows)));
  const bool motion = std::any_of(rows.begin(), rows.end(), [](const SweepRow& r) { return !r.motion.empty(); });
  if (motion)
    WriteFileAtomic(dir + "/trajectories.csv", SweepTrajectoriesCsv(rows));
  else
    std::filesystem::remove(dir + "/trajectories.csv", ec);  // not this sweep's
}

}  // namespace gdch
