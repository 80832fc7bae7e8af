// Safety utility u_s in [-1, 1] of a distance between two vehicles (docs/paper-notes.md, "Utilities").
#pragma once

#include "core/scenario/scenario.h"

namespace gdch {

/// Which distance a safety curve reads.
enum class SafetyDistance { kFootprintGap, kCentreDistance };

/// A safety curve: increasing in the distance, -1 at a crash, approaching 1 far away.
class SafetyCurve {
 public:
  SafetyCurve() : SafetyCurve(SafetyCurveConfig{}, 0.1) {}
  /// `crash_gap_m`: footprint gaps at or below it score -1 (logistic preset).
  SafetyCurve(const SafetyCurveConfig& config, double crash_gap_m);

  /// The distance this curve reads: footprint gap (logistic) or centre distance (authors_erf).
  SafetyDistance distance_kind() const { return kind_; }
  /// u_s of a distance [m] (footprint gap or centre distance, see distance_kind()).
  double operator()(double distance_m) const;
  /// A distance [m] from which on u_s rounds to exactly 1 in single precision (the tree's
  /// storage), or infinity when the curve does not get there within 10 km. The game tree
  /// skips exact distances for pairs it can bound beyond it.
  double SaturationDistance() const { return saturation_m_; }

 private:
  SafetyCurveConfig config_;
  SafetyDistance kind_;
  double crash_gap_m_;
  double logistic_at_crash_;
  double saturation_m_;
};

}  // namespace gdch
