// 2-D vector type used throughout the engine: metres in the world frame unless noted.
#pragma once

#include <Eigen/Core>

namespace gdch {

/// A point or direction in the plane [m], world frame (x east, y north).
using Vec2 = Eigen::Vector2d;

/// Z component of the cross product a x b.
inline double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace gdch
