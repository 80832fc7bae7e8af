// Mapping a track onto a lattice: equivalent steps are told apart by what the track does next.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "core/data/observed_play.h"
#include "core/tree/vehicle_lattice.h"
#include "../test_util.h"

namespace gdch {
namespace {

double StepRms(const Trajectory& a, const Trajectory& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.step.size(); ++i) {
    const double d = (a.step[i].s_m - a.s_start_m) - (b.step[i].s_m - b.s_start_m);
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(a.step.size()));
}

// the track of a vehicle that plays the lattice path ending in `last` (a last-level
// trajectory) and then its continuation, sampled as its trajectories are
ObservedTrack TrackOf(const VehicleLattice& lattice, int last, double dt_p_s) {
  std::vector<int> path = {last};
  for (int n = lattice.node_of(last); lattice.nodes()[static_cast<size_t>(n)].parent_trajectory >= 0;
       n = lattice.node_of(path.back()))
    path.push_back(lattice.nodes()[static_cast<size_t>(n)].parent_trajectory);
  std::reverse(path.begin(), path.end());
  ObservedTrack track;
  track.vehicle = 1;
  const TrajectorySample& first = lattice.trajectories()[static_cast<size_t>(path[0])].step.front();
  const double v0 = lattice.nodes()[static_cast<size_t>(lattice.level_node_begin(0))].state.v_mps;
  // the root's position: one sample before the first, moved back along the heading
  track.samples.push_back({0.0, first.x_m - 0.1 * v0 * first.cos_heading, first.y_m - 0.1 * v0 * first.sin_heading,
                           first.heading_rad, v0});
  for (size_t k = 0; k < path.size(); ++k)
    for (const TrajectorySample& x : lattice.trajectories()[static_cast<size_t>(path[k])].step)
      track.samples.push_back({k * dt_p_s + x.t_s, x.x_m, x.y_m, x.heading_rad, x.v_mps});
  for (const TrajectorySample& x : lattice.continuation(last))
    track.samples.push_back({(path.size() - 1) * dt_p_s + x.t_s, x.x_m, x.y_m, x.heading_rad, x.v_mps});
  return track;
}

}  // namespace

TEST_CASE("a last-level tie between a stop and a proceed is broken by the track after the step") {
  Scenario s = test::Crossing(4, 4);
  const World world(s.road);
  bool found = false;
  for (double speed = 2.0; speed <= 10.0 && !found; speed += 0.5) {
    VehicleDef v = s.vehicles[0];
    v.speed_mps = speed;
    const int levels = 3;
    const VehicleLattice lattice(world, v, s.game, levels, 1000000);
    // a last-level node with a wait and a proceed one motion over the step (within the
    // tie tolerance) that part afterwards
    for (int t = lattice.level_trajectory_begin(levels - 1); t < lattice.level_trajectory_begin(levels - 1) +
                                                                   lattice.level_trajectory_count(levels - 1) &&
                                                               !found;
         ++t) {
      const Trajectory& a = lattice.trajectories()[static_cast<size_t>(t)];
      if (a.maneuver != Maneuver::kWait) continue;
      const LatticeNode& n = lattice.nodes()[static_cast<size_t>(lattice.node_of(t))];
      for (int u = n.first_trajectory; u < n.first_trajectory + n.trajectory_count; ++u) {
        const Trajectory& b = lattice.trajectories()[static_cast<size_t>(u)];
        if (b.maneuver != Maneuver::kProceed || StepRms(a, b) > 0.5 * kObservedTieTolerance_m) continue;
        if (std::fabs(lattice.continuation(t).back().s_m - lattice.continuation(u).back().s_m) < 2.0) continue;
        found = true;
        CAPTURE(speed);
        for (int played : {t, u}) {
          CAPTURE(played);
          const ObservedPlay play = ObservedLatticePath(world, lattice, TrackOf(lattice, played, s.game.dt_p_s),
                                                        s.game.dt_p_s);
          REQUIRE(play.trajectories.size() == static_cast<size_t>(levels));
          CHECK(play.ambiguous.back());  // the step alone cannot tell them apart
          CHECK(lattice.trajectories()[static_cast<size_t>(play.trajectories.back())].maneuver ==
                lattice.trajectories()[static_cast<size_t>(played)].maneuver);
          CHECK(play.maneuvers.back() == lattice.trajectories()[static_cast<size_t>(played)].maneuver);
        }
        break;
      }
    }
  }
  REQUIRE(found);
}

}  // namespace gdch
