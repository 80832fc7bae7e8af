#include "render/population_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/palette.h"
#include "render/plot.h"
#include "render/primitives.h"

namespace gdch::render {
namespace {

std::string Percent(double w) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", std::fabs(w) < 1e-12 ? 0.0 : 100.0 * w);
  return buf;
}

// the least height of a row, so that its 12 px label stays legible
constexpr double kMinRow_px = 16.0;

struct Bar {
  std::string label, tag;
  double weight = 0, low = 0, high = 0;
  Color color;
};

// one panel's rows: a label at the left, a bar from 0 to the weight and the interval
void AddBars(Scene& scene, const std::vector<Bar>& bars, double x0, double x1, double top,
             double row_h, double x_max, const std::string& prefix) {
  const Palette colors;
  auto x_of = [&](double w) { return x0 + std::min(1.0, w / x_max) * (x1 - x0); };
  for (size_t k = 0; k < bars.size(); ++k) {
    const Bar& b = bars[k];
    const double y = top - (k + 0.5) * row_h, half = std::max(2.0, 0.32 * row_h);
    scene.Add(MakeRect(x0, y - half, std::max(x0 + 1.0, x_of(b.weight)), y + half, b.color,
                       prefix + "bar:" + b.tag));
    if (b.high > b.low) {
      const Vec2 a(x_of(b.low), y), c(x_of(b.high), y);
      const std::string tag = prefix + "interval:" + b.tag;
      scene.Add(MakeLine({a, c}, colors.text, 1.5, tag));
      scene.Add(MakeLine({a - Vec2(0, half), a + Vec2(0, half)}, colors.text, 1.5, tag));
      scene.Add(MakeLine({c - Vec2(0, half), c + Vec2(0, half)}, colors.text, 1.5, tag));
    }
    Primitive label = MakeText(Vec2(x0 - 8, y + 6.5), b.label, 12, prefix + "barlabel:" + b.tag);
    label.align_right = true;
    scene.Add(label);
    scene.Add(MakeText(Vec2(x_of(std::max(b.weight, b.high)) + 6, y + 6.5), Percent(b.weight), 11,
                       prefix + "barvalue:" + b.tag));
  }
}

std::string TremblePercent(double tremble) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g %%", 100.0 * tremble);
  return buf;
}

}  // namespace

Scene BuildPopulationFigure(const PopulationEstimate& e, int width, int height) {
  const Palette colors;
  Scene scene;
  scene.Include(Vec2(0, 0));
  scene.Include(Vec2(width, height));
  const int n = std::max<int>(1, static_cast<int>(e.roles.size()));
  const double label_w = 210.0, right = 70.0, gap = 30.0, top = 60.0, bottom = 70.0;
  const double panel_w = (width - gap * (n - 1)) / n;
  for (int r = 0; r < static_cast<int>(e.roles.size()); ++r) {
    const RoleMixture& role = e.roles[size_t(r)];
    // the groups worth a bar, largest first; the models with weight
    std::vector<Bar> groups, models;
    size_t hidden = 0;
    for (size_t g = 0; g < role.groups.size(); ++g) {
      const CellGroup& cg = role.groups[g];
      if (cg.weight < kShownWeight) {
        ++hidden;
        continue;
      }
      const int model = e.cells[size_t(cg.cells.front())].model;
      groups.push_back({GroupLabel(e, cg), std::to_string(g), cg.weight, cg.ci_low, cg.ci_high,
                        colors.Vehicle(model)});
    }
    std::stable_sort(groups.begin(), groups.end(), [](const Bar& a, const Bar& b) { return a.weight > b.weight; });
    for (size_t m = 0; m < role.models.size(); ++m)
      if (role.models[m].weight >= kShownWeight)
        models.push_back({role.models[m].model, role.models[m].model, role.models[m].weight,
                          role.models[m].ci_low, role.models[m].ci_high, colors.Vehicle(static_cast<int>(m))});
    if (role.tied_across_models >= kShownWeight)
      models.push_back({"tied across models", "tied", role.tied_across_models, 0, 0, colors.path_guide});
    // as many groups as rows of kMinRow_px fit beside the models (at most kMaxBars)
    const double span = height - top - bottom;
    const size_t fit = static_cast<size_t>(std::max(1.0, std::floor(span / kMinRow_px)));
    const size_t room = std::min(size_t(kMaxBars), fit > models.size() + 2 ? fit - models.size() - 2 : 1);
    hidden += groups.size() > room ? groups.size() - room : 0;
    groups.resize(std::min(groups.size(), room));
    // the x axis reaches the largest interval, in round steps
    double x_max = 0.05;
    for (const std::vector<Bar>* bars : {&groups, &models})
      for (const Bar& b : *bars) x_max = std::max(x_max, std::max(b.weight, b.high));
    x_max = std::min(1.0, std::ceil(x_max * 10.0 - 1e-9) / 10.0);
    const double px0 = r * (panel_w + gap), x0 = px0 + label_w, x1 = px0 + panel_w - right;
    const size_t rows = groups.size() + models.size() + 1;  // and a gap row between sections
    const double row_h = std::min(26.0, span / std::max<size_t>(rows, 1));
    const std::string prefix = role.role + ":";
    const double title_y = height - 18.0;
    scene.Add(MakeText(Vec2(px0 + 10, title_y),
                       "population (" + role.role + ", " + std::to_string(role.vehicles) + " vehicles)",
                       15, "title:" + role.role));
    const double section_top = height - top;
    scene.Add(MakeText(Vec2(px0 + 10, section_top + 20), "cells", 12, "note:" + role.role + ":cells"));
    AddBars(scene, groups, x0, x1, section_top, row_h, x_max, prefix);
    const double models_top = section_top - (groups.size() + 1) * row_h;
    scene.Add(MakeText(Vec2(px0 + 10, models_top + 0.8 * row_h), "models", 12, "note:" + role.role + ":models"));
    AddBars(scene, models, x0, x1, models_top, row_h, x_max, prefix + "model");
    // the axis beneath, in percent
    const double axis_y = models_top - models.size() * row_h - 6.0;
    scene.Add(MakeLine({{x0, axis_y}, {x1, axis_y}}, colors.text, 1.0, "axes:" + role.role));
    scene.Add(MakeLine({{x0, axis_y}, {x0, section_top}}, colors.text, 1.0, "axes:" + role.role));
    for (double t : NiceTicks(0.0, x_max, 5)) {
      const double x = x0 + t / x_max * (x1 - x0);
      scene.Add(MakeLine({{x, axis_y}, {x, axis_y - 5}}, colors.text, 1.0, "tick:" + role.role));
      scene.Add(MakeText(Vec2(x - 12, axis_y - 9), Percent(t), 11, "ticklabel:" + role.role));
    }
    std::string note = "weight, 95 % bootstrap interval (" + std::to_string(e.bootstrap_resamples) +
                       " resamples); tremble " + TremblePercent(e.tremble);
    if (hidden) note += "; " + std::to_string(hidden) + " smaller groups not drawn";
    scene.Add(MakeText(Vec2(px0 + 10, axis_y - 30), note, 11, "note:" + role.role));
  }
  return scene;
}

}  // namespace gdch::render
