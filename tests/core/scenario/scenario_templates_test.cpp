#include <doctest/doctest.h>

#include <cmath>

#include "core/base/input_error.h"
#include "core/geom/polyline.h"
#include "core/check/scenario_check.h"
#include "core/scenario/scenario_templates.h"
#include "core/scenario/world.h"
#include "tests/core/test_util.h"

using namespace gdch;

TEST_CASE("every template builds a valid scenario with its defaults") {
  for (const ScenarioTemplate& t : ScenarioTemplates()) {
    CAPTURE(t.name);
    const Scenario s = BuildScenarioFromTemplate(t.name, {});
    CHECK_NOTHROW(CheckScenario(s));
    CHECK(s.vehicles.size() >= 2);
  }
}

TEST_CASE("templates stay valid at the ends of their parameter ranges") {
  for (const ScenarioTemplate& t : ScenarioTemplates()) {
    for (const TemplateParam& p : t.params) {
      for (double v : {p.lo, p.hi}) {
        CAPTURE(t.name);
        CAPTURE(p.name);
        CAPTURE(v);
        try {
          CheckScenario(BuildScenarioFromTemplate(t.name, {{p.name, v}}));
        } catch (const InputError& e) {
          // a few combinations are refused on purpose, naming one of the template's parameters
          bool names_a_parameter = false;
          for (const TemplateParam& q : t.params) names_a_parameter |= e.location() == "--" + q.name;
          CHECK(names_a_parameter);
        }
      }
    }
  }
}

TEST_CASE("four-way geometry: stop lines, box and turn radii") {
  const Scenario s = BuildScenarioFromTemplate("four_way", {{"left_turn_radius_m", 15}, {"approach_length_m", 50}});
  const World world(s.road);
  const int left = world.PathIndex("nb_left");
  REQUIRE(left >= 0);
  // the approach ends at the stop line 50 m after the path starts
  REQUIRE(!world.stop_candidates(left).empty());
  CHECK(world.stop_candidates(left)[0] == doctest::Approx(50.0).epsilon(1e-3));
  // the arc's curvature is 1 / R in the middle of the turn
  const Path& p = world.path(left);
  double peak = 0.0;
  for (double x = 50; x < 80; x += 0.25) peak = std::max(peak, p.PoseAt(x).curvature_per_m);
  CHECK(peak == doctest::Approx(1.0 / 15.0).epsilon(0.08));
  // the left turn ends heading west, the right turn heading east
  CHECK(std::cos(p.PoseAt(p.length()).heading_rad) == doctest::Approx(-1.0).epsilon(1e-3));
  const Path& r = world.path(world.PathIndex("nb_right"));
  CHECK(std::cos(r.PoseAt(r.length()).heading_rad) == doctest::Approx(1.0).epsilon(1e-3));
  // the box is centred, with the left-turn geometry inside it: H = R - w / 2
  const IntersectionBox* box = s.road.FindBox("box");
  REQUIRE(box);
  CHECK(box->polygon[2].x() == doctest::Approx(15.0 - 1.75));
  // opposite approaches face each other: the oncoming through path heads south
  const Path& sb = world.path(world.PathIndex("sb_thru_0"));
  CHECK(std::sin(sb.PoseAt(10).heading_rad) == doctest::Approx(-1.0).epsilon(1e-6));
  CHECK(sb.PoseAt(10).position.x() == doctest::Approx(-1.75));
}

TEST_CASE("T-junction has no north arm") {
  const Scenario s = BuildScenarioFromTemplate("t_junction", {});
  for (const PathDef& p : s.road.paths) {
    CAPTURE(p.id);
    CHECK(p.id.rfind("sb_", 0) != 0);
    CHECK(p.id != "nb_thru_0");
  }
  CHECK(s.road.FindPath("wb_left") != nullptr);  // west-going traffic turns left into the stem
  CHECK(s.road.FindPath("nb_left") != nullptr);
}

TEST_CASE("the paper's scenarios: initial states as documented") {
  SUBCASE("IC: the left-turner starts inside the box, the oncoming pair side by side") {
    const Scenario s = BuildScenarioFromTemplate("ic", {});
    const World world(s.road);
    const VehicleDef& lt = s.vehicles[0];
    const Vec2 at = world.path(world.PathIndex(lt.path)).PoseAt(lt.s0_m).position;
    CHECK(PointInPolygon(at, s.road.FindBox("box")->polygon));
    CHECK(s.success.kind == SuccessKind::kIntersectionClearance);
    CHECK(s.game.trajectories.wait == 2);
    CHECK(s.game.trajectories.proceed == 3);
  }
  SUBCASE("MBI: the merging vehicle starts in the through lane, ahead of the on-lane vehicle") {
    const Scenario s = BuildScenarioFromTemplate("mbi", {});
    const World world(s.road);
    const Vec2 m = world.path(world.PathIndex("merge")).PoseAt(s.vehicles[0].s0_m).position;
    const Vec2 o = world.path(world.PathIndex("turn_left")).PoseAt(s.vehicles[1].s0_m).position;
    CHECK(std::abs(m.x() - 1.5 * 3.5) < 0.01);  // smoothing near the lane change moves it by millimetres
    CHECK(o.x() == doctest::Approx(0.5 * 3.5));
    CHECK(m.y() - o.y() == doctest::Approx(5.0).epsilon(1e-3));
  }
  SUBCASE("PP: parked at rest in the strip, approaching 30 m behind at 10 m/s") {
    const Scenario s = BuildScenarioFromTemplate("pp", {});
    const World world(s.road);
    const Vec2 p = world.path(world.PathIndex("pullout")).PoseAt(s.vehicles[0].s0_m).position;
    const Vec2 a = world.path(world.PathIndex("travel")).PoseAt(s.vehicles[1].s0_m).position;
    CHECK(s.vehicles[0].speed_mps == 0.0);
    CHECK(p.y() - a.y() == doctest::Approx(30.0).epsilon(1e-2));
    CHECK(s.vehicles[1].speed_mps == 10.0);
  }
}

TEST_CASE("template errors name the parameter") {
  CHECK_THROWS_WITH_AS(BuildScenarioFromTemplate("roundabout", {}), doctest::Contains("unknown template"), InputError);
  CHECK_THROWS_WITH_AS(BuildScenarioFromTemplate("four_way", {{"lanes_per_direction", 1.5}}),
                       "--lanes_per_direction: expected an integer in [1, 3], got 1.5", InputError);
  CHECK_THROWS_WITH_AS(BuildScenarioFromTemplate("lt", {{"left_turn_radius_m", 30}}),
                       "--left_turn_radius_m: expected a number in [12, 20], got 30", InputError);
}
