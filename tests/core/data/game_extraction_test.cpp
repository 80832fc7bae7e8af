// The extraction rule on hand-made tracks: a clear left turn with an oncoming car, a right
// turn into crossing traffic, and pairs that must not be games.
#include <doctest/doctest.h>

#include <cmath>
#include <set>
#include <string>

#include "core/data/game_extraction.h"
#include "core/data/match_rate.h"
#include "core/data/track_geometry.h"

namespace gdch {
namespace {

constexpr double kPi = 3.14159265358979323846;

// a track along a polyline at constant speed, sampled at 10 Hz from t_begin
RecordedTrack Drive(int64_t id, const std::vector<Vec2>& polyline, double speed, double t_begin,
                    double duration) {
  RecordedTrack t;
  t.id = id;
  t.agent_class = "car";
  std::vector<double> run = {0.0};
  for (size_t k = 1; k < polyline.size(); ++k)
    run.push_back(run.back() + (polyline[k] - polyline[k - 1]).norm());
  for (int f = 0; f <= static_cast<int>(std::lround(duration * 10)); ++f) {
    const double s = std::min(run.back(), speed * f * 0.1);
    size_t k = 1;
    while (k + 1 < run.size() && run[k] < s) ++k;
    const double w = (s - run[k - 1]) / (run[k] - run[k - 1]);
    const Vec2 p = polyline[k - 1] + w * (polyline[k] - polyline[k - 1]);
    const Vec2 d = polyline[k] - polyline[k - 1];
    t.samples.push_back({t_begin + f * 0.1, p.x(), p.y(), std::atan2(d.y(), d.x()), speed, 0.0});
  }
  return t;
}

std::vector<Vec2> Line(Vec2 a, Vec2 b) {
  std::vector<Vec2> pts;
  const int n = static_cast<int>(std::ceil((b - a).norm()));
  for (int k = 0; k <= n; ++k) pts.push_back(a + (b - a) * (static_cast<double>(k) / n));
  return pts;
}

// north from (1.75, -40) to y = -10, a left arc of radius 12 about (-10.25, -10), west to x = -50
std::vector<Vec2> LeftTurnPath() {
  std::vector<Vec2> pts = Line({1.75, -40}, {1.75, -10});
  for (int k = 1; k <= 45; ++k) {
    const double a = kPi / 2 * k / 45;
    pts.push_back(Vec2(-10.25 + 12 * std::cos(a), -10 + 12 * std::sin(a)));
  }
  for (const Vec2& p : Line({-10.25, 2}, {-50, 2})) pts.push_back(p);
  return pts;
}

Recording WithTracks(std::vector<RecordedTrack> tracks) {
  Recording rec;
  rec.dataset = "test";
  rec.id = "hand";
  rec.frame_rate_hz = 10;
  rec.tracks = std::move(tracks);
  return rec;
}

TEST_CASE("track shapes: left, right and straight from the driven geometry") {
  CHECK(ClassifyTrack(Drive(1, LeftTurnPath(), 6, 0, 20)).turn == TurnKind::kLeft);
  const TrackShape left = ClassifyTrack(Drive(1, LeftTurnPath(), 6, 0, 20));
  CHECK(left.heading_change_rad == doctest::Approx(kPi / 2).epsilon(0.02));
  CHECK(ClassifyTrack(Drive(2, Line({-1.75, 40}, {-1.75, -50}), 8, 0, 12)).turn ==
        TurnKind::kStraight);
  // a right turn: the left-turn path mirrored in x
  std::vector<Vec2> right = LeftTurnPath();
  for (Vec2& p : right) p.x() = -p.x();
  CHECK(ClassifyTrack(Drive(3, right, 6, 0, 20)).turn == TurnKind::kRight);
  // too short to tell
  CHECK(ClassifyTrack(Drive(4, Line({0, 0}, {0, 10}), 5, 0, 2)).turn == TurnKind::kOther);
}

TEST_CASE(
    "a clear left turn with an oncoming car is one LT game, starting when both are within "
    "approach_m") {
  const Recording rec = WithTracks(
      {Drive(11, LeftTurnPath(), 6, 0, 14), Drive(12, Line({-1.75, 40}, {-1.75, -60}), 8, 0, 12)});
  ExtractionOptions options;
  const ExtractionReport report = ExtractGames(rec, options);
  REQUIRE(report.games.size() == 1);
  const ExtractedGame& g = report.games[0];
  CHECK(g.kind == GameKind::kLeftTurn);
  CHECK(g.turner_track == 11);
  CHECK(g.other_track == 12);
  // the turner crosses x = -1.75 on the arc where cos(a) = (-1.75 + 10.25) / 12, so the
  // conflict is at y_c = -10 + 12 sin(a) = -1.53 m; the oncoming car (y = 40 - 8 t) is 40 m
  // before it from t = -y_c / 8 = 0.19 s: the first frame is 0.2 s; the
  // turner is then well within 40 m (39.4 m at t = 0)
  const double a = std::acos(8.5 / 12.0), y_c = -10 + 12 * std::sin(a);
  CHECK(y_c == doctest::Approx(-1.53).epsilon(0.01));
  CHECK(g.t0_s == doctest::Approx(0.2));
  const Scenario& s = g.scenario;
  REQUIRE(s.vehicles.size() == 2);
  CHECK(s.road.FindPath(s.vehicles[0].path)->kind == PathKind::kLeftTurn);
  CHECK(s.game.dt_p_s == 2.0);
  CHECK(s.game.dt_h_s == 6.0);
  // initial states: speeds as observed; the oncoming car is 8 * 0.2 m down its path
  CHECK(s.vehicles[0].speed_mps == doctest::Approx(6.0));
  CHECK(s.vehicles[1].speed_mps == doctest::Approx(8.0));
  // wait trajectories stop stop_clearance before the conflict point
  const PathDef* other_path = s.road.FindPath(s.vehicles[1].path);
  REQUIRE(other_path->stop_s_m);
  CHECK(*other_path->stop_s_m ==
        doctest::Approx(40.0 - y_c - options.stop_clearance_m).epsilon(0.01));
  // both drove on at constant speed: proceed at every level
  REQUIRE(s.observed);
  REQUIRE(s.observed->maneuvers.size() == 2);
  for (const ObservedManeuvers& m : s.observed->maneuvers) {
    CHECK(m.levels.size() == 3);
    for (Maneuver x : m.levels) CHECK(x == Maneuver::kProceed);
  }
  // observed tracks from t0, in game time
  CHECK(s.observed->tracks[0].samples.front().t_s == doctest::Approx(0.0));
}

TEST_CASE("a right turn in front of crossing traffic is one RT game") {
  std::vector<Vec2> right = LeftTurnPath();
  for (Vec2& p : right) p.x() = -p.x();  // north, then a right arc, then east along y = 2
  // the crossing vehicle drives east along y = 2 from x = -40
  const Recording rec =
      WithTracks({Drive(21, right, 5, 0, 16), Drive(22, Line({-40, 2}, {60, 2}), 9, 0, 11)});
  const ExtractionReport report = ExtractGames(rec, ExtractionOptions{});
  REQUIRE(report.games.size() == 1);
  CHECK(report.games[0].kind == GameKind::kRightTurn);
  CHECK(report.games[0].turner_track == 21);
}

// the one skipped pair of a recording, or a failed check naming what was found
SkipReason OnlySkipReason(const Recording& rec, const ExtractionOptions& options = {}) {
  const ExtractionReport report = ExtractGames(rec, options);
  CHECK(report.games.empty());
  REQUIRE(report.skipped.size() == 1);
  INFO("detail: " << report.Detail(report.skipped[0]));
  return report.skipped[0].reason;
}

TEST_CASE("pairs that are not games, each with its reason") {
  const Recording straight = WithTracks({Drive(1, Line({1.75, -40}, {1.75, 60}), 8, 0, 12),
                                         Drive(2, Line({-1.75, 40}, {-1.75, -60}), 8, 0, 12)});
  const ExtractionReport none = ExtractGames(straight, ExtractionOptions{});
  CHECK(none.games.empty());
  CHECK(none.candidate_pairs == 0);  // no turner: no candidate pair
  CHECK(none.skipped.empty());
  // a left-turner with a car behind it, same direction: not oncoming
  CHECK(OnlySkipReason(WithTracks({Drive(3, LeftTurnPath(), 6, 0, 14),
                                   Drive(4, Line({1.75, -60}, {1.75, 60}), 8, 0, 14)})) ==
        SkipReason::kNotOncoming);
  // a right-turner and a car coming the other way along the road it turns into
  std::vector<Vec2> right = LeftTurnPath();
  for (Vec2& p : right) p.x() = -p.x();
  CHECK(OnlySkipReason(WithTracks({Drive(21, right, 5, 0, 16),
                                   Drive(22, Line({60, 6}, {-40, 6}), 9, 0, 11)})) ==
        SkipReason::kNotMergedInto);
  // the oncoming car comes a minute later: never present together
  CHECK(OnlySkipReason(WithTracks({Drive(5, LeftTurnPath(), 6, 0, 14),
                                   Drive(6, Line({-1.75, 40}, {-1.75, -60}), 8, 60, 12)})) ==
        SkipReason::kNoTimeOverlap);
  // an oncoming car far to the west: the paths never cross
  CHECK(OnlySkipReason(WithTracks({Drive(9, LeftTurnPath(), 6, 0, 14),
                                   Drive(10, Line({-80, 40}, {-80, -60}), 8, 0, 12)})) ==
        SkipReason::kNoConflict);
  // the oncoming car is through the conflict before the turner comes within approach_m
  ExtractionOptions tight;
  tight.approach_m = 15;
  CHECK(OnlySkipReason(WithTracks({Drive(7, LeftTurnPath(), 6, 0, 14),
                                   Drive(8, Line({-1.75, 10}, {-1.75, -60}), 8, 0, 8)}),
                       tight) == SkipReason::kPassedConflict);
  // the oncoming car passes the crossing in its last two seconds, the slow turner still far
  // away: the window for a start ends before either comes near
  CHECK(OnlySkipReason(WithTracks({Drive(11, LeftTurnPath(), 1.5, 0, 80),
                                   Drive(12, Line({-1.75, 40}, {-1.75, -6}), 8, 0, 5.7)}),
                       tight) == SkipReason::kNeverWithinApproach);
  // a horizon of 30 s is 15 decision levels, more than a game supports: no game can be built
  ExtractionOptions long_horizon;
  long_horizon.dt_h_s = 30;
  CHECK(OnlySkipReason(WithTracks({Drive(13, LeftTurnPath(), 6, 0, 14),
                                   Drive(14, Line({-1.75, 40}, {-1.75, -60}), 8, 0, 12)}),
                       long_horizon) == SkipReason::kNotInstantiable);
  // the oncoming car sampled half a frame off the turner's clock: the game's start is between
  // its samples, so its play from the start is not observed
  CHECK(OnlySkipReason(WithTracks({Drive(17, LeftTurnPath(), 6, 0, 14),
                                   Drive(18, Line({-1.75, 40}, {-1.75, -60}), 8, 0.05, 12)})) ==
        SkipReason::kNotObserved);
  // a track over 100 km long has no path: that track is in no pair
  const Recording too_long = WithTracks({Drive(15, LeftTurnPath(), 6, 0, 14),
                                         Drive(16, Line({-1.75, 40}, {-1.75, -100100}), 70, 0,
                                               1431)});
  const ExtractionReport long_report = ExtractGames(too_long, ExtractionOptions{});
  REQUIRE(long_report.skipped.size() == 1);
  CHECK(long_report.skipped[0].reason == SkipReason::kPathNotBuilt);
  CHECK(long_report.skipped[0].other_track == 16);
  CHECK(long_report.skipped[0].turner_track == -1);
  CHECK(long_report.candidate_pairs == 0);
  // every reason has its own name
  std::set<std::string> names;
  for (SkipReason r : AllSkipReasons()) names.insert(SkipReasonName(r));
  CHECK(names.size() == AllSkipReasons().size());
  CHECK(names.count("never_within_approach") == 1);
}

TEST_CASE("extraction on two threads gives the report of one") {
  const Recording rec = WithTracks(
      {Drive(1, LeftTurnPath(), 6, 0, 14), Drive(2, Line({-1.75, 40}, {-1.75, -60}), 8, 0, 12),
       Drive(3, LeftTurnPath(), 5, 3, 16), Drive(4, Line({-1.75, 60}, {-1.75, -60}), 9, 2, 13),
       Drive(5, Line({1.75, -60}, {1.75, 60}), 8, 0, 14)});
  const ExtractionReport one = ExtractGames(rec, ExtractionOptions{}, 1);
  const ExtractionReport two = ExtractGames(rec, ExtractionOptions{}, 2);
  CHECK(one.games.size() >= 2);
  REQUIRE(one.games.size() == two.games.size());
  for (size_t k = 0; k < one.games.size(); ++k) {
    CHECK(one.games[k].turner_track == two.games[k].turner_track);
    CHECK(one.games[k].other_track == two.games[k].other_track);
    CHECK(one.games[k].t0_s == two.games[k].t0_s);
  }
  REQUIRE(one.skipped.size() == two.skipped.size());
  for (size_t k = 0; k < one.skipped.size(); ++k) {
    CHECK(one.skipped[k].turner_track == two.skipped[k].turner_track);
    CHECK(one.skipped[k].other_track == two.skipped[k].other_track);
    CHECK(one.skipped[k].reason == two.skipped[k].reason);
  }
  CHECK(one.candidate_pairs == two.candidate_pairs);
  CHECK(one.candidate_pairs == static_cast<int64_t>(one.games.size() + one.skipped.size()));
  // handed on as they come: the same pairs in the same order, none kept in the report
  std::vector<SkippedPair> streamed;
  const ExtractionReport sunk =
      ExtractGames(rec, ExtractionOptions{}, 2, [&](const ExtractionReport& part) {
        for (const SkippedPair& p : part.skipped) streamed.push_back(p);
      });
  CHECK(sunk.skipped.empty());
  CHECK(sunk.games.size() == one.games.size());
  REQUIRE(streamed.size() == one.skipped.size());
  for (size_t k = 0; k < streamed.size(); ++k) {
    CHECK(streamed[k].turner_track == one.skipped[k].turner_track);
    CHECK(streamed[k].other_track == one.skipped[k].other_track);
    CHECK(streamed[k].reason == one.skipped[k].reason);
  }
}

TEST_CASE("more turners than one chunk: the same games and skipped pairs on any threads") {
  std::vector<RecordedTrack> tracks;
  for (int k = 0; k < 70; ++k) tracks.push_back(Drive(100 + k, LeftTurnPath(), 6, 20.0 * k, 14));
  tracks.push_back(Drive(1, Line({-1.75, 40}, {-1.75, -60}), 8, 0, 12));
  tracks.push_back(Drive(2, Line({-1.75, 60}, {-1.75, -60}), 9, 400, 13));
  const Recording rec = WithTracks(tracks);
  const ExtractionReport one = ExtractGames(rec, ExtractionOptions{}, 1);
  std::vector<SkippedPair> streamed;
  const ExtractionReport two = ExtractGames(rec, ExtractionOptions{}, 2, [&](const auto& part) {
    for (const SkippedPair& p : part.skipped) streamed.push_back(p);
  });
  CHECK(one.turning_tracks == 70);
  CHECK(one.candidate_pairs == 140);
  CHECK(one.games.size() == 2);  // turner 100 with car 1 at t = 0, turner 120 with car 2 at 400
  REQUIRE(two.games.size() == one.games.size());
  for (size_t k = 0; k < one.games.size(); ++k)
    CHECK(two.games[k].turner_track == one.games[k].turner_track);
  REQUIRE(streamed.size() == one.skipped.size());
  CHECK(streamed.size() == 138);
  for (size_t k = 0; k < streamed.size(); ++k) {
    CHECK(streamed[k].turner_track == one.skipped[k].turner_track);
    CHECK(streamed[k].other_track == one.skipped[k].other_track);
  }
}

TEST_CASE("a track without a path is handed on even when no turner is there to carry it") {
  const Recording rec =
      WithTracks({Drive(16, Line({-1.75, 40}, {-1.75, -100100}), 70, 0, 1431)});
  std::vector<std::string> details;
  const ExtractionReport report =
      ExtractGames(rec, ExtractionOptions{}, 1, [&](const ExtractionReport& part) {
        for (const SkippedPair& p : part.skipped) details.push_back(part.Detail(p));
      });
  REQUIRE(details.size() == 1);
  CHECK(!details[0].empty());
  CHECK(report.skipped.empty());
}

TEST_CASE("FittedAcceleration is the slope of the local quadratic") {
  RecordedTrack t;
  for (int f = 0; f <= 40; ++f) {
    const double u = f * 0.1;
    t.samples.push_back({u, 0, 0, 0, 3 + 2 * u + 0.5 * u * u, 0});
  }
  CHECK(FittedAcceleration(t, 1.0, 0.5) == doctest::Approx(3.0));
  // at the first sample the window is one-sided; the fit is still exact for a quadratic
  CHECK(FittedAcceleration(t, 0.0, 0.5) == doctest::Approx(2.0));
  CHECK(FittedAcceleration(t, 10.0, 0.5) == 0.0);  // no samples there
}

}  // namespace
}  // namespace gdch

namespace gdch {
namespace {

TEST_CASE("one game per turner: a turner meeting two oncoming cars keeps its first game") {
  // turner 1 turns left; car 2 comes at once, car 3 a little later: two games of turner 1
  const Recording rec =
      WithTracks({Drive(1, LeftTurnPath(), 4, 0, 30), Drive(2, Line({-1.75, 40}, {-1.75, -60}), 8, 0, 12),
                  Drive(3, Line({-1.75, 50}, {-1.75, -60}), 8, 1.5, 14),
                  Drive(4, LeftTurnPath(), 6, 40, 14), Drive(5, Line({-1.75, 40}, {-1.75, -60}), 8, 40, 12)});
  const ExtractionReport report = ExtractGames(rec, ExtractionOptions{});
  std::vector<Scenario> games;
  for (const ExtractedGame& g : report.games) games.push_back(g.scenario);
  int of_turner_1 = 0;
  for (const ExtractedGame& g : report.games) of_turner_1 += g.turner_track == 1 ? 1 : 0;
  REQUIRE(of_turner_1 == 2);
  REQUIRE(games.size() == 3);
  const std::vector<size_t> kept = OneGamePerTurner(games);
  REQUIRE(kept.size() == 2);
  CHECK(report.games[kept[0]].turner_track == 1);
  CHECK(report.games[kept[0]].other_track == 2);  // the earlier start
  CHECK(report.games[kept[1]].turner_track == 4);
  // games whose source names no tracks are each their own turner
  std::vector<Scenario> loose(2);
  loose[0].name = "a";
  loose[1].name = "a";
  CHECK(OneGamePerTurner(loose).size() == 2);
}

}  // namespace
}  // namespace gdch
