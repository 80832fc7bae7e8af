// The colours every view uses (one place, so the studio and exports agree).
#pragma once

#include "render/scene.h"

namespace gdch::render {

inline constexpr Color kBackground{250, 250, 247, 255};
inline constexpr Color kLaneSurface{205, 205, 200, 255};
inline constexpr Color kLaneMarking{255, 255, 255, 255};
inline constexpr Color kStopLine{60, 60, 60, 255};
inline constexpr Color kBoxOutline{120, 120, 170, 255};
inline constexpr Color kWait{214, 96, 0, 255};      // wait trajectories
inline constexpr Color kProceed{0, 114, 178, 255};  // proceed trajectories
inline constexpr Color kCrash{200, 0, 0, 255};
inline constexpr Color kText{30, 30, 30, 255};
/// The alpha of candidate trajectories drawn beside chosen ones.
inline constexpr uint8_t kFaintAlpha = 90;

/// The fill colour of vehicle `index` (colour-blind-safe set, cycled).
Color VehicleColor(int index);

}  // namespace gdch::render
