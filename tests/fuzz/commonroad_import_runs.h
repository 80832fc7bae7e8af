// The import options the CommonRoad import's fuzz target runs every input with, so that the
// suite replays the inputs it once crashed on exactly as it ran them: every vehicle at step 0,
// and those within 30 m of the origin at 0.1 s.
#pragma once

#include <vector>

#include "core/data/commonroad_import.h"

namespace gdch::fuzz {

inline std::vector<CommonRoadImportOptions> CommonRoadImportRuns() {
  CommonRoadImportOptions near;
  near.time_s = 0.1;
  near.near = Vec2(0, 0);
  near.radius_m = 30.0;
  return {CommonRoadImportOptions{}, near};
}

}  // namespace gdch::fuzz
