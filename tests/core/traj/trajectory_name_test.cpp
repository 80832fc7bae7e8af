// One name per trajectory: maneuver letter, a proceed's target speed, the lattice index.
#include <doctest/doctest.h>

#include <set>

#include "core/traj/trajectory_name.h"
#include "core/tree/game_tree.h"
#include "../test_util.h"

namespace gdch {

TEST_CASE("a trajectory's name: maneuver, target speed with one decimal, lattice index") {
  Trajectory p;
  p.maneuver = Maneuver::kProceed;
  p.target_speed_mps = 5.5;
  CHECK(TrajectoryName(p, 403) == "P5.5#403");
  p.target_speed_mps = 8.0;
  CHECK(TrajectoryName(p, 182) == "P8#182");  // ".0" dropped
  p.target_speed_mps = 8.04;
  CHECK(TrajectoryName(p, 182) == "P8#182");
  p.target_speed_mps = 0.5;
  CHECK(TrajectoryName(p, 4) == "P0.5#4");
  p.capped_for_curve = true;
  CHECK(TrajectoryDescription(p, 4) == "P0.5#4: proceed to 0.5 m/s, capped for a curve");
  Trajectory w;
  w.maneuver = Maneuver::kWait;
  w.s_transient_end_m = 21.34;
  CHECK(TrajectoryName(w, 401) == "W#401");
  CHECK(TrajectoryDescription(w, 401) == "W#401: stop at s = 21.3 m");
  w.aggressive = true;
  CHECK(TrajectoryDescription(w, 401) == "W#401: stop at s = 21.3 m, aggressive");
}

TEST_CASE("names are unique across a lattice and start with the maneuver's letter") {
  const GameTree tree(test::Shipped("lt"));
  for (int v = 0; v < tree.vehicle_count(); ++v) {
    const VehicleLattice& lat = tree.lattice(v);
    std::set<std::string> names;
    for (size_t t = 0; t < lat.trajectories().size(); ++t) {
      const Trajectory& tr = lat.trajectories()[t];
      const std::string name = TrajectoryName(tr, static_cast<int>(t));
      CHECK(name[0] == (tr.maneuver == Maneuver::kWait ? 'W' : 'P'));
      CHECK(name.substr(name.find('#') + 1) == std::to_string(t));
      names.insert(name);
    }
    CHECK(names.size() == lat.trajectories().size());
  }
}

}  // namespace gdch
