// A played game as ASAM OpenSCENARIO 1.2 (the format esmini and CARLA ScenarioRunner replay):
// every vehicle an entity with its footprint and the scenario's limits, placed at its initial
// state and following one outcome's motion as a timed polyline in world coordinates.
#pragma once

#include <string>

#include "core/sim/rollout.h"
#include "core/tree/game_tree.h"

namespace gdch {

/// The OpenSCENARIO 1.2 document of `tree`'s scenario playing `result`'s outcome `outcome`:
/// per vehicle a ScenarioObject "V<id>" with a Vehicle (BoundingBox of its footprint, centred
/// on the footprint's centre, 1.5 m high; Performance from game.limits; nominal axles),
/// placed by a TeleportAction at its initial state (WorldPosition x, y, h) and driven by a
/// FollowTrajectoryAction (a Polyline of timed vertices: the initial state, then every
/// 0.1 s sample of the played steps, absolute timing, position following mode); the
/// storyboard stops at the horizon. `date` is the FileHeader's ISO 8601 date-time. The road
/// network's LogicFile is `road_file` (the OpenDRIVE file of the road, as a path relative to
/// the OpenSCENARIO file), or left empty when `road_file` is empty. Throws std::out_of_range
/// for an outcome the result does not have.
std::string OpenScenarioXml(const GameTree& tree, const SimulationResult& result, size_t outcome,
                            const std::string& date, const std::string& road_file = "");

}  // namespace gdch
