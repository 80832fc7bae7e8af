// Scenes built from core's data.
#pragma once

#include <string>
#include <vector>

#include "core/scenario/world.h"
#include "core/tree/game_tree.h"
#include "render/palette.h"
#include "render/scene.h"
#include "render/view_transform.h"

namespace gdch::render {

/// What the scene view shows.
struct SceneViewOptions {
  /// The tree node whose state and candidate trajectories are drawn (level 0, node 0: the
  /// start); without a tree, the scenario's initial state and no trajectories.
  const GameTree* tree = nullptr;
  int level = 0;
  int64_t node = 0;
  /// Per vehicle index, the chosen trajectories (lattice-wide) to emphasise; may be empty.
  std::vector<std::vector<int>> chosen;
  bool labels = true;
  /// A frame of a rollout: when non-empty, the vehicles are drawn at these poses (by vehicle
  /// index) instead of the node's state, and no candidate trajectories are drawn.
  std::vector<PathPose> poses;
  /// Paths already driven, drawn under the vehicles (by vehicle index).
  std::vector<std::vector<Vec2>> trails;
  /// Crash points, drawn on top (tag "crash").
  std::vector<Vec2> crashes;
  /// The colours.
  Palette palette;
};

/// The road (lane surfaces, edges, stop lines, intersection boxes), the vehicles as oriented
/// footprints with labels, and each vehicle's candidate trajectories at the node coloured by
/// maneuver (proceed under wait; chosen ones wider, the others then faint; each with an end
/// marker); labels "V<id> <name>" at the upper right of each vehicle, or its upper left
/// (right-aligned) when another vehicle beside it is nearer on the right. Intersection boxes
/// join the focus when something of it comes within 10 m of them. Tags: "lane:ID",
/// "stop:ID", "box:ID", "trajectory:VEHICLE:T:wait|proceed", "vehicle:ID", "label:ID".
Scene BuildScenarioScene(const Scenario& scenario, const World& world, const SceneViewOptions& options);

/// What a view frames: the whole road, or what matters (the scene's focus: the vehicles,
/// their candidate trajectories and trails, and the intersection boxes, with a margin).
enum class FitTarget { kRoad, kVehicles };
/// "road", "vehicles".
const char* FitTargetName(FitTarget fit);
bool ParseFitTarget(const std::string& name, FitTarget* fit);
/// The view of `scene` for a width_px x height_px image: kVehicles frames its focus grown by
/// `margin_m` on every side (the whole scene when it has no focus), kRoad its whole bounds.
/// `left_px` keeps a column at the left free (a legend's, LegendWidth_px) when fitting.
ViewTransform FitView(const Scene& scene, FitTarget fit, int width_px, int height_px, double margin_m = 8.0,
                      double left_px = 0.0);

/// Where vehicle i's footprint centre is in the scene's state [m].
Vec2 VehicleCentre(const Scenario& scenario, const World& world, const SceneViewOptions& options, int vehicle);

}  // namespace gdch::render
