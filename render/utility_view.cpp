#include "render/utility_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/primitives.h"

namespace gdch::render {
namespace {

std::string TrajectoryName(const GameTree& tree, int vehicle, int trajectory) {
  const Trajectory& t = tree.lattice(vehicle).trajectories()[trajectory];
  return std::string(t.maneuver == Maneuver::kWait ? "W" : "P") + std::to_string(trajectory);
}

}  // namespace

Color UtilityColor(double v) {
  v = std::clamp(v, -1.0, 1.0);
  const Color neg{202, 0, 32, 255}, mid{240, 240, 240, 255}, pos{5, 113, 176, 255};
  const Color& far = v < 0 ? neg : pos;
  const double t = std::abs(v);
  auto mix = [&](uint8_t a, uint8_t b) { return static_cast<uint8_t>(std::lround(a + (b - a) * t)); };
  return Color{mix(mid.r, far.r), mix(mid.g, far.g), mix(mid.b, far.b), 255};
}

Scene BuildUtilityMatrix(const UtilityViewOptions& o, int width, int height) {
  Scene scene;
  scene.Include(Vec2(0, 0));
  scene.Include(Vec2(width, height));
  const GameTree& tree = *o.tree;
  std::vector<int> members(tree.vehicle_count());
  tree.NodeMembers(o.level, o.node, members.data());
  const int n = tree.vehicle_count();
  std::vector<int> count(n), first(n);
  std::vector<int64_t> stride(n);
  int64_t s = 1;
  for (int i = n - 1; i >= 0; --i) {
    const LatticeNode& ln = tree.lattice(i).nodes()[members[i]];
    first[i] = ln.first_trajectory;
    count[i] = ln.trajectory_count;
    stride[i] = s;
    s *= ln.trajectory_count;
  }
  const int rows = count[o.row_vehicle], cols = count[o.column_vehicle];
  const double left = 70, bottom = 60, top = 40, bar_w = 90;
  const double cell = std::max(4.0, std::min((width - left - bar_w - 20) / std::max(cols, 1), (height - bottom - top) / std::max(rows, 1)));
  const double gx = left, gy = height - top - rows * cell;
  const int64_t first_row = tree.utility_row(o.level, o.node);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      int64_t action = 0;
      for (int i = 0; i < n; ++i) {
        const int local = i == o.row_vehicle ? r : i == o.column_vehicle ? c : (i < static_cast<int>(o.fixed.size()) ? o.fixed[i] : 0);
        action += std::min(local, std::max(count[i] - 1, 0)) * stride[i];
      }
      const double v = tree.row_safety(o.level, first_row + action, o.row_vehicle);
      // row 0 at the top
      const double y1 = gy + (rows - r) * cell, y0 = y1 - cell;
      scene.Add(MakeRect(gx + c * cell, y0, gx + (c + 1) * cell - 1, y1 - 1, UtilityColor(v), "cell:" + std::to_string(r) + ":" + std::to_string(c)));
    }
    scene.Add(MakeText(Vec2(gx - 45, gy + (rows - r - 0.5) * cell + 6), TrajectoryName(tree, o.row_vehicle, first[o.row_vehicle] + r), 12,
                   "rowlabel:" + std::to_string(r)));
  }
  for (int c = 0; c < cols; ++c)
    scene.Add(MakeText(Vec2(gx + (c + 0.2) * cell, gy - 8), TrajectoryName(tree, o.column_vehicle, first[o.column_vehicle] + c), 12,
                   "columnlabel:" + std::to_string(c)));
  const std::string rid = std::to_string(tree.scenario().vehicles[o.row_vehicle].id);
  const std::string cid = std::to_string(tree.scenario().vehicles[o.column_vehicle].id);
  scene.Add(MakeText(Vec2(gx, height - 12), "u_s of V" + rid + " (rows: V" + rid + ", columns: V" + cid + ")", 14, "title"));
  // colour bar from -1 (bottom) to 1 (top)
  const double bx = width - bar_w + 10, by0 = gy, by1 = gy + rows * cell;
  const int steps = 40;
  for (int k = 0; k < steps; ++k) {
    const double v0 = -1.0 + 2.0 * k / steps;
    scene.Add(MakeRect(bx, by0 + (by1 - by0) * k / steps, bx + 18, by0 + (by1 - by0) * (k + 1) / steps, UtilityColor(v0 + 1.0 / steps),
                   "colorbar"));
  }
  for (double t : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%g", t);
    scene.Add(MakeText(Vec2(bx + 24, by0 + (by1 - by0) * (t + 1) / 2 + 6), buf, 12, "colorbarlabel"));
  }
  return scene;
}

}  // namespace gdch::render
