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

double BoxGap(const OrientedBox& a, const OrientedBox& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double rc = a.c * b.c + a.s * b.s, rs = a.c * b.s - a.s * b.c;  // relative rotation
  // b's centre and half axes in a's frame
  const double pax = a.c * dx + a.s * dy, pay = -a.s * dx + a.c * dy;
  const double uax = rc * b.half_length, uay = rs * b.half_length;
  const double vax = -rs * b.half_width, vay = rc * b.half_width;
  // a's in b's frame: the transposed rotation (its negations are exact, so these are the
  // numbers the same construction from b's side gives)
  const double pbx = -(b.c * dx + b.s * dy), pby = -(-b.s * dx + b.c * dy);
  const double ubx = rc * a.half_length, uby = -rs * a.half_length;
  const double vbx = rs * a.half_width, vby = rc * a.half_width;
  // separating-axis test on the four axes: overlapping or touching boxes are 0 apart
  const double eax = std::abs(uax) + std::abs(vax), eay = std::abs(uay) + std::abs(vay);
  const double ebx = std::abs(ubx) + std::abs(vbx), eby = std::abs(uby) + std::abs(vby);
  const bool separated = pax - eax > a.half_length || pax + eax < -a.half_length ||
                         pay - eay > a.half_width || pay + eay < -a.half_width ||
                         pbx - ebx > b.half_length || pbx + ebx < -b.half_length ||
                         pby - eby > b.half_width || pby + eby < -b.half_width;
  if (!separated) return 0.0;
  // the smallest distance of a corner of either box to the other box, in that box's frame:
  // eight independent lanes the compiler vectorises
  const double cx[8] = {pax + uax + vax, pax + uax - vax, pax - uax + vax, pax - uax - vax,
                        pbx + ubx + vbx, pbx + ubx - vbx, pbx - ubx + vbx, pbx - ubx - vbx};
  const double cy[8] = {pay + uay + vay, pay + uay - vay, pay - uay + vay, pay - uay - vay,
                        pby + uby + vby, pby + uby - vby, pby - uby + vby, pby - uby - vby};
  const double hx[8] = {a.half_length, a.half_length, a.half_length, a.half_length,
                        b.half_length, b.half_length, b.half_length, b.half_length};
  const double hy[8] = {a.half_width, a.half_width, a.half_width, a.half_width,
                        b.half_width, b.half_width, b.half_width, b.half_width};
  double q2[8];
  for (int k = 0; k < 8; ++k) {
    const double qx = std::max(std::abs(cx[k]) - hx[k], 0.0);
    const double qy = std::max(std::abs(cy[k]) - hy[k], 0.0);
    q2[k] = qx * qx + qy * qy;
  }
  double best2 = q2[0];
  for (int k = 1; k < 8; ++k) best2 = std::min(best2, q2[k]);
  return std::sqrt(best2);
}

double FootprintGap(const Footprint& a, const Footprint& b) {
  const OrientedBox ba{a.centre.x(), a.centre.y(), std::cos(a.heading_rad), std::sin(a.heading_rad), 0.5 * a.length_m, 0.5 * a.width_m};
  const OrientedBox bb{b.centre.x(), b.centre.y(), std::cos(b.heading_rad), std::sin(b.heading_rad), 0.5 * b.length_m, 0.5 * b.width_m};
  return BoxGap(ba, bb);
}

}  // namespace gdch
