#include "core/data/observed_play.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/input_error.h"

namespace gdch {

namespace {

bool PositionAt(const ObservedTrack& track, double t, Vec2* p) {
  const auto& s = track.samples;
  if (s.empty() || t < s.front().t_s - 1e-6 || t > s.back().t_s + 1e-6) return false;
  auto it = std::lower_bound(s.begin(), s.end(), t, [](const TrackSample& a, double v) { return a.t_s < v; });
  if (it == s.end()) it = s.end() - 1;
  if (it == s.begin() || std::fabs(it->t_s - t) < 1e-9) {
    *p = Vec2(it->x_m, it->y_m);
    return true;
  }
  const TrackSample& b = *it;
  const TrackSample& a = *(it - 1);
  const double w = (t - a.t_s) / (b.t_s - a.t_s);
  *p = Vec2(a.x_m + w * (b.x_m - a.x_m), a.y_m + w * (b.y_m - a.y_m));
  return true;
}

}  // namespace

const char* NearestRuleName(NearestRule rule) { return rule == NearestRule::kPositionRms ? "rms" : "length"; }

bool ParseNearestRule(const std::string& name, NearestRule* rule) {
  if (name == "rms") *rule = NearestRule::kPositionRms;
  else if (name == "length") *rule = NearestRule::kStepLength;
  else return false;
  return true;
}

ObservedPlay ObservedLatticePath(const World& world, const VehicleLattice& lattice, const ObservedTrack& track,
                                 double dt_p_s, NearestRule rule) {
  ObservedPlay play;
  const Path& path = world.path(lattice.path_index());
  int node = lattice.level_node_begin(0);
  Vec2 p;
  if (!PositionAt(track, 0.0, &p)) return play;
  double s_prev = path.ProjectNear(p, lattice.nodes()[static_cast<size_t>(node)].state.s_m, 30.0);
  for (int k = 0; k < lattice.levels(); ++k) {
    const double t_k = k * dt_p_s;
    if (!PositionAt(track, t_k + dt_p_s, &p)) break;
    const LatticeNode& n = lattice.nodes()[static_cast<size_t>(node)];
    if (n.trajectory_count == 0) break;
    // the observed advance along the path at each sample time of the step
    const std::vector<TrajectorySample>& ref = lattice.trajectories()[static_cast<size_t>(n.first_trajectory)].step;
    std::vector<double> advance(ref.size());
    double s_run = s_prev;
    for (size_t i = 0; i < ref.size(); ++i) {
      Vec2 q;
      PositionAt(track, t_k + ref[i].t_s, &q);
      s_run = path.ProjectNear(q, s_run, 30.0);
      advance[i] = s_run - s_prev;
    }
    const double observed_length = advance.back();
    std::vector<double> errors;
    int best = -1;
    double best_error = std::numeric_limits<double>::infinity();
    for (int t = n.first_trajectory; t < n.first_trajectory + n.trajectory_count; ++t) {
      const Trajectory& tr = lattice.trajectories()[static_cast<size_t>(t)];
      double error = 0.0;
      if (rule == NearestRule::kStepLength) {
        error = std::fabs(tr.step_length_m() - observed_length);
      } else {
        for (size_t i = 0; i < tr.step.size() && i < advance.size(); ++i) {
          const double d = (tr.step[i].s_m - tr.s_start_m) - advance[i];
          error += d * d;
        }
        error = std::sqrt(error / static_cast<double>(std::max<size_t>(1, tr.step.size())));
      }
      errors.push_back(error);
      if (error < best_error) {
        best_error = error;
        best = t;
      }
    }
    // the trajectories the observation cannot tell from the nearest
    std::vector<int> candidates;
    bool wait = false, proceed = false;
    for (int t = n.first_trajectory; t < n.first_trajectory + n.trajectory_count; ++t)
      if (errors[static_cast<size_t>(t - n.first_trajectory)] <= best_error + kObservedTieTolerance_m) {
        candidates.push_back(t);
        (lattice.trajectories()[static_cast<size_t>(t)].maneuver == Maneuver::kWait ? wait : proceed) = true;
      }
    play.candidates.push_back(std::move(candidates));
    play.ambiguous.push_back(wait && proceed);
    s_prev = s_run;
    play.trajectories.push_back(best);
    play.maneuvers.push_back(lattice.trajectories()[static_cast<size_t>(best)].maneuver);
    node = lattice.child_of(best);
    if (node < 0) break;
  }
  return play;
}

ObservedJointPlay ObserveInTree(const GameTree& tree, const Observed& observed, NearestRule rule) {
  ObservedJointPlay joint;
  const Scenario& s = tree.scenario();
  const double dt_p = s.game.dt_p_s;
  int levels = tree.levels();
  for (int i = 0; i < tree.vehicle_count(); ++i) {
    const int id = s.vehicles[static_cast<size_t>(i)].id;
    const ObservedTrack* track = nullptr;
    for (const ObservedTrack& t : observed.tracks)
      if (t.vehicle == id) track = &t;
    if (!track) throw InputError("/observed/tracks", "no observed track for vehicle " + std::to_string(id));
    joint.plays.push_back(ObservedLatticePath(tree.world(), tree.lattice(i), *track, dt_p, rule));
    levels = std::min(levels, static_cast<int>(joint.plays.back().trajectories.size()));
  }
  // walk the joint tree along the observed trajectories
  std::vector<int> lattice_nodes(static_cast<size_t>(tree.vehicle_count()));
  for (int k = 0; k < levels; ++k) {
    for (int i = 0; i < tree.vehicle_count(); ++i) {
      const int t = joint.plays[static_cast<size_t>(i)].trajectories[static_cast<size_t>(k)];
      lattice_nodes[static_cast<size_t>(i)] = tree.lattice(i).node_of(t);
    }
    joint.nodes.push_back(tree.NodeOf(k, lattice_nodes.data()));
  }
  return joint;
}

std::string ManeuverLetters(const ObservedPlay& play) {
  std::string out = ManeuverLetters(play.maneuvers);
  for (size_t k = 0; k < out.size() && k < play.ambiguous.size(); ++k)
    if (play.ambiguous[k]) out[k] = static_cast<char>(out[k] - 'A' + 'a');
  return out;
}

std::string ManeuverLetters(const std::vector<Maneuver>& maneuvers) {
  std::string out;
  for (Maneuver m : maneuvers) out += m == Maneuver::kWait ? 'W' : 'P';
  return out;
}

}  // namespace gdch
