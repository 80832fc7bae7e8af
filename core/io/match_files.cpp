#include "core/io/match_files.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/data/text_table.h"
#include "core/base/atomic_file.h"

namespace gdch {

namespace {

std::string NumOrEmpty(double v) {
  return std::isfinite(v) ? TextTable::Num(v) : "";
}

std::string Fixed(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

nlohmann::json NumOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

std::string MatchCsv(const std::vector<MatchTableRow>& rows) {
  TextTable t({"model", "kind", "games", "score", "match_rate", "match_rate_ci_low",
               "match_rate_ci_high", "mean_matched_type", "mean_matched_type_turner",
               "mean_matched_type_other", "moderate_rate", "moderate_rate_ci_low",
               "moderate_rate_ci_high"});
  for (const MatchTableRow& r : rows)
    t.Row({r.model, GameKindName(r.kind), std::to_string(r.games), TextTable::Num(r.score),
           NumOrEmpty(r.rate), NumOrEmpty(r.rate_ci_low), NumOrEmpty(r.rate_ci_high),
           NumOrEmpty(r.mean_matched_type), NumOrEmpty(r.mean_matched_type_turner),
           NumOrEmpty(r.mean_matched_type_other), NumOrEmpty(r.moderate_rate),
           NumOrEmpty(r.moderate_ci_low), NumOrEmpty(r.moderate_ci_high)});
  return t.str();
}

std::string MatchJson(const std::vector<MatchTableRow>& rows, const MatchOptions& options,
                      const std::vector<GameMatch>& results) {
  const AmbiguityShares shares = AmbiguityOf(results);
  nlohmann::json root;
  root["counting"] = MatchCountingName(options.counting);
  root["ambiguity"] = AmbiguityRuleName(options.ambiguity);
  root["games"] = results.size();
  root["ambiguous_games_share"] = shares.games;
  root["ambiguous_levels_share"] = shares.levels;
  root["dropped_games"] = shares.dropped;
  root["rows"] = nlohmann::json::array();
  for (const MatchTableRow& r : rows)
    root["rows"].push_back({{"model", r.model},
                            {"kind", GameKindName(r.kind)},
                            {"games", r.games},
                            {"score", r.score},
                            {"match_rate", NumOrNull(r.rate)},
                            {"match_rate_ci", {NumOrNull(r.rate_ci_low), NumOrNull(r.rate_ci_high)}},
                            {"mean_matched_type", NumOrNull(r.mean_matched_type)},
                            {"mean_matched_type_turner", NumOrNull(r.mean_matched_type_turner)},
                            {"mean_matched_type_other", NumOrNull(r.mean_matched_type_other)},
                            {"moderate_rate", NumOrNull(r.moderate_rate)},
                            {"moderate_rate_ci", {NumOrNull(r.moderate_ci_low), NumOrNull(r.moderate_ci_high)}}});
  return root.dump(2) + "\n";
}

std::string MatchMarkdown(const std::vector<MatchTableRow>& rows) {
  int lt = 0, rt = 0;
  std::vector<std::string> models;
  for (const MatchTableRow& r : rows) {
    if (models.empty() || models.back() != r.model) models.push_back(r.model);
    (r.kind == GameKind::kLeftTurn ? lt : rt) = r.games;
  }
  std::string out = "| model | LT rate [95 % CI] (" + std::to_string(lt) +
                    " games) | LT mean type | LT moderate types | RT rate [95 % CI] (" + std::to_string(rt) +
                    " games) | RT mean type | RT moderate types |\n|---|---:|---:|---:|---:|---:|---:|\n";
  auto with_interval = [](double v, double lo, double hi) {
    return Fixed(v) + (std::isfinite(v) ? " [" + Fixed(lo) + ", " + Fixed(hi) + "]" : "");
  };
  for (const std::string& m : models) {
    std::string cells[6] = {"-", "-", "-", "-", "-", "-"};
    for (const MatchTableRow& r : rows) {
      if (r.model != m) continue;
      const int base = r.kind == GameKind::kLeftTurn ? 0 : 3;
      cells[base] = with_interval(r.rate, r.rate_ci_low, r.rate_ci_high);
      cells[base + 1] = Fixed(r.mean_matched_type);
      cells[base + 2] = with_interval(r.moderate_rate, r.moderate_ci_low, r.moderate_ci_high);
    }
    out += "| " + m;
    for (const std::string& c : cells) out += " | " + c;
    out += " |\n";
  }
  return out + "\nModerate types: every vehicle's type within [-0.5, 0.5]. SSPE at type -1 admits every action by its definition.\n";
}

std::string MatchGamesCsv(const std::vector<GameMatch>& results) {
  // game names are free text: keep the table's columns intact
  auto clean = [](std::string s) {
    for (char& c : s)
      if (c == ',' || c == '\n' || c == '\r') c = ' ';
    return s;
  };
  TextTable t({"game", "kind", "levels", "ambiguous_levels", "observed", "model", "score",
               "turner_matched", "other_matched", "matching_combinations", "turner_mean_type",
               "other_mean_type"});
  for (const GameMatch& g : results)
    for (const ModelMatch& m : g.models)
      t.Row({clean(g.game), GameKindName(g.kind), std::to_string(g.levels),
             std::to_string(g.ambiguous_levels), g.observed, m.model,
             TextTable::Num(m.score), m.vehicle_matched[0] ? "1" : "0",
             m.vehicle_matched[1] ? "1" : "0", std::to_string(m.matching_combinations),
             NumOrEmpty(m.mean_matched_type[0]), NumOrEmpty(m.mean_matched_type[1])});
  return t.str();
}

void WriteMatchFiles(const std::string& dir, const std::vector<GameMatch>& results,
                     const MatchOptions& options) {
  std::filesystem::create_directories(dir);
  const std::vector<MatchTableRow> rows = SummarizeMatches(results, options.models);
  WriteFileAtomic(dir + "/match.csv", MatchCsv(rows));
  WriteFileAtomic(dir + "/match.json", MatchJson(rows, options, results));
  WriteFileAtomic(dir + "/match.md", MatchMarkdown(rows));
  WriteFileAtomic(dir + "/games.csv", MatchGamesCsv(results));
}

}  // namespace gdch
