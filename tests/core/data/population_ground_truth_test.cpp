// The population estimate on synthetic traffic of known drivers: a mixture of three models
// at several types recovered within 0.05 for every group of cells, a single-model population
// recovered as such, and drivers who switched from accommodating to not found by impatient
// (the "study" label: each case solves hundreds of games).
#include <doctest/doctest.h>

#include <cmath>
#include <map>

#include "core/data/game_extraction.h"
#include "core/data/match_rate.h"
#include "core/data/population_estimate.h"
#include "core/data/synthetic_traffic.h"
#include "core/model/impatient.h"
#include "core/model/model_spec.h"

namespace gdch {
namespace {

struct Study {
  SynthResult synth;
  std::vector<ExtractedGame> games;
  MatchRun run;
  PopulationEstimate estimate;
  std::vector<std::string> models;
};

Study Run(const std::vector<SynthOptions::Driver>& population, int games, uint64_t seed,
          const std::vector<std::string>& candidates, bool likelihoods = true,
          MatchCounting counting = MatchCounting::kGame) {
  Study s;
  SynthOptions so;
  so.games = games;
  so.seed = seed;
  so.population = population;
  s.synth = SynthesizeTraffic(so, 10.0);
  s.synth.recording.id = "synthetic";
  s.games = ExtractGames(s.synth.recording, ExtractionOptions{}).games;
  std::vector<Scenario> scenarios;
  for (const ExtractedGame& g : s.games) scenarios.push_back(g.scenario);
  const ModelRegistry registry = BuiltinModels();
  s.models = ExpandEstimateModels(candidates, registry, 3);
  MatchOptions mo;
  mo.models = s.models;
  mo.likelihoods = likelihoods;
  mo.counting = counting;
  s.run = MatchGames(scenarios, mo, 0, {}, nullptr);
  if (!likelihoods) return s;
  std::vector<GameLikelihoods> lk;
  for (const GameMatch& g : s.run.results)
    if (!g.dropped) lk.push_back(g.likelihoods);
  std::vector<ModelSpec> specs;
  for (const std::string& m : s.models) specs.push_back(ParseModelSpec(m, registry, "models"));
  const std::vector<double> grid = GameSettings{}.type_grid;
  EstimateOptions eo;
  eo.bootstrap_resamples = 100;
  s.estimate = EstimatePopulation(lk, s.models, LikelihoodCells(specs, registry, static_cast<int>(grid.size())),
                                  grid, eo);
  return s;
}

// the population's weight of a cell: its driver's share (incomplete information; the
// population below has no model of complete information)
double TrueWeight(const std::vector<SynthOptions::Driver>& population, const PopulationEstimate& e,
                  int cell) {
  double total = 0, w = 0;
  for (const SynthOptions::Driver& d : population) {
    total += d.weight;
    const LikelihoodCell& c = e.cells[size_t(cell)];
    if (e.models[size_t(c.model)] == d.model && c.other_type < 0 && e.type_grid[size_t(c.own_type)] == d.gamma)
      w += d.weight;
  }
  return w / total;
}

}  // namespace

TEST_CASE("estimate study: a known mixture of three models is recovered within 0.05 for every group") {
  const std::vector<SynthOptions::Driver> population = {
      {"ac", -0.5, 0.20}, {"ac", 0.5, 0.15}, {"l1", 0.0, 0.20},
      {"l1", 1.0, 0.10},  {"nac", -1.0, 0.15}, {"nac", 0.0, 0.20}};
  const Study s = Run(population, 1000, 11, {"ac", "nac", "l1", "sspe", "impatient"});
  REQUIRE(s.run.errors.empty());
  REQUIRE(s.games.size() == 1000);
  const PopulationEstimate& e = s.estimate;
  REQUIRE(e.roles.size() == 1);
  CHECK(e.roles[0].vehicles >= 1990);
  CHECK(e.roles[0].converged);
  double worst = 0;
  int groups_with_truth = 0;
  for (const CellGroup& g : e.roles[0].groups) {
    double truth = 0;
    for (int c : g.cells) truth += TrueWeight(population, e, c);
    groups_with_truth += truth > 0 ? 1 : 0;
    CAPTURE(GroupLabel(e, g));
    CAPTURE(truth);
    CHECK(std::fabs(g.weight - truth) <= 0.05);
    worst = std::max(worst, std::fabs(g.weight - truth));
  }
  MESSAGE("largest error of a group's weight: " << worst);
  CHECK(groups_with_truth == 6);  // none of the true cells is tied to another
  // the models' sums, and the intervals hold them
  const std::map<std::string, double> truth = {{"ac", 0.35}, {"l1", 0.30}, {"nac", 0.35}};
  for (const ModelWeight& m : e.roles[0].models) {
    const double t = truth.count(m.model) ? truth.at(m.model) : 0.0;
    CAPTURE(m.model);
    CHECK(std::fabs(m.weight - t) <= 0.05);
  }
  // the mixture explains the data better than any model alone, by BIC
  for (const ModelFit& f : e.single_models) CHECK(e.bic < f.bic);
}

TEST_CASE("estimate study: a single-model population is recovered as such") {
  const std::vector<SynthOptions::Driver> population = {{"l1", 0.0, 0.5}, {"l1", 1.0, 0.5}};
  const Study s = Run(population, 300, 12, {"ac", "nac", "l1", "sspe"});
  const PopulationEstimate& e = s.estimate;
  for (const ModelWeight& m : e.roles[0].models)
    if (m.model == "l1") {
      CHECK(m.weight >= 0.95);
      CHECK(m.ci_low < m.weight);
    }
  // and by the information criteria, l1 alone explains it best
  for (const ModelFit& f : e.single_models)
    if (f.model == "l1") {
      CHECK(f.bic < e.bic);
      for (const ModelFit& g : e.single_models) CHECK(f.bic <= g.bic);
    }
}

TEST_CASE("estimate study: drivers who switched are matched by impatient and given its cells") {
  const std::vector<SynthOptions::Driver> population = {
      {"impatient:patience=1", -0.5, 0.2}, {"impatient:patience=1", 0.0, 0.2},
      {"impatient:patience=1", 0.5, 0.2},  {"ac", 0.0, 0.2}, {"nac", 0.0, 0.2}};
  // each vehicle counted on its own: its partner may follow another model
  const Study s = Run(population, 400, 13, {"ac", "nac", "l1", "impatient"}, true, MatchCounting::kVehicle);
  // the vehicles that switched: impatient drivers that waited before their last level
  std::map<std::string, size_t> game_of;
  for (size_t g = 0; g < s.games.size(); ++g) game_of[s.games[g].scenario.name] = g;
  int switched = 0, matched = 0;
  double switching_mass = 0;
  for (const VehiclePosterior& p : s.estimate.posterior) {
    const GameMatch& match = s.run.results[p.game];
    const SynthTruth& t = s.synth.truth[p.game];
    const std::string& model = p.vehicle == 0 ? t.turner_model : t.other_model;
    const std::string& played = p.vehicle == 0 ? t.turner_maneuvers : t.other_maneuvers;
    if (model != "impatient:patience=1" || played.find('W') == std::string::npos ||
        played.find('W') + 1 >= played.size())
      continue;
    ++switched;
    for (const ModelMatch& m : match.models)
      if (m.model == "impatient:patience=1") matched += m.vehicle_matched[size_t(p.vehicle)] ? 1 : 0;
    for (size_t g = 0; g < p.groups.size(); ++g) {
      bool all_switching = true;
      for (int c : s.estimate.roles[0].groups[g].cells)
        all_switching &= s.estimate.models[size_t(s.estimate.cells[size_t(c)].model)].rfind("impatient", 0) == 0;
      if (all_switching) switching_mass += p.groups[g];
    }
  }
  MESSAGE(switched << " switching vehicles, matched " << matched << ", mean switching posterior "
                   << switching_mass / std::max(1, switched));
  REQUIRE(switched >= 50);
  CHECK(matched >= 0.95 * switched);
  CHECK(switching_mass >= 0.9 * switched);
}

TEST_CASE("estimate study: the match rates are the same with the likelihoods computed beside them") {
  const std::vector<SynthOptions::Driver> population = {{"ac", 0.0, 1}, {"l1", 0.5, 1}, {"qlk", 0.0, 1}, {"sspe", 0.0, 1}};
  for (MatchCounting counting : {MatchCounting::kGame, MatchCounting::kVehicle, MatchCounting::kDecision}) {
    SynthOptions so;
    so.games = 40;
    so.seed = 14;
    so.population = population;
    SynthResult synth = SynthesizeTraffic(so, 10.0);
    synth.recording.id = "synthetic";
    std::vector<Scenario> scenarios;
    for (const ExtractedGame& g : ExtractGames(synth.recording, ExtractionOptions{}).games)
      scenarios.push_back(g.scenario);
    MatchOptions mo;
    mo.models = {"ac", "nac", "impatient:patience=1", "l1", "qlk", "sspe", "mspe", "robust"};
    mo.counting = counting;
    const MatchRun plain = MatchGames(scenarios, mo, 0, {}, nullptr);
    mo.likelihoods = true;
    const MatchRun beside = MatchGames(scenarios, mo, 0, {}, nullptr);
    REQUIRE(plain.results.size() == beside.results.size());
    for (size_t g = 0; g < plain.results.size(); ++g)
      for (size_t m = 0; m < mo.models.size(); ++m) {
        const ModelMatch &a = plain.results[g].models[m], &b = beside.results[g].models[m];
        CHECK(a.score == b.score);
        CHECK(a.moderate_score == b.moderate_score);
        CHECK(a.matching_combinations == b.matching_combinations);
        CHECK(a.vehicle_matched == b.vehicle_matched);
        for (size_t v = 0; v < 2; ++v)
          CHECK((a.mean_matched_type[v] == b.mean_matched_type[v] ||
                 (std::isnan(a.mean_matched_type[v]) && std::isnan(b.mean_matched_type[v]))));
      }
  }
}

}  // namespace gdch
