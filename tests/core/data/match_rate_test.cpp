// Match-rate arithmetic: the table from per-game results by hand, and the two countings'
// relations on a real extracted game.
#include <doctest/doctest.h>

#include <cmath>

#include "core/data/match_rate.h"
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
  const std::vector<GameMatch> results = {
      Game(GameKind::kLeftTurn, {Result("x", 1, true, true, -0.5, 0.5)}),
      Game(GameKind::kLeftTurn, {Result("x", 0, false, false, 0, 0)}),
      Game(GameKind::kLeftTurn, {Result("x", 1, true, true, 1.0, 0.0)}),
      Game(GameKind::kRightTurn, {Result("x", 0.5, true, false, 0.25, 0)}),
  };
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
  const std::string md = MatchMarkdown(rows);
  CHECK(md.find("| x | 0.67 [0.00, 1.00] | 0.25 | 0.50 [0.50, 0.50] | 0.25 |") != std::string::npos);
  CHECK(md.find("LT rate [95 % CI] (3 games)") != std::string::npos);
}

TEST_CASE("MatchCounting names") {
  MatchCounting c;
  CHECK(ParseMatchCounting("vehicle", &c));
  CHECK(c == MatchCounting::kVehicle);
  CHECK_FALSE(ParseMatchCounting("half", &c));
}

}  // namespace
}  // namespace gdch
