#include "core/model/solution.h"

#include <algorithm>

namespace gdch {

bool Solution::Contains(int trajectory) const {
  for (size_t k = 0; k < trajectories.size(); ++k)
    if (trajectories[k] == trajectory && probabilities[k] > 0.0) return true;
  return false;
}

double Solution::ManeuverProbability(const VehicleLattice& lattice, Maneuver m) const {
  double p = 0.0;
  for (size_t k = 0; k < trajectories.size(); ++k)
    if (lattice.trajectories()[trajectories[k]].maneuver == m) p += probabilities[k];
  return p;
}

Solution Solution::Uniform(std::vector<int> t) {
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  Solution s;
  s.trajectories = std::move(t);
  s.probabilities.assign(s.trajectories.size(), s.trajectories.empty() ? 0.0 : 1.0 / s.trajectories.size());
  return s;
}

}  // namespace gdch
