#include "core/model/impatient.h"

#include <algorithm>

namespace gdch {

ImpatientOptions ParseImpatientOptions(const std::map<std::string, OptionValue>& options,
                                       const std::string& pointer) {
  ImpatientOptions o;
  for (const auto& [key, value] : options) {
    RequireKnownOption("impatient", key, pointer, {"patience", "step_safety"});
    const std::string where = pointer + "/" + key;
    if (key == "patience")
      o.patience = static_cast<int>(OptionNumber(value, where, 0, kMaxPatience, true));
    else
      o.step_safety = ParseStepSafety(value, where);
  }
  return o;
}

std::vector<int> BelievedPatiences(int levels) {
  std::vector<int> out;
  for (int w = 1; w <= std::min(levels - 1, kMaxBelievedPatiences); ++w) out.push_back(w);
  return out;
}

int WaitsBefore(const VehicleLattice& lattice, int lattice_node) {
  int waits = 0;
  for (int n = lattice_node; lattice.nodes()[size_t(n)].parent_trajectory >= 0;) {
    const int t = lattice.nodes()[size_t(n)].parent_trajectory;
    waits += lattice.trajectories()[size_t(t)].maneuver == Maneuver::kWait ? 1 : 0;
    n = lattice.node_of(t);
  }
  return waits;
}

std::vector<PatienceRange> ConsistentPatienceTypes(const std::vector<ManeuverObservation>& history) {
  const int length = static_cast<int>(history.size());
  // waits_before[k]: the observed waits at levels < k
  std::vector<int> waits_before(size_t(length) + 1, 0);
  for (int k = 0; k < length; ++k)
    waits_before[size_t(k) + 1] =
        waits_before[size_t(k)] + (history[size_t(k)].observed == Maneuver::kWait ? 1 : 0);
  const int most = length > 0 ? waits_before[size_t(length) - 1] : 0;
  std::vector<PatienceRange> out;
  for (int w = 0; w <= most + 1; ++w) {
    // the switch level: the first level with w waits before it, else the history's length
    int s = 0;
    while (s < length && waits_before[size_t(s)] < w) ++s;
    const std::vector<ManeuverObservation> before(history.begin(), history.begin() + s),
        after(history.begin() + s, history.end());
    const TypeInterval ac = ConsistentTypeInterval(Automaton::kAccommodating, before),
                       nac = ConsistentTypeInterval(Automaton::kNonAccommodating, after);
    PatienceRange r;
    r.min_patience = w;
    r.max_patience = w <= most ? w : std::numeric_limits<int>::max();
    r.types.lower_exclusive = std::max(ac.lower_exclusive, nac.lower_exclusive);
    r.types.upper_inclusive = std::min(ac.upper_inclusive, nac.upper_inclusive);
    if (r.types.lower_exclusive < r.types.upper_inclusive) out.push_back(r);
  }
  return out;
}

}  // namespace gdch
