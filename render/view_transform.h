// World [m] to pixel [px] mapping of a view: uniform scale, y up in the world, down on screen.
#pragma once

#include <cmath>

#include "render/scene.h"

namespace gdch::render {

struct ViewTransform {
  int width_px = 800, height_px = 600;
  double scale_px_per_m = 1.0;
  Vec2 offset_px = Vec2::Zero();  // pixel position of the world origin, y measured upwards
  /// Line widths, marker radii and text sizes given in pixels are multiplied by this (a figure
  /// drawn at print resolution, Magnified).
  double pixel_scale = 1.0;

  Vec2 ToPixel(const Vec2& world) const {
    return Vec2(offset_px.x() + scale_px_per_m * world.x(), height_px - (offset_px.y() + scale_px_per_m * world.y()));
  }
  Vec2 ToWorld(const Vec2& pixel) const {
    return Vec2((pixel.x() - offset_px.x()) / scale_px_per_m, (height_px - pixel.y() - offset_px.y()) / scale_px_per_m);
  }
  /// The view that shows the world box [min, max] centred with `margin_px` on every side.
  /// The same picture `factor` times denser: every position, width and text size scaled.
  ViewTransform Magnified(double factor) const {
    ViewTransform v = *this;
    v.width_px = static_cast<int>(std::lround(width_px * factor));
    v.height_px = static_cast<int>(std::lround(height_px * factor));
    v.scale_px_per_m = scale_px_per_m * factor;
    v.offset_px = offset_px * factor;
    v.pixel_scale = pixel_scale * factor;
    return v;
  }
  static ViewTransform Fit(const Vec2& min, const Vec2& max, int width_px, int height_px, double margin_px = 20.0);
  /// The same within the image's part right of `left_px` (a legend's column).
  static ViewTransform FitRightOf(const Vec2& min, const Vec2& max, int width_px, int height_px, double left_px,
                                  double margin_px = 20.0);
};

}  // namespace gdch::render
