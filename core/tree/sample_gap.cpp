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
  size_t closest = 0;
  for (size_t k = 0; k < n; ++k) {
    const double dc = std::hypot(a[k].x_m - b[k].x_m, a[k].y_m - b[k].y_m);
    if (dc < r.centre) {
      r.centre = dc;
      closest = k;
    }
  }
  auto exact = [&](size_t k) {
    const Footprint fa{Vec2(a[k].x_m, a[k].y_m), a[k].heading_rad, va.length_m, va.width_m};
    const Footprint fb{Vec2(b[k].x_m, b[k].y_m), b[k].heading_rad, vb.length_m, vb.width_m};
    return FootprintGap(fa, fb);
  };
  r.gap = exact(closest);
  for (size_t k = 0; k < n && r.gap > 0.0; ++k) {
    if (k == closest) continue;
    const double lower = std::hypot(a[k].x_m - b[k].x_m, a[k].y_m - b[k].y_m) - radii;
    if (lower >= r.gap) continue;
    r.gap = std::min(r.gap, exact(k));
  }
  return r;
}

}  // namespace gdch
