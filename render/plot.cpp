#include "render/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "render/palette.h"
#include "render/primitives.h"

namespace gdch::render {
namespace {

std::string Format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

}  // namespace

std::vector<double> NiceTicks(double lo, double hi, int count) {
  std::vector<double> ticks;
  if (!(hi > lo) || count < 2) return {lo};
  const double raw = (hi - lo) / (count - 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(t);
  return ticks;
}

ViewTransform FigureView(int width_px, int height_px) {
  ViewTransform v;
  v.width_px = width_px;
  v.height_px = height_px;
  v.scale_px_per_m = 1.0;
  v.offset_px = Vec2::Zero();
  return v;
}

namespace {

// a series' line, error bars and points in a panel, `map` taking data to figure coordinates
template <typename Map>
void AddSeries(Scene& scene, const PlotSeries& s, const PlotPanel& p, Map map) {
  if (s.line && s.points.size() > 1) {
    std::vector<Vec2> pts;
    for (const Vec2& q : s.points) pts.push_back(map(q.x(), q.y()));
    scene.Add(MakeLine(pts, s.color, 2.0, "line:" + p.title + ":" + s.label));
  }
  for (size_t k = 0; k < s.x_intervals.size() && k < s.points.size(); ++k) {
    const Vec2 a = map(s.x_intervals[k].x(), s.points[k].y());
    const Vec2 b = map(s.x_intervals[k].y(), s.points[k].y());
    const std::string tag = "errorbar:" + p.title + ":" + s.label;
    scene.Add(MakeLine({a, b}, s.color, 1.5, tag));
    scene.Add(MakeLine({a - Vec2(0, 4), a + Vec2(0, 4)}, s.color, 1.5, tag));
    scene.Add(MakeLine({b - Vec2(0, 4), b + Vec2(0, 4)}, s.color, 1.5, tag));
  }
  for (const Vec2& q : s.points) {
    Primitive dot;
    dot.kind = PrimitiveKind::kDisc;
    dot.points = {map(q.x(), q.y())};
    dot.color = s.color;
    dot.width_px = 6.0;
    dot.tag = "point:" + p.title + ":" + s.label;
    scene.Add(dot);
  }
}

}  // namespace

Scene BuildPlotFigure(const std::vector<PlotPanel>& panels, int width, int height) {
  const Palette colors;  // charts keep the built-in colours
  Scene scene;
  scene.Include(Vec2(0, 0));
  scene.Include(Vec2(width, height));
  const double legend_w = 150.0, left = 60.0, bottom = 55.0, top = 35.0, gap = 55.0;
  const int n = std::max<int>(1, static_cast<int>(panels.size()));
  const double panel_w = (width - legend_w - left - gap * (n - 1) - 15.0) / n;
  const double panel_h = height - bottom - top;
  std::vector<std::pair<std::string, Color>> legend;
  for (int k = 0; k < static_cast<int>(panels.size()); ++k) {
    const PlotPanel& p = panels[k];
    const double x0 = left + k * (panel_w + gap), y0 = bottom;
    auto map = [&](double x, double y) {
      return Vec2(x0 + (x - p.x_min) / (p.x_max - p.x_min) * panel_w,
                  y0 + (y - p.y_min) / (p.y_max - p.y_min) * panel_h);
    };
    // frame, ticks and labels
    Primitive frame =
        MakeLine({{x0, y0}, {x0 + panel_w, y0}, {x0 + panel_w, y0 + panel_h}, {x0, y0 + panel_h}},
                 colors.text, 1.0, "axes:" + p.title);
    frame.closed = true;
    scene.Add(frame);
    for (double t : NiceTicks(p.x_min, p.x_max, 6)) {
      const Vec2 a = map(t, p.y_min);
      scene.Add(MakeLine({a, a - Vec2(0, 5)}, colors.text, 1.0, "tick:" + p.title + ":x"));
      scene.Add(MakeText(a - Vec2(8, 8), Format(t), 12, "ticklabel:" + p.title));
    }
    for (double t : NiceTicks(p.y_min, p.y_max, 6)) {
      const Vec2 a = map(p.x_min, t);
      scene.Add(MakeLine({a, a - Vec2(5, 0)}, colors.text, 1.0, "tick:" + p.title + ":y"));
      scene.Add(MakeText(a - Vec2(38, -6), Format(t), 12, "ticklabel:" + p.title));
    }
    scene.Add(MakeText(Vec2(x0 + 0.5 * panel_w - 4.0 * p.title.size(), y0 + panel_h + 25), p.title,
                       15, "title:" + p.title));
    scene.Add(MakeText(Vec2(x0 + 0.5 * panel_w - 3.2 * p.x_label.size(), y0 - 28), p.x_label, 13,
                       "xlabel:" + p.title));
    scene.Add(MakeText(Vec2(x0 + 4, y0 + panel_h - 4), p.y_label, 12, "ylabel:" + p.title));
    // series
    for (const PlotSeries& s : p.series) {
      if (std::find_if(legend.begin(), legend.end(),
                       [&](const auto& e) { return e.first == s.label; }) == legend.end())
        legend.push_back({s.label, s.color});
      AddSeries(scene, s, p, map);
    }
  }
  // one legend for every panel
  const double lx = width - legend_w + 10, ly = height - top - 10;
  for (size_t k = 0; k < legend.size(); ++k) {
    Primitive dot;
    dot.kind = PrimitiveKind::kDisc;
    dot.points = {Vec2(lx, ly - 22.0 * k)};
    dot.color = legend[k].second;
    dot.width_px = 6.0;
    dot.tag = "legend:" + legend[k].first;
    scene.Add(dot);
    scene.Add(MakeText(Vec2(lx + 14, ly - 22.0 * k + 7), legend[k].first, 13,
                       "legendlabel:" + legend[k].first));
  }
  return scene;
}

std::vector<PlotPanel> SweepPanels(const std::vector<SummaryRow>& rows) {
  std::vector<std::string> scenarios, models;
  double sd_max = 0.05;
  for (const SummaryRow& r : rows) {
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) == scenarios.end())
      scenarios.push_back(r.scenario);
    if (std::find(models.begin(), models.end(), r.population) == models.end())
      models.push_back(r.population);
    sd_max = std::max(sd_max, r.sd_success);
  }
  std::vector<PlotPanel> panels;
  for (const std::string& sc : scenarios) {
    PlotPanel p;
    p.title = sc;
    p.x_label = "mean success";
    p.y_label = "SD across types";
    p.x_min = 0;
    p.x_max = 1;
    p.y_min = 0;
    p.y_max = std::ceil(sd_max * 1.15 * 20) / 20;
    for (size_t m = 0; m < models.size(); ++m)
      for (const SummaryRow& r : rows)
        if (r.scenario == sc && r.population == models[m])
          p.series.push_back({models[m],
                              Palette().Vehicle(static_cast<int>(m)),
                              {Vec2(r.mean_success, r.sd_success)},
                              false,
                              {Vec2(r.success_ci_low, r.success_ci_high)}});
    panels.push_back(p);
  }
  return panels;
}

}  // namespace gdch::render
