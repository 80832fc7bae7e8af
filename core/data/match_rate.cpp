#include "core/model/model_spec.h"
#include "core/data/match_rate.h"

#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "core/base/bootstrap.h"
#include "core/base/input_error.h"
#include "core/base/parallel_for.h"
#include "core/check/scenario_check.h"
#include "core/data/observation_likelihood.h"
#include "core/data/observed_play.h"
#include "core/model/model_options.h"
#include "core/model/solve_play.h"
#include "core/model/solve_session.h"

namespace gdch {

namespace {

using LevelOutcomes = std::vector<LevelOutcome>;
constexpr LevelOutcome kMiss = LevelOutcome::kMiss, kHit = LevelOutcome::kHit,
                       kNoObservation = LevelOutcome::kNoObservation;

// does the vehicle's solution at each observed level hold its observed maneuver? With
// `every_level` false the levels after the first miss are not solved (left as misses)
LevelOutcomes VehicleOutcomes(SolveSession& session, const std::string& model,
                              const ModelOptions& model_options, const ObservedJointPlay& joint,
                              int vehicle, const std::vector<double>& types,
                              const MatchOptions& options, bool every_level) {
  const VehicleLattice& lattice = session.tree().lattice(vehicle);
  ModelQuery query;
  query.vehicle = vehicle;
  query.types = types;
  query.options = model_options;
  LevelOutcomes out(static_cast<size_t>(joint.levels()), kMiss);
  const ObservedPlay& play = joint.plays[static_cast<size_t>(vehicle)];
  for (int k = 0; k < joint.levels(); ++k) {
    bool allowed[2];
    if (!AllowedManeuvers(lattice, play, k, options.ambiguity, allowed)) {
      out[static_cast<size_t>(k)] = kNoObservation;
      continue;
    }
    const Solution sol = session.Solve(model, query, k, joint.nodes[static_cast<size_t>(k)]);
    bool ok = false;
    if (sol.mixed) {
      for (int m = 0; m < 2; ++m)
        if (allowed[m] &&
            sol.ManeuverProbability(lattice, m == 0 ? Maneuver::kWait : Maneuver::kProceed) >=
                options.mixed_threshold - 1e-12)
          ok = true;
    } else {
      for (int t : sol.trajectories)
        if (allowed[lattice.trajectories()[static_cast<size_t>(t)].maneuver == Maneuver::kWait ? 0
                                                                                               : 1])
          ok = true;
    }
    out[static_cast<size_t>(k)] = ok ? kHit : kMiss;
    if (!ok && !every_level) break;
  }
  return out;
}

// every observed level a hit (the levels that are no observation left out)
bool AllHit(const LevelOutcomes& levels) {
  for (LevelOutcome o : levels)
    if (o == kMiss) return false;
  return true;
}

double Mean(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

}  // namespace

const char* MatchCountingName(MatchCounting counting) {
  switch (counting) {
    case MatchCounting::kGame:
      return "game";
    case MatchCounting::kVehicle:
      return "vehicle";
    case MatchCounting::kDecision:
      return "decision";
  }
  return "game";
}

bool ParseMatchCounting(const std::string& name, MatchCounting* counting) {
  for (MatchCounting c : {MatchCounting::kGame, MatchCounting::kVehicle, MatchCounting::kDecision})
    if (name == MatchCountingName(c)) {
      *counting = c;
      return true;
    }
  return false;
}

const char* AmbiguityRuleName(AmbiguityRule rule) {
  switch (rule) {
    case AmbiguityRule::kLenient:
      return "lenient";
    case AmbiguityRule::kStrict:
      return "strict";
    case AmbiguityRule::kDrop:
      return "drop";
  }
  return "lenient";
}

bool ParseAmbiguityRule(const std::string& name, AmbiguityRule* rule) {
  for (AmbiguityRule r : {AmbiguityRule::kLenient, AmbiguityRule::kStrict, AmbiguityRule::kDrop})
    if (name == AmbiguityRuleName(r)) {
      *rule = r;
      return true;
    }
  return false;
}

namespace {

// a model of incomplete information is solved once per own type
using MatchTable = OutcomeTable;

MatchTable MatchesOverTypes(SolveSession& session, const BehaviourModel& model, const ModelOptions& model_options,
                            const ObservedJointPlay& joint, const std::vector<double>& grid,
                            const MatchOptions& options) {
  const std::string& name = model.name();
  const size_t n = grid.size();
  const bool every_level = options.counting == MatchCounting::kDecision;
  MatchTable matches(2, std::vector<std::vector<LevelOutcomes>>(n, std::vector<LevelOutcomes>(n)));
  for (int v = 0; v < 2; ++v) {
    if (!model.complete_information()) {
      // the solution reads only the own type: one solve per own type
      for (size_t g = 0; g < n; ++g) {
        const LevelOutcomes o = VehicleOutcomes(session, name, model_options, joint, v,
                                                {grid[g], grid[g]}, options, every_level);
        for (size_t h = 0; h < n; ++h) matches[v][v == 0 ? g : h][v == 0 ? h : g] = o;
      }
    } else {
      for (size_t a = 0; a < n; ++a)
        for (size_t b = 0; b < n; ++b)
          matches[v][a][b] = VehicleOutcomes(session, name, model_options, joint, v,
                                             {grid[a], grid[b]}, options, every_level);
    }
  }
  return matches;
}

// the outcome table of the model whose cells start at `first_cell`, from its solutions'
// maneuver probabilities: a level matches when an allowed maneuver is in the set, or for a
// mixed solution has at least the threshold's probability (what VehicleOutcomes decides)
MatchTable OutcomesFromChances(const GameLikelihoods& likelihoods, const CellChances& chances,
                               size_t first_cell, bool complete, size_t n, int levels,
                               const MatchOptions& options) {
  MatchTable matches(2, std::vector<std::vector<LevelOutcomes>>(n, std::vector<LevelOutcomes>(n)));
  for (int v = 0; v < 2; ++v) {
    const VehicleLikelihoods& vl = likelihoods.vehicles[size_t(v)];
    for (size_t a = 0; a < n; ++a)
      for (size_t b = 0; b < n; ++b) {
        const size_t own = v == 0 ? a : b, other = v == 0 ? b : a;
        const size_t cell = first_cell + (complete ? own * n + other : own);
        LevelOutcomes o(size_t(levels), kNoObservation);
        for (size_t l = 0; l < vl.levels.size(); ++l) {
          const ManeuverChance& c = chances[cell][size_t(v)][l];
          const double floor = c.mixed ? options.mixed_threshold - 1e-12 : 1e-300;
          const bool hit = (vl.allowed[l][0] && c.wait >= floor) || (vl.allowed[l][1] && c.proceed >= floor);
          o[size_t(vl.levels[l])] = hit ? kHit : kMiss;
        }
        matches[size_t(v)][a][b] = std::move(o);
      }
  }
  return matches;
}

// kDecision: each observation matched by some combination; the share matched, and each
// vehicle's mean over its matched observations of the mean own type matching them
void CountDecisions(const MatchTable& matches, const std::vector<double>& grid, int levels,
                    ModelMatch* mm) {
  const size_t n = grid.size();
  int observations = 0, matched = 0;
  for (int v = 0; v < 2; ++v) {
    std::vector<double> level_types;
    bool all = true;
    for (int k = 0; k < levels; ++k) {
      if (matches[v][0][0][static_cast<size_t>(k)] == kNoObservation) continue;
      ++observations;
      std::vector<double> types;
      for (size_t a = 0; a < n; ++a)
        for (size_t b = 0; b < n; ++b)
          if (matches[v][a][b][static_cast<size_t>(k)] == kHit) types.push_back(grid[v == 0 ? a : b]);
      if (types.empty()) {
        all = false;
        continue;
      }
      ++matched;
      level_types.push_back(Mean(types));
    }
    mm->vehicle_matched[static_cast<size_t>(v)] = all;
    mm->mean_matched_type[static_cast<size_t>(v)] = Mean(level_types);
  }
  mm->score = observations > 0 ? static_cast<double>(matched) / observations : 0.0;
}

// the model's score on the game, counted as the options say, and each vehicle's mean
// matched type
}  // namespace

ModelMatch CountModelMatch(const std::string& name, const OutcomeTable& matches,
                           const std::vector<double>& grid, MatchCounting counting) {
  const int levels = grid.empty() ? 0 : static_cast<int>(matches[0][0][0].size());
  ModelMatch mm;
  mm.model = name;
  mm.vehicle_matched.assign(2, false);
  mm.mean_matched_type.assign(2, std::numeric_limits<double>::quiet_NaN());
  const size_t n = grid.size();
  std::vector<double> types[2];
  for (size_t a = 0; a < n; ++a)
    for (size_t b = 0; b < n; ++b) {
      const bool first = AllHit(matches[0][a][b]), second = AllHit(matches[1][a][b]);
      const bool both = first && second;
      if (both) ++mm.matching_combinations;
      if (counting == MatchCounting::kGame) {
        if (both) {
          types[0].push_back(grid[a]);
          types[1].push_back(grid[b]);
        }
      } else {
        if (first) types[0].push_back(grid[a]);
        if (second) types[1].push_back(grid[b]);
      }
    }
  if (counting == MatchCounting::kDecision) {
    CountDecisions(matches, grid, levels, &mm);
    return mm;
  }
  for (int v = 0; v < 2; ++v) {
    mm.vehicle_matched[static_cast<size_t>(v)] = !types[v].empty();
    mm.mean_matched_type[static_cast<size_t>(v)] = Mean(types[v]);
  }
  if (counting == MatchCounting::kGame)
    mm.score = mm.matching_combinations > 0 ? 1.0 : 0.0;
  else
    mm.score = 0.5 * (mm.vehicle_matched[0] ? 1 : 0) + 0.5 * (mm.vehicle_matched[1] ? 1 : 0);
  return mm;
}

double ModerateScore(const OutcomeTable& matches, const std::vector<double>& grid, MatchCounting counting) {
  std::vector<size_t> keep;
  std::vector<double> moderate;
  for (size_t k = 0; k < grid.size(); ++k)
    if (std::fabs(grid[k]) <= kModerateType + 1e-12) {
      keep.push_back(k);
      moderate.push_back(grid[k]);
    }
  if (keep.empty()) return 0.0;
  OutcomeTable cut(2, std::vector<std::vector<std::vector<LevelOutcome>>>(keep.size(), std::vector<std::vector<LevelOutcome>>(keep.size())));
  for (int v = 0; v < 2; ++v)
    for (size_t a = 0; a < keep.size(); ++a)
      for (size_t b = 0; b < keep.size(); ++b) cut[v][a][b] = matches[v][keep[a]][keep[b]];
  return CountModelMatch("", cut, moderate, counting).score;
}

GameMatch MatchGame(const Scenario& game, const MatchOptions& options, int tree_threads) {
  const std::optional<GameKind> kind = GameKindOf(game);
  if (!kind)
    throw InputError(
        "/vehicles",
        "not a turn game: expected two vehicles, the first on a left_turn or right_turn path");
  if (!game.observed)
    throw InputError("/observed",
                     "the game has no observed block (extract games with gdch extract)");
  CheckScenario(game);
  const GameTree tree(game, tree_threads);
  SolveSession session(tree);
  const ObservedJointPlay joint = ObserveInTree(tree, *game.observed, options.nearest);
  if (joint.levels() == 0)
    throw InputError("/observed", "no decision level is observed for both vehicles");
  GameMatch out;
  out.game = game.name;
  out.kind = *kind;
  out.levels = joint.levels();
  for (int v = 0; v < 2; ++v) {
    if (v) out.observed += ' ';
    std::string letters = ManeuverLetters(joint.plays[static_cast<size_t>(v)]);
    letters.resize(static_cast<size_t>(joint.levels()));
    out.observed += std::to_string(game.vehicles[static_cast<size_t>(v)].id) + ":" + letters;
  }
  // the observations, and whether the ambiguity rule leaves each vehicle some
  for (int v = 0; v < 2; ++v) {
    int kept = 0;
    for (int k = 0; k < joint.levels(); ++k) {
      const bool ambiguous = joint.plays[static_cast<size_t>(v)].ambiguous[static_cast<size_t>(k)];
      ++out.observations;
      out.ambiguous_levels += ambiguous ? 1 : 0;
      kept += ambiguous && options.ambiguity == AmbiguityRule::kDrop ? 0 : 1;
    }
    if (kept == 0) out.dropped = true;
  }
  if (out.dropped) return out;
  const std::vector<double>& grid = game.game.type_grid;
  // what the queries below read, solved ahead on this thread: the equilibria of every type
  // combination, level-k and robust for every own type together (sharing the last level's
  // edge reads and the work of like nodes), QLk's distributions; the results are the same
  std::vector<ModelSpec> specs;
  std::vector<std::vector<VehicleModel>> assignments;
  for (const std::string& name : options.models) {
    specs.push_back(ParseModelSpec(name, session.registry(), "--models"));
    assignments.push_back(std::vector<VehicleModel>(game.vehicles.size(),
                                                    VehicleModel{specs.back().model, specs.back().options}));
  }
  PrepareRuns(session, assignments, AllTypeCombinations(grid, tree.vehicle_count()), 1);
  // with the likelihoods, the outcomes follow from the same solves
  // (the cells model by model, as LikelihoodCells lists them: first_cell is each model's first)
  CellChances chances;
  if (options.likelihoods)
    out.likelihoods = ObservationLikelihoods(session, game.name, joint, specs, options.ambiguity, &chances);
  size_t first_cell = 0;
  for (size_t m = 0; m < options.models.size(); ++m) {
    const std::string& name = options.models[m];
    const ModelSpec& spec = specs[m];
    const BehaviourModel& model = *session.registry().Find(spec.model);
    const MatchTable matches =
        options.likelihoods
            ? OutcomesFromChances(out.likelihoods, chances, first_cell, model.complete_information(),
                                  grid.size(), joint.levels(), options)
            : MatchesOverTypes(session, model, spec.options, joint, grid, options);
    first_cell += (model.complete_information() ? grid.size() : 1) * grid.size();
    ModelMatch mm = CountModelMatch(name, matches, grid, options.counting);
    mm.moderate_score = ModerateScore(matches, grid, options.counting);
    out.models.push_back(std::move(mm));
  }
  return out;
}

MatchRun MatchGames(const std::vector<Scenario>& games, const MatchOptions& options, int threads,
                    const std::function<void(size_t)>& progress, const std::atomic<bool>* cancel) {
  threads = ThreadCount(threads);
  std::vector<std::optional<GameMatch>> slots(games.size());
  std::vector<std::string> errors(games.size());
  std::atomic<size_t> next{0};
  std::atomic<size_t> done{0};
  std::mutex mutex;
  auto worker = [&] {
    while (!(cancel && cancel->load())) {
      const size_t k = next.fetch_add(1);
      if (k >= games.size()) return;
      try {
        slots[k] = MatchGame(games[k], options, threads > 1 ? 1 : 0);
      } catch (const std::exception& e) {
        errors[k] = games[k].name + ": " + e.what();
      }
      const size_t d = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(mutex);
        progress(d);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  MatchRun run;
  run.cancelled = cancel && cancel->load();
  for (size_t k = 0; k < games.size(); ++k) {
    if (slots[k]) run.results.push_back(std::move(*slots[k]));
    if (!errors[k].empty()) run.errors.push_back(errors[k]);
  }
  return run;
}

std::vector<size_t> OneGamePerTurner(const std::vector<Scenario>& games) {
  std::set<std::string> seen;
  std::vector<size_t> kept;
  for (size_t k = 0; k < games.size(); ++k) {
    const std::string source = games[k].observed ? games[k].observed->source : games[k].name;
    // "... KIND T<turner> O<other> t<start>": the turner is everything before " O"
    const size_t other = source.rfind(" O");
    const size_t turner = source.rfind(" T", other);
    const std::string key = other != std::string::npos && turner != std::string::npos
                                ? source.substr(0, other)
                                : source + "#" + std::to_string(k);
    if (seen.insert(key).second) kept.push_back(k);
  }
  return kept;
}

AmbiguityShares AmbiguityOf(const std::vector<GameMatch>& results) {
  AmbiguityShares out;
  size_t games_with = 0;
  int64_t levels = 0, ambiguous = 0;
  for (const GameMatch& g : results) {
    games_with += g.ambiguous_levels > 0 ? 1 : 0;
    levels += g.observations;
    ambiguous += g.ambiguous_levels;
    out.dropped += g.dropped ? 1 : 0;
  }
  out.games = results.empty() ? 0.0 : static_cast<double>(games_with) / results.size();
  out.levels = levels == 0 ? 0.0 : static_cast<double>(ambiguous) / levels;
  return out;
}

namespace {

constexpr int kMatchBootstrapResamples = 2000;

}  // namespace

std::vector<MatchTableRow> SummarizeMatches(const std::vector<GameMatch>& results,
                                            const std::vector<std::string>& models) {
  std::vector<MatchTableRow> rows;
  for (const std::string& model : models)
    for (GameKind kind : {GameKind::kLeftTurn, GameKind::kRightTurn}) {
      MatchTableRow row;
      row.model = model;
      row.kind = kind;
      std::vector<double> all, role[2], scores, moderate;
      for (const GameMatch& g : results) {
        if (g.kind != kind) continue;
        for (const ModelMatch& m : g.models) {
          if (m.model != model) continue;
          ++row.games;
          row.score += m.score;
          scores.push_back(m.score);
          moderate.push_back(m.moderate_score);
          for (int v = 0; v < 2; ++v)
            if (m.vehicle_matched[static_cast<size_t>(v)]) {
              all.push_back(m.mean_matched_type[static_cast<size_t>(v)]);
              role[v].push_back(m.mean_matched_type[static_cast<size_t>(v)]);
            }
        }
      }
      row.rate = row.games ? row.score / row.games : std::numeric_limits<double>::quiet_NaN();
      // over the games, seeded from what the interval is of
      std::mt19937_64 rng(SeedFromText(model + "\n" + GameKindName(kind)));
      const ConfidenceInterval ci = BootstrapMeanInterval(scores, rng, kMatchBootstrapResamples);
      row.rate_ci_low = row.games ? ci.low : std::numeric_limits<double>::quiet_NaN();
      row.rate_ci_high = row.games ? ci.high : std::numeric_limits<double>::quiet_NaN();
      const ConfidenceInterval mci = BootstrapMeanInterval(moderate, rng, kMatchBootstrapResamples);
      row.moderate_rate = row.games ? Mean(moderate) : std::numeric_limits<double>::quiet_NaN();
      row.moderate_ci_low = row.games ? mci.low : std::numeric_limits<double>::quiet_NaN();
      row.moderate_ci_high = row.games ? mci.high : std::numeric_limits<double>::quiet_NaN();
      row.mean_matched_type = Mean(all);
      row.mean_matched_type_turner = Mean(role[0]);
      row.mean_matched_type_other = Mean(role[1]);
      rows.push_back(row);
    }
  return rows;
}

}  // namespace gdch
