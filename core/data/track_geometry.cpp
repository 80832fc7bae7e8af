#include "core/data/track_geometry.h"

#include <algorithm>
#include <cmath>

#include "core/geom/polyline.h"

namespace gdch {

namespace {

constexpr double kPi = 3.14159265358979323846;

// the point at arc position s of a polyline (clamped)
Vec2 PointAtArc(const std::vector<Vec2>& pts, double s) {
  double run = 0.0;
  for (size_t k = 1; k < pts.size(); ++k) {
    const double seg = (pts[k] - pts[k - 1]).norm();
    if (run + seg >= s && seg > 0.0) return pts[k - 1] + (pts[k] - pts[k - 1]) * ((s - run) / seg);
    run += seg;
  }
  return pts.back();
}

}  // namespace

const char* TurnKindName(TurnKind kind) {
  switch (kind) {
    case TurnKind::kStraight:
      return "straight";
    case TurnKind::kLeft:
      return "left";
    case TurnKind::kRight:
      return "right";
    case TurnKind::kOther:
      return "other";
  }
  return "other";
}

std::vector<Vec2> TrackPolyline(const RecordedTrack& track, double spacing_m) {
  std::vector<Vec2> pts;
  for (const RecordedSample& s : track.samples) {
    const Vec2 p(s.x_m, s.y_m);
    if (pts.empty() || (p - pts.back()).norm() >= spacing_m) pts.push_back(p);
  }
  // keep the very last position even when it is within the spacing of the previous one
  if (!track.samples.empty() && pts.size() > 1) {
    const Vec2 last(track.samples.back().x_m, track.samples.back().y_m);
    if ((last - pts.back()).norm() > 1e-9) pts.back() = last;
  }
  return pts;
}

TrackShape ClassifyTrack(const RecordedTrack& track, const TrackShapeRule& rule) {
  TrackShape shape;
  const std::vector<Vec2> pts = TrackPolyline(track);
  if (pts.size() < 2) return shape;
  shape.length_m = PolylineLength(pts);
  if (shape.length_m < rule.min_length_m) return shape;
  const double span = std::min(rule.direction_span_m, shape.length_m / 3.0);
  const Vec2 a = PointAtArc(pts, span) - pts.front();
  const Vec2 b = pts.back() - PointAtArc(pts, shape.length_m - span);
  if (a.norm() < 1e-6 || b.norm() < 1e-6) return shape;
  shape.start_direction = a.normalized();
  shape.end_direction = b.normalized();
  shape.heading_change_rad = std::atan2(Cross(shape.start_direction, shape.end_direction),
                                        shape.start_direction.dot(shape.end_direction));
  const double deg = std::fabs(shape.heading_change_rad) * 180.0 / kPi;
  if (deg <= rule.straight_max_deg)
    shape.turn = TurnKind::kStraight;
  else if (deg >= rule.turn_min_deg && deg <= rule.turn_max_deg)
    shape.turn = shape.heading_change_rad > 0.0 ? TurnKind::kLeft : TurnKind::kRight;
  return shape;
}

}  // namespace gdch
