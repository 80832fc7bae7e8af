#include "core/tree/sample_gap.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geom/footprint.h"

namespace gdch {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

OrientedBox BoxAt(const TrajectorySample& s, const VehicleDef& v) {
  return OrientedBox{s.x_m, s.y_m, s.cos_heading, s.sin_heading, 0.5 * v.length_m, 0.5 * v.width_m};
}

Footprint FootprintOf(const VehicleDef& v) {
  Footprint f;
  f.length_m = v.length_m;
  f.width_m = v.width_m;
  return f;
}

}  // namespace

double CircumRadii(const VehicleDef& va, const VehicleDef& vb) {
  return FootprintOf(va).CircumRadius() + FootprintOf(vb).CircumRadius();
}

SampleGap MinGapOverSamples(const std::vector<TrajectorySample>& a, const VehicleDef& va,
                            const std::vector<TrajectorySample>& b, const VehicleDef& vb) {
  SampleGap r{kInfinity, kInfinity};
  const size_t n = std::min(a.size(), b.size());
  if (n == 0) return r;
  const double radii = CircumRadii(va, vb);
  // squared centre distances; the closest sample first
  thread_local std::vector<double> d2;
  d2.resize(n);
  size_t closest = 0;
  double best_d2 = kInfinity;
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

BoundedGap MinGapPacked(const PackedSamples& a, int qa, const VehicleDef& va,
                        const PackedSamples& b, int qb, const VehicleDef& vb, double far_m,
                        bool centre_kind, double radii) {
  BoundedGap out;
  SampleGap& r = out.exact;
  r = {kInfinity, kInfinity};
  const int n = std::min(a.samples(qa), b.samples(qb));
  if (n == 0) return out;

  // far test: the nearest pair of same-chunk boxes bounds every sample pair's centre distance
  // (a chunk's boxes contain both sequences' centres there, also when one sequence ends
  // inside it); squared, one square root for the nearest
  auto squared_distance = [](const ChunkBox& p, const ChunkBox& q) {
    const double dx = std::max({0.0, p.min_x - q.max_x, q.min_x - p.max_x});
    const double dy = std::max({0.0, p.min_y - q.max_y, q.min_y - p.max_y});
    return dx * dx + dy * dy;
  };
  // less a nanometre, so rounding never lifts the bound above a true distance
  auto far_beyond = [&](double nearest_d2) {
    const double nearest_bound = std::max(0.0, std::sqrt(nearest_d2) - 1e-9);
    return (centre_kind ? nearest_bound : nearest_bound - radii) >= far_m;
  };
  // first the two sequences' bounds, which hold their chunk boxes: their squared distance is
  // at most every chunk pair's (the same operations on numbers no nearer), so when it is
  // clearly beyond reach (a micrometre, far above the rounding of the square root the chunk
  // test takes) the chunk test is far too; most far pairs end here, without a square root
  const double reach_m = centre_kind ? far_m : far_m + radii;
  const double beyond_d2 = (reach_m + 1e-6) * (reach_m + 1e-6);
  if (reach_m > 0.0 && squared_distance(a.bounds(qa), b.bounds(qb)) >= beyond_d2) {
    out.far = true;
    return out;
  }
  const int chunks = std::min(a.chunks(qa), b.chunks(qb));
  const ChunkBox* box_a = a.boxes(qa);
  const ChunkBox* box_b = b.boxes(qb);
  // the test below only fails more as the nearest distance falls, so the scan stops at the
  // first chunk pair clearly within reach (below `within_d2`, with a margin far above the
  // rounding of the square root): a near pair is known near without reading all its boxes
  const double within_d2 = reach_m > 0.0 ? reach_m * reach_m * (1.0 - 1e-9) : 0.0;
  double nearest_d2 = kInfinity;
  for (int c = 0; c < chunks && nearest_d2 >= within_d2; ++c)
    nearest_d2 = std::min(nearest_d2, squared_distance(box_a[c], box_b[c]));
  if (far_beyond(nearest_d2)) {
    out.far = true;
    return out;
  }

  // every sample's squared centre distance; the closest sample first
  const double *ax = a.x(qa), *ay = a.y(qa), *ac = a.cos(qa), *as = a.sin(qa);
  const double *bx = b.x(qb), *by = b.y(qb), *bc = b.cos(qb), *bs = b.sin(qb);
  thread_local std::vector<double> d2_buffer;
  d2_buffer.resize(n);
  // (through a plain pointer: the loops below call out, and a thread-local vector's data
  // would be loaded again through the thread pointer at every sample)
  double* const d2 = d2_buffer.data();
  for (int k = 0; k < n; ++k) {
    const double dx = ax[k] - bx[k], dy = ay[k] - by[k];
    d2[k] = dx * dx + dy * dy;
  }
  // the least, in four independent chains (a minimum in any order is the same number), then
  // its first sample
  double least4[4] = {d2[0], d2[0], d2[0], d2[0]};
  int k4 = 1;
  for (; k4 + 3 < n; k4 += 4)
    for (int c = 0; c < 4; ++c) least4[c] = std::min(least4[c], d2[k4 + c]);
  for (; k4 < n; ++k4) least4[0] = std::min(least4[0], d2[k4]);
  const double least = std::min(std::min(least4[0], least4[1]), std::min(least4[2], least4[3]));
  int closest = 0;
  while (closest + 1 < n && d2[closest] != least) ++closest;
  r.centre = std::sqrt(least);
  const double la = 0.5 * va.length_m, wa = 0.5 * va.width_m;
  const double lb = 0.5 * vb.length_m, wb = 0.5 * vb.width_m;
  auto box_a_at = [&](int k) { return OrientedBox{ax[k], ay[k], ac[k], as[k], la, wa}; };
  auto box_b_at = [&](int k) { return OrientedBox{bx[k], by[k], bc[k], bs[k], lb, wb}; };
  r.gap = BoxGap(box_a_at(closest), box_b_at(closest));

  // the others in order, as MinGapOverSamples: a sample can beat the best gap only when its
  // centre distance is below gap + radii, and (the extra tests, cheapest first) its
  // projected bound and its separating-axis bound below the gap; the bounds carry a
  // nanometre of slack, so they skip only samples whose exact gap could not be smaller, and
  // the minimum is MinGapOverSamples's bit for bit
  constexpr double kSlack = 1e-9;
  // (reach2: the squared centre distance below which a sample could beat the gap)
  double reach2 = (r.gap + radii) * (r.gap + radii);
  for (int k = 0; k < n && r.gap > 0.0; ++k) {
    if (d2[k] >= reach2 || k == closest) continue;
    const OrientedBox ka = box_a_at(k), kb = box_b_at(k);
    if (d2[k] > 0.0 &&
        ProjectedGapBound(ka, kb, bx[k] - ax[k], by[k] - ay[k], std::sqrt(d2[k])) >= r.gap + kSlack)
      continue;
    if (AxisGapBound(ka, kb) >= r.gap + kSlack) continue;
    const double gap = BoxGap(ka, kb);
    if (gap < r.gap) {
      r.gap = gap;
      reach2 = (r.gap + radii) * (r.gap + radii);
    }
  }
  return out;
}

}  // namespace gdch
