// The files of a game extraction: games/<game>.json (written by the caller), index.csv (one
// row per game) and skipped.csv (one row per candidate pair that is not a game, with the
// reason). docs/data.md documents their columns.
#pragma once

#include <map>
#include <ostream>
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
/// skipped.csv's rows go to a stream as they come (a recording of n tracks has up to n^2 / 4
/// candidate pairs); the index is kept (a row per game).
class ExtractionTables {
 public:
  /// Writes skipped.csv's header to `skipped` at once, its rows with each AddSkipped.
  explicit ExtractionTables(std::ostream& skipped);
  /// A game written to `file` (relative to the output folder).
  void AddGame(const Recording& recording, const ExtractedGame& game, const std::string& file);
  /// The skipped pairs of (part of) a recording's report.
  void AddSkipped(const Recording& recording, const ExtractionReport& report);
  /// A recording's count of candidate pairs (its report, once ExtractGames is done).
  void AddCandidates(const ExtractionReport& report) { candidate_pairs_ += report.candidate_pairs; }

  std::string IndexCsv() const { return index_.str(); }
  size_t games() const { return games_; }
  int64_t candidate_pairs() const { return candidate_pairs_; }
  /// Skipped pairs by reason (SkipReasonName), reasons with none left out.
  const std::map<std::string, size_t>& skipped_by_reason() const { return by_reason_; }
  /// "412 no_conflict, 37 not_oncoming, ..." (most first), or "none".
  std::string SkippedSummary() const;

 private:
  TextTable index_;
  std::ostream& skipped_;
  size_t games_ = 0;
  int64_t candidate_pairs_ = 0;
  std::map<std::string, size_t> by_reason_;
};

}  // namespace gdch
