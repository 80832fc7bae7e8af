#include "core/geom/footprint.h"

#include <algorithm>
#include <cmath>

#include "core/geom/polyline.h"

namespace gdch {

std::array<Vec2, 4> Footprint::Corners() const {
  const Vec2 f(std::cos(heading_rad), std::sin(heading_rad));
  const Vec2 l(-f.y(), f.x());
  const Vec2 hf = 0.5 * length_m * f;
  const Vec2 hl = 0.5 * width_m * l;
  return {centre + hf + hl, centre - hf + hl, centre - hf - hl, centre + hf - hl};
}

double Footprint::CircumRadius() const { return 0.5 * std::hypot(length_m, width_m); }

namespace {

// projections of both boxes on `axis` are disjoint
bool SeparatedOn(const Vec2& axis, const std::array<Vec2, 4>& ca, const std::array<Vec2, 4>& cb) {
  double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
  for (int k = 0; k < 4; ++k) {
    const double pa = ca[k].dot(axis), pb = cb[k].dot(axis);
    amin = std::min(amin, pa);
    amax = std::max(amax, pa);
    bmin = std::min(bmin, pb);
    bmax = std::max(bmax, pb);
  }
  return amax < bmin || bmax < amin;
}

}  // namespace

bool FootprintsOverlap(const Footprint& a, const Footprint& b) {
  const auto ca = a.Corners();
  const auto cb = b.Corners();
  const Vec2 axes[4] = {Vec2(std::cos(a.heading_rad), std::sin(a.heading_rad)),
                        Vec2(-std::sin(a.heading_rad), std::cos(a.heading_rad)),
                        Vec2(std::cos(b.heading_rad), std::sin(b.heading_rad)),
                        Vec2(-std::sin(b.heading_rad), std::cos(b.heading_rad))};
  for (const Vec2& axis : axes) {
    if (SeparatedOn(axis, ca, cb)) return false;
  }
  return true;
}

double FootprintGap(const Footprint& a, const Footprint& b) {
  if (FootprintsOverlap(a, b)) return 0.0;
  // for disjoint convex polygons the closest pair involves a vertex of one and an edge of the other
  const auto ca = a.Corners();
  const auto cb = b.Corners();
  double best = 1e300;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      best = std::min(best, PointSegmentDistance(ca[i], cb[j], cb[(j + 1) % 4]));
      best = std::min(best, PointSegmentDistance(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  }
  return best;
}

}  // namespace gdch
