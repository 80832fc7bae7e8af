// The files of a sweep: runs.csv (one row per rollout), runs_vehicles.csv (per rollout and
// vehicle), state_values.csv (per swept field of each initial state), summary.csv,
// summary.json and states.csv (one row per initial state and population).
#pragma once

#include <string>
#include <vector>

#include "core/sim/sweep.h"

namespace gdch {

/// The rollout tables, tidy (one value per cell), numbers with 17 significant digits so that
/// reading them back gives the same doubles (docs/sweep-format.md):
/// runs.csv, one row per rollout, numbered by `run` in order;
std::string RunsCsv(const std::vector<SweepRow>& rows);
/// runs_vehicles.csv, one row per rollout and vehicle (its id, model, type, maneuvers);
std::string RunVehiclesCsv(const std::vector<SweepRow>& rows);
/// state_values.csv, one row per swept field of each (scenario, initial state).
std::string StateValuesCsv(const std::vector<SweepRow>& rows);
/// The rows those three texts describe (read from the folder `dir`, named in messages);
/// throws InputError "DIR/FILE: line L[, column C]: ..." on a malformed table.
std::vector<SweepRow> ParseRunTables(const std::string& runs, const std::string& vehicles, const std::string& state_values,
                                     const std::string& dir);

/// trajectories.csv: each rollout's most probable outcome's motion (rows with SweepRow::motion),
/// one row per vehicle and sample: run, outcome, weight, vehicle, t_s, x_m, y_m, heading_rad,
/// speed_mps.
std::string SweepTrajectoriesCsv(const std::vector<SweepRow>& rows);
/// Reads trajectories.csv text (of the folder `dir`) back into the rows ParseRunTables read
/// from the same folder; InputError "DIR/trajectories.csv: line L, column C: ..." when malformed.
void ParseSweepTrajectories(const std::string& text, const std::string& dir, std::vector<SweepRow>* rows);

std::string SummaryCsv(const std::vector<SummaryRow>& summary);
/// Parses summary.csv text; throws InputError "FILE: line L[, column C]: ..." when malformed.
std::vector<SummaryRow> ParseSummaryCsv(const std::string& text, const std::string& file);
std::string SummaryJson(const std::vector<SummaryRow>& summary);
/// states.csv text: a row per scenario, initial state and population (SummarizeStates).
std::string StatesCsv(const std::vector<StateSummaryRow>& states);

/// Writes runs.csv, runs_vehicles.csv, state_values.csv, summary.csv, summary.json and
/// states.csv into `dir` (created if missing), each atomically; and trajectories.csv when any
/// row holds motion (a trajectories.csv of an earlier sweep there is removed otherwise).
void WriteSweepFiles(const std::string& dir, const std::vector<SweepRow>& rows);

}  // namespace gdch
