// Plots (axes, ticks, legend; scatter and line series) as scenes in figure pixels, y up.
#pragma once

#include <string>
#include <vector>

#include "core/sim/sweep.h"
#include "render/scene.h"
#include "render/view_transform.h"

namespace gdch::render {

struct PlotSeries {
  std::string label;
  Color color;
  std::vector<Vec2> points;  // data coordinates
  bool line = false;         // connect the points; otherwise a scatter
  /// Horizontal error bars: for each point its x interval [low, high] (data coordinates),
  /// drawn with end caps; empty for none.
  std::vector<Vec2> x_intervals;
};

struct PlotPanel {
  std::string title, x_label, y_label;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  std::vector<PlotSeries> series;
};

/// Panels side by side in a figure of width x height pixels, one legend for all series
/// labels. Tags: "axes:PANEL", "tick:...", "point:PANEL:LABEL", "line:PANEL:LABEL",
/// "errorbar:PANEL:LABEL", "legend:LABEL".
Scene BuildPlotFigure(const std::vector<PlotPanel>& panels, int width_px, int height_px);

/// The paper's Fig. 4 from a sweep summary: one panel per scenario, each model's mean
/// success (x) against its SD across type combinations (y), a colour per population, the
/// success rate's 95 % bootstrap interval as a horizontal error bar.
std::vector<PlotPanel> SweepPanels(const std::vector<SummaryRow>& rows);

/// The view that draws a figure scene one unit to one pixel.
ViewTransform FigureView(int width_px, int height_px);

/// Up to `count` round tick values covering [lo, hi].
std::vector<double> NiceTicks(double lo, double hi, int count);

}  // namespace gdch::render
