#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "core/geom/path.h"

using gdch::Path;
using gdch::Vec2;

TEST_CASE("a straight path: pose, projection, extrapolation") {
  const Path p({{0, 0}, {10, 0}});
  CHECK(p.length() == doctest::Approx(10.0));
  const auto pose = p.PoseAt(3.0);
  CHECK(pose.position.isApprox(Vec2(3, 0)));
  CHECK(pose.heading_rad == doctest::Approx(0.0));
  CHECK(pose.curvature_per_m == doctest::Approx(0.0));
  // beyond either end the path continues straight along its end tangent
  CHECK(p.PoseAt(12.0).position.isApprox(Vec2(12, 0)));
  CHECK(p.PoseAt(-1.0).position.isApprox(Vec2(-1, 0)));
  CHECK(p.Project({5, 3}) == doctest::Approx(5.0));
  CHECK(p.Project({-4, 1}) == doctest::Approx(0.0));
  const auto crossings = p.Crossings({6, -1}, {6, 1});
  REQUIRE(crossings.size() == 1);
  CHECK(crossings[0] == doctest::Approx(6.0));
}

TEST_CASE("a quarter circle: length, heading and curvature") {
  const double r = 12.0;
  std::vector<Vec2> arc;
  for (int k = 0; k <= 90; ++k) {
    const double a = M_PI / 2 * k / 90.0;
    arc.emplace_back(r * std::sin(a), r - r * std::cos(a));  // starts heading +x, turns left
  }
  const Path p(arc);
  CHECK(p.length() == doctest::Approx(M_PI / 2 * r).epsilon(0.01));
  const auto mid = p.PoseAt(p.length() / 2);
  CHECK(mid.heading_rad == doctest::Approx(M_PI / 4).epsilon(0.01));
  CHECK(mid.curvature_per_m == doctest::Approx(1.0 / r).epsilon(0.02));
  CHECK(p.PoseAt(p.length()).heading_rad == doctest::Approx(M_PI / 2).epsilon(0.02));
  CHECK(p.MaxAbsCurvature(0, p.length()) == doctest::Approx(1.0 / r).epsilon(0.05));
}

TEST_CASE("a sharp corner is smoothed into a bounded curvature") {
  const Path p({{0, 0}, {20, 0}, {20, 20}});
  // the corner becomes a curve of finite curvature; the ends stay put
  CHECK(p.PoseAt(0).position.isApprox(Vec2(0, 0)));
  CHECK(p.PoseAt(p.length()).position.isApprox(Vec2(20, 20)));
  CHECK(p.MaxAbsCurvature(0, p.length()) < 1.0);
  CHECK(p.MaxAbsCurvature(0, p.length()) > 0.05);
  CHECK(p.PoseAt(p.length() / 2).curvature_per_m > 0.0);  // a left turn
}

TEST_CASE("degenerate polylines are refused") {
  CHECK_THROWS_AS(Path({{1, 1}}), std::invalid_argument);
  CHECK_THROWS_AS(Path({{1, 1}, {1, 1}, {1, 1}}), std::invalid_argument);
  CHECK_THROWS_AS(Path({{0, 0}, {0.1, 0}}), std::invalid_argument);
  CHECK_THROWS_AS(Path({{0, 0}, {NAN, 1}}), std::invalid_argument);
}

TEST_CASE(
    "the largest curvature over a span bounds every pose in it, and is 0 on a straight stretch") {
  // straight for 50 m, then a bend, then straight again
  const Path p({{0, 0}, {50, 0}, {60, 2}, {68, 8}, {72, 18}, {72, 80}});
  for (int trial = 0; trial < 200; ++trial) {
    const double s0 = -5.0 + 0.61 * trial, s1 = s0 + 3.0 + 0.37 * (trial % 40);
    const double bound = p.MaxAbsCurvature(s0, s1);
    for (double s = s0; s <= s1; s += 0.05) CHECK(std::abs(p.PoseAt(s).curvature_per_m) <= bound);
    // a wider span never has less
    CHECK(p.MaxAbsCurvature(s0 - 1.0, s1 + 1.0) >= bound);
  }
  CHECK(p.MaxAbsCurvature(0.0, 12.0) == 0.0);
  CHECK(p.MaxAbsCurvature(-20.0, -5.0) == 0.0);  // before the start: extrapolated straight
  CHECK(p.MaxAbsCurvature(0.0, p.length()) > 0.05);
  CHECK(p.MaxAbsCurvature(p.length() + 1.0, p.length() + 9.0) == 0.0);
}
