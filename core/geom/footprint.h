// Vehicle footprints (oriented rectangles) and the distance gap between them.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "core/geom/vec2.h"

namespace gdch {

/// A vehicle footprint: a rectangle centred on `centre` [m], its long side along
/// `heading_rad`, of full `length_m` x `width_m`.
struct Footprint {
  Vec2 centre = Vec2::Zero();
  double heading_rad = 0.0;
  double length_m = 4.5;
  double width_m = 1.8;

  /// Corners in the world frame [m]: front-left, rear-left, rear-right, front-right.
  std::array<Vec2, 4> Corners() const;
  /// Radius of the circumscribed circle [m].
  double CircumRadius() const;
};

/// Euclidean distance between two footprints [m]: 0 when they touch or overlap, otherwise
/// the smallest distance between their boundaries. Exact for oriented rectangles.
double FootprintGap(const Footprint& a, const Footprint& b);

/// True when the two footprints overlap or touch (separating-axis test).
bool FootprintsOverlap(const Footprint& a, const Footprint& b);

/// A footprint with its heading's cosine and sine precomputed (the gap kernel's input).
struct OrientedBox {
  double x = 0.0, y = 0.0;      // centre [m]
  double c = 1.0, s = 0.0;      // cos and sin of the heading
  double half_length = 2.25, half_width = 0.9;  // [m]
};

/// FootprintGap on precomputed boxes: each box's corners are taken into the other's frame,
/// where a separating-axis test on the four axes decides overlap and the distance is the
/// smallest corner-to-box distance (exact: for disjoint convex polygons the closest pair
/// involves a vertex). One square root, no trigonometry.
double BoxGap(const OrientedBox& a, const OrientedBox& b);

/// A lower bound on BoxGap(a, b) [m] from the projection onto the line through both centres:
/// the centre distance less each box's half extent along that line (any direction separates
/// convex shapes by at least their projections' gap). Tighter than the circumcircles' bound
/// for elongated boxes, and a few multiplications instead of BoxGap's corner tests.
/// `dx`, `dy` are b's centre less a's [m] and `distance_m` their norm (> 0).
inline double ProjectedGapBound(const OrientedBox& a, const OrientedBox& b, double dx, double dy,
                                double distance_m) {
  const double extents =
      a.half_length * std::abs(dx * a.c + dy * a.s) + a.half_width * std::abs(dy * a.c - dx * a.s) +
      b.half_length * std::abs(dx * b.c + dy * b.s) + b.half_width * std::abs(dy * b.c - dx * b.s);
  return distance_m - extents / distance_m;
}

/// A lower bound on BoxGap(a, b) [m] from the separating axes: the largest gap between the
/// boxes' projections onto the four axes of either box (each direction separates convex
/// shapes by at least their projections' gap). It equals the gap when the nearest features
/// are a corner and an edge, the common case for separated boxes, is below it when two corners
/// are nearest, and at most 0 when the boxes overlap. A fifth of BoxGap's operations.
inline double AxisGapBound(const OrientedBox& a, const OrientedBox& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  // the relative rotation's cosine and sine, magnitudes only: a box's half extent along the
  // other's axes
  const double rc = std::abs(a.c * b.c + a.s * b.s), rs = std::abs(a.c * b.s - a.s * b.c);
  const double along_a =
      std::abs(a.c * dx + a.s * dy) - a.half_length - (rc * b.half_length + rs * b.half_width);
  const double across_a =
      std::abs(a.c * dy - a.s * dx) - a.half_width - (rs * b.half_length + rc * b.half_width);
  const double along_b =
      std::abs(b.c * dx + b.s * dy) - b.half_length - (rc * a.half_length + rs * a.half_width);
  const double across_b =
      std::abs(b.c * dy - b.s * dx) - b.half_width - (rs * a.half_length + rc * a.half_width);
  return std::max(std::max(along_a, across_a), std::max(along_b, across_b));
}

}  // namespace gdch
