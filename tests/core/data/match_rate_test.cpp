// Match-rate arithmetic: the table from per-game results by hand, and the two countings'
// relations on a real extracted game.
#include <doctest/doctest.h>

#include <cmath>

#include "core/data/match_rate.h"
#include "core/data/synthetic_traffic.h"
#include "core/io/match_files.h"

namespace gdch {
namespace {

ModelMatch Result(const std::string& model, double score, bool a, bool b, double ta, double tb) {
  ModelMatch m;
  m.model = model;
  m.score = score;
  m.vehicle_matched = {a, b};
  m.mean_matched_type = {a ? ta : NAN, b ? tb : NAN};
  return m;
}

GameMatch Game(GameKind kind, std::vector<ModelMatch> models) {
  GameMatch g;
  g.kind = kind;
  g.models = std::move(models);
  return g;
}

TEST_CASE("SummarizeMatches: rates and mean matched types by hand") {
  // three LT games, one RT game; model "x"
  std::vector<GameMatch> results = {
      Game(GameKind::kLeftTurn, {Result("x", 1, true, true, -0.5, 0.5)}),
      Game(GameKind::kLeftTurn, {Result("x", 0, false, false, 0, 0)}),
      Game(GameKind::kLeftTurn, {Result("x", 1, true, true, 1.0, 0.0)}),
      Game(GameKind::kRightTurn, {Result("x", 0.5, true, false, 0.25, 0)}),
  };
  // the first LT game matches among moderate types too, the third only with a type 1.0
  results[0].models[0].moderate_score = 1.0;
  results[3].models[0].moderate_score = 0.5;
  const std::vector<MatchTableRow> rows = SummarizeMatches(results, {"x"});
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].kind == GameKind::kLeftTurn);
  CHECK(rows[0].games == 3);
  CHECK(rows[0].rate == doctest::Approx(2.0 / 3.0));
  // matched vehicles' types: -0.5, 0.5, 1.0, 0.0 -> 0.25; turners -0.5, 1.0 -> 0.25; others 0.25
  CHECK(rows[0].mean_matched_type == doctest::Approx(0.25));
  CHECK(rows[0].mean_matched_type_turner == doctest::Approx(0.25));
  CHECK(rows[0].mean_matched_type_other == doctest::Approx(0.25));
  CHECK(rows[1].games == 1);
  CHECK(rows[1].rate == doctest::Approx(0.5));
  CHECK(rows[1].mean_matched_type == doctest::Approx(0.25));
  CHECK(std::isnan(rows[1].mean_matched_type_other));
  // the intervals over games: LT scores 1, 0, 1 resample to k/3 with k ~ Binomial(3, 2/3),
  // P(k = 0) = 1/27 > 0.025 and P(k <= 2) = 19/27 < 0.975: [0, 1]; one RT game: its score
  CHECK(rows[0].rate_ci_low == 0.0);
  CHECK(rows[0].rate_ci_high == 1.0);
  CHECK(rows[1].rate_ci_low == 0.5);
  CHECK(rows[1].rate_ci_high == 0.5);
  // the Markdown table: rates with their intervals and types with two decimals, "-" where
  // nothing matched
  CHECK(rows[0].moderate_rate == doctest::Approx(1.0 / 3.0));
  CHECK(rows[1].moderate_rate == 0.5);
  const std::string md = MatchMarkdown(rows);
  CHECK(md.find("| x | 0.67 [0.00, 1.00] | 0.25 | 0.33 [0.00, 1.00] | 0.50 [0.50, 0.50] | 0.25 | 0.50 [0.50, 0.50] |") !=
        std::string::npos);
  CHECK(md.find("LT rate [95 % CI] (3 games)") != std::string::npos);
}

TEST_CASE("MatchCounting and AmbiguityRule names") {
  MatchCounting c;
  CHECK(ParseMatchCounting("vehicle", &c));
  CHECK(c == MatchCounting::kVehicle);
  CHECK(ParseMatchCounting("decision", &c));
  CHECK(c == MatchCounting::kDecision);
  CHECK_FALSE(ParseMatchCounting("half", &c));
  AmbiguityRule r;
  CHECK(ParseAmbiguityRule("drop", &r));
  CHECK(r == AmbiguityRule::kDrop);
  CHECK(std::string(AmbiguityRuleName(AmbiguityRule::kStrict)) == "strict");
  CHECK_FALSE(ParseAmbiguityRule("loose", &r));
}

constexpr LevelOutcome H = LevelOutcome::kHit, M = LevelOutcome::kMiss,
                       N = LevelOutcome::kNoObservation;

// outcomes[v][a][b] for the grid {-1, 1}, from per-combination level lists in the order
// (-1,-1), (-1,1), (1,-1), (1,1)
OutcomeTable Table(std::vector<std::vector<LevelOutcome>> turner,
                   std::vector<std::vector<LevelOutcome>> other) {
  OutcomeTable t(2, std::vector<std::vector<std::vector<LevelOutcome>>>(
                        2, std::vector<std::vector<LevelOutcome>>(2)));
  for (int k = 0; k < 4; ++k) {
    t[0][k / 2][k % 2] = turner[static_cast<size_t>(k)];
    t[1][k / 2][k % 2] = other[static_cast<size_t>(k)];
  }
  return t;
}

TEST_CASE("the three countings on a hand-made outcome table") {
  const std::vector<double> grid = {-1, 1};
  //                       (-1,-1)  (-1,1)   (1,-1)   (1,1)
  const OutcomeTable t = Table({{H, H}, {H, M}, {M, H}, {M, M}},   // turner
                               {{M, H}, {H, H}, {H, M}, {H, H}});  // other
  // game: no combination has both vehicles hit at both levels (the turner only at (-1,-1),
  // where the other misses level 0): 0
  const ModelMatch game = CountModelMatch("x", t, grid, MatchCounting::kGame);
  CHECK(game.score == 0.0);
  CHECK(game.matching_combinations == 0);
  CHECK_FALSE(game.vehicle_matched[0]);
  // vehicle: the turner at (-1,-1) (own type -1), the other at (-1,1) and (1,1) (own type 1
  // both): 1/2 + 1/2
  const ModelMatch vehicle = CountModelMatch("x", t, grid, MatchCounting::kVehicle);
  CHECK(vehicle.score == 1.0);
  CHECK(vehicle.mean_matched_type[0] == -1.0);
  CHECK(vehicle.mean_matched_type[1] == 1.0);
  // decision: four observations, each hit by some combination: 4/4. Mean own types: turner
  // level 0 {-1, -1} -> -1, level 1 {-1, 1} -> 0, so -0.5; other level 0 {1, -1, 1} -> 1/3,
  // level 1 {-1, 1, 1} -> 1/3, so 1/3
  const ModelMatch decision = CountModelMatch("x", t, grid, MatchCounting::kDecision);
  CHECK(decision.score == 1.0);
  CHECK(decision.vehicle_matched[0]);
  CHECK(decision.vehicle_matched[1]);
  CHECK(decision.mean_matched_type[0] == doctest::Approx(-0.5));
  CHECK(decision.mean_matched_type[1] == doctest::Approx(1.0 / 3.0));
}

TEST_CASE("the moderate-type score counts only combinations of types within [-0.5, 0.5]") {
  const std::vector<double> grid = {-1, 0, 0.5};
  // turner x other types on a 3 x 3 grid, one level each; (a, b) row-major
  auto table = [](std::vector<LevelOutcome> turner, std::vector<LevelOutcome> other) {
    OutcomeTable t(2, std::vector<std::vector<std::vector<LevelOutcome>>>(3, std::vector<std::vector<LevelOutcome>>(3)));
    for (int k = 0; k < 9; ++k) {
      t[0][k / 3][k % 3] = {turner[static_cast<size_t>(k)]};
      t[1][k / 3][k % 3] = {other[static_cast<size_t>(k)]};
    }
    return t;
  };
  // both hit only at (-1, -1): a match, but not among moderate types
  const OutcomeTable low = table({H, M, M, M, M, M, M, M, M}, {H, M, M, M, M, M, M, M, M});
  CHECK(CountModelMatch("x", low, grid, MatchCounting::kGame).score == 1.0);
  CHECK(ModerateScore(low, grid, MatchCounting::kGame) == 0.0);
  // both hit at (0, 0.5): moderate too
  const OutcomeTable mid = table({M, M, M, M, M, H, M, M, M}, {M, M, M, M, M, H, M, M, M});
  CHECK(ModerateScore(mid, grid, MatchCounting::kGame) == 1.0);
  // vehicle counting: the turner hits at (0, -1) (own type moderate, the other's not: left
  // out), the other at (0.5, 0) (both moderate): 1/2
  const OutcomeTable split = table({M, M, M, H, M, M, M, M, M}, {M, M, M, M, M, M, M, H, M});
  CHECK(CountModelMatch("x", split, grid, MatchCounting::kVehicle).score == 1.0);
  CHECK(ModerateScore(split, grid, MatchCounting::kVehicle) == 0.5);
}

TEST_CASE("a level that is no observation is left out of every counting") {
  const std::vector<double> grid = {-1, 1};
  // the turner's level 1 was dropped (ambiguous); it hits level 0 only at (1,1); the other
  // hits level 0 everywhere and misses level 1 everywhere
  const OutcomeTable t = Table({{M, N}, {M, N}, {M, N}, {H, N}},
                               {{H, M}, {H, M}, {H, M}, {H, M}});
  // game: the other never hits both of its levels: 0
  CHECK(CountModelMatch("x", t, grid, MatchCounting::kGame).score == 0.0);
  // vehicle: the turner matches at (1,1) (its dropped level does not count), the other not
  const ModelMatch vehicle = CountModelMatch("x", t, grid, MatchCounting::kVehicle);
  CHECK(vehicle.score == 0.5);
  CHECK(vehicle.mean_matched_type[0] == 1.0);
  // decision: three observations (turner 0, other 0 and 1), two matched: 2/3
  const ModelMatch decision = CountModelMatch("x", t, grid, MatchCounting::kDecision);
  CHECK(decision.score == doctest::Approx(2.0 / 3.0));
  CHECK(decision.vehicle_matched[0]);
  CHECK_FALSE(decision.vehicle_matched[1]);
}

TEST_CASE("ambiguity rules on synthetic games: strict never above lenient, drop leaves levels out") {
  SynthOptions synth;
  synth.games = 10;
  synth.seed = 4;
  synth.models = {"ac", "nac"};
  const SynthResult traffic = SynthesizeTraffic(synth, 10.0, nullptr, nullptr);
  const ExtractionReport games = ExtractGames(traffic.recording, ExtractionOptions{});
  REQUIRE(games.games.size() >= 8);
  int ambiguous = 0, strictly_lower = 0;
  for (const ExtractedGame& g : games.games) {
    MatchOptions o;
    o.models = {"ac", "nac", "maxmax"};
    o.counting = MatchCounting::kDecision;
    const GameMatch lenient = MatchGame(g.scenario, o, 1);
    o.ambiguity = AmbiguityRule::kStrict;
    const GameMatch strict = MatchGame(g.scenario, o, 1);
    o.ambiguity = AmbiguityRule::kDrop;
    const GameMatch dropped = MatchGame(g.scenario, o, 1);
    CHECK(lenient.observations == 2 * lenient.levels);
    CHECK(strict.ambiguous_levels == lenient.ambiguous_levels);
    ambiguous += lenient.ambiguous_levels > 0 ? 1 : 0;
    for (size_t m = 0; m < lenient.models.size(); ++m) {
      CHECK(strict.models[m].score <= lenient.models[m].score);
      strictly_lower += strict.models[m].score < lenient.models[m].score ? 1 : 0;
    }
    // with no ambiguous level the three rules agree
    if (lenient.ambiguous_levels == 0) {
      REQUIRE(dropped.models.size() == lenient.models.size());
      for (size_t m = 0; m < lenient.models.size(); ++m) {
        CHECK(strict.models[m].score == lenient.models[m].score);
        CHECK(dropped.models[m].score == lenient.models[m].score);
      }
    }
    // a game is dropped only when a vehicle has no unambiguous level
    if (dropped.dropped) CHECK(dropped.models.empty());
  }
  MESSAGE(ambiguous << " of " << games.games.size() << " games have an ambiguous level; strict "
                    << "scored below lenient " << strictly_lower << " times");
}

}  // namespace
}  // namespace gdch
