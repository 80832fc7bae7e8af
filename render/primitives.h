// Small constructors of scene primitives shared by the views.
#pragma once

#include <string>
#include <vector>

#include "render/palette.h"
#include "render/scene.h"

namespace gdch::render {

inline Primitive MakeText(const Vec2& at, const std::string& text, double size_px, const std::string& tag,
                          Color color = Palette().text) {
  Primitive p;
  p.kind = PrimitiveKind::kText;
  p.points = {at};
  p.text = text;
  p.color = color;
  p.text_size_px = size_px;
  p.tag = tag;
  return p;
}

inline Primitive MakeLine(std::vector<Vec2> points, Color color, double width_px, const std::string& tag) {
  Primitive p;
  p.points = std::move(points);
  p.color = color;
  p.width_px = width_px;
  p.tag = tag;
  return p;
}

/// An axis-aligned filled rectangle [x0, x1] x [y0, y1].
inline Primitive MakeRect(double x0, double y0, double x1, double y1, Color color, const std::string& tag) {
  Primitive p;
  p.kind = PrimitiveKind::kPolygon;
  p.points = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  p.color = color;
  p.tag = tag;
  return p;
}

inline Primitive MakeDisc(const Vec2& centre, double radius_px, Color color, const std::string& tag) {
  Primitive p;
  p.kind = PrimitiveKind::kDisc;
  p.points = {centre};
  p.color = color;
  p.width_px = radius_px;
  p.tag = tag;
  return p;
}

}  // namespace gdch::render
