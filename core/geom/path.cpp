#include "core/geom/path.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/geom/polyline.h"

namespace gdch {
namespace {

double WrapAngle(double a) {
  while (a > M_PI) a -= 2.0 * M_PI;
  while (a < -M_PI) a += 2.0 * M_PI;
  return a;
}

// signed curvature of the circle through three points (Menger curvature)
double ThreePointCurvature(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double ab = (b - a).norm(), bc = (c - b).norm(), ca = (a - c).norm();
  const double denom = ab * bc * ca;
  if (denom < 1e-12) return 0.0;
  return 2.0 * Cross(b - a, c - b) / denom;
}

}  // namespace

Path::Path(const std::vector<Vec2>& polyline, const PathSmoothing& smoothing) {
  std::vector<Vec2> clean = RemoveNearDuplicatePoints(polyline, 1e-6);
  if (clean.size() < 2) throw std::invalid_argument("needs at least two distinct points");
  for (const Vec2& p : clean) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) throw std::invalid_argument("has a non-finite coordinate");
    if (std::abs(p.x()) > kMaxCoordinate_m || std::abs(p.y()) > kMaxCoordinate_m)
      throw std::invalid_argument("has a coordinate beyond 1000 km from the origin");
  }
  const double length = PolylineLength(clean);
  if (length < 0.5) throw std::invalid_argument("is shorter than 0.5 m");
  if (length > kMaxLength_m) throw std::invalid_argument("is longer than 100 km");

  // smooth the corners, then resample uniformly so that s lookups are O(1)
  spacing_ = smoothing.resample_spacing_m;
  points_ = ResampleUniform(ChaikinSmooth(clean, smoothing.chaikin_iterations), spacing_);
  const size_t n = points_.size();
  s_.resize(n);
  s_[0] = 0.0;
  for (size_t i = 1; i < n; ++i) s_[i] = s_[i - 1] + (points_[i] - points_[i - 1]).norm();
  length_ = s_.back();

  // headings from central differences (one-sided at the ends)
  heading_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec2 d = points_[std::min(i + 1, n - 1)] - points_[i == 0 ? 0 : i - 1];
    heading_[i] = std::atan2(d.y(), d.x());
  }

  // curvature from three-point circles, lightly averaged to suppress resampling noise
  std::vector<double> raw(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) raw[i] = ThreePointCurvature(points_[i - 1], points_[i], points_[i + 1]);
  if (n > 2) {
    raw[0] = raw[1];
    raw[n - 1] = raw[n - 2];
  }
  curvature_.resize(n);
  const int w = std::max(0, smoothing.curvature_window);
  for (size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    int count = 0;
    for (int k = -w; k <= w; ++k) {
      const long j = static_cast<long>(i) + k;
      if (j < 0 || j >= static_cast<long>(n)) continue;
      sum += raw[j];
      ++count;
    }
    curvature_[i] = sum / count;
  }
}

PathPose Path::PoseAt(double s_m) const {
  PathPose pose;
  if (points_.empty()) return pose;
  if (s_m <= 0.0) {
    pose.heading_rad = heading_.front();
    pose.position = points_.front() + s_m * Vec2(std::cos(pose.heading_rad), std::sin(pose.heading_rad));
    return pose;
  }
  if (s_m >= length_) {
    pose.heading_rad = heading_.back();
    pose.position = points_.back() + (s_m - length_) * Vec2(std::cos(pose.heading_rad), std::sin(pose.heading_rad));
    return pose;
  }
  // uniform spacing gives a near-exact first guess; correct it for the shorter last segment
  size_t i = std::min(static_cast<size_t>(s_m / spacing_), s_.size() - 2);
  while (i + 1 < s_.size() - 1 && s_[i + 1] < s_m) ++i;
  while (i > 0 && s_[i] > s_m) --i;
  const double seg = s_[i + 1] - s_[i];
  const double u = seg > 0.0 ? (s_m - s_[i]) / seg : 0.0;
  pose.position = points_[i] + u * (points_[i + 1] - points_[i]);
  pose.heading_rad = WrapAngle(heading_[i] + u * WrapAngle(heading_[i + 1] - heading_[i]));
  pose.curvature_per_m = curvature_[i] + u * (curvature_[i + 1] - curvature_[i]);
  return pose;
}

double Path::Project(const Vec2& p) const { return ProjectNear(p, 0.5 * length_, length_ + 1.0); }

double Path::ProjectNear(const Vec2& p, double s_hint_m, double window_m) const {
  if (points_.size() < 2) return 0.0;
  const long last = static_cast<long>(points_.size()) - 2;
  const long lo = std::clamp(static_cast<long>((s_hint_m - window_m) / spacing_) - 1, 0L, last);
  const long hi = std::clamp(static_cast<long>((s_hint_m + window_m) / spacing_) + 1, 0L, last);
  double best_d = 1e300, best_s = 0.0;
  for (long i = lo; i <= hi; ++i) {
    const Vec2 ab = points_[i + 1] - points_[i];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - points_[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (p - (points_[i] + t * ab)).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best_s = s_[i] + t * (s_[i + 1] - s_[i]);
    }
  }
  return best_s;
}

double Path::MaxAbsCurvature(double s0_m, double s1_m) const {
  double best = 0.0;
  if (curvature_.empty()) return best;
  // the points within a spacing of the span (s_ increases): from a bisection, two points
  // early so that the exact test below (whose rounding may differ from the bisection's)
  // decides the first; the end test is monotone in s
  auto first = std::lower_bound(s_.begin(), s_.end(), s0_m - spacing_);
  first -= std::min<std::ptrdiff_t>(2, first - s_.begin());
  for (auto it = first; it != s_.end() && !(*it - spacing_ > s1_m); ++it) {
    if (*it + spacing_ < s0_m) continue;
    best = std::max(best, std::abs(curvature_[size_t(it - s_.begin())]));
  }
  return best;
}

std::vector<double> Path::Crossings(const Vec2& a, const Vec2& b) const {
  std::vector<double> out;
  for (size_t i = 0; i + 1 < points_.size(); ++i) {
    double t = 0.0;
    if (SegmentIntersection(points_[i], points_[i + 1], a, b, &t)) {
      const double s = s_[i] + t * (s_[i + 1] - s_[i]);
      if (out.empty() || s - out.back() > 1e-6) out.push_back(s);
    }
  }
  return out;
}

}  // namespace gdch
