#include <doctest/doctest.h>

#include "core/geom/polyline.h"

using gdch::Vec2;

TEST_CASE("PolylineLength sums segment lengths") {
  CHECK(gdch::PolylineLength({{0, 0}, {3, 4}, {3, 10}}) == doctest::Approx(11.0));
  CHECK(gdch::PolylineLength({{1, 1}}) == 0.0);
}

TEST_CASE("RemoveNearDuplicatePoints keeps the ends exactly") {
  const auto out = gdch::RemoveNearDuplicatePoints({{0, 0}, {0, 0}, {1, 0}, {1.0000001, 0}, {2, 0}, {2, 0}}, 1e-3);
  REQUIRE(out.size() == 3);
  CHECK(out[0] == Vec2(0, 0));
  CHECK(out[1] == Vec2(1, 0));
  CHECK(out[2] == Vec2(2, 0));
  // all points coincide: one point remains
  CHECK(gdch::RemoveNearDuplicatePoints({{3, 3}, {3, 3}}, 1e-6).size() == 1);
}

TEST_CASE("ChaikinSmooth fixes the ends and cuts corners") {
  const std::vector<Vec2> square_corner = {{0, 0}, {10, 0}, {10, 10}};
  const auto s = gdch::ChaikinSmooth(square_corner, 1);
  // ends, then 1/4 and 3/4 points of each interior segment side of the corner
  REQUIRE(s.size() == 4);
  CHECK(s.front() == Vec2(0, 0));
  CHECK(s.back() == Vec2(10, 10));
  CHECK(s[1].isApprox(Vec2(7.5, 0)));
  CHECK(s[2].isApprox(Vec2(10, 2.5)));
}

TEST_CASE("ResampleUniform spaces points evenly along the length") {
  const auto r = gdch::ResampleUniform({{0, 0}, {10, 0}, {10, 10}}, 1.0);
  REQUIRE(r.size() == 21);
  for (size_t i = 1; i < r.size(); ++i) CHECK((r[i] - r[i - 1]).norm() == doctest::Approx(1.0));
  CHECK(r[10].isApprox(Vec2(10, 0)));
}

TEST_CASE("SegmentIntersection and PointInPolygon") {
  double t = -1;
  CHECK(gdch::SegmentIntersection({0, 0}, {10, 0}, {4, -1}, {4, 1}, &t));
  CHECK(t == doctest::Approx(0.4));
  CHECK_FALSE(gdch::SegmentIntersection({0, 0}, {10, 0}, {11, -1}, {11, 1}, &t));
  CHECK_FALSE(gdch::SegmentIntersection({0, 0}, {10, 0}, {0, 1}, {10, 1}, &t));  // parallel
  const std::vector<Vec2> box = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  CHECK(gdch::PointInPolygon({0, 0}, box));
  CHECK(gdch::PointInPolygon({1, 0}, box));  // boundary counts as inside
  CHECK_FALSE(gdch::PointInPolygon({1.01, 0}, box));
  CHECK(gdch::PointSegmentDistance({5, 3}, {0, 0}, {10, 0}) == doctest::Approx(3.0));
  CHECK(gdch::PointSegmentDistance({-3, 4}, {0, 0}, {10, 0}) == doctest::Approx(5.0));
}
