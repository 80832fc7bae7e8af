#include "core/data/observed_play.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/input_error.h"
#include "core/data/track_geometry.h"

namespace gdch {

namespace {

bool PositionAt(const ObservedTrack& track, double t, Vec2* p) {
  return PositionAtTime(track.samples, t, p);
}

}  // namespace

const char* NearestRuleName(NearestRule rule) {
  return rule == NearestRule::kPositionRms ? "rms" : "length";
}

bool ParseNearestRule(const std::string& name, NearestRule* rule) {
  if (name == "rms")
    *rule = NearestRule::kPositionRms;
  else if (name == "length")
    *rule = NearestRule::kStepLength;
  else
    return false;
  return true;
}

namespace {

// the distance (by `rule`) of a trajectory's step from the observed advance
double StepError(const Trajectory& tr, const std::vector<double>& advance, NearestRule rule) {
  if (rule == NearestRule::kStepLength) return std::fabs(tr.step_length_m() - advance.back());
  double sum = 0.0;
  const size_t n = std::min(tr.step.size(), advance.size());
  for (size_t i = 0; i < n; ++i) {
    const double d = (tr.step[i].s_m - tr.s_start_m) - advance[i];
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(std::max<size_t>(1, n)));
}

// the best fit below a node: at each level only trajectories within the tie tolerance of
// that level's nearest are considered, and among them the one whose continuation fits
// the rest of the track best (so a tie between equivalent steps is broken by what the
// vehicle did next). `budget` bounds the search; when it runs out the nearest is taken.
struct Fit {
  double total = 0.0;
  std::vector<int> path;
};

Fit BestFit(const VehicleLattice& lattice, const std::vector<std::vector<double>>& advances,
            NearestRule rule, int node, int level, int* budget) {
  Fit fit;
  if (node < 0 || level >= static_cast<int>(advances.size())) return fit;
  const LatticeNode& n = lattice.nodes()[static_cast<size_t>(node)];
  if (n.trajectory_count == 0) return fit;
  std::vector<double> errors;
  double best = std::numeric_limits<double>::infinity();
  for (int t = n.first_trajectory; t < n.first_trajectory + n.trajectory_count; ++t) {
    errors.push_back(StepError(lattice.trajectories()[static_cast<size_t>(t)],
                               advances[static_cast<size_t>(level)], rule));
    best = std::min(best, errors.back());
  }
  fit.total = std::numeric_limits<double>::infinity();
  for (int t = n.first_trajectory; t < n.first_trajectory + n.trajectory_count; ++t) {
    const double e = errors[static_cast<size_t>(t - n.first_trajectory)];
    if (e > best + kObservedTieTolerance_m) continue;
    Fit below;
    if (--*budget > 0)
      below = BestFit(lattice, advances, rule, lattice.child_of(t), level + 1, budget);
    const double total = e + below.total;
    if (total < fit.total) {
      fit.total = total;
      fit.path = {t};
      fit.path.insert(fit.path.end(), below.path.begin(), below.path.end());
    }
    if (*budget <= 0 && !fit.path.empty()) break;
  }
  return fit;
}

}  // namespace

ObservedPlay ObservedLatticePath(const World& world, const VehicleLattice& lattice,
                                 const ObservedTrack& track, double dt_p_s, NearestRule rule) {
  ObservedPlay play;
  const Path& path = world.path(lattice.path_index());
  const int root = lattice.level_node_begin(0);
  const LatticeNode& root_node = lattice.nodes()[static_cast<size_t>(root)];
  Vec2 p;
  if (root_node.trajectory_count == 0 || !PositionAt(track, 0.0, &p)) return play;
  // the observed advance along the path at each sample time of each observed step,
  // measured from the track's own position at the step's start
  const std::vector<TrajectorySample>& ref =
      lattice.trajectories()[static_cast<size_t>(root_node.first_trajectory)].step;
  std::vector<std::vector<double>> advances;
  double s_prev = path.ProjectNear(p, root_node.state.s_m, 30.0);
  for (int k = 0; k < lattice.levels(); ++k) {
    const double t_k = k * dt_p_s;
    if (!PositionAt(track, t_k + dt_p_s, &p)) break;
    std::vector<double> advance(ref.size());
    double s_run = s_prev;
    for (size_t i = 0; i < ref.size(); ++i) {
      Vec2 q;
      PositionAt(track, t_k + ref[i].t_s, &q);
      s_run = path.ProjectNear(q, s_run, 30.0);
      advance[i] = s_run - s_prev;
    }
    s_prev = s_run;
    advances.push_back(std::move(advance));
  }
  int budget = 20000;
  play.trajectories = BestFit(lattice, advances, rule, root, 0, &budget).path;
  // per level: the maneuver, and the trajectories the observation cannot tell apart
  for (size_t k = 0; k < play.trajectories.size(); ++k) {
    const int t = play.trajectories[k];
    const LatticeNode& n = lattice.nodes()[static_cast<size_t>(lattice.node_of(t))];
    double best = std::numeric_limits<double>::infinity();
    std::vector<double> errors;
    for (int u = n.first_trajectory; u < n.first_trajectory + n.trajectory_count; ++u) {
      errors.push_back(
          StepError(lattice.trajectories()[static_cast<size_t>(u)], advances[k], rule));
      best = std::min(best, errors.back());
    }
    std::vector<int> candidates;
    bool wait = false, proceed = false;
    for (int u = n.first_trajectory; u < n.first_trajectory + n.trajectory_count; ++u)
      if (errors[static_cast<size_t>(u - n.first_trajectory)] <= best + kObservedTieTolerance_m) {
        candidates.push_back(u);
        (lattice.trajectories()[static_cast<size_t>(u)].maneuver == Maneuver::kWait ? wait
                                                                                    : proceed) =
            true;
      }
    play.maneuvers.push_back(lattice.trajectories()[static_cast<size_t>(t)].maneuver);
    play.candidates.push_back(std::move(candidates));
    play.ambiguous.push_back(wait && proceed);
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
    if (!track)
      throw InputError("/observed/tracks", "no observed track for vehicle " + std::to_string(id));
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
