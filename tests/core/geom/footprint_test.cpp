#include <doctest/doctest.h>

#include <cmath>

#include "core/geom/footprint.h"
#include "core/geom/polyline.h"
#include "tests/core/test_util.h"

using gdch::Footprint;
using gdch::FootprintGap;
using gdch::Vec2;

namespace {

Footprint Box(double x, double y, double heading_deg, double length = 4.0, double width = 2.0) {
  return Footprint{Vec2(x, y), heading_deg * M_PI / 180.0, length, width};
}

// distance between the boundaries by dense sampling of both outlines (independent of the SAT code)
double SampledGap(const Footprint& a, const Footprint& b) {
  const auto ca = a.Corners(), cb = b.Corners();
  const std::vector<Vec2> poly_a(ca.begin(), ca.end()), poly_b(cb.begin(), cb.end());
  auto outline = [](const std::vector<Vec2>& c) {
    std::vector<Vec2> pts;
    for (int e = 0; e < 4; ++e)
      for (int k = 0; k < 100; ++k) pts.push_back(c[e] + (c[(e + 1) % 4] - c[e]) * (k / 100.0));
    return pts;
  };
  const auto pa = outline(poly_a), pb = outline(poly_b);
  // overlapping outlines, or one box inside the other
  bool touching = gdch::PointInPolygon(a.centre, poly_b) || gdch::PointInPolygon(b.centre, poly_a);
  for (const Vec2& p : pa) touching = touching || gdch::PointInPolygon(p, poly_b);
  for (const Vec2& p : pb) touching = touching || gdch::PointInPolygon(p, poly_a);
  if (touching) return 0.0;
  double best = 1e300;
  for (const Vec2& p : pa)
    for (const Vec2& q : pb) best = std::min(best, (p - q).norm());
  return best;
}

}  // namespace

TEST_CASE("footprint gap: hand-computed cases") {
  // side by side, parallel: centre distance 5 minus two half widths
  CHECK(FootprintGap(Box(0, 0, 0), Box(0, 5, 0)) == doctest::Approx(3.0));
  // nose to tail: 10 minus two half lengths
  CHECK(FootprintGap(Box(0, 0, 0), Box(10, 0, 0)) == doctest::Approx(6.0));
  // touching and overlapping
  CHECK(FootprintGap(Box(0, 0, 0), Box(4, 0, 0)) == doctest::Approx(0.0));
  CHECK(FootprintGap(Box(0, 0, 0), Box(3, 0, 0)) == 0.0);
  // crossing (one rotated 90 degrees on top of the other)
  CHECK(FootprintGap(Box(0, 0, 0), Box(0, 0, 90)) == 0.0);
  // rotated 90 degrees ahead: 5 - half length of A (2) - half width of B (1)
  CHECK(FootprintGap(Box(0, 0, 0), Box(5, 0, 90)) == doctest::Approx(2.0));
  // corner to corner of two unit squares (2 x 2) on a diagonal: (1,1) to (3,3)
  CHECK(FootprintGap(Box(0, 0, 0, 2, 2), Box(4, 4, 0, 2, 2)) == doctest::Approx(std::sqrt(8.0)));
  // a square rotated 45 degrees pointing its vertex at A's side: 4 - 1 - sqrt(2)
  CHECK(FootprintGap(Box(0, 0, 0, 2, 2), Box(4, 0, 45, 2, 2)) == doctest::Approx(3.0 - std::sqrt(2.0)));
}

TEST_CASE("footprint gap: properties on random pairs") {
  auto rng = gdch::test::Rng();
  for (int trial = 0; trial < 300; ++trial) {
    const Footprint a = Box(gdch::test::Uniform(rng, -3, 3), gdch::test::Uniform(rng, -3, 3), gdch::test::Uniform(rng, -180, 180),
                            gdch::test::Uniform(rng, 2, 6), gdch::test::Uniform(rng, 1, 2.5));
    const Footprint b = Box(gdch::test::Uniform(rng, -8, 8), gdch::test::Uniform(rng, -8, 8), gdch::test::Uniform(rng, -180, 180),
                            gdch::test::Uniform(rng, 2, 6), gdch::test::Uniform(rng, 1, 2.5));
    const double g = FootprintGap(a, b);
    const double dc = (a.centre - b.centre).norm();
    CHECK(g >= 0.0);
    CHECK(g == doctest::Approx(FootprintGap(b, a)));
    CHECK(g <= dc + 1e-12);
    CHECK(g >= dc - a.CircumRadius() - b.CircumRadius() - 1e-9);
    // dense sampling of the outlines agrees to within the sampling step
    CHECK(std::abs(g - SampledGap(a, b)) < 0.05);
  }
}
