// Scenarios and recorded traffic as CommonRoad 2020a (commonroad.in.tum.de): lanelets from
// the road's lanes, dynamic obstacles with trajectories from vehicles' motion.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/data/recording.h"
#include "core/road/road.h"
#include "core/sim/rollout.h"
#include "core/tree/game_tree.h"

namespace gdch {

/// One dynamic obstacle: its CommonRoad id (> 0, unique), type ("car", "truck", ...),
/// rectangle [m], and its states at consecutive time steps from step 0 (t_s is ignored; the
/// k-th state is step k).
struct CommonRoadObstacle {
  int64_t id = 1;
  std::string type = "car";
  double length_m = 4.5;
  double width_m = 1.8;
  std::vector<TrackSample> states;
};

/// The root element's attributes.
struct CommonRoadHeader {
  /// Written as given; CommonRoad's convention is COUNTRY_SCENE-CONFIG_..._T-1.
  std::string benchmark_id = "ZAM_Gdch-1_1_T-1";
  /// xs:date, YYYY-MM-DD.
  std::string date = "2026-01-01";
  std::string author = "gdch";
  std::string affiliation = "gdch";
  std::string source = "gdch";
  /// Seconds per time step [s], > 0.
  double time_step_s = 0.1;
};

/// The CommonRoad 2020a document of `road` and `obstacles`. Every lane is a lanelet (its
/// bounds the centreline offset by half the width to each side at every vertex, so the
/// centreline is their midpoint), with the lanes it continues and that continue it
/// (LaneGraph) as predecessors and successors, laneletType urban (and intersection for a
/// junction's connecting lanes), and a stop line where one of the road's stop lines crosses
/// its end. Lanelet ids follow the largest obstacle id. Each obstacle has a rectangle shape,
/// its first state as the initial state (time 0) and the others as its trajectory (a single
/// state is repeated at step 1, as the format needs a trajectory). The format requires a
/// planning problem: the first obstacle's initial state again, with the goal to reach the
/// last step. Throws std::invalid_argument for no lanes, no obstacles, an obstacle without
/// states or with a non-positive or repeated id.
std::string CommonRoadXml(const Road& road, const std::vector<CommonRoadObstacle>& obstacles,
                          const CommonRoadHeader& header);

/// The obstacles of `tree`'s scenario playing `result`'s outcome `outcome`: one per vehicle,
/// its id the vehicle's (or, when some id is not positive, the vehicle's index + 1), its
/// motion (OutcomeMotion) at the scenario's sample step. Throws std::out_of_range for an
/// outcome the result does not have.
std::vector<CommonRoadObstacle> PlayedObstacles(const GameTree& tree, const SimulationResult& result, size_t outcome);

/// The tracks `track_ids` of `recording` from time `from_s` to `to_s` [s] as obstacles at the
/// recording's frame step (each track's samples in the window, the first at step 0: CommonRoad
/// 2020a starts every obstacle at step 0, so every track must have a sample at from_s). Types
/// car, truck or bus from the track's class (car when the class is none of them). Throws
/// std::invalid_argument for an unknown track, a track without a sample at from_s, or samples
/// off the frame grid.
std::vector<CommonRoadObstacle> RecordedObstacles(const Recording& recording, const std::vector<int64_t>& track_ids,
                                                  double from_s, double to_s);

/// A benchmark id for a name: "ZAM_" + its letters and digits (at most 40) + "-1_1_T-1".
std::string CommonRoadBenchmarkId(const std::string& name);

}  // namespace gdch
