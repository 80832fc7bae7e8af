// File > Export in the exchange formats (OpenSCENARIO with its OpenDRIVE road, OpenDRIVE,
// CommonRoad) and File > Import of CommonRoad: what the menu calls, with no ImGui, so that it
// is tested without a window.
#pragma once

#include <string>

#include "app/studio/app_state.h"

namespace gdch::studio {

/// Writes the document to `path` in the format its extension asks for: .xodr its road
/// (OpenDRIVE 1.6); .xosc (OpenSCENARIO 1.2, with the road beside it as .xodr) or .xml
/// (CommonRoad 2020a) the most probable outcome of its solved game, as the cursor's model and
/// types play it. Returns "wrote FILE ..." for the status line. Throws std::runtime_error with
/// what to do: another extension, no current solve (solve first), a file that cannot be written.
std::string ExportDocument(const AppState& state, const std::string& path);

}  // namespace gdch::studio
