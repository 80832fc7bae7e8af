#include "core/tree/sample_gap.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geom/footprint.h"

namespace gdch {
namespace {

OrientedBox BoxAt(const TrajectorySample& s, const VehicleDef& v) {
  return OrientedBox{s.x_m, s.y_m, s.cos_heading, s.sin_heading, 0.5 * v.length_m, 0.5 * v.width_m};
}

}  // namespace

double CircumRadii(const VehicleDef& va, const VehicleDef& vb) {
  return 0.5 * std::hypot(va.length_m, va.width_m) + 0.5 * std::hypot(vb.length_m, vb.width_m);
}

SampleGap MinGapOverSamples(const std::vector<TrajectorySample>& a, const VehicleDef& va,
                            const std::vector<TrajectorySample>& b, const VehicleDef& vb) {
  SampleGap r{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  const size_t n = std::min(a.size(), b.size());
  if (n == 0) return r;
  const double radii = CircumRadii(va, vb);
  // squared centre distances; the closest sample first
  thread_local std::vector<double> d2;
  d2.resize(n);
  size_t closest = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < n; ++k) {
    const double dx = a[k].x_m - b[k].x_m, dy = a[k].y_m - b[k].y_m;
    d2[k] = dx * dx + dy * dy;
    if (d2[k] < best_d2) {
      best_d2 = d2[k];
      closest = k;
    }
  }
  r.centre = std::sqrt(best_d2);
  r.gap = BoxGap(BoxAt(a[closest], va), BoxAt(b[closest], vb));
  // another sample can only beat the best gap when its centre distance is below gap + radii
  for (size_t k = 0; k < n && r.gap > 0.0; ++k) {
    if (k == closest) continue;
    const double reach = r.gap + radii;
    if (d2[k] >= reach * reach) continue;
    r.gap = std::min(r.gap, BoxGap(BoxAt(a[k], va), BoxAt(b[k], vb)));
  }
  return r;
}

SampleBounds BoundSamples(const std::vector<TrajectorySample>& s) {
  SampleBounds out;
  out.samples = s.size();
  for (size_t begin = 0; begin < s.size(); begin += SampleBounds::kSampleChunk) {
    const size_t end = std::min(s.size(), begin + SampleBounds::kSampleChunk);
    double x0 = s[begin].x_m, x1 = x0, y0 = s[begin].y_m, y1 = y0;
    for (size_t k = begin + 1; k < end; ++k) {
      x0 = std::min(x0, s[k].x_m);
      x1 = std::max(x1, s[k].x_m);
      y0 = std::min(y0, s[k].y_m);
      y1 = std::max(y1, s[k].y_m);
    }
    out.min_x.push_back(x0);
    out.max_x.push_back(x1);
    out.min_y.push_back(y0);
    out.max_y.push_back(y1);
  }
  return out;
}

BoundedGap MinGapWithBounds(const std::vector<TrajectorySample>& a, const VehicleDef& va,
                            const SampleBounds& ba, const std::vector<TrajectorySample>& b,
                            const VehicleDef& vb, const SampleBounds& bb, double far_m,
                            bool centre_kind) {
  return MinGapWithBounds(a, va, ba, b, vb, bb, far_m, centre_kind, CircumRadii(va, vb));
}

BoundedGap MinGapWithBounds(const std::vector<TrajectorySample>& a, const VehicleDef& va,
                            const SampleBounds& ba, const std::vector<TrajectorySample>& b,
                            const VehicleDef& vb, const SampleBounds& bb, double far_m,
                            bool centre_kind, double radii) {
  BoundedGap out;
  if (a.size() != b.size() || ba.samples != a.size() || bb.samples != b.size() || a.empty()) {
    out.exact = MinGapOverSamples(a, va, b, vb);
    return out;
  }
  const size_t chunks = ba.min_x.size();
  // the squared distance between the two boxes of each chunk, a lower bound on the squared
  // centre distance of its sample pairs; the square root is taken for the nearest chunk alone
  thread_local std::vector<double> box_d2;
  box_d2.resize(chunks);
  size_t nearest = 0;
  for (size_t c = 0; c < chunks; ++c) {
    const double dx = std::max({0.0, ba.min_x[c] - bb.max_x[c], bb.min_x[c] - ba.max_x[c]});
    const double dy = std::max({0.0, ba.min_y[c] - bb.max_y[c], bb.min_y[c] - ba.max_y[c]});
    box_d2[c] = dx * dx + dy * dy;
    if (box_d2[c] < box_d2[nearest]) nearest = c;
  }
  // less a nanometre, so rounding never lifts the bound above a true distance
  const double nearest_bound = std::max(0.0, std::sqrt(box_d2[nearest]) - 1e-9);
  const double lower = centre_kind ? nearest_bound : nearest_bound - radii;
  if (lower >= far_m) {
    out.far = true;
    return out;
  }
  // exact distances, chunk by chunk, the chunk nearest by its bound first; a chunk is skipped
  // when its bound shows it cannot hold a smaller gap (or centre distance) than found so far
  SampleGap& r = out.exact;
  r.gap = std::numeric_limits<double>::infinity();
  double best_d2 = std::numeric_limits<double>::infinity();
  auto scan = [&](size_t c) {
    const size_t begin = c * SampleBounds::kSampleChunk,
                 end = std::min(a.size(), begin + SampleBounds::kSampleChunk);
    double d2[SampleBounds::kSampleChunk] = {};
    size_t closest = begin;
    for (size_t k = begin; k < end; ++k) {
      const double dx = a[k].x_m - b[k].x_m, dy = a[k].y_m - b[k].y_m;
      d2[k - begin] = dx * dx + dy * dy;
      if (d2[k - begin] < d2[closest - begin]) closest = k;
    }
    best_d2 = std::min(best_d2, d2[closest - begin]);
    // the chunk's closest sample first, then the others that could still beat the best gap
    for (size_t q = 0; q <= end - begin; ++q) {
      const size_t k = q == 0 ? closest : begin + q - 1;
      if ((q > 0 && k == closest) || r.gap <= 0.0) continue;
      const double reach = r.gap + radii;
      if (d2[k - begin] >= reach * reach) continue;
      r.gap = std::min(r.gap, BoxGap(BoxAt(a[k], va), BoxAt(b[k], vb)));
    }
  };
  scan(nearest);
  // a chunk is scanned unless its box distance shows it cannot hold a smaller gap or centre
  // distance; the squared tests carry a micrometre of slack, so they scan every chunk a test
  // on rooted distances would (scanning more never changes a minimum)
  constexpr double kSlack = 1e-6;
  for (size_t c = 0; c < chunks; ++c) {
    if (c == nearest) continue;
    const double reach = r.gap + radii + kSlack;
    const bool gap_possible = r.gap > 0.0 && box_d2[c] < reach * reach;
    const bool centre_possible = centre_kind && box_d2[c] < best_d2 + kSlack * (1.0 + best_d2);
    if (gap_possible || centre_possible) scan(c);
  }
  r.centre = std::sqrt(best_d2);
  return out;
}

}  // namespace gdch
