// The files of a game extraction: games/<game>.json (written by the caller), index.csv (one
// row per game) and skipped.csv (one row per candidate pair that is not a game, with the
// reason). docs/data.md documents their columns.
#pragma once

#include <map>
#include <string>

#include "core/data/game_extraction.h"
#include "core/data/recording.h"
#include "core/data/text_table.h"

namespace gdch {

/// A game's id, unique across locations and recordings: the location, the recording, the
/// kind and the two tracks in one flat name ("DR_USA_Intersection_EP0_vehicle_tracks_000_LT_
/// T12_O40"; without a location, from the recording on).
std::string GameId(const Recording& recording, const ExtractedGame& game);

/// index.csv and skipped.csv, built recording by recording, with the counts of the summary.
class ExtractionTables {
 public:
  ExtractionTables();
  /// A game written to `file` (relative to the output folder).
  void AddGame(const Recording& recording, const ExtractedGame& game, const std::string& file);
  /// Every skipped pair of a recording's report.
  void AddSkipped(const Recording& recording, const ExtractionReport& report);

  std::string IndexCsv() const { return index_.str(); }
  std::string SkippedCsv() const { return skipped_.str(); }
  size_t games() const { return games_; }
  size_t candidate_pairs() const { return candidate_pairs_; }
  /// Skipped pairs by reason (SkipReasonName), reasons with none left out.
  const std::map<std::string, size_t>& skipped_by_reason() const { return by_reason_; }
  /// "412 no_conflict, 37 not_oncoming, ..." (most first), or "none".
  std::string SkippedSummary() const;

 private:
  TextTable index_, skipped_;
  size_t games_ = 0, candidate_pairs_ = 0;
  std::map<std::string, size_t> by_reason_;
};

}  // namespace gdch
