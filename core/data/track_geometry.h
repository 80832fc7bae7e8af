// The shape of a recorded track: its polyline, its start and end directions, and whether it
// turns left, turns right or goes straight.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/data/recording.h"
#include "core/geom/vec2.h"

namespace gdch {

enum class TurnKind { kStraight, kLeft, kRight, kOther };
const char* TurnKindName(TurnKind kind);

/// Thresholds of the turn classification (docs/data.md).
struct TrackShapeRule {
  /// Directions are taken over this much path at each end [m].
  double direction_span_m = 8.0;
  /// |heading change| at most this is straight [deg].
  double straight_max_deg = 25.0;
  /// A turn changes heading by between these [deg] (left: counter-clockwise).
  double turn_min_deg = 55.0;
  double turn_max_deg = 125.0;
  /// Shorter tracks are kOther [m].
  double min_length_m = 20.0;
};

struct TrackShape {
  TurnKind turn = TurnKind::kOther;
  /// Signed heading change from the start direction to the end direction [rad, ccw > 0].
  double heading_change_rad = 0.0;
  /// Unit directions of travel at the start and at the end.
  Vec2 start_direction = Vec2::UnitX();
  Vec2 end_direction = Vec2::UnitX();
  /// Length of the driven polyline [m].
  double length_m = 0.0;
};

/// The positions of a track with consecutive points closer than `spacing_m` dropped (so
/// standing still adds nothing); the first and last position are kept.
std::vector<Vec2> TrackPolyline(const RecordedTrack& track, double spacing_m = 0.5);

/// Classifies a track from its driven polyline. Directions come from the geometry, not the
/// recorded headings, so a dataset's heading convention or noise does not matter.
TrackShape ClassifyTrack(const RecordedTrack& track, const TrackShapeRule& rule = {});

/// The position at time t [m] of samples with t_s, x_m and y_m, increasing in time (linear
/// between samples); false outside their span (1e-6 s of slack at the ends).
template <typename Sample>
bool PositionAtTime(const std::vector<Sample>& s, double t_s, Vec2* position) {
  if (s.empty() || t_s < s.front().t_s - 1e-6 || t_s > s.back().t_s + 1e-6) return false;
  auto it = std::lower_bound(s.begin(), s.end(), t_s,
                             [](const Sample& a, double t) { return a.t_s < t; });
  if (it == s.end()) it = s.end() - 1;
  if (it == s.begin() || std::fabs(it->t_s - t_s) < 1e-9) {
    *position = Vec2(it->x_m, it->y_m);
    return true;
  }
  const Sample& b = *it;
  const Sample& a = *(it - 1);
  const double w = (t_s - a.t_s) / (b.t_s - a.t_s);
  *position = Vec2(a.x_m + w * (b.x_m - a.x_m), a.y_m + w * (b.y_m - a.y_m));
  return true;
}

/// The position of a track at time t [m]; false outside its span.
inline bool TrackPositionAt(const RecordedTrack& track, double t_s, Vec2* position) {
  return PositionAtTime(track.samples, t_s, position);
}

}  // namespace gdch
