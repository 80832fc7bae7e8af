// Dear ImGui backend: draws into an ImDrawList (the studio's canvas, and off-screen renders).
#pragma once

#include "render/canvas.h"

struct ImDrawList;

namespace gdch::render {

class ImGuiCanvas : public Canvas {
 public:
  explicit ImGuiCanvas(ImDrawList* list) : list_(list) {}
  void Polyline(const std::vector<Vec2>& px, Color color, double width_px, bool closed) override;
  /// Non-convex polygons are filled by ear-clipping triangulation (ImGui fills convex only).
  void Polygon(const std::vector<Vec2>& px, Color color) override;
  void Disc(const Vec2& centre_px, double radius_px, Color color) override;
  void Text(const Vec2& anchor_px, const std::string& text, Color color, double size_px, bool align_right) override;

 private:
  ImDrawList* list_;
};

/// Triangles (index triples) of a simple polygon by ear clipping.
std::vector<int> TriangulatePolygon(const std::vector<Vec2>& polygon);

}  // namespace gdch::render
