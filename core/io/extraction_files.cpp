#include "core/io/extraction_files.h"

#include <algorithm>
#include <cstdio>
#include <utility>
#include <vector>

#include "core/data/dataset_format.h"
#include "core/data/observed_play.h"

namespace gdch {

std::string GameId(const Recording& recording, const ExtractedGame& game) {
  const std::string stem = recording.id + "_" + GameKindName(game.kind) + "_T" +
                           std::to_string(game.turner_track) + "_O" +
                           std::to_string(game.other_track);
  return FlatName(recording.location.empty() ? stem : recording.location + "_" + stem);
}

namespace {

void WriteRow(std::ostream& out, const std::vector<std::string>& fields) {
  for (size_t c = 0; c < fields.size(); ++c) out << (c ? "," : "") << fields[c];
  out << '\n';
}

}  // namespace

ExtractionTables::ExtractionTables(std::ostream& skipped)
    : index_({"game", "file", "dataset", "location", "recording", "kind", "turner_track",
              "other_track", "t0_s", "levels", "turner_maneuvers", "other_maneuvers"}),
      skipped_(skipped) {
  WriteRow(skipped_, {"dataset", "location", "recording", "kind", "turner_track", "other_track",
                      "reason", "detail"});
}

void ExtractionTables::AddGame(const Recording& recording, const ExtractedGame& g,
                               const std::string& file) {
  const Observed& obs = *g.scenario.observed;
  char t0[32];
  std::snprintf(t0, sizeof t0, "%.3f", g.t0_s);
  const size_t levels = std::min(obs.maneuvers[0].levels.size(), obs.maneuvers[1].levels.size());
  index_.Row({GameId(recording, g), file, recording.dataset, TextTable::Quoted(recording.location),
              TextTable::Quoted(recording.id), GameKindName(g.kind),
              std::to_string(g.turner_track), std::to_string(g.other_track), t0,
              std::to_string(levels), ManeuverLetters(g.plays[0]), ManeuverLetters(g.plays[1])});
  ++games_;
}

void ExtractionTables::AddSkipped(const Recording& recording, const ExtractionReport& report) {
  auto track = [](int64_t id) { return id < 0 ? std::string() : std::to_string(id); };
  const std::string location = TextTable::Quoted(recording.location);
  const std::string id = TextTable::Quoted(recording.id);
  for (const SkippedPair& p : report.skipped) {
    WriteRow(skipped_, {recording.dataset, location, id, GameKindName(p.kind),
                        track(p.turner_track), track(p.other_track), SkipReasonName(p.reason),
                        TextTable::Quoted(report.Detail(p))});
    ++by_reason_[SkipReasonName(p.reason)];
  }
}

std::string ExtractionTables::SkippedSummary() const {
  std::vector<std::pair<std::string, size_t>> counts(by_reason_.begin(), by_reason_.end());
  std::stable_sort(counts.begin(), counts.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::string out;
  for (const auto& [reason, count] : counts)
    out += (out.empty() ? "" : ", ") + std::to_string(count) + " " + reason;
  return out.empty() ? "none" : out;
}

}  // namespace gdch
