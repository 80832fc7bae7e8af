// The geometry built from a scenario's road: smoothed paths and their stop points.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geom/footprint.h"
#include "core/geom/path.h"
#include "core/scenario/scenario.h"

namespace gdch {

/// Road geometry ready for trajectory generation. Paths are indexed like road.paths.
class World {
 public:
  /// Builds every path of the road. Throws InputError at the offending lane or path for
  /// unknown lanes, lanes that do not connect and degenerate polylines.
  explicit World(const Road& road);

  const Road& road() const { return road_; }
  /// Index of the path with this id, or -1.
  int PathIndex(const std::string& id) const;
  const Path& path(int index) const { return paths_[index]; }
  int path_count() const { return static_cast<int>(paths_.size()); }

  /// Arc position where a vehicle whose centre is at `s_m` must stop with its front bumper
  /// before the next stop point: the first candidate c with c - half_length > s_m + 0.05, as
  /// c - half_length [m]. Candidates: the path's explicit stop_s_m, else every stop line it
  /// crosses, else the entries of intersection boxes. Empty when nothing lies ahead.
  std::optional<double> StopCentreAhead(int path_index, double s_m, double half_length_m) const;

  /// Stop point candidates of a path (arc positions, increasing) [m].
  const std::vector<double>& stop_candidates(int path_index) const { return stops_[path_index]; }

  /// The footprint of a vehicle whose centre is at `s_m` on path `path_index`.
  Footprint FootprintAt(int path_index, double s_m, double length_m, double width_m) const;

 private:
  Road road_;
  std::vector<Path> paths_;
  std::vector<std::vector<double>> stops_;
};

/// Progress normalisation length of a path [m] (its own, or the game's by kind).
double ProgressLength(const PathDef& path, const ProgressConfig& progress);

}  // namespace gdch
