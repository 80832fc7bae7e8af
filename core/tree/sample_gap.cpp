#include "core/tree/sample_gap.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geom/footprint.h"

namespace gdch {

SampleGap MinGapOverSamples(const std::vector<TrajectorySample>& a, const VehicleDef& va,
                            const std::vector<TrajectorySample>& b, const VehicleDef& vb) {
  SampleGap r{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  const size_t n = std::min(a.size(), b.size());
  if (n == 0) return r;
  const double radii = 0.5 * std::hypot(va.length_m, va.width_m) + 0.5 * std::hypot(vb.length_m, vb.width_m);
  // squared centre distances; the closest sample first
  thread_local std::vector<double> d2;
  d2.resize(n);
  const size_t m = n;
  size_t closest = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < m; ++k) {
    const double dx = a[k].x_m - b[k].x_m, dy = a[k].y_m - b[k].y_m;
    d2[k] = dx * dx + dy * dy;
    if (d2[k] < best_d2) {
      best_d2 = d2[k];
      closest = k;
    }
  }
  r.centre = std::sqrt(best_d2);
  auto exact = [&](size_t k) {
    const OrientedBox fa{a[k].x_m, a[k].y_m, a[k].cos_heading, a[k].sin_heading, 0.5 * va.length_m, 0.5 * va.width_m};
    const OrientedBox fb{b[k].x_m, b[k].y_m, b[k].cos_heading, b[k].sin_heading, 0.5 * vb.length_m, 0.5 * vb.width_m};
    return BoxGap(fa, fb);
  };
  r.gap = exact(closest);
  // another sample can only beat the best gap when its centre distance is below gap + radii
  for (size_t k = 0; k < m && r.gap > 0.0; ++k) {
    if (k == closest) continue;
    const double reach = r.gap + radii;
    if (d2[k] >= reach * reach) continue;
    r.gap = std::min(r.gap, exact(k));
  }
  return r;
}

}  // namespace gdch
