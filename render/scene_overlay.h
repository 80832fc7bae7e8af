// What a scene figure needs to be read on its own: a legend (maneuver colours, chosen against
// candidate trajectories, each vehicle's colour and name), a scale bar in metres and the time.
// Built as primitives placed in world coordinates so that they land at fixed pixels of a
// view: every canvas (ImGui, SVG, the off-screen renderer) draws them like the scene.
#pragma once

#include <string>
#include <vector>

#include "core/scenario/scenario.h"
#include "render/palette.h"
#include "render/scene.h"
#include "render/view_transform.h"

namespace gdch::render {

struct OverlayOptions {
  bool legend = true;
  bool scale_bar = true;
  /// Legend rows for the trajectories (wait, proceed, chosen, candidate).
  bool trajectories = true;
  /// One legend row per vehicle, in vehicle order (its colour is palette.Vehicle(index)):
  /// "V1 left-turner".
  std::vector<std::string> vehicles;
  /// Shown at the top right as "t = 2.0 s" when >= 0 [s].
  double time_s = -1.0;
  /// Text height [px]; everything else scales with it.
  double text_size_px = 13.0;
  /// The colours (the scene's, so that the legend's swatches match it).
  Palette palette;
};

/// The legend (top left), scale bar (bottom left) and time (top right) of `view`, laid out
/// for its pixel scale (text and lines grow with it). Tags:
/// "legend", "legend:wait", "legend:proceed", "legend:chosen", "legend:candidate",
/// "legend:vehicle:N", "scalebar", "scalebar:label", "time".
Scene BuildOverlay(const ViewTransform& view, const OverlayOptions& options);

/// The overlay of a scenario figure: a legend row per vehicle ("V1 left-turner", or "V1"
/// when it has no name) and the time, `time_s` (negative: none).
OverlayOptions ScenarioOverlay(const Scenario& scenario, double time_s);

/// A metric grid under a scene: thin lines every `spacing_m` (<= 0: the scale bar's length)
/// across what `view` shows, tag "grid", in the palette's grid colour.
Scene BuildGrid(const ViewTransform& view, double spacing_m = 0.0, const Palette& palette = Palette());

/// The width the legend takes from the left edge, its margin included [px] (0 without one),
/// on a view of that pixel scale.
double LegendWidth_px(const OverlayOptions& options, double pixel_scale = 1.0);

/// The scale bar's length: the largest of 1, 2 and 5 times a power of ten that is at most
/// `max_m` [m] (0 when max_m <= 0).
double ScaleBarLength_m(double max_m);

/// "20 m", "500 m", "2 km", "0.5 m".
std::string LengthLabel(double length_m);

}  // namespace gdch::render
