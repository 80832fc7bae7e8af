// Plan curves: hand-computed points on lines and arcs, exact recovery of sampled arcs, and the
// fit's tolerance on many random polylines of lines, arcs and noise.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/geom/plan_curve.h"

using namespace gdch;

TEST_CASE("CurvePoint: a quarter circle of radius 10 and a line, by hand") {
  const CurvePiece arc{Vec2(0, 0), 0.0, 10.0 * M_PI / 2, 0.1};
  CHECK(CurvePoint(arc, arc.length_m).x() == doctest::Approx(10.0));
  CHECK(CurvePoint(arc, arc.length_m).y() == doctest::Approx(10.0));
  CHECK(CurveHeading(arc, arc.length_m) == doctest::Approx(M_PI / 2));
  const CurvePiece right{Vec2(1, 2), M_PI / 2, 5.0 * M_PI, -0.2};  // half a circle, clockwise
  CHECK(CurvePoint(right, right.length_m).x() == doctest::Approx(11.0));
  CHECK(CurvePoint(right, right.length_m).y() == doctest::Approx(2.0).epsilon(1e-9));
  const CurvePiece line{Vec2(1, 1), M_PI / 4, std::sqrt(2.0), 0.0};
  CHECK(CurvePoint(line, line.length_m).x() == doctest::Approx(2.0));
  CHECK(CurvePoint(line, line.length_m).y() == doctest::Approx(2.0));
}

TEST_CASE("FitPlanCurve: a sampled arc comes back as one arc, a line and an arc as a few pieces") {
  std::vector<Vec2> arc;
  for (int k = 0; k <= 90; ++k) {
    const double a = k * M_PI / 180;
    arc.emplace_back(20 + 15 * std::sin(a), 15 - 15 * std::cos(a));
  }
  const std::vector<CurvePiece> one = FitPlanCurve(arc, 0.02);
  REQUIRE(one.size() == 1);
  CHECK(one[0].curvature_per_m == doctest::Approx(1.0 / 15));
  CHECK(one[0].length_m == doctest::Approx(15 * M_PI / 2));
  CHECK(one[0].heading_rad == doctest::Approx(0.0).epsilon(1e-9));
  // 20 m straight, then the arc: the line may take the arc's first few metres (within the
  // tolerance), the headings at the joints stay within a few degrees
  std::vector<Vec2> pts = {Vec2(0, 0), Vec2(10, 0)};
  pts.insert(pts.end(), arc.begin(), arc.end());
  const std::vector<CurvePiece> pieces = FitPlanCurve(pts, 0.02);
  CHECK(pieces.size() <= 3);
  CHECK(std::abs(pieces[0].curvature_per_m) < 1e-3);
  CHECK(pieces[0].length_m >= 20.0);
  for (size_t i = 0; i + 1 < pieces.size(); ++i)
    CHECK(std::abs(CurveHeading(pieces[i], pieces[i].length_m) - pieces[i + 1].heading_rad) < 0.06);
  CHECK(PlanCurveDeviation(pieces, pts, 0.002) < 0.0205);
}

TEST_CASE("FitPlanCurve: within the tolerance on random polylines, and pieces join end to end") {
  std::mt19937 rng(20261224);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    CAPTURE(trial);
    // a random chain of lines and arcs sampled at a random step, with some noise
    std::vector<Vec2> pts = {Vec2(100 * unit(rng), 100 * unit(rng))};
    double heading = 2 * M_PI * unit(rng);
    const double step = 0.3 + 2.0 * unit(rng), noise = trial % 3 == 0 ? 0.03 * unit(rng) : 0.0;
    for (int part = 0; part < 3; ++part) {
      const double length = 5 + 25 * unit(rng);
      const double curvature = unit(rng) < 0.4 ? 0.0 : (unit(rng) - 0.5) * 0.3;
      const int n = static_cast<int>(std::ceil(length / step));
      const CurvePiece truth{pts.back(), heading, length, curvature};
      for (int k = 1; k <= n; ++k) {
        const Vec2 p = CurvePoint(truth, length * k / n);
        pts.push_back(p + noise * Vec2(unit(rng) - 0.5, unit(rng) - 0.5));
      }
      heading = CurveHeading(truth, length);
    }
    for (double tol : {0.05, 0.01}) {
      const std::vector<CurvePiece> pieces = FitPlanCurve(pts, tol);
      CHECK(PlanCurveDeviation(pieces, pts, 0.5 * tol) <= 1.02 * tol);
      CHECK((pieces.front().start - pts.front()).norm() < 1e-9);
      for (size_t i = 0; i + 1 < pieces.size(); ++i)
        CHECK((CurvePoint(pieces[i], pieces[i].length_m) - pieces[i + 1].start).norm() < 1e-6);
      CHECK((CurvePoint(pieces.back(), pieces.back().length_m) - pts.back()).norm() < 1e-6);
      CHECK(pieces.size() < pts.size());
    }
  }
}

TEST_CASE("FitPlanCurve: fewer than two distinct points is refused") {
  CHECK_THROWS_AS(FitPlanCurve({Vec2(1, 1), Vec2(1, 1)}, 0.05), std::invalid_argument);
}
