#include "core/geom/footprint.h"

#include <algorithm>
#include <cmath>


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

namespace {

// corners of b in a's frame: separation along a's axes, and the smallest squared distance of a
// corner of b to a's box; false when a's axes do not separate the boxes
bool CornersInFrame(const OrientedBox& a, const OrientedBox& b, double* best2) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  // b's centre and half axes in a's frame
  const double px = a.c * dx + a.s * dy, py = -a.s * dx + a.c * dy;
  const double rc = a.c * b.c + a.s * b.s, rs = a.c * b.s - a.s * b.c;  // relative rotation
  const double ux = rc * b.half_length, uy = rs * b.half_length;
  const double vx = -rs * b.half_width, vy = rc * b.half_width;
  const double ex = std::abs(ux) + std::abs(vx), ey = std::abs(uy) + std::abs(vy);
  const bool separated = px - ex > a.half_length || px + ex < -a.half_length || py - ey > a.half_width || py + ey < -a.half_width;
  const double cx[4] = {px + ux + vx, px + ux - vx, px - ux + vx, px - ux - vx};
  const double cy[4] = {py + uy + vy, py + uy - vy, py - uy + vy, py - uy - vy};
  for (int k = 0; k < 4; ++k) {
    const double qx = std::max(std::abs(cx[k]) - a.half_length, 0.0);
    const double qy = std::max(std::abs(cy[k]) - a.half_width, 0.0);
    *best2 = std::min(*best2, qx * qx + qy * qy);
  }
  return separated;
}

}  // namespace

double BoxGap(const OrientedBox& a, const OrientedBox& b) {
  double best2 = 1e300;
  const bool sep_a = CornersInFrame(a, b, &best2);
  const bool sep_b = CornersInFrame(b, a, &best2);
  if (!sep_a && !sep_b) return 0.0;
  return std::sqrt(best2);
}

double FootprintGap(const Footprint& a, const Footprint& b) {
  const OrientedBox ba{a.centre.x(), a.centre.y(), std::cos(a.heading_rad), std::sin(a.heading_rad), 0.5 * a.length_m, 0.5 * a.width_m};
  const OrientedBox bb{b.centre.x(), b.centre.y(), std::cos(b.heading_rad), std::sin(b.heading_rad), 0.5 * b.length_m, 0.5 * b.width_m};
  return BoxGap(ba, bb);
}

}  // namespace gdch
