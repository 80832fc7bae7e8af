// The population estimate on likelihoods built by hand: EM's fixed point against the
// mixture's maximum computed in closed form, tied cells, the tremble, the bootstrap, roles,
// the information criteria, and the files read back.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/base/input_error.h"
#include "core/data/population_estimate.h"
#include "core/io/estimate_files.h"
#include "core/model/behaviour_model.h"

namespace gdch {
namespace {

// a game of one observed vehicle (or two) whose cells give these probabilities at its levels
GameLikelihoods Game(const std::string& name, const std::vector<std::vector<double>>& turner,
                     const std::vector<std::vector<double>>& other = {}) {
  GameLikelihoods g;
  g.game = name;
  for (int v = 0; v < 2; ++v) {
    const auto& p = v == 0 ? turner : other;
    VehicleLikelihoods vl;
    vl.vehicle = v;
    vl.probability = p.empty() ? std::vector<std::vector<double>>(turner.size()) : p;
    const size_t levels = p.empty() ? 0 : p.front().size();
    for (size_t k = 0; k < levels; ++k) {
      vl.levels.push_back(static_cast<int>(k));
      vl.chance.push_back(0.5);
      vl.allowed.push_back({true, false});
    }
    g.vehicles.push_back(vl);
  }
  return g;
}

// cells of model 0 at types 0, 1, ... of a grid as long as needed
std::vector<LikelihoodCell> Cells(int n) {
  std::vector<LikelihoodCell> cells;
  for (int c = 0; c < n; ++c) cells.push_back({0, c, -1});
  return cells;
}

std::vector<double> Grid(int n) {
  std::vector<double> grid;
  for (int c = 0; c < n; ++c) grid.push_back(c);
  return grid;
}

EstimateOptions Fixed(double tremble, int resamples = 0) {
  EstimateOptions o;
  o.fit_tremble = false;
  o.tremble = tremble;
  o.bootstrap_resamples = resamples;
  return o;
}

// 30 vehicles only cell A explains, 70 only cell B
std::vector<GameLikelihoods> Separated(int x = 30, int y = 70) {
  std::vector<GameLikelihoods> games;
  for (int k = 0; k < x; ++k) games.push_back(Game("x" + std::to_string(k), {{1.0}, {0.0}}));
  for (int k = 0; k < y; ++k) games.push_back(Game("y" + std::to_string(k), {{0.0}, {1.0}}));
  return games;
}

}  // namespace

TEST_CASE("estimate: EM reaches the mixture's maximum, computed by hand") {
  const double eps = 0.02, a = 1 - eps + eps / 2, b = eps / 2;
  const PopulationEstimate e = EstimatePopulation(Separated(), {"m"}, Cells(2), Grid(2), Fixed(eps));
  REQUIRE(e.roles.size() == 1);
  REQUIRE(e.roles[0].groups.size() == 2);
  // d/dw [30 log(w a + (1 - w) b) + 70 log(w b + (1 - w) a)] = 0
  const double w = (30 * a - 70 * b) / (100 * (a - b));
  CHECK(e.roles[0].groups[0].weight == doctest::Approx(w).epsilon(1e-6));
  CHECK(e.roles[0].groups[1].weight == doctest::Approx(1 - w).epsilon(1e-6));
  CHECK(e.roles[0].converged);
  const double ll = 30 * std::log(w * a + (1 - w) * b) + 70 * std::log(w * b + (1 - w) * a);
  CHECK(e.log_likelihood == doctest::Approx(ll).epsilon(1e-9));
  // one free weight, the tremble given; n = 100 vehicles
  CHECK(e.parameters == 1);
  CHECK(e.aic == doctest::Approx(2 - 2 * ll));
  CHECK(e.bic == doctest::Approx(std::log(100.0) - 2 * ll));
  // the posterior of a vehicle only A explains
  REQUIRE(e.posterior.size() == 100);
  CHECK(e.posterior[0].groups[0] == doctest::Approx(w * a / (w * a + (1 - w) * b)));
  // each model alone: one model, so the same fit
  REQUIRE(e.single_models.size() == 1);
  CHECK(e.single_models[0].log_likelihood == doctest::Approx(ll).epsilon(1e-9));
}

TEST_CASE("estimate: cells the data cannot tell apart are one group") {
  std::vector<GameLikelihoods> games;
  // cells 1 and 2 agree on every observation, cell 0 differs
  for (int k = 0; k < 40; ++k) games.push_back(Game("a" + std::to_string(k), {{1.0, 0.5}, {0.0, 1.0}, {0.0, 1.0}}));
  for (int k = 0; k < 60; ++k) games.push_back(Game("b" + std::to_string(k), {{0.0, 1.0}, {1.0, 0.5}, {1.0, 0.5}}));
  const PopulationEstimate e = EstimatePopulation(games, {"m"}, Cells(3), Grid(3), Fixed(0.01));
  REQUIRE(e.roles[0].groups.size() == 2);
  CHECK(e.roles[0].groups[0].cells == std::vector<int>{0});
  CHECK(e.roles[0].groups[1].cells == std::vector<int>{1, 2});
  CHECK(GroupLabel(e, e.roles[0].groups[1]) == "m gamma=1 (+1 tied)");
  // the group's weight is what one of its cells gets alone
  std::vector<GameLikelihoods> two = games;
  for (GameLikelihoods& g : two) g.vehicles[0].probability.pop_back(), g.vehicles[1].probability.pop_back();
  const PopulationEstimate alone = EstimatePopulation(two, {"m"}, Cells(2), Grid(2), Fixed(0.01));
  CHECK(e.roles[0].groups[1].weight == doctest::Approx(alone.roles[0].groups[1].weight).epsilon(1e-9));
  CHECK(e.log_likelihood == doctest::Approx(alone.log_likelihood).epsilon(1e-9));
}

TEST_CASE("estimate: the fitted tremble recovers the rate of trembles") {
  // every vehicle is cell A; at each of three levels it trembles with probability 0.2 and
  // then plays either maneuver, so it leaves A's prediction with probability 0.1
  std::mt19937_64 rng(5);
  std::vector<GameLikelihoods> games;
  for (int k = 0; k < 4000; ++k) {
    std::vector<double> pa, pb;
    for (int l = 0; l < 3; ++l) {
      const bool off = std::uniform_real_distribution<double>(0, 1)(rng) < 0.1;
      pa.push_back(off ? 0.0 : 1.0);
      pb.push_back(off ? 1.0 : 0.0);
    }
    games.push_back(Game("g" + std::to_string(k), {pa, pb}));
  }
  EstimateOptions o;
  o.bootstrap_resamples = 0;
  const PopulationEstimate e = EstimatePopulation(games, {"m"}, Cells(2), Grid(2), o);
  CHECK(e.tremble_fitted);
  CHECK(e.tremble == doctest::Approx(0.2).epsilon(0.15));
  CHECK(e.roles[0].groups[0].weight > 0.97);
  CHECK(e.parameters == 2);  // one weight and the tremble
  // the fit is the best: a tremble beside it is no better
  for (double t : {0.8 * e.tremble, 1.25 * e.tremble})
    CHECK(EstimatePopulation(games, {"m"}, Cells(2), Grid(2), Fixed(t)).log_likelihood <= e.log_likelihood + 1e-6);
}

TEST_CASE("estimate: bootstrap intervals are seeded, hold the estimate and shrink with the data") {
  const PopulationEstimate a = EstimatePopulation(Separated(), {"m"}, Cells(2), Grid(2), Fixed(0.01, 300));
  const PopulationEstimate b = EstimatePopulation(Separated(), {"m"}, Cells(2), Grid(2), Fixed(0.01, 300));
  EstimateOptions other = Fixed(0.01, 300);
  other.seed = 2;
  const PopulationEstimate c = EstimatePopulation(Separated(), {"m"}, Cells(2), Grid(2), other);
  const CellGroup& g = a.roles[0].groups[0];
  CHECK(g.ci_low == b.roles[0].groups[0].ci_low);
  CHECK(g.ci_high == b.roles[0].groups[0].ci_high);
  CHECK((g.ci_low != c.roles[0].groups[0].ci_low || g.ci_high != c.roles[0].groups[0].ci_high));
  CHECK(g.ci_low < g.weight);
  CHECK(g.weight < g.ci_high);
  // a binomial share of 100: about +-1.96 sqrt(0.3 0.7 / 100) = +-0.09
  CHECK(g.ci_high - g.ci_low == doctest::Approx(0.18).epsilon(0.3));
  const PopulationEstimate big =
      EstimatePopulation(Separated(300, 700), {"m"}, Cells(2), Grid(2), Fixed(0.01, 300));
  CHECK(big.roles[0].groups[0].ci_high - big.roles[0].groups[0].ci_low <
        0.5 * (g.ci_high - g.ci_low));
  // the model's weight is its groups' sum, with an interval of its own
  REQUIRE(a.roles[0].models.size() == 1);
  CHECK(a.roles[0].models[0].weight == doctest::Approx(1.0));
}

TEST_CASE("estimate: separate roles fit a mixture each") {
  std::vector<GameLikelihoods> games;
  // turners are cell A, others cell B
  for (int k = 0; k < 50; ++k) games.push_back(Game("g" + std::to_string(k), {{1.0}, {0.0}}, {{0.0}, {1.0}}));
  EstimateOptions o = Fixed(0.01);
  o.separate_roles = true;
  const PopulationEstimate e = EstimatePopulation(games, {"m"}, Cells(2), Grid(2), o);
  REQUIRE(e.roles.size() == 2);
  CHECK(e.roles[0].role == "turner");
  CHECK(e.roles[0].vehicles == 50);
  CHECK(e.roles[0].groups[0].weight > 0.99);
  CHECK(e.roles[1].groups[1].weight > 0.99);
  // shared, the two cells split the population
  const PopulationEstimate shared = EstimatePopulation(games, {"m"}, Cells(2), Grid(2), Fixed(0.01));
  CHECK(shared.roles[0].groups[0].weight == doctest::Approx(0.5).epsilon(1e-6));
}

TEST_CASE("estimate: a model with estimate variants is expanded when named bare") {
  const ModelRegistry registry = BuiltinModels();
  CHECK(ExpandEstimateModels({"ac", "impatient", "impatient:patience=2"}, registry, 3) ==
        std::vector<std::string>{"ac", "impatient:patience=1", "impatient:patience=2", "impatient:patience=2"});
  CHECK(ExpandEstimateModels({"impatient"}, registry, 4).size() == 3);
}

TEST_CASE("estimate files: estimate.json reads back, and a wrong one names where") {
  const PopulationEstimate e = EstimatePopulation(Separated(), {"m"}, Cells(2), Grid(2), Fixed(0.01, 50));
  const std::string json = EstimateJson(e, Fixed(0.01, 50));
  const PopulationEstimate back = ParseEstimateJson(json, "estimate.json");
  REQUIRE(back.roles.size() == 1);
  REQUIRE(back.roles[0].groups.size() == 2);
  CHECK(back.roles[0].groups[0].weight == e.roles[0].groups[0].weight);
  CHECK(back.roles[0].groups[1].ci_high == e.roles[0].groups[1].ci_high);
  CHECK(back.cells.size() == 2);
  CHECK(back.tremble == e.tremble);
  CHECK(back.single_models.size() == 1);
  CHECK(EstimateWeightsCsv(back) == EstimateWeightsCsv(e));
  CHECK(EstimateFitsCsv(back) == EstimateFitsCsv(e));
  auto fails = [&](const std::string& from, const std::string& to, const std::string& where) {
    std::string text = json;
    const size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    CHECK_THROWS_WITH_AS(ParseEstimateJson(text, "e.json"), doctest::Contains(where.c_str()), InputError);
  };
  fails("\"gdch-estimate\"", "\"gdch-match\"", "e.json: /format");
  fails("\"own_type\": 1", "\"own_type\": 7", "e.json: /cells/1/own_type");
  fails("\"roles\": [", "\"rolls\": 1, \"roles\": [", "rolls");
  CHECK_THROWS_WITH_AS(ParseEstimateJson("{", "e.json"), doctest::Contains("e.json: not JSON"), InputError);
  // tidy rows: one group per line, the label quoted only when it must be
  const std::string csv = EstimateWeightsCsv(e);
  CHECK(csv.rfind("role,group,label,cells,weight,ci_low,ci_high\nall,0,m gamma=0,1,", 0) == 0);
  CHECK(EstimatePosteriorCsv(e, {}).find("\n0,turner,all,0,") != std::string::npos);
}

}  // namespace gdch

namespace gdch {
TEST_CASE("estimate options: roles and the tremble read from their text") {
  EstimateOptions o;
  CHECK(ParseEstimateRoles("separate", &o));
  CHECK(o.separate_roles);
  CHECK_FALSE(ParseEstimateRoles("both", &o));
  CHECK(ParseTremble("0.05", &o));
  CHECK_FALSE(o.fit_tremble);
  CHECK(o.tremble == 0.05);
  CHECK(ParseTremble("fit", &o));
  CHECK(o.fit_tremble);
  for (const char* bad : {"1", "-0.1", "often", "0.1x", ""}) CHECK_FALSE(ParseTremble(bad, &o));
}
}  // namespace gdch
