// A scenario's figures as the bytes of a file: the scene at a node (road, vehicles, the
// candidate trajectories with the chosen ones emphasised, legend, scale bar, time), as PNG
// (off-screen OpenGL through EGL, no display) or SVG. What `gdch render --view scene` writes
// and the Python module's gdch.render returns.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/api/gdch.h"
#include "render/offscreen_renderer.h"
#include "render/palette.h"
#include "render/scene_builder.h"
#include "render/scene_overlay.h"

namespace gdch::render {

enum class FigureFormat { kPng, kSvg };

/// What a scene figure shows and how large it is.
struct SceneFigureOptions {
  /// The image [px] (with `publication`, only its aspect counts).
  int width_px = 1200, height_px = 900;
  /// The node shown: its decision level and joint node (0, 0: the start).
  int level = 0;
  int64_t node = 0;
  /// Whose choices are emphasised: "" each vehicle's own model, else every vehicle this
  /// model (AssignModels); `types` one per vehicle, empty: the file's (TypesFor).
  std::string model;
  std::vector<double> types;
  /// What the view frames: the vehicles, their trajectories and the conflict area, or the road.
  FitTarget fit = FitTarget::kVehicles;
  /// Print: white, `width_cm` wide at 300 dpi, laid out as a 480 px figure (PublicationSize).
  bool publication = false;
  double width_cm = 8.5;
  Palette palette;
};

/// A figure's file content and the image's size [px].
struct FigureBytes {
  std::string bytes;
  int width_px = 0, height_px = 0;
};

/// How a scene figure is framed and sized.
struct FigureFrame {
  /// The image [px] (in print, only its aspect counts).
  int width_px = 1200, height_px = 900;
  FitTarget fit = FitTarget::kVehicles;
  /// Print: `width_cm` wide at 300 dpi, laid out as a 480 px figure and drawn denser
  /// (PublicationSize), the overlay's text at 12 px, on white.
  bool publication = false;
  double width_cm = 8.5;
};

/// `scene` framed by `frame` (the legend's column left free when there is an overlay), with
/// `overlay` over it when given, on `background` (white in print), as PNG (drawn by an
/// OffscreenRenderer in `context`) or SVG. What every scene figure goes through: the CLI's,
/// the Python module's and the studio's export. Throws std::invalid_argument for a print
/// size out of range (PublicationSize).
FigureBytes DrawSceneFigure(Scene scene, const OverlayOptions* overlay, const FigureFrame& frame, Color background,
                            FigureFormat format,
                            OffscreenRenderer::Context context = OffscreenRenderer::Context::kOwnEgl);

/// The scene of `game` at the node of `options`, as PNG or SVG. InputError at "level" or
/// "node" for a node the tree does not have, at "model"/"types" as AssignModels and TypesFor;
/// std::runtime_error when a PNG is asked and no EGL display can be opened.
FigureBytes RenderSceneFigure(Game& game, const SceneFigureOptions& options, FigureFormat format);

}  // namespace gdch::render
