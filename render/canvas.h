// The drawing interface every backend implements (pixel coordinates, y down).
#pragma once

#include <string>
#include <vector>

#include "render/scene.h"
#include "render/view_transform.h"

namespace gdch::render {

class Canvas {
 public:
  virtual ~Canvas() = default;
  virtual void Polyline(const std::vector<Vec2>& px, Color color, double width_px, bool closed) = 0;
  /// A filled simple polygon (convex or not).
  virtual void Polygon(const std::vector<Vec2>& px, Color color) = 0;
  virtual void Disc(const Vec2& centre_px, double radius_px, Color color) = 0;
  /// Text whose top left (or, `align_right`, top right) is at the anchor.
  virtual void Text(const Vec2& anchor_px, const std::string& text, Color color, double size_px,
                    bool align_right) = 0;
  /// Called around each primitive (the SVG backend groups and tags elements with it).
  virtual void Begin(const Primitive&) {}
  virtual void End() {}
};

/// Draws every primitive of the scene, in order, through the view.
void DrawScene(const Scene& scene, const ViewTransform& view, Canvas& canvas);

}  // namespace gdch::render
