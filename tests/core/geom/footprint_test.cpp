#include <doctest/doctest.h>

#include <cmath>

#include "core/geom/footprint.h"
#include "core/geom/polyline.h"
#include "tests/core/test_util.h"

using gdch::AxisGapBound;
using gdch::BoxGap;
using gdch::Footprint;
using gdch::FootprintGap;
using gdch::OrientedBox;
using gdch::ProjectedGapBound;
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
    // the projected bound never exceeds the gap, and beats the circles' bound
    const OrientedBox oa{a.centre.x(), a.centre.y(), std::cos(a.heading_rad),
                         std::sin(a.heading_rad), 0.5 * a.length_m, 0.5 * a.width_m};
    const OrientedBox ob{b.centre.x(), b.centre.y(), std::cos(b.heading_rad),
                         std::sin(b.heading_rad), 0.5 * b.length_m, 0.5 * b.width_m};
    const Vec2 d = b.centre - a.centre;
    const double projected = ProjectedGapBound(oa, ob, d.x(), d.y(), dc);
    CHECK(projected <= BoxGap(oa, ob) + 1e-12);
    CHECK(projected >= dc - a.CircumRadius() - b.CircumRadius() - 1e-12);
    // so does the separating-axis bound, in either order; it is at most 0 when they touch
    const double axes = AxisGapBound(oa, ob);
    CHECK(axes <= BoxGap(oa, ob) + 1e-12);
    CHECK(axes == doctest::Approx(AxisGapBound(ob, oa)).epsilon(1e-12));
    if (g == 0.0) CHECK(axes <= 1e-12);
  }
}

TEST_CASE("footprint gap: the projected bound, hand-computed") {
  // nose to tail on the x axis: the bound is the gap, 10 - 2.25 - 2.25
  const OrientedBox a{0.0, 0.0, 1.0, 0.0, 2.25, 0.9}, b{10.0, 0.0, 1.0, 0.0, 2.25, 0.9};
  CHECK(ProjectedGapBound(a, b, 10.0, 0.0, 10.0) == doctest::Approx(5.5));
  CHECK(BoxGap(a, b) == doctest::Approx(5.5));
  // b turned across at (0, 10): a's half width 0.9 and b's half length 2.25 along y
  const OrientedBox c{0.0, 10.0, 0.0, 1.0, 2.25, 0.9};
  CHECK(ProjectedGapBound(a, c, 0.0, 10.0, 10.0) == doctest::Approx(10.0 - 0.9 - 2.25));
  // diagonal (3, 4), both along x: extents 2.25 * 3/5 + 0.9 * 4/5 each, so 5 - 2 * 2.07
  const OrientedBox e{3.0, 4.0, 1.0, 0.0, 2.25, 0.9};
  CHECK(ProjectedGapBound(a, e, 3.0, 4.0, 5.0) == doctest::Approx(5.0 - 2.0 * 2.07));
  CHECK(ProjectedGapBound(a, e, 3.0, 4.0, 5.0) <= BoxGap(a, e));
}

TEST_CASE("footprint gap: the separating-axis bound, hand-computed") {
  // nose to tail: a corner meets an edge, so the bound is the gap, 10 - 2.25 - 2.25
  const OrientedBox a{0.0, 0.0, 1.0, 0.0, 2.25, 0.9}, b{10.0, 0.0, 1.0, 0.0, 2.25, 0.9};
  CHECK(AxisGapBound(a, b) == doctest::Approx(5.5));
  // b turned across at (0, 10): along a's y axis 10 - 0.9 - 2.25
  const OrientedBox c{0.0, 10.0, 0.0, 1.0, 2.25, 0.9};
  CHECK(AxisGapBound(a, c) == doctest::Approx(10.0 - 0.9 - 2.25));
  CHECK(BoxGap(a, c) == doctest::Approx(10.0 - 0.9 - 2.25));
  // diagonal squares (2 x 2) at (0, 0) and (4, 4): corners (1, 1) and (3, 3) are nearest,
  // the gap is sqrt(8), the best axis leaves 4 - 1 - 1 = 2
  const OrientedBox s{0.0, 0.0, 1.0, 0.0, 1.0, 1.0}, t{4.0, 4.0, 1.0, 0.0, 1.0, 1.0};
  CHECK(AxisGapBound(s, t) == doctest::Approx(2.0));
  CHECK(BoxGap(s, t) == doctest::Approx(std::sqrt(8.0)));
  // a square turned 45 degrees at (4, 0) pointing a corner at s's side: its half extent along
  // x is sqrt(2), so the bound is the gap, 4 - 1 - sqrt(2); along its own axes it is less
  const double r = std::sqrt(0.5);
  const OrientedBox u{4.0, 0.0, r, r, 1.0, 1.0};
  CHECK(AxisGapBound(s, u) == doctest::Approx(3.0 - std::sqrt(2.0)));
  CHECK(BoxGap(s, u) == doctest::Approx(3.0 - std::sqrt(2.0)));
  // overlapping, offset 1 m along x: negative, the largest of the axes' overlaps (across,
  // 0 - 0.9 - 0.9, against 1 - 2.25 - 2.25 along)
  const OrientedBox v{1.0, 0.0, 1.0, 0.0, 2.25, 0.9};
  CHECK(AxisGapBound(a, v) == doctest::Approx(-1.8));
  CHECK(BoxGap(a, v) == 0.0);
}
