// World [m] to pixel [px] mapping of a view: uniform scale, y up in the world, down on screen.
#pragma once

#include "render/scene.h"

namespace gdch::render {

struct ViewTransform {
  int width_px = 800, height_px = 600;
  double scale_px_per_m = 1.0;
  Vec2 offset_px = Vec2::Zero();  // pixel position of the world origin, y measured upwards

  Vec2 ToPixel(const Vec2& world) const {
    return Vec2(offset_px.x() + scale_px_per_m * world.x(), height_px - (offset_px.y() + scale_px_per_m * world.y()));
  }
  Vec2 ToWorld(const Vec2& pixel) const {
    return Vec2((pixel.x() - offset_px.x()) / scale_px_per_m, (height_px - pixel.y() - offset_px.y()) / scale_px_per_m);
  }
  /// The view that shows the world box [min, max] centred with `margin_px` on every side.
  static ViewTransform Fit(const Vec2& min, const Vec2& max, int width_px, int height_px, double margin_px = 20.0);
};

}  // namespace gdch::render
