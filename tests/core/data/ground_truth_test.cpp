// Ground-truth recovery: synthetic traffic of known drivers, written in every format, read
// back, extracted and matched (the "study" label: it solves hundreds of games).
#include <doctest/doctest.h>

#include <cctype>
#include <filesystem>

#include <unistd.h>

#include "core/data/dataset_format.h"
#include "core/data/game_extraction.h"
#include "core/data/match_rate.h"
#include "core/data/observed_play.h"
#include "core/data/synthetic_traffic.h"

namespace gdch {
namespace {

struct Recovered {
  std::vector<SynthTruth> truth;
  std::vector<ExtractedGame> games;
};

Recovered WriteReadExtract(const SynthOptions& options, DatasetFormat format) {
  const double rate = format == DatasetFormat::kInd ? 25.0 : 10.0;
  SynthResult synth = SynthesizeTraffic(options, rate);
  synth.recording.id = "gt";
  // a folder of this process's own: ctest runs the test cases as parallel processes
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("gdch_gt_" + std::string(DatasetFormatName(format)) + "_" + std::to_string(::getpid())))
                              .string();
  std::filesystem::remove_all(dir);
  WriteRecording(synth.recording, format, dir);
  const std::vector<RecordingSource> sources = FindRecordings(dir, format);
  REQUIRE(sources.size() == 1);
  const Recording rec = ReadRecording(sources[0]);
  std::filesystem::remove_all(dir);
  return {synth.truth, ExtractGames(rec, ExtractionOptions{}).games};
}

double Rate(const std::vector<GameMatch>& results, const std::string& model) {
  double score = 0;
  for (const GameMatch& g : results)
    for (const ModelMatch& m : g.models)
      if (m.model == model) score += m.score;
  return score / static_cast<double>(results.size());
}

std::vector<Scenario> Scenarios(const std::vector<ExtractedGame>& games) {
  std::vector<Scenario> out;
  for (const ExtractedGame& g : games) out.push_back(g.scenario);
  return out;
}

// the observed maneuvers equal the drivers' at every level the observation can tell, up to
// the first level it cannot (after it the mapped node may be an equivalent one)
void CheckManeuvers(const SynthTruth& truth, const ExtractedGame& game) {
  const std::string said[2] = {truth.turner_maneuvers, truth.other_maneuvers};
  for (int v = 0; v < 2; ++v) {
    const std::string seen = ManeuverLetters(game.plays[v]);
    REQUIRE(seen.size() == said[v].size());
    CAPTURE(seen);
    CAPTURE(said[v]);
    for (size_t k = 0; k < seen.size(); ++k) {
      if (!std::isupper(static_cast<unsigned char>(seen[k]))) break;
      CHECK(seen[k] == said[v][k]);
    }
  }
}

TEST_CASE("200 games of AC drivers: ac matches at >= 0.95, nac and maxmax measurably less") {
  SynthOptions o;
  o.games = 200;
  o.seed = 7;
  o.models = {"ac"};
  const Recovered r = WriteReadExtract(o, DatasetFormat::kInd);
  // every game is found, in order, with the drivers' tracks and maneuvers
  REQUIRE(r.games.size() == r.truth.size());
  for (size_t g = 0; g < r.games.size(); ++g) {
    CAPTURE(g);
    CHECK(r.games[g].kind == r.truth[g].kind);
    CHECK(r.games[g].turner_track == r.truth[g].turner_track);
    CHECK(r.games[g].other_track == r.truth[g].other_track);
    CHECK(r.games[g].t0_s == doctest::Approx(r.truth[g].t0_s));
    CheckManeuvers(r.truth[g], r.games[g]);
  }
  MatchOptions mo;
  mo.models = {"ac", "nac", "maxmax"};
  const MatchRun run = MatchGames(Scenarios(r.games), mo, 0, {}, nullptr);
  REQUIRE(run.errors.empty());
  REQUIRE(run.results.size() == 200);
  const double ac = Rate(run.results, "ac"), nac = Rate(run.results, "nac"),
               maxmax = Rate(run.results, "maxmax");
  MESSAGE("AC drivers: ac " << ac << ", nac " << nac << ", maxmax " << maxmax);
  CHECK(ac >= 0.95);
  CHECK(nac < ac - 0.3);
  CHECK(maxmax < ac - 0.1);
}

TEST_CASE("200 games of NAC drivers: nac matches at >= 0.95, ac measurably less") {
  SynthOptions o;
  o.games = 200;
  o.seed = 8;
  o.models = {"nac"};
  const Recovered r = WriteReadExtract(o, DatasetFormat::kInteraction);
  REQUIRE(r.games.size() == r.truth.size());
  MatchOptions mo;
  mo.models = {"ac", "nac"};
  const MatchRun run = MatchGames(Scenarios(r.games), mo, 0, {}, nullptr);
  REQUIRE(run.results.size() == 200);
  const double ac = Rate(run.results, "ac"), nac = Rate(run.results, "nac");
  MESSAGE("NAC drivers: ac " << ac << ", nac " << nac);
  CHECK(nac >= 0.95);
  CHECK(ac < nac - 0.3);
  // the authors' counting scores each vehicle: never below the game counting
  mo.counting = MatchCounting::kVehicle;
  const MatchRun halves = MatchGames(Scenarios(r.games), mo, 0, {}, nullptr);
  CHECK(Rate(halves.results, "ac") >= ac);
  CHECK(Rate(halves.results, "nac") >= nac);
}

// the confusion matrix's diagonal as scripts/reproduce.sh draws it (150 games, seed 1,
// INTERACTION format): drivers of each set-valued model are matched by their own model at
// >= 0.95 even when an ambiguous level counts only the maneuver taken as observed (QLk is
// left out: its rule P >= 0.5 does not recover a nearly uniform distribution's choices)
TEST_CASE("drivers of every set-valued model are matched by it at >= 0.95 under strict ambiguity") {
  for (const std::string model : {"ac", "nac", "maxmax", "maxmin", "l1", "spne", "sspe", "mspe", "robust"}) {
    CAPTURE(model);
    SynthOptions o;
    o.games = 150;
    o.seed = 1;
    o.models = {model};
    const Recovered r = WriteReadExtract(o, DatasetFormat::kInteraction);
    REQUIRE(r.games.size() == r.truth.size());
    MatchOptions mo;
    mo.models = {model};
    mo.ambiguity = AmbiguityRule::kStrict;
    const MatchRun run = MatchGames(Scenarios(r.games), mo, 0, {}, nullptr);
    REQUIRE(run.results.size() == 150);
    const double rate = Rate(run.results, model);
    MESSAGE(model << " drivers, strict: " << rate);
    CHECK(rate >= 0.95);
  }
}

TEST_CASE("on a mixed AC/NAC population only vehicle counting with strict ambiguity gives AC + NAC near 1") {
  // the paper's AC and NAC rates sum to 1 in every column of its Table 1; which counting
  // gives that on drivers who are all AC or NAC? game counting needs one type pair to fit
  // both vehicles with the same model (a mixed pair fits neither: the sum falls short);
  // decision counting lets each level be fitted by either (levels where both automata act
  // alike count twice: above 1); vehicle counting scores each vehicle by its own automaton,
  // and strict ambiguity keeps a level from fitting both
  SynthOptions o;
  o.games = 150;
  o.seed = 2;
  o.models = {"ac", "nac"};
  const Recovered r = WriteReadExtract(o, DatasetFormat::kInteraction);
  MatchOptions mo;
  mo.models = {"ac", "nac"};
  auto sum = [&](MatchCounting counting, AmbiguityRule rule) {
    mo.counting = counting;
    mo.ambiguity = rule;
    const MatchRun run = MatchGames(Scenarios(r.games), mo, 0, {}, nullptr);
    REQUIRE(run.errors.empty());
    return Rate(run.results, "ac") + Rate(run.results, "nac");
  };
  const double vehicle_strict = sum(MatchCounting::kVehicle, AmbiguityRule::kStrict);
  const double vehicle_lenient = sum(MatchCounting::kVehicle, AmbiguityRule::kLenient);
  const double game_strict = sum(MatchCounting::kGame, AmbiguityRule::kStrict);
  const double decision_strict = sum(MatchCounting::kDecision, AmbiguityRule::kStrict);
  MESSAGE("AC + NAC: vehicle/strict " << vehicle_strict << ", vehicle/lenient " << vehicle_lenient << ", game/strict "
                                      << game_strict << ", decision/strict " << decision_strict);
  CHECK(vehicle_strict == doctest::Approx(1.0).epsilon(0.05));
  CHECK(vehicle_lenient > vehicle_strict);  // an ambiguous level fits both automata
  CHECK(game_strict < 0.8);
  CHECK(decision_strict > 1.2);
}

TEST_CASE("all three formats give the same games") {
  SynthOptions o;
  o.games = 30;
  o.seed = 11;
  o.models = {"ac", "nac"};
  const Recovered ind = WriteReadExtract(o, DatasetFormat::kInd);
  const Recovered interaction = WriteReadExtract(o, DatasetFormat::kInteraction);
  const Recovered ngsim = WriteReadExtract(o, DatasetFormat::kNgsim);
  REQUIRE(ind.games.size() == 30);
  for (const Recovered* other : {&interaction, &ngsim}) {
    REQUIRE(other->games.size() == ind.games.size());
    // NGSIM's clock starts at its earliest row: compare starts relative to the first game
    const double shift = other->games[0].t0_s - ind.games[0].t0_s;
    for (size_t g = 0; g < ind.games.size(); ++g) {
      CAPTURE(g);
      const ExtractedGame& a = ind.games[g];
      const ExtractedGame& b = other->games[g];
      CHECK(b.kind == a.kind);
      CHECK(b.turner_track == a.turner_track);
      CHECK(b.other_track == a.other_track);
      CHECK(b.t0_s - shift == doctest::Approx(a.t0_s));
      for (int v = 0; v < 2; ++v) {
        const VehicleDef& x = a.scenario.vehicles[static_cast<size_t>(v)];
        const VehicleDef& y = b.scenario.vehicles[static_cast<size_t>(v)];
        CHECK(y.speed_mps == doctest::Approx(x.speed_mps).epsilon(1e-6));
        CHECK(std::fabs(y.s0_m - x.s0_m) < 0.05);
        CHECK(std::fabs(y.accel_mps2 - x.accel_mps2) < 0.05);
      }
      CheckManeuvers(ind.truth[g], b);
    }
  }
}

}  // namespace
}  // namespace gdch
