#include "core/geom/polyline.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gdch {

double PolylineLength(const std::vector<Vec2>& points) {
  double length = 0.0;
  for (size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

std::vector<Vec2> RemoveNearDuplicatePoints(const std::vector<Vec2>& points, double min_spacing_m) {
  std::vector<Vec2> out;
  if (points.empty()) return out;
  out.push_back(points.front());
  for (size_t i = 1; i < points.size(); ++i) {
    if ((points[i] - out.back()).norm() >= min_spacing_m) out.push_back(points[i]);
  }
  // the last point is kept exactly: it replaces a kept point that crowds it
  if (out.size() > 1 && out.back() != points.back()) out.back() = points.back();
  return out;
}

std::vector<Vec2> ChaikinSmooth(const std::vector<Vec2>& points, int iterations) {
  std::vector<Vec2> current = points;
  for (int it = 0; it < iterations && current.size() > 2; ++it) {
    std::vector<Vec2> next;
    next.reserve(current.size() * 2);
    next.push_back(current.front());
    for (size_t i = 0; i + 1 < current.size(); ++i) {
      const Vec2& p = current[i];
      const Vec2& q = current[i + 1];
      // the first and last segments keep their end points so the ends do not move
      if (i != 0) next.push_back(0.75 * p + 0.25 * q);
      if (i + 2 != current.size()) next.push_back(0.25 * p + 0.75 * q);
    }
    next.push_back(current.back());
    current.swap(next);
  }
  return current;
}

std::vector<Vec2> ResampleUniform(const std::vector<Vec2>& points, double spacing_m) {
  std::vector<Vec2> out;
  if (points.size() < 2) return points;
  const double total = PolylineLength(points);
  const int n = std::max(1, static_cast<int>(std::ceil(total / spacing_m - 1e-9)));
  const double step = total / n;
  out.reserve(n + 1);
  out.push_back(points.front());
  size_t seg = 0;
  double seg_start = 0.0;
  for (int k = 1; k < n; ++k) {
    const double target = k * step;
    while (seg + 1 < points.size() - 1 &&
           seg_start + (points[seg + 1] - points[seg]).norm() < target) {
      seg_start += (points[seg + 1] - points[seg]).norm();
      ++seg;
    }
    const double seg_len = (points[seg + 1] - points[seg]).norm();
    const double u = seg_len > 0.0 ? std::clamp((target - seg_start) / seg_len, 0.0, 1.0) : 0.0;
    out.push_back(points[seg] + u * (points[seg + 1] - points[seg]));
  }
  out.push_back(points.back());
  return out;
}

bool SegmentIntersection(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1,
                         double* t_a) {
  const Vec2 r = a1 - a0;
  const Vec2 s = b1 - b0;
  const double denom = Cross(r, s);
  if (std::abs(denom) < 1e-12) return false;  // parallel or degenerate
  const Vec2 qp = b0 - a0;
  const double t = Cross(qp, s) / denom;
  const double u = Cross(qp, r) / denom;
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return false;
  if (t_a) *t_a = t;
  return true;
}

bool PointInPolygon(const Vec2& p, const std::vector<Vec2>& polygon) {
  bool inside = false;
  const size_t n = polygon.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if (PointSegmentDistance(p, a, b) < 1e-9) return true;
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

std::vector<Vec2> ResampleCount(const std::vector<Vec2>& pts, size_t n) {
  if (pts.size() == n) return pts;
  const double total = PolylineLength(pts);
  std::vector<Vec2> out;
  size_t seg = 0;
  double seg_start = 0.0;
  for (size_t k = 0; k < n; ++k) {
    const double s = total * static_cast<double>(k) / static_cast<double>(n - 1);
    while (seg + 2 < pts.size() && seg_start + (pts[seg + 1] - pts[seg]).norm() < s) {
      seg_start += (pts[seg + 1] - pts[seg]).norm();
      ++seg;
    }
    const double len = (pts[seg + 1] - pts[seg]).norm();
    const double u = len > 0 ? std::clamp((s - seg_start) / len, 0.0, 1.0) : 0.0;
    out.push_back(pts[seg] + u * (pts[seg + 1] - pts[seg]));
  }
  return out;
}

double PointPolylineDistance(const Vec2& p, const std::vector<Vec2>& points) {
  if (points.size() == 1) return (p - points[0]).norm();
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < points.size(); ++i) best = std::min(best, PointSegmentDistance(p, points[i], points[i + 1]));
  return best;
}

}  // namespace gdch
