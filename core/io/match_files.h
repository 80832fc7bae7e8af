// The files of a match-rate evaluation: match.csv and match.json (one row per model and kind
// of game), match.md (the paper's Table 1 layout) and games.csv (one row per game and model).
#pragma once

#include <string>
#include <vector>

#include "core/data/match_rate.h"

namespace gdch {

std::string MatchCsv(const std::vector<MatchTableRow>& rows);
/// The counting, the ambiguity rule, the number of games and the ambiguity shares are
/// recorded beside the rows.
std::string MatchJson(const std::vector<MatchTableRow>& rows, const MatchOptions& options,
                      const std::vector<GameMatch>& results);
/// Models as rows; for LT and RT the match rate and the mean matched type (two decimals);
/// the number of games in the header.
std::string MatchMarkdown(const std::vector<MatchTableRow>& rows);
std::string MatchGamesCsv(const std::vector<GameMatch>& results);

/// Writes the four files into `dir` (created), each atomically.
void WriteMatchFiles(const std::string& dir, const std::vector<GameMatch>& results,
                     const MatchOptions& options);

}  // namespace gdch
