// Arc-length parameterised reference path: the curve a vehicle follows.
#pragma once

#include <vector>

#include "core/geom/vec2.h"

namespace gdch {

/// A pose on a path: position [m], heading [rad, counter-clockwise from +x] and signed
/// curvature [1/m, positive turning left].
struct PathPose {
  Vec2 position = Vec2::Zero();
  double heading_rad = 0.0;
  double curvature_per_m = 0.0;
};

/// Construction parameters of a Path.
struct PathSmoothing {
  /// Chaikin corner-cutting iterations applied to the input polyline.
  int chaikin_iterations = 3;
  /// Spacing of the internal resampled polyline [m].
  double resample_spacing_m = 0.5;
  /// Half-width of the moving average applied to the curvature estimate [samples]: ±2 m at
  /// the default spacing, wide enough to flatten the ripple of paths built from recorded
  /// positions (docs/engine.md).
  int curvature_window = 4;
};

/// Bounds on path geometry: inputs beyond them are refused rather than approximated.
inline constexpr double kMaxCoordinate_m = 1e6;
inline constexpr double kMaxLength_m = 1e5;

/// A smoothed polyline parameterised by arc length s in [0, length()]. Queries beyond the
/// ends extrapolate along the end tangent with zero curvature, so a vehicle that runs past
/// the end of its path keeps going straight.
class Path {
 public:
  Path() = default;
  /// Builds the path from a polyline of at least two distinct points; throws
  /// std::invalid_argument for a degenerate polyline (fewer than two distinct points, total
  /// length below 0.5 m or above kMaxLength_m, a coordinate beyond kMaxCoordinate_m).
  explicit Path(const std::vector<Vec2>& polyline, const PathSmoothing& smoothing = {});

  /// Arc length of the whole path [m].
  double length() const { return length_; }
  /// Pose at arc position s [m]; extrapolated beyond either end.
  PathPose PoseAt(double s_m) const;
  /// Arc position of the point of the path closest to `p` [m], clamped to [0, length()].
  double Project(const Vec2& p) const;
  /// The same, searching only within `window_m` of `s_hint_m` (for points that move
  /// continuously along the path).
  double ProjectNear(const Vec2& p, double s_hint_m, double window_m) const;
  /// The resampled points (for drawing).
  const std::vector<Vec2>& points() const { return points_; }
  /// Largest |curvature| over s in [s0, s1] [1/m].
  double MaxAbsCurvature(double s0_m, double s1_m) const;
  /// Arc positions where the path crosses segment [a, b], increasing.
  std::vector<double> Crossings(const Vec2& a, const Vec2& b) const;

 private:
  std::vector<Vec2> points_;
  std::vector<double> s_;
  std::vector<double> heading_;
  std::vector<double> curvature_;
  double spacing_ = 0.5;
  double length_ = 0.0;
};

}  // namespace gdch
