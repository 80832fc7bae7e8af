// An abstract scene: tagged primitives in world coordinates [m], built from core's data and
// drawn by any canvas (ImGui draw lists on OpenGL, SVG). Nothing here knows a backend.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/geom/vec2.h"

namespace gdch::render {

/// 8-bit RGBA.
struct Color {
  uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Color& o) const { return r == o.r && g == o.g && b == o.b && a == o.a; }
  bool operator!=(const Color& o) const { return !(*this == o); }
};

/// What a primitive is.
enum class PrimitiveKind { kPolyline, kPolygon, kDisc, kText };

/// One primitive. `tag` names what it shows ("vehicle:1", "trajectory:1:5:wait", "lane:nb_in_0")
/// so that exports can group and tests can find it.
struct Primitive {
  PrimitiveKind kind = PrimitiveKind::kPolyline;
  std::vector<Vec2> points;   // polyline / polygon vertices, disc centre, text anchor [m]
  Color color;
  double width_px = 1.0;      // line width [px]; disc radius [px]
  double width_m = 0.0;       // when > 0: line width in world units [m] (lane surfaces)
  bool closed = false;        // polylines
  std::string text;
  double text_size_px = 13.0;
  /// Text: the anchor is the text's top right (else its top left).
  bool align_right = false;
  std::string tag;
};

/// A scene: primitives in drawing order, the world bounds it covers, and the bounds of what
/// matters in it (the vehicles, their trajectories and trails, and the conflict areas).
struct Scene {
  std::vector<Primitive> items;
  Vec2 min = Vec2(1e300, 1e300);
  Vec2 max = Vec2(-1e300, -1e300);
  Vec2 focus_min = Vec2(1e300, 1e300);
  Vec2 focus_max = Vec2(-1e300, -1e300);

  void Add(Primitive p);
  /// Adds a primitive that is part of what matters: its points grow the focus bounds too.
  void AddFocus(Primitive p);
  /// Grows the bounds without drawing.
  void Include(const Vec2& p);
  /// Grows the focus bounds (and the bounds) without drawing.
  void IncludeFocus(const Vec2& p);
  /// True when something grew the focus bounds.
  bool has_focus() const { return focus_min.x() <= focus_max.x(); }
  /// Appends another scene's primitives (drawn after this one's), bounds unchanged.
  void Append(const Scene& other);
  /// Number of primitives whose tag starts with `prefix`.
  int Count(const std::string& prefix) const;
};

}  // namespace gdch::render
