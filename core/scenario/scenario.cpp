#include "core/scenario/scenario.h"

#include <cmath>

namespace gdch {

const VehicleDef* Scenario::FindVehicle(int id) const {
  for (const VehicleDef& v : vehicles)
    if (v.id == id) return &v;
  return nullptr;
}

SweepAxis RangeAxis(const std::string& field, double lo, double hi, int n) {
  SweepAxis a;
  a.field = field;
  a.from_range = true;
  a.range_lo = lo;
  a.range_hi = hi;
  a.range_n = n;
  for (int k = 0; k < n; ++k) a.values.push_back(n == 1 ? lo : lo + (hi - lo) * k / (n - 1));
  return a;
}

const char* ManeuverName(Maneuver m) {
  return m == Maneuver::kWait ? "wait" : "proceed";
}

const char* SafetyPresetName(SafetyPreset p) {
  return p == SafetyPreset::kLogistic ? "logistic" : "authors_erf";
}

const char* AggregationName(Aggregation a) {
  return a == Aggregation::kLexicographic ? "lexicographic" : "threshold_scalar";
}

const char* ValueModeName(GameSettings::ValueMode m) {
  switch (m) {
    case GameSettings::ValueMode::kCombineSteps:
      return "combine_steps";
    case GameSettings::ValueMode::kCombineMeans:
      return "combine_means";
    case GameSettings::ValueMode::kAuthorsRecursive:
      return "authors_recursive";
  }
  return "combine_steps";
}

const char* SuccessKindName(SuccessKind k) {
  switch (k) {
    case SuccessKind::kNone:
      return "none";
    case SuccessKind::kIntersectionClearance:
      return "intersection_clearance";
    case SuccessKind::kMergeBeforeIntersection:
      return "merge_before_intersection";
    case SuccessKind::kParkingPullout:
      return "parking_pullout";
  }
  return "none";
}

TrajectoryCounts DefaultTrajectoryCounts(int vehicle_count) {
  if (vehicle_count >= 3) return {2, 3};
  return {4, 4};
}

double NearestType(const std::vector<double>& grid, double gamma) {
  double nearest = grid.front();
  for (double g : grid)
    if (std::fabs(g - gamma) < std::fabs(nearest - gamma)) nearest = g;
  return nearest;
}

}  // namespace gdch
