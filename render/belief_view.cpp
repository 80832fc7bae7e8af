#include "render/belief_view.h"

#include <cstdio>

#include "render/primitives.h"

namespace gdch::render {
namespace {

std::string Num(double v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

Scene BuildBeliefView(const BeliefHistory& h, int width, int height) {
  Scene scene;
  scene.Include(Vec2(0, 0));
  scene.Include(Vec2(width, height));
  const int levels = static_cast<int>(h.masks.size());
  const int types = static_cast<int>(h.type_grid.size());
  const int models = static_cast<int>(h.models.size());
  scene.Add(MakeText(Vec2(20, height - 12), h.observer + " believes about " + h.about, 15, "title"));
  const double left = 80, bottom = 50, top = 45, right = 30;
  const double w = width - left - right, hgt = height - bottom - top;
  if (models <= 2) {
    // type axis (y) over decision levels (x); one column of markers per model per level
    auto y_of = [&](int g) { return bottom + hgt * (types == 1 ? 0.5 : static_cast<double>(g) / (types - 1)); };
    for (int g = 0; g < types; ++g) {
      Primitive grid;
      grid.points = {{left, y_of(g)}, {left + w, y_of(g)}};
      grid.color = Color{225, 225, 225, 255};
      grid.tag = "grid";
      scene.Add(grid);
      scene.Add(MakeText(Vec2(left - 40, y_of(g) + 6), Num(h.type_grid[g]), 12, "typelabel"));
    }
    for (int k = 0; k < levels; ++k) {
      const double x = left + w * (k + 0.5) / levels;
      scene.Add(MakeText(Vec2(x - 15, bottom - 20), "t=" + Num(k * h.dt_p_s) + "s", 12, "levellabel"));
      if (h.resets[k]) scene.Add(MakeText(Vec2(x - 18, height - top + 10), "reset", 12, "reset:" + std::to_string(k)));
      for (int m = 0; m < models; ++m) {
        const double xm = x + (m == 0 ? -14.0 : 14.0) * (models > 1 ? 1 : 0);
        const Color c = Palette().Vehicle(m == 0 ? 0 : 2);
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
    for (int m = 0; m < models; ++m) scene.Add(MakeText(Vec2(left + w - 160 + 80 * m, height - top + 10), h.models[m], 13, "legend:" + h.models[m]));
    return scene;
  }
  // model x type grids, one per level
  const double panel_w = w / levels - 20;
  const double cell = std::min(panel_w / types, hgt / models);
  for (int k = 0; k < levels; ++k) {
    const double x0 = left + k * (panel_w + 20);
    scene.Add(MakeText(Vec2(x0, bottom - 20), "t=" + Num(k * h.dt_p_s) + "s" + (h.resets[k] ? " (reset)" : ""), 12,
                   h.resets[k] ? "reset:" + std::to_string(k) : "levellabel"));
    for (int m = 0; m < models; ++m) {
      if (k == 0) scene.Add(MakeText(Vec2(10, bottom + (models - m - 0.5) * cell + 6), h.models[m], 12, "modellabel"));
      for (int g = 0; g < types; ++g) {
        const bool on = h.masks[k][m] >> g & 1;
        const double y1 = bottom + (models - m) * cell, x = x0 + g * cell;
        Primitive r;
        r.kind = PrimitiveKind::kPolygon;
        r.points = {{x, y1 - cell + 1}, {x + cell - 1, y1 - cell + 1}, {x + cell - 1, y1}, {x, y1}};
        r.color = on ? Palette().Vehicle(0) : Color{230, 230, 230, 255};
        r.tag = on ? "belief:" + std::to_string(k) + ":" + h.models[m] + ":" + Num(h.type_grid[g]) : "empty";
        scene.Add(r);
      }
    }
    for (int g = 0; g < types; ++g) scene.Add(MakeText(Vec2(x0 + g * cell + 2, bottom + models * cell + 16), Num(h.type_grid[g]), 11, "typelabel"));
  }
  return scene;
}

}  // namespace gdch::render
