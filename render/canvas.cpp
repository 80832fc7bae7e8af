#include "render/canvas.h"

namespace gdch::render {

void DrawScene(const Scene& scene, const ViewTransform& view, Canvas& canvas) {
  std::vector<Vec2> px;
  for (const Primitive& p : scene.items) {
    px.clear();
    for (const Vec2& q : p.points) px.push_back(view.ToPixel(q));
    canvas.Begin(p);
    switch (p.kind) {
      case PrimitiveKind::kPolyline:
        canvas.Polyline(px, p.color, p.width_m > 0 ? p.width_m * view.scale_px_per_m : p.width_px * view.pixel_scale,
                        p.closed);
        break;
      case PrimitiveKind::kPolygon: canvas.Polygon(px, p.color); break;
      case PrimitiveKind::kDisc: canvas.Disc(px[0], p.width_px * view.pixel_scale, p.color); break;
      case PrimitiveKind::kText: canvas.Text(px[0], p.text, p.color, p.text_size_px * view.pixel_scale, p.align_right); break;
    }
    canvas.End();
  }
}

}  // namespace gdch::render
