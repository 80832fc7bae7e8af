// Polyline utilities: validation, smoothing and uniform resampling.
#pragma once

#include <vector>

#include "core/geom/vec2.h"

namespace gdch {

/// Total length of a polyline [m].
double PolylineLength(const std::vector<Vec2>& points);

/// Removes consecutive points closer than `min_spacing_m` (keeps the first and last).
std::vector<Vec2> RemoveNearDuplicatePoints(const std::vector<Vec2>& points, double min_spacing_m);

/// Chaikin corner cutting, `iterations` times; the end points stay fixed. Each iteration
/// replaces every interior corner by two points at 1/4 and 3/4 of its adjacent segments, so
/// the curve stays within the convex hull of the input and tangent directions at the ends
/// are preserved.
std::vector<Vec2> ChaikinSmooth(const std::vector<Vec2>& points, int iterations);

/// Resamples a polyline at uniform arc-length spacing (the last point is always kept).
std::vector<Vec2> ResampleUniform(const std::vector<Vec2>& points, double spacing_m);

/// Resamples a polyline (at least two points) at `n` >= 2 points evenly spaced by arc length,
/// the first and last kept.
std::vector<Vec2> ResampleCount(const std::vector<Vec2>& points, size_t n);

/// True when segments [a0,a1] and [b0,b1] intersect; `t_a` receives the parameter along a.
bool SegmentIntersection(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1,
                         double* t_a);

/// True when `p` lies inside (or on the boundary of) the simple polygon `polygon`.
bool PointInPolygon(const Vec2& p, const std::vector<Vec2>& polygon);

/// Distance from `p` to the segment [a, b] [m].
double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);

/// Distance from `p` to the polyline `points` (one point: to it) [m]; infinity for none.
double PointPolylineDistance(const Vec2& p, const std::vector<Vec2>& points);

}  // namespace gdch
