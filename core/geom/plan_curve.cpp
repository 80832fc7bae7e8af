#include "core/geom/plan_curve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/geom/polyline.h"

namespace gdch {

namespace {

// below this |curvature| [1/m] a piece is a straight line (a 1e6 m radius bends 100 m by 5 mm)
constexpr double kStraightCurvature = 1e-9;

// the arc from a to b through m (a line when the three are collinear)
CurvePiece PieceThrough(const Vec2& a, const Vec2& m, const Vec2& b) {
  const Vec2 chord = b - a;
  const double c = chord.norm();
  const double denom = (m - a).norm() * (b - m).norm() * c;
  double k = denom > 0 ? 2.0 * Cross(m - a, b - m) / denom : 0.0;
  CurvePiece piece;
  piece.start = a;
  const double chord_heading = std::atan2(chord.y(), chord.x());
  const double half_sin = std::clamp(0.5 * c * k, -1.0, 1.0);
  if (std::abs(k) < kStraightCurvature) k = 0.0;
  if (k == 0.0) {
    piece.heading_rad = chord_heading;
    piece.length_m = c;
    return piece;
  }
  const double sweep = 2.0 * std::asin(half_sin);
  piece.heading_rad = chord_heading - 0.5 * sweep;
  piece.length_m = sweep / k;
  piece.curvature_per_m = k;
  return piece;
}

// the arc from a at heading h [rad] to b (a line when b lies straight ahead); a length of 0
// when b lies behind a's normal, where no such arc runs forward
CurvePiece PieceFrom(const Vec2& a, double heading_rad, const Vec2& b) {
  const Vec2 chord = b - a;
  const double c = chord.norm();
  const double off = std::remainder(std::atan2(chord.y(), chord.x()) - heading_rad, 2.0 * M_PI);
  CurvePiece piece;
  piece.start = a;
  piece.heading_rad = heading_rad;
  if (std::abs(off) >= 0.5 * M_PI) return piece;
  const double k = c > 0 ? 2.0 * std::sin(off) / c : 0.0;
  if (std::abs(k) < kStraightCurvature) {
    piece.length_m = c * std::cos(off);
    return piece;
  }
  piece.curvature_per_m = k;
  piece.length_m = 2.0 * off / k;
  return piece;
}

// the curve sampled every step_m or finer, both ends included
std::vector<Vec2> Sampled(const std::vector<CurvePiece>& pieces, double step_m) {
  std::vector<Vec2> out;
  for (const CurvePiece& p : pieces) {
    const int n = std::max(1, static_cast<int>(std::ceil(p.length_m / step_m)));
    for (int k = out.empty() ? 0 : 1; k <= n; ++k) out.push_back(CurvePoint(p, p.length_m * k / n));
  }
  return out;
}

// the vertex of points[first..last] nearest the middle by arc length
size_t MiddleVertex(const std::vector<Vec2>& points, size_t first, size_t last) {
  double total = 0.0;
  for (size_t i = first; i < last; ++i) total += (points[i + 1] - points[i]).norm();
  double run = 0.0;
  size_t best = first + 1;
  double best_gap = std::numeric_limits<double>::infinity();
  for (size_t i = first + 1; i < last; ++i) {
    run += (points[i] - points[i - 1]).norm();
    if (std::abs(run - 0.5 * total) < best_gap) best_gap = std::abs(run - 0.5 * total), best = i;
  }
  return best;
}

}  // namespace

Vec2 CurvePoint(const CurvePiece& piece, double s_m) {
  const double h = piece.heading_rad, k = piece.curvature_per_m;
  if (k == 0.0) return piece.start + s_m * Vec2(std::cos(h), std::sin(h));
  return piece.start + Vec2(std::sin(h + k * s_m) - std::sin(h), std::cos(h) - std::cos(h + k * s_m)) / k;
}

double CurveHeading(const CurvePiece& piece, double s_m) { return piece.heading_rad + piece.curvature_per_m * s_m; }

double PlanCurveDeviation(const std::vector<CurvePiece>& pieces, const std::vector<Vec2>& points, double step_m) {
  const std::vector<Vec2> curve = Sampled(pieces, step_m);
  double worst = 0.0;
  for (const Vec2& p : points) worst = std::max(worst, PointPolylineDistance(p, curve));
  for (const Vec2& c : curve) worst = std::max(worst, PointPolylineDistance(c, points));
  return worst;
}

std::vector<CurvePiece> FitPlanCurve(const std::vector<Vec2>& input, double tolerance_m) {
  const std::vector<Vec2> points = RemoveNearDuplicatePoints(input, 1e-6);
  if (points.size() < 2) throw std::invalid_argument("FitPlanCurve: fewer than two distinct points");
  // sample the candidates finely enough that sampling adds little to the deviation
  const double step_m = std::max(1e-3, std::min(0.05, tolerance_m));
  const auto fits = [&](const CurvePiece& piece, size_t first, size_t last) {
    const std::vector<Vec2> span(points.begin() + first, points.begin() + last + 1);
    return PlanCurveDeviation({piece}, span, step_m) <= tolerance_m;
  };
  std::vector<CurvePiece> pieces;
  size_t first = 0;
  while (first + 1 < points.size()) {
    // free pieces: arcs through the first, middle and last vertex; the segment between
    // adjacent vertices always fits
    size_t free_reach = first + 1;
    CurvePiece free_best = PieceThrough(points[first], 0.5 * (points[first] + points[first + 1]), points[first + 1]);
    for (size_t last = first + 2; last < points.size(); ++last) {
      const CurvePiece candidate = PieceThrough(points[first], points[MiddleVertex(points, first, last)], points[last]);
      if (!fits(candidate, first, last)) break;
      free_best = candidate, free_reach = last;
    }
    // tangent pieces continue the previous piece's heading; taken when they reach as far, so
    // that the curve stays smooth wherever the polyline is
    size_t tangent_reach = first;
    CurvePiece tangent_best;
    if (!pieces.empty()) {
      const double heading = CurveHeading(pieces.back(), pieces.back().length_m);
      for (size_t last = first + 1; last < points.size(); ++last) {
        const CurvePiece candidate = PieceFrom(points[first], heading, points[last]);
        if (candidate.length_m <= 0.0 || !fits(candidate, first, last)) break;
        tangent_best = candidate, tangent_reach = last;
      }
    }
    const bool tangent = tangent_reach > first && tangent_reach >= free_reach;
    pieces.push_back(tangent ? tangent_best : free_best);
    first = tangent ? tangent_reach : free_reach;
  }
  return pieces;
}

}  // namespace gdch
