#include "render/scene_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/palette.h"

namespace gdch::render {

namespace {

// the overlay's own primitives, given in pixels and stored in the view's world coordinates
class PixelPainter {
 public:
  PixelPainter(const ViewTransform& view, const Palette& palette, Scene* scene)
      : view_(view), palette_(palette), scene_(scene) {}
  const Palette& palette() const { return palette_; }
  void Box(double x0, double y0, double x1, double y1, Color fill, Color edge, const std::string& tag) {
    Primitive p;
    p.kind = PrimitiveKind::kPolygon;
    p.points = {W(x0, y0), W(x1, y0), W(x1, y1), W(x0, y1)};
    p.color = fill;
    p.tag = tag;
    scene_->items.push_back(p);
    p.kind = PrimitiveKind::kPolyline;
    p.closed = true;
    p.color = edge;
    p.width_px = 1.0;
    scene_->items.push_back(p);
  }
  void Line(double x0, double y0, double x1, double y1, Color c, double width_px, const std::string& tag) {
    Primitive p;
    p.points = {W(x0, y0), W(x1, y1)};
    p.color = c;
    p.width_px = width_px;
    p.tag = tag;
    scene_->items.push_back(p);
  }
  void Text(double x, double y, const std::string& text, double size_px, const std::string& tag) {
    Primitive p;
    p.kind = PrimitiveKind::kText;
    p.points = {W(x, y)};
    p.text = text;
    p.text_size_px = size_px;
    p.color = palette_.text;
    p.tag = tag;
    scene_->items.push_back(p);
  }

 private:
  Vec2 W(double x, double y) const { return view_.ToWorld(Vec2(x, y)); }
  const ViewTransform& view_;
  const Palette& palette_;
  Scene* scene_;
};

// a text's width at a size, for laying out boxes (a sans-serif's average advance)
double TextWidth(const std::string& text, double size_px) { return 0.55 * size_px * static_cast<double>(text.size()); }

struct Row {
  std::string label, tag;
  Color color;
  double width_px;
  bool swatch;  // a filled square (vehicles) instead of a line
};

std::vector<Row> LegendRows(const OverlayOptions& o) {
  std::vector<Row> rows;
  if (o.trajectories) {
    const Palette& c = o.palette;
    rows.push_back({"wait", "legend:wait", c.wait, 3.0, false});
    rows.push_back({"proceed", "legend:proceed", c.proceed, 3.0, false});
    rows.push_back({"chosen", "legend:chosen", c.text, 4.0, false});
    rows.push_back({"candidate", "legend:candidate", c.text, 1.5, false});
  }
  for (size_t i = 0; i < o.vehicles.size(); ++i)
    rows.push_back({o.vehicles[i], "legend:vehicle:" + std::to_string(i), o.palette.Vehicle(static_cast<int>(i)), 0.0, true});
  return rows;
}

// the legend box's width [px]
double LegendBoxWidth(const std::vector<Row>& rows, double s) {
  double text_w = 0.0;
  for (const Row& r : rows) text_w = std::max(text_w, TextWidth(r.label, s));
  return 2 * 0.6 * s + 2.2 * s + 0.5 * s + text_w;
}

constexpr double kEdge_px = 10.0;  // the overlay's distance from the image's edges

// `k`: the view's pixel scale, by which the canvas enlarges text and lines (the layout
// grows with it; the primitives keep their unscaled sizes)
void Legend(PixelPainter& paint, const OverlayOptions& o, double k) {
  const std::vector<Row> rows = LegendRows(o);
  if (rows.empty()) return;
  const double s = k * o.text_size_px, row_h = 1.5 * s, pad = 0.6 * s, key_w = 2.2 * s;
  const double x0 = k * kEdge_px, y0 = k * kEdge_px;
  paint.Box(x0, y0, x0 + LegendBoxWidth(rows, s), y0 + 2 * pad + row_h * static_cast<double>(rows.size()),
            o.palette.panel, o.palette.panel_edge, "legend");
  for (size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    const double y = y0 + pad + row_h * static_cast<double>(k), mid = y + 0.5 * row_h, kx = x0 + pad;
    if (r.swatch)
      paint.Box(kx + 0.5 * s, mid - 0.4 * s, kx + key_w - 0.5 * s, mid + 0.4 * s, r.color, r.color, r.tag);
    else
      paint.Line(kx, mid, kx + key_w, mid, r.color, r.width_px, r.tag);
    paint.Text(kx + key_w + 0.5 * s, mid - 0.5 * s, r.label, o.text_size_px, r.tag + ":label");
  }
}

void ScaleBar(PixelPainter& paint, const ViewTransform& view, double text_px) {
  const double k = view.pixel_scale, size_px = k * text_px;
  // at most a fifth of the width
  const double length_m = ScaleBarLength_m(0.2 * view.width_px / view.scale_px_per_m);
  if (length_m <= 0) return;
  const double len_px = length_m * view.scale_px_per_m, x0 = 12.0 * k, y = view.height_px - 14.0 * k;
  const std::string label = LengthLabel(length_m);
  const Palette& c = paint.palette();
  paint.Box(x0 - 6 * k, y - 1.9 * size_px, x0 + std::max(len_px, TextWidth(label, size_px)) + 6 * k, y + 8 * k,
            c.panel, c.panel_edge, "scalebar");
  paint.Line(x0, y, x0 + len_px, y, c.text, 3.0, "scalebar");
  paint.Line(x0, y - 5 * k, x0, y + 3 * k, c.text, 1.5, "scalebar");
  paint.Line(x0 + len_px, y - 5 * k, x0 + len_px, y + 3 * k, c.text, 1.5, "scalebar");
  paint.Text(x0, y - 1.6 * size_px, label, text_px, "scalebar:label");
}

}  // namespace

double LegendWidth_px(const OverlayOptions& o, double pixel_scale) {
  if (!o.legend) return 0.0;
  const std::vector<Row> rows = LegendRows(o);
  return rows.empty() ? 0.0 : pixel_scale * (kEdge_px + LegendBoxWidth(rows, o.text_size_px));
}

double ScaleBarLength_m(double max_m) {
  if (!(max_m > 0) || !std::isfinite(max_m)) return 0.0;
  const double decade = std::pow(10.0, std::floor(std::log10(max_m)));
  for (double f : {5.0, 2.0, 1.0})
    if (f * decade <= max_m * (1 + 1e-12)) return f * decade;
  return decade;
}

std::string LengthLabel(double length_m) {
  char buf[32];
  if (length_m >= 1000.0)
    std::snprintf(buf, sizeof buf, "%g km", length_m / 1000.0);
  else
    std::snprintf(buf, sizeof buf, "%g m", length_m);
  return buf;
}

OverlayOptions ScenarioOverlay(const Scenario& scenario, double time_s) {
  OverlayOptions o;
  for (const VehicleDef& v : scenario.vehicles)
    o.vehicles.push_back("V" + std::to_string(v.id) + (v.name.empty() ? "" : " " + v.name));
  o.time_s = time_s;
  return o;
}

Scene BuildGrid(const ViewTransform& view, double spacing_m, const Palette& palette) {
  Scene scene;
  if (spacing_m <= 0) spacing_m = ScaleBarLength_m(0.2 * view.width_px / view.scale_px_per_m);
  if (!(spacing_m > 0)) return scene;
  // the world rectangle the view shows (y up in the world)
  const Vec2 a = view.ToWorld(Vec2(0, view.height_px)), b = view.ToWorld(Vec2(view.width_px, 0));
  const double lines = (b.x() - a.x()) / spacing_m + (b.y() - a.y()) / spacing_m;
  if (!(lines < 400)) return scene;  // too dense to draw or read
  Primitive p;
  p.color = palette.grid;
  p.width_px = 1.0;
  p.tag = "grid";
  for (double x = std::ceil(a.x() / spacing_m) * spacing_m; x <= b.x(); x += spacing_m) {
    p.points = {Vec2(x, a.y()), Vec2(x, b.y())};
    scene.items.push_back(p);
  }
  for (double y = std::ceil(a.y() / spacing_m) * spacing_m; y <= b.y(); y += spacing_m) {
    p.points = {Vec2(a.x(), y), Vec2(b.x(), y)};
    scene.items.push_back(p);
  }
  return scene;
}

Scene BuildOverlay(const ViewTransform& view, const OverlayOptions& o) {
  Scene scene;
  PixelPainter paint(view, o.palette, &scene);
  const double k = view.pixel_scale;
  if (o.legend) Legend(paint, o, k);
  if (o.scale_bar) ScaleBar(paint, view, o.text_size_px);
  if (o.time_s >= 0) {
    char t[32];
    std::snprintf(t, sizeof t, "t = %.1f s", o.time_s);
    const double s = k * o.text_size_px, w = TextWidth(t, s), e = k * kEdge_px;
    paint.Box(view.width_px - w - e - 1.2 * s, e, view.width_px - e, e + 1.8 * s, o.palette.panel,
              o.palette.panel_edge, "time");
    paint.Text(view.width_px - w - e - 0.6 * s, e + 0.4 * s, t, o.text_size_px, "time:label");
  }
  return scene;
}

}  // namespace gdch::render
