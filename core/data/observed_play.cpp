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

// the RMS difference of a last-level trajectory's continuation (its profile for dt_h after
// the step) from the observed advance after the step, over the samples the track covers
double ContinuationError(const VehicleLattice& lattice, int trajectory, const std::vector<double>& advance) {
  const std::vector<TrajectorySample>& c = lattice.continuation(trajectory);
  const double s_end = lattice.trajectories()[static_cast<size_t>(trajectory)].end().s_m;
  double sum = 0.0;
  const size_t n = std::min(c.size(), advance.size());
  for (size_t i = 0; i < n; ++i) {
    const double d = (c[i].s_m - s_end) - advance[i];
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(std::max<size_t>(1, n)));
}

// what the track shows: its advance over each observed step, and over the continuation
// after the last level (empty when the track ends before it or a level is unobserved)
struct ObservedAdvances {
  std::vector<std::vector<double>> steps;
  std::vector<double> after_last;
};

// the best fit below a node: at each level only trajectories within the tie tolerance of
// that level's nearest are considered, and among them the one whose continuation fits
// the rest of the track best (so a tie between equivalent steps is broken by what the
// vehicle did next; after the last level, by the trajectory's own continuation against the
// track). `budget` bounds the search; when it runs out the nearest is taken.
struct Fit {
  double total = 0.0;
  std::vector<int> path;
};

Fit BestFit(const VehicleLattice& lattice, const ObservedAdvances& observed, NearestRule rule, int node, int level,
            int* budget) {
  const std::vector<std::vector<double>>& advances = observed.steps;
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
    if (level + 1 == lattice.levels()) {
      if (!observed.after_last.empty()) below.total = ContinuationError(lattice, t, observed.after_last);
    } else if (--*budget > 0) {
      below = BestFit(lattice, observed, rule, lattice.child_of(t), level + 1, budget);
    }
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
  ObservedAdvances observed;
  std::vector<std::vector<double>>& advances = observed.steps;
  double s_prev = path.ProjectNear(p, root_node.state.s_m, 30.0);
  // the advance from s_prev at the given times after t_k, as far as the track reaches (and,
  // `within_path`, as far as the path: a projection past its end sticks there); s_prev moves
  // to the last position reached
  auto advance_at = [&](double t_k, const std::vector<TrajectorySample>& times, bool within_path) {
    std::vector<double> advance;
    double s_run = s_prev;
    for (const TrajectorySample& x : times) {
      Vec2 q;
      if (!PositionAt(track, t_k + x.t_s, &q)) break;
      s_run = path.ProjectNear(q, s_run, 30.0);
      if (within_path && s_run >= path.length()) break;
      advance.push_back(s_run - s_prev);
    }
    s_prev = s_run;
    return advance;
  };
  for (int k = 0; k < lattice.levels(); ++k) {
    const double t_k = k * dt_p_s;
    if (!PositionAt(track, t_k + dt_p_s, &p)) break;
    advances.push_back(advance_at(t_k, ref, false));
  }
  // the continuation's sample times are every last-level trajectory's
  const int last = lattice.levels() - 1;
  if (static_cast<int>(advances.size()) == lattice.levels() && lattice.level_trajectory_count(last) > 0)
    observed.after_last =
        advance_at(last * dt_p_s, lattice.continuation(lattice.level_trajectory_begin(last)), true);
  int budget = 20000;
  play.trajectories = BestFit(lattice, observed, rule, root, 0, &budget).path;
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
