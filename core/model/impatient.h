// The impatient automaton: a level-0 driver that starts accommodating (AC) and switches, once
// and for good, to non-accommodating (NAC) after it has waited `patience` decision levels (the
// left-turner who waits, then creeps forward out of impatience). AC is its case patience =
// infinity, NAC its case patience = 0.
#pragma once

#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "core/model/automaton.h"
#include "core/tree/vehicle_lattice.h"

namespace gdch {

/// The options of impatient; each field is the option of the same name (docs/models.md).
struct ImpatientOptions {
  /// Decision levels spent waiting after which the driver plays NAC (>= 0; 0 is NAC from the
  /// start).
  int patience = 1;
  StepSafetyReference step_safety = StepSafetyReference::kBestCase;

  /// The fields as a comparable value (cache keys).
  auto Tuple() const { return std::make_tuple(patience, static_cast<int>(step_safety)); }
};

/// The largest patience an option may give (a game has far fewer decision levels).
inline constexpr int kMaxPatience = 100;

/// The patiences of the impatient cells a level-1 agent with switching level-0 beliefs holds
/// in a tree of `levels` decision levels: 1 .. min(levels - 1, kMaxBelievedPatiences) (patience
/// 0 is NAC and patience >= levels AC, cells it holds already).
inline constexpr int kMaxBelievedPatiences = 3;
std::vector<int> BelievedPatiences(int levels);

/// impatient's options from a vehicle's "options" object.
ImpatientOptions ParseImpatientOptions(const std::map<std::string, OptionValue>& options,
                                       const std::string& pointer);

/// The number of wait trajectories on the vehicle's own way to a lattice node (its levels
/// before the node's).
int WaitsBefore(const VehicleLattice& lattice, int lattice_node);

/// The automaton the driver plays after `waits` waits: NAC once waits >= patience, else AC.
inline Automaton ImpatientMode(int waits, int patience) {
  return waits >= patience ? Automaton::kNonAccommodating : Automaton::kAccommodating;
}

/// The patiences min_patience <= w <= max_patience, each with the same consistent types.
struct PatienceRange {
  int min_patience = 0;
  int max_patience = std::numeric_limits<int>::max();  // max(): no upper end
  TypeInterval types;
  bool Contains(int patience, double gamma) const {
    return patience >= min_patience && patience <= max_patience && types.Contains(gamma);
  }
};

/// The closed form of the (patience, type) pairs consistent with a history at maneuver level.
/// The waits before level k are the history's own, so a patience w fixes the level s_w at
/// which the driver switched: the first k with w waits before it (s_0 = 0; the history's
/// length when it never waited w times before its last level). The types are then
///   (AC's interval over levels < s_w) intersected with (NAC's over levels >= s_w),
/// each ConsistentTypeInterval. Patiences with the same s_w share one range: w = 0, 1, ...,
/// W (W the waits before the last level), then every w > W (AC over the whole history). A
/// range whose interval is empty is left out.
std::vector<PatienceRange> ConsistentPatienceTypes(const std::vector<ManeuverObservation>& history);

}  // namespace gdch
