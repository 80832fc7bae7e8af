#include "core/utility/safety_curve.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gdch {
namespace {

double Logistic(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

}  // namespace

SafetyCurve::SafetyCurve(const SafetyCurveConfig& config, double crash_gap_m)
    : config_(config),
      kind_(config.preset == SafetyPreset::kLogistic ? SafetyDistance::kFootprintGap
                                                     : SafetyDistance::kCentreDistance),
      crash_gap_m_(crash_gap_m),
      logistic_at_crash_(
          Logistic(config.logistic_steepness_per_m * (crash_gap_m - config.logistic_midpoint_m))) {
  // u_s increases with the distance, so "rounds to 1" holds from some distance on: bisect for
  // it, then add a margin
  auto saturated = [&](double d) { return static_cast<float>((*this)(d)) == 1.0f; };
  double lo = 0.0, hi = 1e4;
  if (!saturated(hi)) {
    saturation_m_ = std::numeric_limits<double>::infinity();
    return;
  }
  for (int k = 0; k < 100 && hi - lo > 1e-6; ++k) {
    const double mid = 0.5 * (lo + hi);
    (saturated(mid) ? hi : lo) = mid;
  }
  saturation_m_ = hi + 0.01;
}

double SafetyCurve::operator()(double d) const {
  if (kind_ == SafetyDistance::kFootprintGap) {
    if (d <= crash_gap_m_) return -1.0;
    // a logistic rescaled so that the crash gap maps to -1 and infinity to 1
    const double f = Logistic(config_.logistic_steepness_per_m * (d - config_.logistic_midpoint_m));
    const double u = -1.0 + 2.0 * (f - logistic_at_crash_) / (1.0 - logistic_at_crash_);
    return std::clamp(u, -1.0, 1.0);
  }
  // the authors' curve on the centre distance, as their code writes it
  const double d_c = std::max(d, 0.0);
  const double c = std::erf((d_c - config_.erf_centre_m) / (config_.erf_scale_m * 2.0));
  if (d_c >= config_.erf_knee_m) return c;
  return std::pow(c + 2.0, d_c / config_.erf_knee_m) - 2.0;
}

}  // namespace gdch
