#include "core/io/sweep_files.h"

#include <filesystem>
#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/base/input_error.h"
#include "core/base/atomic_file.h"

namespace gdch {
namespace {

const char* kRunsHeader =
    "scenario,state,state_values,population,types,mode,outcomes,success,crash,expected_min_gap_m,min_gap_m,"
    "avoidable,best_min_gap_m,maneuvers";
const char* kSummaryHeader =
    "scenario,population,mean_success,sd_success,crash_rate,count,success_ci_low,success_ci_high,"
    "crash_ci_low,crash_ci_high,states,unavoidable_states,success_avoidable,crash_rate_avoidable,"
    "crash_avoidable_ci_low,crash_avoidable_ci_high";
const char* kStatesHeader =
    "scenario,state,state_values,population,avoidable,best_min_gap_m,mean_success,crash_rate,count";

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
  for (const SweepRow& r : rows) {
    std::string types;
    for (size_t k = 0; k < r.types.size(); ++k) types += (k ? ";" : "") + Num(r.types[k]);
    out += Quote(r.scenario) + "," + std::to_string(r.state) + "," + Quote(r.state_values) + "," + Quote(r.population) + "," +
           types + "," + r.mode + "," + std::to_string(r.outcomes) + "," + Num(r.success) + "," + Num(r.crash) + "," +
           Num(r.expected_min_gap_m) + "," + Num(r.min_gap_m) + "," + (r.avoidable ? "1" : "0") + "," +
           Num(r.best_min_gap_m) + "," + Quote(r.maneuvers) + "\n";
  }
  return out;
}

std::vector<SweepRow> ParseRunsCsv(const std::string& text, const std::string& file) {
  std::vector<SweepRow> rows;
  ReadCsv(text, file, kRunsHeader, 14, [&](const std::vector<std::string>& f, const std::string& where) {
    SweepRow r;
    r.scenario = f[0];
    r.state = static_cast<int>(ParseDouble(f[1], where + ", column 2"));
    r.state_values = f[2];
    r.population = f[3];
    std::stringstream ts(f[4]);
    std::string t;
    while (std::getline(ts, t, ';')) r.types.push_back(ParseDouble(t, where + ", column 5"));
    r.mode = f[5];
    if (r.mode != "enumerated" && r.mode != "sampled")
      throw InputError(where + ", column 6", "expected enumerated or sampled, got \"" + r.mode + "\"");
    r.outcomes = static_cast<int64_t>(ParseDouble(f[6], where + ", column 7"));
    r.success = ParseDouble(f[7], where + ", column 8");
    r.crash = ParseDouble(f[8], where + ", column 9");
    r.expected_min_gap_m = ParseDouble(f[9], where + ", column 10");
    r.min_gap_m = ParseDouble(f[10], where + ", column 11");
    r.avoidable = ParseFlag(f[11], where + ", column 12");
    r.best_min_gap_m = ParseDouble(f[12], where + ", column 13");
    r.maneuvers = f[13];
    rows.push_back(std::move(r));
  });
  return rows;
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
    out += Quote(s.scenario) + "," + std::to_string(s.state) + "," + Quote(s.state_values) + "," + Quote(s.population) +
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
  WriteFileAtomic(dir + "/summary.csv", SummaryCsv(summary));
  WriteFileAtomic(dir + "/summary.json", SummaryJson(summary));
  WriteFileAtomic(dir + "/states.csv", StatesCsv(SummarizeStates(rows)));
}

}  // namespace gdch
