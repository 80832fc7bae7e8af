// A CommonRoad scenario (2020a, or 2018b) as a gdch scenario: lanelets become lanes, chosen
// dynamic obstacles vehicles on paths through the lanelets, with their state at one moment.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario/scenario.h"

namespace gdch {

/// Which obstacles become vehicles, and when the game starts.
struct CommonRoadImportOptions {
  /// Keep exactly these obstacle ids (in this order); empty: every vehicle obstacle that has a
  /// state at `time_s` (and lies within `radius_m` of `near`, when set).
  std::vector<int64_t> vehicles;
  /// The moment whose states become the initial states [s, from the file's step 0]; it must
  /// fall on a time step.
  double time_s = 0.0;
  /// Keep only obstacles within radius_m [m] of this point [m] at time_s.
  std::optional<Vec2> near;
  double radius_m = std::numeric_limits<double>::infinity();
};

/// What the import dropped or changed, for the user to see.
struct CommonRoadImportReport {
  /// Obstacles left out: not a vehicle type, no state at the time, out of the radius.
  int not_vehicles = 0, absent = 0, too_far = 0;
  /// The largest distance from a vehicle's recorded position to its path [m] (the path runs
  /// on lanelet centrelines; the vehicle is placed on it).
  double largest_offset_m = 0.0;
};

/// Reads `text` (file `name`, for messages). Each lanelet is a lane "l<id>": its centreline the
/// midpoints of its bounds (resampled to equal counts when they differ), its width their mean
/// distance; a lanelet's stop line is a stop line. Each kept obstacle (types car, truck, bus,
/// taxi, priorityVehicle; one rectangle) is a vehicle with the obstacle's id, size, speed and
/// acceleration at the time; its path "v<id>" starts on the lanelet nearest its position whose
/// direction is within 45 degrees of its heading and follows successors (at a fork the one
/// nearest its later recorded positions) for at most 300 m; the path's kind is left_turn or
/// right_turn when it turns more than 45 degrees, else through; s0 is the position projected
/// onto the path. Models and types are gdch's defaults. InputErrors, located
/// "NAME: line L: /commonRoad/...": malformed XML, not CommonRoad, a missing element, a number
/// that is not finite, a lanelet reference to no lanelet, a bound of fewer than two points,
/// non-positive sizes; a chosen obstacle that is not a vehicle, has another shape, no state at
/// the time or no lanelet running its way; no obstacle or more than kMaxVehicles kept; a
/// scenario CheckScenario refuses ("NAME: the imported scenario cannot be played: ...").
Scenario ImportCommonRoad(const std::string& text, const std::string& name, const CommonRoadImportOptions& options,
                          CommonRoadImportReport* report = nullptr);
Scenario ImportCommonRoadFile(const std::string& path, const CommonRoadImportOptions& options,
                              CommonRoadImportReport* report = nullptr);

}  // namespace gdch
