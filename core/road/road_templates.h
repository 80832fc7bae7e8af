// Parameterised road layouts: four-way intersection, T-junction, lane merge ahead of a turn
// lane, parking strip beside a travel lane. Right-hand traffic; metres; the junction centre
// (or the stop line) at the origin; see docs/scenario-format.md for every id they create.
#pragma once

#include "core/road/road.h"

namespace gdch {

/// Four-way intersection of two straight roads, each with `lanes_per_direction` lanes per
/// direction. Approaches: "nb" (from the south, heading north), "sb", "eb", "wb". The box is
/// the square [-H, H]^2 with H = max(lanes * lane_width + 2, left_turn_radius - lane_width / 2)
/// so that a left turn of the given radius fits from stop line to exit.
struct FourWayParams {
  int lanes_per_direction = 1;
  double lane_width_m = 3.5;
  /// Radius of the left-turn arcs, [12, 20] m, and of the right-turn arcs, [6, 10] m (capped
  /// so that the right turn starts at or after the stop line).
  double left_turn_radius_m = 15.0;
  double right_turn_radius_m = 8.0;
  /// Length of each approach before its stop line and of each exit after the box [m].
  double approach_length_m = 50.0;
  double exit_length_m = 50.0;
};

/// Lanes "<dir>_in_<l>", "<dir>_out_<l>", connectors "<dir>_thru_<l>_conn", "<dir>_left_conn",
/// "<dir>_right_conn"; paths "<dir>_thru_<l>", "<dir>_left", "<dir>_right"; stop lines
/// "<dir>_stop"; box "box". Lane 0 is the innermost (next to the centre line).
Road FourWayIntersection(const FourWayParams& p);

/// A T-junction: the four-way layout without the north arm (the main road runs east-west,
/// the stem comes from the south).
Road TJunction(const FourWayParams& p);

/// A two-lane northbound approach to an intersection: a left-turn lane "turn" (inner) and a
/// through lane "through" (outer). Paths: "turn_left" (turn lane, then a left turn), "merge"
/// (starts in the through lane, changes into the turn lane, then turns left; its wait
/// trajectories stop before the lane change starts), "through".
/// The stop line "stop" is at y = 0; the box "box" lies beyond it.
struct MergeTurnLaneParams {
  double lane_width_m = 3.5;
  double approach_length_m = 80.0;
  /// Distance before the stop line where the lane change starts, and its length [m].
  double merge_start_m = 45.0;
  double merge_length_m = 25.0;
  double left_turn_radius_m = 12.0;
  double exit_length_m = 40.0;
};
Road MergeTurnLane(const MergeTurnLaneParams& p);

/// A northbound travel lane "travel" with a parking strip "parking" on its right. Paths:
/// "travel" (the whole lane, from y = -approach_length) and "pullout" (from the start of the
/// strip at y = 0, an S-curve into the travel lane over pullout_length, then along it).
struct ParkingStripParams {
  double lane_width_m = 3.5;
  double parking_width_m = 2.5;
  double strip_length_m = 40.0;
  double pullout_length_m = 15.0;
  double approach_length_m = 80.0;
  double beyond_length_m = 120.0;
};
Road ParkingStrip(const ParkingStripParams& p);

}  // namespace gdch
