// The road network of a scenario: lanes, named paths, stop lines and intersection boxes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geom/vec2.h"

namespace gdch {

/// A lane: a centreline polyline [m, world frame] and a width [m].
struct Lane {
  std::string id;
  std::vector<Vec2> centreline;
  double width_m = 3.5;
};

/// What a path does at the junction. It sets the default proceed speed range and the
/// progress normalisation length (see docs/scenario-format.md).
enum class PathKind { kThrough, kLeftTurn, kRightTurn, kMerge, kExit };

/// Inclusive speed range [m/s].
struct SpeedRange {
  double min_mps = 0.0;
  double max_mps = 0.0;
};

/// A named reference path: either a sequence of lanes whose centrelines are joined end to
/// end, or an explicit polyline. Exactly one of `lanes` and `points` is non-empty.
struct PathDef {
  std::string id;
  std::vector<std::string> lanes;
  std::vector<Vec2> points;
  PathKind kind = PathKind::kThrough;
  /// Target speeds of proceed trajectories; default from `kind`.
  std::optional<SpeedRange> proceed_speed_mps;
  /// Distance over the horizon that earns full progress [m]; default from `kind` and the
  /// game's progress normalisation.
  std::optional<double> progress_length_m;
  /// Arc position where wait trajectories must have stopped [m]; default: the first stop
  /// line the path crosses ahead of the vehicle, else the entry of the first intersection box.
  std::optional<double> stop_s_m;
};

/// A stop line: a segment across one or more lanes [m, world frame].
struct StopLine {
  std::string id;
  Vec2 from = Vec2::Zero();
  Vec2 to = Vec2::Zero();
};

/// An intersection box (conflict zone): a simple polygon [m, world frame].
struct IntersectionBox {
  std::string id;
  std::vector<Vec2> polygon;
};

/// The whole road network.
struct Road {
  std::vector<Lane> lanes;
  std::vector<PathDef> paths;
  std::vector<StopLine> stop_lines;
  std::vector<IntersectionBox> boxes;

  const Lane* FindLane(const std::string& id) const;
  const PathDef* FindPath(const std::string& id) const;
  const IntersectionBox* FindBox(const std::string& id) const;
};

/// Scenario-file name of a path kind ("through", "left_turn", ...).
const char* PathKindName(PathKind kind);
/// Parses a path kind name; false when unknown.
bool ParsePathKind(const std::string& name, PathKind* kind);
/// The authors' proceed target-speed range for a path kind [m/s]: left turn (0.5, 12),
/// right turn (0.5, 8), through and merge (5, 18), exit (8, 18).
SpeedRange DefaultProceedSpeeds(PathKind kind);

/// The polyline of a path definition: its points, or its lanes' centrelines joined (the
/// first point of each following lane is dropped when it coincides with the previous end).
/// Throws InputError (location `pointer`) for an unknown lane or lanes that do not connect
/// (gap over 1 m).
std::vector<Vec2> PathPolyline(const Road& road, const PathDef& def, const std::string& pointer);

}  // namespace gdch
