// The files of a sweep: runs.csv (one row per rollout), summary.csv, summary.json and
// states.csv (one row per initial state and population).
#pragma once

#include <string>
#include <vector>

#include "core/sim/sweep.h"

namespace gdch {

/// runs.csv text: a header and one row per rollout, numbers with 17 significant digits so
/// that reading them back gives the same doubles.
std::string RunsCsv(const std::vector<SweepRow>& rows);
/// Parses runs.csv text; throws InputError "FILE: line L: ..." on a malformed file.
std::vector<SweepRow> ParseRunsCsv(const std::string& text, const std::string& file);

std::string SummaryCsv(const std::vector<SummaryRow>& summary);
/// Parses summary.csv text; throws InputError "FILE: line L[, column C]: ..." when malformed.
std::vector<SummaryRow> ParseSummaryCsv(const std::string& text, const std::string& file);
std::string SummaryJson(const std::vector<SummaryRow>& summary);
/// states.csv text: a row per scenario, initial state and population (SummarizeStates).
std::string StatesCsv(const std::vector<StateSummaryRow>& states);

/// Writes runs.csv, summary.csv, summary.json and states.csv into `dir` (created if missing), atomically.
void WriteSweepFiles(const std::string& dir, const std::vector<SweepRow>& rows);

}  // namespace gdch
