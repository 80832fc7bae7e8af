#include "core/data/population_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <random>
#include <stdexcept>

#include "core/base/input_error.h"
#include "core/base/parallel_for.h"
#include "core/model/model_spec.h"
#include "core/data/text_table.h"

namespace gdch {
namespace {

// [SECTION] the data of one role: tied cells grouped, vehicles with equal rows merged

// one observed vehicle
struct Unit {
  size_t game = 0;
  int vehicle = 0;
  int role = 0;
  const VehicleLikelihoods* likelihoods = nullptr;
};

// probabilities compared for ties and merged rows at this resolution (they are ratios of
// small counts, or QLk's exponentials, far apart at this scale unless equal)
int64_t Quantized(double p) { return std::llround(p * 1e12); }

struct RoleData {
  std::vector<size_t> units;              // indices into the units
  std::vector<std::vector<int>> groups;   // cells of each group
  // distinct rows: a vehicle's chance and each group's probabilities, level by level
  std::vector<std::vector<double>> row_chance;
  std::vector<std::vector<std::vector<double>>> row_p;  // [row][group][level]
  std::vector<int> unit_row;                           // per unit of the role
  std::vector<double> counts;                          // vehicles per row
};

RoleData BuildRole(const std::vector<Unit>& units, int role, const std::vector<int>& cells) {
  RoleData d;
  for (size_t u = 0; u < units.size(); ++u)
    if (units[u].role == role) d.units.push_back(u);
  // cells whose probabilities agree on every observation of the role are one group
  std::map<std::vector<int64_t>, int> group_of;
  for (int c : cells) {
    std::vector<int64_t> key;
    for (size_t u : d.units)
      for (double p : units[u].likelihoods->probability[size_t(c)]) key.push_back(Quantized(p));
    const auto [it, fresh] = group_of.emplace(key, static_cast<int>(d.groups.size()));
    if (fresh) d.groups.emplace_back();
    d.groups[size_t(it->second)].push_back(c);
  }
  // vehicles whose rows agree are one row with a count
  std::map<std::vector<int64_t>, int> row_of;
  for (size_t u : d.units) {
    const VehicleLikelihoods& v = *units[u].likelihoods;
    std::vector<int64_t> key;
    for (double c : v.chance) key.push_back(Quantized(c));
    for (const std::vector<int>& g : d.groups) {
      key.push_back(-1);
      for (double p : v.probability[size_t(g.front())]) key.push_back(Quantized(p));
    }
    const auto [it, fresh] = row_of.emplace(key, static_cast<int>(d.row_chance.size()));
    if (fresh) {
      d.row_chance.push_back(v.chance);
      std::vector<std::vector<double>> p;
      for (const std::vector<int>& g : d.groups) p.push_back(v.probability[size_t(g.front())]);
      d.row_p.push_back(std::move(p));
      d.counts.push_back(0.0);
    }
    d.unit_row.push_back(it->second);
    d.counts[size_t(it->second)] += 1.0;
  }
  return d;
}

// [SECTION] EM

// L[row * groups + g]: the probability of the row's observations under group g, trembling
std::vector<double> RowLikelihoods(const RoleData& d, double tremble) {
  const size_t groups = d.groups.size();
  std::vector<double> L(d.row_p.size() * groups);
  for (size_t r = 0; r < d.row_p.size(); ++r)
    for (size_t g = 0; g < groups; ++g) {
      double l = 1.0;
      for (size_t k = 0; k < d.row_chance[r].size(); ++k)
        l *= (1.0 - tremble) * d.row_p[r][g][k] + tremble * d.row_chance[r][k];
      L[r * groups + g] = l;
    }
  return L;
}

struct EmResult {
  double log_likelihood = 0.0;
  int iterations = 0;
  bool converged = false;
};

double LogLikelihood(const std::vector<double>& L, const std::vector<double>& counts,
                     const std::vector<double>& w) {
  const size_t groups = w.size();
  double ll = 0.0;
  for (size_t r = 0; r < counts.size(); ++r) {
    if (counts[r] == 0.0) continue;
    double s = 0.0;
    for (size_t g = 0; g < groups; ++g) s += w[g] * L[r * groups + g];
    ll += counts[r] * std::log(s);
  }
  return ll;
}

// one EM step from w into next: each group's share of the rows' posterior mass
void EmStep(const std::vector<double>& L, const std::vector<double>& counts, double total,
            const std::vector<double>& w, std::vector<double>& next) {
  const size_t groups = w.size();
  std::fill(next.begin(), next.end(), 0.0);
  for (size_t r = 0; r < counts.size(); ++r) {
    if (counts[r] == 0.0) continue;
    const double* row = &L[r * groups];
    double s = 0.0;
    for (size_t g = 0; g < groups; ++g) s += w[g] * row[g];
    const double scale = counts[r] / s;
    for (size_t g = 0; g < groups; ++g) next[g] += w[g] * row[g] * scale;
  }
  for (size_t g = 0; g < groups; ++g) next[g] /= total;
}

// EM from the weights in `w` (updated in place) on rows with multiplicities `counts`,
// accelerated by SQUAREM (Varadhan and Roland 2008, scheme S3): from two EM steps it
// extrapolates along their direction, keeps the extrapolation only when it does not lower
// the log-likelihood, and takes one EM step from it; so every iteration is at least as good
// as two plain EM steps and the fixed point is EM's
EmResult RunEm(const std::vector<double>& L, const std::vector<double>& counts,
               std::vector<double>& w, const EstimateOptions& options) {
  const size_t groups = w.size();
  double total = 0.0;
  for (double c : counts) total += c;
  EmResult out;
  if (groups == 0 || total == 0.0) {
    out.converged = true;
    return out;
  }
  std::vector<double> w1(groups), w2(groups), x(groups), next(groups);
  double ll = LogLikelihood(L, counts, w);
  for (out.iterations = 0; out.iterations < options.max_iterations;) {
    EmStep(L, counts, total, w, w1);
    EmStep(L, counts, total, w1, w2);
    double rr = 0.0, vv = 0.0;
    for (size_t g = 0; g < groups; ++g) {
      const double r = w1[g] - w[g], v = w2[g] - 2.0 * w1[g] + w[g];
      rr += r * r;
      vv += v * v;
    }
    double ll2 = LogLikelihood(L, counts, w2);
    const std::vector<double>* best = &w2;
    if (vv > 0.0) {
      const double alpha = -std::sqrt(rr / vv);
      // the extrapolation, kept on the simplex
      double sum = 0.0;
      for (size_t g = 0; g < groups; ++g) {
        const double r = w1[g] - w[g], v = w2[g] - 2.0 * w1[g] + w[g];
        x[g] = std::max(0.0, w[g] - 2.0 * alpha * r + alpha * alpha * v);
        sum += x[g];
      }
      if (sum > 0.0) {
        for (double& v : x) v /= sum;
        EmStep(L, counts, total, x, next);
        const double ll_next = LogLikelihood(L, counts, next);
        if (ll_next >= ll2) {
          ll2 = ll_next;
          best = &next;
        }
      }
    }
    w = *best;
    ++out.iterations;
    const double gain = ll2 - ll;
    ll = ll2;
    if (gain < options.tolerance) {
      out.converged = true;
      break;
    }
  }
  out.log_likelihood = ll;
  return out;
}

// [SECTION] the tremble: golden-section search of the profile log-likelihood in log(tremble)

struct RoleFitState {
  RoleData data;
  std::vector<double> weights;
  EmResult em;
};

double FitAt(std::vector<RoleFitState>& roles, double tremble, const EstimateOptions& options) {
  double ll = 0.0;
  for (RoleFitState& r : roles) {
    r.em = RunEm(RowLikelihoods(r.data, tremble), r.data.counts, r.weights, options);
    ll += r.em.log_likelihood;
  }
  return ll;
}

void StartUniform(std::vector<RoleFitState>& roles) {
  for (RoleFitState& r : roles)
    r.weights.assign(r.data.groups.size(), r.data.groups.empty() ? 0.0 : 1.0 / r.data.groups.size());
}

// golden-section steps: each narrows log(tremble) by 0.618, so 24 leave 13.1 x 0.618^24 = 1.2e-4,
// a relative precision of 1e-4 on the tremble
constexpr int kGoldenSteps = 24;

// the tremble maximizing the profile log-likelihood (each evaluation EM from the last
// evaluation's weights), and the fit at it from uniform weights
double FitTremble(std::vector<RoleFitState>& roles, const EstimateOptions& options) {
  if (!options.fit_tremble) {
    StartUniform(roles);
    FitAt(roles, options.tremble, options);
    return options.tremble;
  }
  StartUniform(roles);
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = std::log(kMinTremble), b = std::log(kMaxTremble);
  double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
  double f1 = FitAt(roles, std::exp(x1), options), f2 = FitAt(roles, std::exp(x2), options);
  for (int step = 0; step < kGoldenSteps; ++step) {
    if (f1 >= f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - phi * (b - a);
      f1 = FitAt(roles, std::exp(x1), options);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + phi * (b - a);
      f2 = FitAt(roles, std::exp(x2), options);
    }
  }
  const double tremble = std::exp(0.5 * (a + b));
  StartUniform(roles);
  FitAt(roles, tremble, options);
  return tremble;
}

// percentile (nearest rank) of sorted values
double Rank(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t r = static_cast<size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, r == 0 ? 0 : r - 1)];
}

// a resample's seed: the estimate's seed and the resample's index mixed (SplitMix64's finalizer)
uint64_t ResampleSeed(uint64_t seed, size_t resample) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * (uint64_t(resample) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::vector<Unit> UnitsOf(const std::vector<GameLikelihoods>& games, bool separate_roles) {
  std::vector<Unit> units;
  for (size_t g = 0; g < games.size(); ++g)
    for (const VehicleLikelihoods& v : games[g].vehicles)
      if (!v.levels.empty()) units.push_back({g, v.vehicle, separate_roles ? v.vehicle : 0, &v});
  return units;
}

int FreeParameters(const std::vector<RoleFitState>& roles, bool fitted) {
  int k = fitted ? 1 : 0;
  for (const RoleFitState& r : roles)
    if (!r.data.units.empty()) k += static_cast<int>(r.data.groups.size()) - 1;
  return k;
}

}  // namespace

bool ParseEstimateRoles(const std::string& text, EstimateOptions* options) {
  if (text != "shared" && text != "separate") return false;
  options->separate_roles = text == "separate";
  return true;
}

bool ParseTremble(const std::string& text, EstimateOptions* options) {
  if (text == "fit") {
    options->fit_tremble = true;
    return true;
  }
  char* end = nullptr;
  const double e = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end || !(e >= 0.0 && e < 1.0)) return false;
  options->fit_tremble = false;
  options->tremble = e;
  return true;
}

std::vector<std::string> ExpandEstimateModels(const std::vector<std::string>& names,
                                              const ModelRegistry& registry, int levels) {
  std::vector<std::string> out;
  for (const std::string& name : names) {
    const BehaviourModel* model = registry.Find(name);
    const std::vector<std::string> variants = model ? model->estimate_variants(levels) : std::vector<std::string>{};
    if (variants.empty()) out.push_back(name);
    for (const std::string& v : variants) out.push_back(name + ":" + v);
  }
  return out;
}

EstimateRun EstimateGames(const std::vector<Scenario>& games, const std::vector<std::string>& models,
                          MatchOptions match, const EstimateOptions& options, int threads,
                          const std::function<void(size_t)>& progress, const std::atomic<bool>* cancel) {
  if (games.empty()) throw InputError("games", "no games to estimate");
  const ModelRegistry registry = BuiltinModels();
  int levels = 1;
  for (const Scenario& g : games)
    levels = std::max(levels, static_cast<int>(std::lround(g.game.dt_h_s / g.game.dt_p_s)));
  // one type grid for every game: the cells are its types
  const std::vector<double>& grid = games.front().game.type_grid;
  for (const Scenario& g : games)
    if (g.game.type_grid != grid)
      throw InputError(g.name, "its type grid differs from the first game's; an estimate needs one grid");
  EstimateRun run;
  match.models = ExpandEstimateModels(models, registry, levels);
  match.likelihoods = true;
  run.match_options = match;
  run.match = MatchGames(games, match, threads, progress, cancel);
  std::vector<GameLikelihoods> likelihoods;
  for (const GameMatch& g : run.match.results)
    if (!g.dropped) {
      likelihoods.push_back(g.likelihoods);
      run.game_names.push_back(g.game);
    }
  if (likelihoods.empty()) throw std::runtime_error("no game could be estimated");
  std::vector<ModelSpec> specs;
  for (const std::string& m : match.models) specs.push_back(ParseModelSpec(m, registry, "models"));
  EstimateOptions o = options;
  if (o.threads == 0) o.threads = threads;
  run.estimate = EstimatePopulation(likelihoods, match.models,
                                    LikelihoodCells(specs, registry, static_cast<int>(grid.size())), grid, o);
  return run;
}

std::string CellLabel(const PopulationEstimate& e, int cell) {
  const LikelihoodCell& c = e.cells[size_t(cell)];
  std::string label = e.models[size_t(c.model)] + " gamma=" + TextTable::Num(e.type_grid[size_t(c.own_type)]);
  if (c.other_type >= 0) label += "/" + TextTable::Num(e.type_grid[size_t(c.other_type)]);
  return label;
}

std::string GroupLabel(const PopulationEstimate& e, const CellGroup& g) {
  std::string label = CellLabel(e, g.cells.front());
  if (g.cells.size() > 1) label += " (+" + std::to_string(g.cells.size() - 1) + " tied)";
  return label;
}

namespace {

// [SECTION] the estimate's parts

// the fitted roles' mixtures, log-likelihood and criteria into `e`
void RecordFit(const std::vector<RoleFitState>& fit, const EstimateOptions& options, double vehicles,
               PopulationEstimate& e) {
  for (size_t r = 0; r < fit.size(); ++r) {
    const RoleFitState& s = fit[r];
    RoleMixture m;
    m.role = !options.separate_roles ? "all" : r == 0 ? "turner" : "other";
    m.vehicles = static_cast<int>(s.data.units.size());
    for (size_t g = 0; g < s.data.groups.size(); ++g)
      m.groups.push_back({s.data.groups[g], s.weights[g], s.weights[g], s.weights[g]});
    m.log_likelihood = s.em.log_likelihood;
    m.iterations = s.em.iterations;
    m.converged = s.em.converged;
    e.log_likelihood += m.log_likelihood;
    e.roles.push_back(std::move(m));
  }
  e.parameters = FreeParameters(fit, options.fit_tremble);
  e.aic = 2.0 * e.parameters - 2.0 * e.log_likelihood;
  e.bic = e.parameters * std::log(std::max(1.0, vehicles)) - 2.0 * e.log_likelihood;
}

// each model's weight in a role: the groups all of whose cells are that model's; the last
// entry the groups tying cells of several models
std::vector<double> ModelWeights(const RoleFitState& s, const std::vector<LikelihoodCell>& cells, size_t models,
                                 const std::vector<double>& w) {
  std::vector<double> out(models + 1, 0.0);
  for (size_t g = 0; g < s.data.groups.size(); ++g) {
    const std::vector<int>& group = s.data.groups[g];
    int m = cells[size_t(group.front())].model;
    for (int c : group)
      if (cells[size_t(c)].model != m) m = -1;
    out[m < 0 ? models : size_t(m)] += w[g];
  }
  return out;
}

// every observed vehicle's posterior over its role's groups, by game and vehicle
std::vector<VehiclePosterior> Posteriors(const std::vector<RoleFitState>& fit, const std::vector<Unit>& units,
                                         double tremble) {
  std::vector<VehiclePosterior> out;
  for (size_t r = 0; r < fit.size(); ++r) {
    const RoleFitState& s = fit[r];
    const std::vector<double> L = RowLikelihoods(s.data, tremble);
    const size_t groups = s.data.groups.size();
    for (size_t k = 0; k < s.data.units.size(); ++k) {
      const Unit& u = units[s.data.units[k]];
      const double* row = &L[size_t(s.data.unit_row[k]) * groups];
      double sum = 0.0;
      for (size_t g = 0; g < groups; ++g) sum += s.weights[g] * row[g];
      VehiclePosterior p{u.game, u.vehicle, static_cast<int>(r), std::vector<double>(groups)};
      for (size_t g = 0; g < groups; ++g) p.groups[g] = s.weights[g] * row[g] / sum;
      out.push_back(std::move(p));
    }
  }
  std::sort(out.begin(), out.end(), [](const VehiclePosterior& a, const VehiclePosterior& b) {
    return a.game != b.game ? a.game < b.game : a.vehicle < b.vehicle;
  });
  return out;
}

// the weights of every bootstrap resample of the games: draws[role][b] the groups' weights,
// then (after the groups) the models' (ModelWeights); the tremble held at its fit, EM from
// the fitted weights
using Draws = std::vector<std::vector<std::vector<double>>>;
void Bootstrap(const std::vector<RoleFitState>& fit, const std::vector<Unit>& units, size_t games,
               const std::vector<LikelihoodCell>& cells, size_t models, double tremble,
               const EstimateOptions& options, Draws* groups, Draws* model_draws) {
  const size_t roles = fit.size(), resamples = size_t(options.bootstrap_resamples);
  groups->assign(roles, std::vector<std::vector<double>>(resamples));
  model_draws->assign(roles, std::vector<std::vector<double>>(resamples));
  if (resamples == 0 || games == 0) {
    groups->assign(roles, {});
    model_draws->assign(roles, {});
    return;
  }
  // each game's rows per role
  std::vector<std::vector<std::pair<size_t, int>>> game_rows(games);  // (role, row)
  for (size_t r = 0; r < roles; ++r)
    for (size_t k = 0; k < fit[r].data.units.size(); ++k)
      game_rows[units[fit[r].data.units[k]].game].push_back({r, fit[r].data.unit_row[k]});
  std::vector<std::vector<double>> L(roles);
  for (size_t r = 0; r < roles; ++r) L[r] = RowLikelihoods(fit[r].data, tremble);
  // resample b draws from a generator of its own, seeded from the seed and b, so the
  // intervals do not depend on the threads
  ParallelFor(resamples, options.threads, [&](size_t b, int) {
    std::mt19937_64 rng(ResampleSeed(options.seed, b));
    std::uniform_int_distribution<size_t> pick(0, games - 1);
    std::vector<std::vector<double>> counts(roles);
    for (size_t r = 0; r < roles; ++r) counts[r].assign(fit[r].data.counts.size(), 0.0);
    for (size_t d = 0; d < games; ++d)
      for (const auto& [r, row] : game_rows[pick(rng)]) counts[r][size_t(row)] += 1.0;
    for (size_t r = 0; r < roles; ++r) {
      std::vector<double> w = fit[r].weights;
      RunEm(L[r], counts[r], w, options);
      (*model_draws)[r][b] = ModelWeights(fit[r], cells, models, w);
      (*groups)[r][b] = std::move(w);
    }
  });
}

// entry k of every draw, its 95 % interval (the value itself without draws)
void Interval(const std::vector<std::vector<double>>& draws, size_t k, double value, double* low, double* high) {
  *low = *high = value;
  if (draws.empty()) return;
  std::vector<double> v;
  for (const std::vector<double>& d : draws) v.push_back(d[k]);
  *low = Rank(v, 0.025);
  *high = Rank(v, 0.975);
}

// each model alone: its own cells, its own tremble fitted the same way
std::vector<ModelFit> SingleModelFits(const std::vector<Unit>& units, int roles, const std::vector<std::string>& models,
                                      const std::vector<LikelihoodCell>& cells, const EstimateOptions& options) {
  std::vector<ModelFit> out(models.size());
  const double n = static_cast<double>(units.size());
  ParallelFor(models.size(), options.threads, [&](size_t k, int) {
    std::vector<int> own;
    for (size_t c = 0; c < cells.size(); ++c)
      if (cells[c].model == static_cast<int>(k)) own.push_back(static_cast<int>(c));
    std::vector<RoleFitState> alone(static_cast<size_t>(roles));
    for (int r = 0; r < roles; ++r) alone[size_t(r)].data = BuildRole(units, r, own);
    ModelFit& f = out[k];
    f.model = models[k];
    f.tremble = FitTremble(alone, options);
    for (const RoleFitState& s : alone) f.log_likelihood += s.em.log_likelihood;
    f.parameters = FreeParameters(alone, options.fit_tremble);
    f.aic = 2.0 * f.parameters - 2.0 * f.log_likelihood;
    f.bic = f.parameters * std::log(std::max(1.0, n)) - 2.0 * f.log_likelihood;
  });
  return out;
}

}  // namespace

PopulationEstimate EstimatePopulation(const std::vector<GameLikelihoods>& games,
                                      const std::vector<std::string>& models,
                                      const std::vector<LikelihoodCell>& cells,
                                      const std::vector<double>& type_grid,
                                      const EstimateOptions& options) {
  for (const GameLikelihoods& g : games)
    for (const VehicleLikelihoods& v : g.vehicles)
      if (v.probability.size() != cells.size())
        throw std::invalid_argument("EstimatePopulation: game " + g.game +
                                    " has likelihoods of another list of cells");
  PopulationEstimate e;
  e.models = models;
  e.type_grid = type_grid;
  e.cells = cells;
  e.games = static_cast<int>(games.size());
  e.bootstrap_resamples = options.bootstrap_resamples;
  const std::vector<Unit> units = UnitsOf(games, options.separate_roles);
  const int roles = options.separate_roles ? 2 : 1;
  std::vector<int> all(cells.size());
  for (size_t c = 0; c < cells.size(); ++c) all[c] = static_cast<int>(c);

  // the mixture of every cell, then the posteriors and the intervals around it
  std::vector<RoleFitState> fit(static_cast<size_t>(roles));
  for (int r = 0; r < roles; ++r) fit[size_t(r)].data = BuildRole(units, r, all);
  e.tremble = FitTremble(fit, options);
  e.tremble_fitted = options.fit_tremble;
  RecordFit(fit, options, static_cast<double>(units.size()), e);
  e.posterior = Posteriors(fit, units, e.tremble);
  Draws group_draws, model_draws;
  Bootstrap(fit, units, games.size(), cells, models.size(), e.tremble, options, &group_draws, &model_draws);
  for (size_t r = 0; r < fit.size(); ++r) {
    RoleMixture& m = e.roles[r];
    for (size_t g = 0; g < m.groups.size(); ++g)
      Interval(group_draws[r], g, m.groups[g].weight, &m.groups[g].ci_low, &m.groups[g].ci_high);
    const std::vector<double> mw = ModelWeights(fit[r], cells, models.size(), fit[r].weights);
    for (size_t k = 0; k < models.size(); ++k) {
      ModelWeight w{models[k], mw[k], mw[k], mw[k]};
      Interval(model_draws[r], k, mw[k], &w.ci_low, &w.ci_high);
      m.models.push_back(w);
    }
    m.tied_across_models = mw[models.size()];
  }
  e.single_models = SingleModelFits(units, roles, models, cells, options);
  return e;
}

}  // namespace gdch
