#include "render/belief_view.h"

#include <algorithm>
#include <cstdio>

#include "render/primitives.h"

namespace gdch::render {
namespace {

std::string Num(double v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// the type sizes of a figure [px]: readable at the size it is drawn (a 1200 x 900 figure
// gets 18 px labels), never below 12
struct TextSizes {
  double label, tick, title;
  explicit TextSizes(int height_px)
      : label(std::clamp(height_px / 50.0, 12.0, 24.0)), tick(0.9 * label), title(1.25 * label) {}
};

// the width a text of `chars` characters takes at `size_px` (the sans fonts' mean advance)
double TextWidth(size_t chars, double size_px) { return 0.55 * size_px * static_cast<double>(chars); }

// a text whose right end is at `at` (a text's anchor is its top corner)
Primitive RightAligned(const Vec2& at, const std::string& text, double size_px, const std::string& tag) {
  Primitive p = MakeText(at, text, size_px, tag);
  p.align_right = true;
  return p;
}

// the fill of a grid cell that is not consistent
constexpr Color kRuledOut{230, 230, 230, 255};

// the colour of cell model m on the type axis
Color ModelColor(int m) { return Palette().Vehicle(m == 0 ? 0 : 2); }

// a legend in the top margin, right-aligned at `right_x`, its texts' tops at `top_y`: a
// swatch in each model's colour, then its name
void AddLegend(Scene& scene, const std::vector<std::string>& models, double right_x, double top_y,
               const TextSizes& text) {
  const double swatch = 0.35 * text.label, gap = 0.8 * text.label;
  double width = 0.0;
  for (const std::string& m : models) width += 2 * swatch + 0.4 * text.label + TextWidth(m.size(), text.label) + gap;
  double x = right_x - width + gap;
  for (size_t m = 0; m < models.size(); ++m) {
    Primitive dot;
    dot.kind = PrimitiveKind::kDisc;
    dot.points = {{x + swatch, top_y - 0.55 * text.label}};
    dot.color = ModelColor(static_cast<int>(m));
    dot.width_px = swatch;
    dot.tag = "legend:swatch:" + models[m];
    scene.Add(dot);
    x += 2 * swatch + 0.4 * text.label;
    scene.Add(MakeText(Vec2(x, top_y), models[m], text.label, "legend:" + models[m]));
    x += TextWidth(models[m].size(), text.label) + gap;
  }
}

}  // namespace

Scene BuildBeliefView(const BeliefHistory& h, int width, int height) {
  Scene scene;
  scene.Include(Vec2(0, 0));
  scene.Include(Vec2(width, height));
  const int levels = static_cast<int>(h.masks.size());
  const int types = static_cast<int>(h.type_grid.size());
  const int models = static_cast<int>(h.models.size());
  const TextSizes text(height);
  // margins: the title, legend and axis title above; the level labels and time axis below
  const double left = 20 + TextWidth(5, text.tick) + 0.8 * text.label, right = 30;
  const double top = 4.6 * text.label, bottom = 3.6 * text.label;
  const double w = width - left - right, hgt = height - bottom - top;
  // (texts hang from their anchors: y is a text's top)
  scene.Add(MakeText(Vec2(20, height - 0.8 * text.title), h.observer + " believes about " + h.about,
                     text.title, "title"));
  scene.Add(MakeText(Vec2(left + 0.5 * w - TextWidth(13, text.label) / 2, bottom - 1.9 * text.label),
                     "decision time", text.label, "axis:time"));
  const double axis_title_top = height - top + 1.9 * text.label;
  auto level_label = [&](int k) { return "t = " + Num(k * h.dt_p_s) + " s"; };
  if (models <= 2) {
    // type axis (y) over decision levels (x); one column of markers per model per level
    const std::string type_axis = "type of " + h.about;
    scene.Add(MakeText(Vec2(20, axis_title_top), type_axis, text.label, "axis:type"));
    AddLegend(scene, h.models, width - right, height - 0.9 * text.title, text);
    auto y_of = [&](int g) { return bottom + hgt * (types == 1 ? 0.5 : static_cast<double>(g) / (types - 1)); };
    for (int g = 0; g < types; ++g) {
      Primitive grid;
      grid.points = {{left, y_of(g)}, {left + w, y_of(g)}};
      grid.color = Color{225, 225, 225, 255};
      grid.tag = "grid";
      scene.Add(grid);
      const std::string tick = Num(h.type_grid[g]);
      scene.Add(RightAligned(Vec2(left - 0.6 * text.label, y_of(g) + 0.55 * text.tick), tick, text.tick, "typelabel"));
    }
    for (int k = 0; k < levels; ++k) {
      const double x = left + w * (k + 0.5) / levels;
      const std::string label = level_label(k);
      scene.Add(MakeText(Vec2(x - TextWidth(label.size(), text.tick) / 2, bottom - 0.8 * text.tick), label, text.tick,
                         "levellabel"));
      if (h.resets[k])
        scene.Add(MakeText(Vec2(x - TextWidth(5, text.tick) / 2, height - top + 1.2 * text.tick), "reset", text.tick,
                           "reset:" + std::to_string(k)));
      for (int m = 0; m < models; ++m) {
        const double xm = x + (m == 0 ? -14.0 : 14.0) * (models > 1 ? 1 : 0);
        const Color c = ModelColor(m);
        int lo = -1, hi = -1;
        for (int g = 0; g < types; ++g) {
          if (!(h.masks[k][m] >> g & 1)) continue;
          if (lo < 0) lo = g;
          hi = g;
          Primitive dot;
          dot.kind = PrimitiveKind::kDisc;
          dot.points = {{xm, y_of(g)}};
          dot.color = c;
          dot.width_px = 5.0;
          dot.tag = "belief:" + std::to_string(k) + ":" + h.models[m] + ":" + Num(h.type_grid[g]);
          scene.Add(dot);
        }
        if (lo >= 0 && hi > lo) {
          Primitive bar;
          bar.points = {{xm, y_of(lo)}, {xm, y_of(hi)}};
          bar.color = c;
          bar.width_px = 2.0;
          bar.tag = "interval:" + std::to_string(k) + ":" + h.models[m];
          scene.Add(bar);
        }
      }
    }
    return scene;
  }
  // model x type grids, one per level, the model names on the left and the types below
  double model_width = 0.0;
  for (const std::string& m : h.models) model_width = std::max(model_width, TextWidth(m.size(), text.tick));
  const double grid_left = 20 + model_width + 0.6 * text.label;
  const double panel_w = (width - grid_left - right) / levels - 20;
  // cells fill the panels' width and the height under the titles (up to three times as tall
  // as wide): square cells left most of a landscape figure empty above a flat grid
  const double cell_w = panel_w / types;
  const double grid_top = height - top - 1.4 * text.label;
  const double cell_h = std::min((grid_top - bottom) / models, 3.0 * cell_w);
  // the title over the grids (clear of their type labels and of the figure's title), and
  // what their fills mean at the right of it
  const double grid_title_top = bottom + models * cell_h + 1.3 * text.tick + 1.8 * text.label;
  scene.Add(MakeText(Vec2(20, grid_title_top), "cell model (rows) x type of " + h.about + " (columns)", text.label,
                     "axis:type"));
  // (right to left: the key's entries end at the right margin)
  struct KeyEntry {
    const char* label;
    const char* name;  // of the tags "legend:NAME" and "legend:swatch:NAME"
    Color color;
  };
  double key_x = width - right;
  for (const KeyEntry& entry : {KeyEntry{"ruled out", "ruled_out", kRuledOut},
                                KeyEntry{"consistent", "consistent", Palette().Vehicle(0)}}) {
    scene.Add(RightAligned(Vec2(key_x, grid_title_top), entry.label, text.label, std::string("legend:") + entry.name));
    key_x -= TextWidth(std::string(entry.label).size(), text.label) + 0.4 * text.label;
    const double side = 0.8 * text.label, y = grid_title_top - 0.1 * text.label;
    Primitive key;
    key.kind = PrimitiveKind::kPolygon;
    key.points = {{key_x - side, y - side}, {key_x, y - side}, {key_x, y}, {key_x - side, y}};
    key.color = entry.color;
    key.tag = std::string("legend:swatch:") + entry.name;
    scene.Add(key);
    key_x -= side + 1.2 * text.label;
  }
  for (int k = 0; k < levels; ++k) {
    const double x0 = grid_left + k * (panel_w + 20);
    const std::string label = level_label(k) + (h.resets[k] ? " (reset)" : "");
    scene.Add(MakeText(Vec2(x0, bottom - 0.8 * text.tick), label, text.tick,
                       h.resets[k] ? "reset:" + std::to_string(k) : "levellabel"));
    for (int m = 0; m < models; ++m) {
      if (k == 0)
        scene.Add(MakeText(Vec2(20, bottom + (models - m - 0.5) * cell_h + 0.55 * text.tick),
                           h.models[m], text.tick, "modellabel"));
      for (int g = 0; g < types; ++g) {
        const bool on = h.masks[k][m] >> g & 1;
        const double y1 = bottom + (models - m) * cell_h, x = x0 + g * cell_w;
        Primitive r;
        r.kind = PrimitiveKind::kPolygon;
        r.points = {
            {x, y1 - cell_h + 1}, {x + cell_w - 1, y1 - cell_h + 1}, {x + cell_w - 1, y1}, {x, y1}};
        r.color = on ? Palette().Vehicle(0) : kRuledOut;
        r.tag = on ? "belief:" + std::to_string(k) + ":" + h.models[m] + ":" + Num(h.type_grid[g]) : "empty";
        scene.Add(r);
      }
    }
    for (int g = 0; g < types; ++g) {
      const std::string tick = Num(h.type_grid[g]);
      scene.Add(MakeText(Vec2(x0 + (g + 0.5) * cell_w - TextWidth(tick.size(), text.tick) / 2,
                              bottom + models * cell_h + 1.3 * text.tick),
                         tick, text.tick, "typelabel"));
    }
  }
  return scene;
}

}  // namespace gdch::render
