// The population of drivers that best explains a set of games: a mixture over model cells
// (a model and a type, or for a model of complete information a type profile) fitted by
// maximum likelihood with EM, a tremble so that no observation is impossible, percentile
// bootstrap intervals over games, and cells the data cannot tell apart reported as tied
// groups (docs/data.md, "Population estimate").
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/data/match_rate.h"
#include "core/data/observation_likelihood.h"

namespace gdch {

struct EstimateOptions {
  /// One mixture for every vehicle (false) or one per role, the turner's and the other's.
  bool separate_roles = false;
  /// Fit the tremble (in [kMinTremble, kMaxTremble]) or use `tremble`.
  bool fit_tremble = true;
  double tremble = 0.01;
  /// Bootstrap resamples of the games (0: no intervals).
  int bootstrap_resamples = 200;
  uint64_t seed = 1;
  /// EM stops when an iteration gains less than this in log-likelihood, or after
  /// max_iterations (then `converged` is false).
  double tolerance = 1e-9;
  int max_iterations = 20000;
  /// Threads for the bootstrap resamples and the single-model fits (0: one per core); the
  /// results do not depend on it.
  int threads = 0;
};

/// "shared" or "separate" into options.separate_roles; false for anything else.
bool ParseEstimateRoles(const std::string& text, EstimateOptions* options);
/// "fit", or a probability in [0, 1) (the tremble given), into options; false otherwise.
bool ParseTremble(const std::string& text, EstimateOptions* options);

/// The bounds of a fitted tremble.
inline constexpr double kMinTremble = 1e-6, kMaxTremble = 0.5;

/// Cells of one role that give every observation of the role the same probability: the data
/// cannot split weight between them, so they share one weight.
struct CellGroup {
  std::vector<int> cells;  // indices into PopulationEstimate::cells, increasing
  double weight = 0.0;
  /// 95 % percentile bootstrap interval of the weight (the weight itself without resamples).
  double ci_low = 0.0, ci_high = 0.0;
};

/// The weight of one model in a role: its groups' weights summed (groups holding cells of
/// several models are not counted to any model; `tied` sums them).
struct ModelWeight {
  std::string model;
  double weight = 0.0, ci_low = 0.0, ci_high = 0.0;
};

/// One role's mixture.
struct RoleMixture {
  std::string role;  // "all", or "turner" and "other"
  int vehicles = 0;  // observed vehicles of the role (the estimate's units)
  std::vector<CellGroup> groups;
  std::vector<ModelWeight> models;  // in the order of the models given
  double tied_across_models = 0.0;
  double log_likelihood = 0.0;
  int iterations = 0;
  bool converged = false;
};

/// A fit of one model alone (its own cells), compared with the mixture of all.
struct ModelFit {
  std::string model;
  double tremble = 0.0;
  double log_likelihood = 0.0;
  int parameters = 0;
  double aic = 0.0, bic = 0.0;
};

/// One observed vehicle's posterior over its role's groups.
struct VehiclePosterior {
  size_t game = 0;  // index into the games given
  int vehicle = 0;
  int role = 0;  // index into PopulationEstimate::roles
  std::vector<double> groups;
};

struct PopulationEstimate {
  std::vector<std::string> models;  // labels, as given
  std::vector<double> type_grid;
  std::vector<LikelihoodCell> cells;
  std::vector<RoleMixture> roles;
  double tremble = 0.0;
  bool tremble_fitted = false;
  int games = 0;
  /// Log-likelihood of the whole mixture (every role), its free parameters (each role's
  /// groups less one, and the tremble when fitted), AIC = 2k - 2 LL and BIC = k ln(n) - 2 LL
  /// with n the observed vehicles.
  double log_likelihood = 0.0;
  int parameters = 0;
  double aic = 0.0, bic = 0.0;
  std::vector<ModelFit> single_models;
  std::vector<VehiclePosterior> posterior;
  int bootstrap_resamples = 0;
};

/// The models an estimate fits, from the names given: a model named without options whose
/// model has estimate variants (BehaviourModel::estimate_variants: impatient's patience) is
/// one cell model per variant ("impatient:patience=1", ...), for games of at most `levels`
/// decision levels; every other name stays as it is.
std::vector<std::string> ExpandEstimateModels(const std::vector<std::string>& names,
                                              const ModelRegistry& registry, int levels);

/// A whole estimate of games: each solved once for the match rate and the likelihoods
/// (`match`'s options, its models replaced by ExpandEstimateModels of `models`), then
/// EstimatePopulation over the games not dropped.
struct EstimateRun {
  MatchRun match;
  MatchOptions match_options;  // as run: the expanded models, likelihoods on
  std::vector<std::string> game_names;  // of the estimate's games, in its order
  PopulationEstimate estimate;
};
/// Throws InputError when the games' type grids differ (the cells are one grid's types) or
/// there is no game, std::runtime_error when no game could be estimated. `progress` and
/// `cancel` as MatchGames'; a cancelled run estimates the games finished.
EstimateRun EstimateGames(const std::vector<Scenario>& games, const std::vector<std::string>& models,
                          MatchOptions match, const EstimateOptions& options, int threads,
                          const std::function<void(size_t)>& progress = {},
                          const std::atomic<bool>* cancel = nullptr);

/// "ac gamma=0.5", "sspe gamma=0.5/-1" (own / other).
std::string CellLabel(const PopulationEstimate& estimate, int cell);
/// The group's first cell's label, with "(+N tied)" when it has more.
std::string GroupLabel(const PopulationEstimate& estimate, const CellGroup& group);

/// Fits the mixture to the games' likelihoods (ObservationLikelihoods over `cells`, which
/// LikelihoodCells listed for `models` on `type_grid`). Games whose vehicles have no
/// observed level add nothing. Deterministic in options.seed.
PopulationEstimate EstimatePopulation(const std::vector<GameLikelihoods>& games,
                                      const std::vector<std::string>& models,
                                      const std::vector<LikelihoodCell>& cells,
                                      const std::vector<double>& type_grid,
                                      const EstimateOptions& options);

}  // namespace gdch
