#include "core/traj/trajectory_name.h"

#include <cstdio>

namespace gdch {

namespace {

// one decimal, ".0" dropped
std::string Speed(double mps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", mps);
  std::string s = buf;
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s;
}

}  // namespace

std::string TrajectoryName(const Trajectory& t, int lattice_index) {
  const std::string index = "#" + std::to_string(lattice_index);
  return t.maneuver == Maneuver::kWait ? "W" + index : "P" + Speed(t.target_speed_mps) + index;
}

std::string TrajectoryDescription(const Trajectory& t, int lattice_index) {
  const std::string name = TrajectoryName(t, lattice_index);
  if (t.maneuver == Maneuver::kWait) {
    char buf[64];
    std::snprintf(buf, sizeof buf, ": stop at s = %.1f m", t.s_transient_end_m);
    return name + buf + (t.aggressive ? ", aggressive" : "");
  }
  return name + ": proceed to " + Speed(t.target_speed_mps) + " m/s" + (t.capped_for_curve ? ", capped for a curve" : "") +
         (t.aggressive ? ", aggressive" : "");
}

}  // namespace gdch
