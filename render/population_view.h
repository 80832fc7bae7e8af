// The figure of a population estimate: per role, the weights of the groups of cells (tied
// cells share a bar), largest first, each with its 95 % bootstrap interval, and the models'
// summed weights beneath. Figure pixels, y up.
#pragma once

#include "core/data/population_estimate.h"
#include "render/scene.h"

namespace gdch::render {

/// Groups and models drawn per role: those whose weight reaches this, at most kMaxBars groups.
inline constexpr double kShownWeight = 0.005;
inline constexpr int kMaxBars = 24;

/// One panel per role side by side in width x height pixels. Tags: "panel:ROLE",
/// "bar:ROLE:GROUP", "interval:ROLE:GROUP", "barlabel:ROLE:GROUP", "modelbar:ROLE:MODEL",
/// "tick:...", "title:...", "note:...".
Scene BuildPopulationFigure(const PopulationEstimate& estimate, int width_px, int height_px);

}  // namespace gdch::render
