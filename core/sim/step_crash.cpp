#include "core/sim/step_crash.h"

#include <algorithm>

#include "core/geom/footprint.h"

namespace gdch {

StepCrash FirstCrashInStep(const GameTree& tree, int level, const int* traj) {
  const Scenario& s = tree.scenario();
  const int n = tree.vehicle_count();
  StepCrash out;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (tree.PairGap(level, i, j, traj[i], traj[j]) > s.game.crash_gap_m) continue;
      // the first sample of this step where the pair is within the crash gap
      const auto& a = tree.lattice(i).trajectories()[traj[i]].step;
      const auto& b = tree.lattice(j).trajectories()[traj[j]].step;
      for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
        const Footprint fa{Vec2(a[k].x_m, a[k].y_m), a[k].heading_rad, s.vehicles[i].length_m, s.vehicles[i].width_m};
        const Footprint fb{Vec2(b[k].x_m, b[k].y_m), b[k].heading_rad, s.vehicles[j].length_m, s.vehicles[j].width_m};
        if (FootprintGap(fa, fb) <= s.game.crash_gap_m) return {true, a[k].t_s, i, j};
      }
    }
  }
  return out;
}

}  // namespace gdch
