// SVG backend: vector figures for papers. Each primitive becomes one element carrying its
// tag (class = the tag's kind, data-tag = the whole tag).
#pragma once

#include <string>

#include "render/canvas.h"

namespace gdch::render {

class SvgCanvas : public Canvas {
 public:
  SvgCanvas(int width_px, int height_px, Color background);
  void Polyline(const std::vector<Vec2>& px, Color color, double width_px, bool closed) override;
  void Polygon(const std::vector<Vec2>& px, Color color) override;
  void Disc(const Vec2& centre_px, double radius_px, Color color) override;
  void Text(const Vec2& anchor_px, const std::string& text, Color color, double size_px, bool align_right) override;
  void Begin(const Primitive& p) override { tag_ = p.tag; }
  void End() override { tag_.clear(); }
  /// The finished document.
  std::string Finish();

 private:
  std::string Attributes() const;
  std::string out_;
  std::string tag_;
};

}  // namespace gdch::render
