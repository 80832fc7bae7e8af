// A plan-view curve of straight lines and circular arcs fitted to a polyline: the reference
// line form of OpenDRIVE (<planView> geometries) and of other road formats.
#pragma once

#include <vector>

#include "core/geom/vec2.h"

namespace gdch {

/// One piece of a plan curve: from `start` [m] at heading `heading_rad` [rad, counter-clockwise
/// from +x], `length_m` [m] along a circle of signed curvature `curvature_per_m` [1/m, positive
/// turning left; 0 is a straight line].
struct CurvePiece {
  Vec2 start = Vec2::Zero();
  double heading_rad = 0.0;
  double length_m = 0.0;
  double curvature_per_m = 0.0;
};

/// The point `s_m` [m] along `piece` (0 <= s_m <= length_m; beyond it the circle continues).
Vec2 CurvePoint(const CurvePiece& piece, double s_m);

/// The heading [rad] `s_m` [m] along `piece`.
double CurveHeading(const CurvePiece& piece, double s_m);

/// Lines and arcs that follow `points` (at least two distinct points) within `tolerance_m`:
/// every vertex lies within the tolerance of the curve and every point of the curve within the
/// tolerance of the polyline. Each piece runs from one vertex to a later one, so the pieces
/// join end to end. Greedy: each piece reaches the farthest vertex it can, as an arc through
/// its first, middle and last vertex or, preferred when it reaches as far, as the arc that
/// continues the previous piece's heading (so the curve is smooth where the polyline is; at
/// corners the heading jumps). A piece between two adjacent vertices always fits.
std::vector<CurvePiece> FitPlanCurve(const std::vector<Vec2>& points, double tolerance_m);

/// The largest distance [m] between `pieces` and `points` both ways (each vertex to the curve,
/// each point of the curve sampled every `step_m` to the polyline): what FitPlanCurve bounds.
double PlanCurveDeviation(const std::vector<CurvePiece>& pieces, const std::vector<Vec2>& points, double step_m = 0.05);

}  // namespace gdch
