// How a road's lanes connect: which lane continues which (an end meeting a start), and the
// junctions where lanes fork or merge. What OpenDRIVE links and CommonRoad's lanelet
// predecessors and successors are written from.
#pragma once

#include <string>
#include <vector>

#include "core/road/road.h"

namespace gdch {

/// A lane's end meets another's start when they lie within this distance [m].
inline constexpr double kLaneJoinTolerance_m = 0.05;

/// The connections of a road's lanes, by index into road.lanes.
struct LaneGraph {
  /// successors[i]: the lanes whose start meets lane i's end; predecessors[i] the reverse.
  std::vector<std::vector<int>> successors;
  std::vector<std::vector<int>> predecessors;
  /// connector[i]: lane i starts where lanes fork or ends where lanes merge, so it is a
  /// connecting lane inside a junction rather than a road of its own.
  std::vector<bool> connector;
  /// junction[i]: the junction of connector i (0, 1, ...), -1 for a lane that is not one.
  /// Connectors that share a fork or a merge, or whose middle lies in one intersection box,
  /// belong to one junction.
  std::vector<int> junction;
  int junction_count = 0;
  /// junction_box[j]: the intersection box (index into road.boxes) that holds a connector of
  /// junction j, -1 for none.
  std::vector<int> junction_box;
};

/// `road` itself when it has lanes; else (a game extracted from recorded traffic, whose
/// vehicles drive on explicit paths) the road with each path as a lane of the same id,
/// `width_m` wide, for the formats that need lanes.
Road WithPathLanes(const Road& road, double width_m = 3.5);

/// The graph of `road`'s lanes (lanes with fewer than two points join nothing).
LaneGraph BuildLaneGraph(const Road& road);

}  // namespace gdch
