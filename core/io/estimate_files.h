// The files of a population estimate (docs/data.md, "Population estimate"): estimate.json
// (everything, and what the studio and gdch render read back), weights.csv (one row per
// group of tied cells), model_weights.csv, cells.csv, posterior.csv and fits.csv.
#pragma once

#include <string>
#include <vector>

#include "core/data/population_estimate.h"

namespace gdch {

std::string EstimateJson(const PopulationEstimate& estimate, const EstimateOptions& options);
/// role, group, label, cells, weight, ci_low, ci_high.
std::string EstimateWeightsCsv(const PopulationEstimate& estimate);
/// role, model, weight, ci_low, ci_high; a model "tied" row holds the groups of several
/// models (no interval).
std::string EstimateModelWeightsCsv(const PopulationEstimate& estimate);
/// role, cell, model, own_gamma, other_gamma (empty for incomplete information), group.
std::string EstimateCellsCsv(const PopulationEstimate& estimate);
/// game, vehicle (turner, other), role, group, posterior: each observed vehicle's posterior
/// over its role's groups, the groups below kPosteriorFloor left out.
std::string EstimatePosteriorCsv(const PopulationEstimate& estimate,
                                 const std::vector<std::string>& game_names);
/// fit (mixture, or a model alone), tremble, log_likelihood, parameters, aic, bic.
std::string EstimateFitsCsv(const PopulationEstimate& estimate);

/// Posteriors below this are not written to posterior.csv (a vehicle's rows then sum to at
/// least 1 - groups x kPosteriorFloor).
inline constexpr double kPosteriorFloor = 1e-6;

/// Writes the six files into `dir` (created), each atomically.
void WriteEstimateFiles(const std::string& dir, const PopulationEstimate& estimate,
                        const EstimateOptions& options, const std::vector<std::string>& game_names);

/// An estimate read back from estimate.json's text (its posterior is not in the file, so
/// empty). Throws InputError naming `file` and the JSON pointer of what is wrong.
PopulationEstimate ParseEstimateJson(const std::string& text, const std::string& file);

}  // namespace gdch
