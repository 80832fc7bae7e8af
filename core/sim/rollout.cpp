#include "core/sim/rollout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <unordered_map>

#include "core/sim/outcome_evaluations.h"
#include "core/sim/step_crash.h"
#include "core/sim/success_predicate.h"

namespace gdch {
namespace {

// a vehicle's choices at a node: local indices with positive probability
struct Choices {
  std::vector<int> local;
  std::vector<double> probability;
};

std::vector<Choices> NodeChoices(SolveSession& session, const std::vector<VehicleModel>& assignment,
                                 const std::vector<double>& types, PlayRule play, int level, int64_t node) {
  const NodeView view = MakeNodeView(session.tree(), level, node);
  std::vector<Choices> out(view.vehicles);
  for (int i = 0; i < view.vehicles; ++i) {
    const BehaviourModel* model = session.registry().Find(assignment[i].model);
    const ModelQuery query{i, types, assignment[i].options};
    const Solution s = model->Solve(session, query, level, node);
    if (play == PlayRule::kSelected) {
      const int t = model->Selected(session, query, level, node, s);
      if (t >= 0) {
        out[i].local.push_back(t - view.first[i]);
        out[i].probability.push_back(1.0);
      }
      continue;
    }
    for (size_t k = 0; k < s.trajectories.size(); ++k) {
      if (s.probabilities[k] <= 0.0) continue;
      out[i].local.push_back(s.trajectories[k] - view.first[i]);
      out[i].probability.push_back(s.probabilities[k]);
    }
  }
  return out;
}

uint64_t Mix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// the nodes a play reaches, each with its vehicles' choices and the number of outcomes from
// it, keyed by node * levels + level
struct CountedNode {
  std::vector<Choices> choices;
  int64_t outcomes = 0;
};
using CountedPlay = std::unordered_map<int64_t, CountedNode>;

// the choices of every vehicle at a node allow a joint action
bool HasJointAction(const NodeView& view, const std::vector<Choices>& choices) {
  if (view.actions == 0) return false;
  for (const Choices& c : choices)
    if (c.local.empty()) return false;
  return true;
}

// the joint action of the choices `pick` (one index per vehicle) and their probability
int64_t PickedAction(const NodeView& view, const std::vector<Choices>& choices,
                     const std::vector<size_t>& pick, double* probability) {
  int64_t action = 0;
  for (int i = 0; i < view.vehicles; ++i) {
    action += choices[i].local[pick[i]] * view.stride[i];
    *probability *= choices[i].probability[pick[i]];
  }
  return action;
}

// the next combination of choices, vehicle n-1 fastest; false after the last
bool NextPick(const std::vector<Choices>& choices, std::vector<size_t>& pick) {
  for (int i = static_cast<int>(pick.size()) - 1; i >= 0; --i) {
    if (++pick[i] < choices[i].local.size()) return true;
    pick[i] = 0;
  }
  return false;
}

// the number of outcomes the play has from a node, at most `cap` (a count above it is
// returned as cap + 1); each node once, its choices kept in `counted` for the enumeration,
// so the cost is the nodes reached, not the outcomes
int64_t CountOutcomes(SolveSession& session, const std::vector<VehicleModel>& assignment,
                      const std::vector<double>& types, PlayRule play, int level, int64_t node,
                      int64_t cap, CountedPlay& counted) {
  const GameTree& tree = session.tree();
  const int64_t key = node * tree.levels() + level;
  if (const auto it = counted.find(key); it != counted.end()) return it->second.outcomes;
  const NodeView view = MakeNodeView(tree, level, node);
  CountedNode entry{NodeChoices(session, assignment, types, play, level, node), 0};
  int64_t total = 0;
  if (!HasJointAction(view, entry.choices)) {
    total = 1;  // a dead end: one outcome ends here
  } else {
    std::vector<size_t> pick(view.vehicles, 0);
    do {
      double unused = 1.0;
      const int64_t action = PickedAction(view, entry.choices, pick, &unused);
      total += level + 1 == tree.levels()
                   ? 1
                   : CountOutcomes(session, assignment, types, play, level + 1,
                                   tree.Child(level, node, action), cap, counted);
    } while (total <= cap && NextPick(entry.choices, pick));
    total = std::min(total, cap + 1);
  }
  entry.outcomes = total;
  counted.emplace(key, std::move(entry));
  return total;
}

// depth-first enumeration of a play counted in full (CountOutcomes at most the budget)
void Enumerate(const GameTree& tree, const CountedPlay& counted, int level, int64_t node,
               double weight, RolloutOutcome& path, std::vector<RolloutOutcome>& out) {
  const NodeView view = MakeNodeView(tree, level, node);
  const std::vector<Choices>& choices = counted.at(node * tree.levels() + level).choices;
  if (!HasJointAction(view, choices)) {
    // a dead end before the horizon: the outcome ends here
    RolloutOutcome& o = out.emplace_back(path);
    o.weight = weight;
    return;
  }
  std::vector<size_t> pick(view.vehicles, 0);
  do {
    double w = weight;
    const int64_t action = PickedAction(view, choices, pick, &w);
    path.nodes.push_back(node);
    path.actions.push_back(action);
    if (level + 1 == tree.levels()) {
      RolloutOutcome& o = out.emplace_back(path);
      o.weight = w;
    } else {
      Enumerate(tree, counted, level + 1, tree.Child(level, node, action), w, path, out);
    }
    path.nodes.pop_back();
    path.actions.pop_back();
  } while (NextPick(choices, pick));
}

RolloutOutcome SampleOne(SolveSession& session, const std::vector<VehicleModel>& assignment, const std::vector<double>& types,
                         PlayRule play, std::mt19937_64& rng) {
  const GameTree& tree = session.tree();
  RolloutOutcome o;
  int64_t node = 0;
  for (int level = 0; level < tree.levels(); ++level) {
    const NodeView view = MakeNodeView(tree, level, node);
    const std::vector<Choices> choices = NodeChoices(session, assignment, types, play, level, node);
    bool empty = view.actions == 0;
    for (const Choices& c : choices) empty |= c.local.empty();
    if (empty) break;
    int64_t action = 0;
    for (int i = 0; i < view.vehicles; ++i) {
      // inverse transform on the cumulative probabilities
      const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
      double acc = 0.0;
      size_t k = 0;
      for (; k + 1 < choices[i].local.size(); ++k) {
        acc += choices[i].probability[k];
        if (u < acc) break;
      }
      action += choices[i].local[k] * view.stride[i];
    }
    o.nodes.push_back(node);
    o.actions.push_back(action);
    if (level + 1 < tree.levels()) node = tree.Child(level, node, action);
  }
  return o;
}

}  // namespace

void EvaluateOutcome(const GameTree& tree, RolloutOutcome* o) {
  const Scenario& s = tree.scenario();
  const int n = tree.vehicle_count();
  const int played = static_cast<int>(o->actions.size());
  o->maneuvers.assign(n, {});
  o->min_gap_m = std::numeric_limits<double>::infinity();
  o->crash = false;
  PlayedMotion motion;
  motion.samples.assign(n, {});
  std::vector<int> traj(n);
  for (int level = 0; level < played; ++level) {
    tree.ActionMembers(level, o->nodes[level], o->actions[level], traj.data());
    for (int i = 0; i < n; ++i) {
      const Trajectory& t = tree.lattice(i).trajectories()[traj[i]];
      o->maneuvers[i].push_back(t.maneuver);
      for (TrajectorySample x : t.step) {
        x.t_s += level * s.game.dt_p_s;
        motion.samples[i].push_back(x);
      }
    }
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) o->min_gap_m = std::min<double>(o->min_gap_m, tree.PairGap(level, i, j, traj[i], traj[j]));
    if (o->crash) continue;
    const StepCrash crash = FirstCrashInStep(tree, level, traj.data());
    if (crash.crash) {
      o->crash = true;
      o->crash_time_s = level * s.game.dt_p_s + crash.time_in_step_s;
      o->crash_a = crash.a;
      o->crash_b = crash.b;
    }
  }
  if (n < 2) o->min_gap_m = 0.0;
  // a path that ended before the horizon (a vehicle had no trajectory) is no success
  o->success = played == tree.levels() && EvaluateSuccess(s, tree.world(), motion, o->crash);
}

SimulationResult Simulate(SolveSession& session, const std::vector<VehicleModel>& assignment, const std::vector<double>& types,
                          const RolloutOptions& options) {
  const GameTree& tree = session.tree();
  SimulationResult r;
  r.mode = options.mode;
  if (options.mode == ChoiceMode::kEnumerate) {
    // counted first: a play with more outcomes than the budget is sampled without being
    // enumerated, and the enumeration reads the choices the count solved
    CountedPlay counted;
    const int64_t count =
        CountOutcomes(session, assignment, types, options.play, 0, 0, options.max_outcomes, counted);
    if (count <= options.max_outcomes) {
      RolloutOutcome path;
      r.outcomes.reserve(static_cast<size_t>(count));
      Enumerate(tree, counted, 0, 0, 1.0, path, r.outcomes);
    } else {
      r.mode = ChoiceMode::kSample;
      r.fell_back = true;
    }
  }
  if (r.mode == ChoiceMode::kSample) {
    for (int k = 0; k < options.samples; ++k) {
      std::mt19937_64 rng(Mix(options.seed ^ Mix(static_cast<uint64_t>(k))));
      RolloutOutcome o = SampleOne(session, assignment, types, options.play, rng);
      o.weight = 1.0 / options.samples;
      r.outcomes.push_back(std::move(o));
    }
  }
  r.min_gap_m = std::numeric_limits<double>::infinity();
  double best_weight = -1.0;
  // paths evaluated by earlier rollouts on this session are looked up (a frozen session,
  // which may be read by several threads, keeps nothing: each path is evaluated afresh)
  OutcomeEvaluations* evaluations = session.frozen() ? nullptr : &session.Cache<OutcomeEvaluations>();
  for (size_t k = 0; k < r.outcomes.size(); ++k) {
    RolloutOutcome& o = r.outcomes[k];
    if (evaluations)
      evaluations->Evaluate(&o);
    else
      EvaluateOutcome(tree, &o);
    r.success_probability += o.weight * (o.success ? 1.0 : 0.0);
    r.crash_probability += o.weight * (o.crash ? 1.0 : 0.0);
    r.expected_min_gap_m += o.weight * o.min_gap_m;
    r.min_gap_m = std::min(r.min_gap_m, o.min_gap_m);
    if (o.weight > best_weight + 1e-12) {
      best_weight = o.weight;
      r.most_probable = k;
    }
  }
  return r;
}

std::vector<TrackSample> OutcomeMotion(const GameTree& tree, const RolloutOutcome& o, int vehicle) {
  const double dt_p = tree.scenario().game.dt_p_s;
  const VehicleLattice& lat = tree.lattice(vehicle);
  const LatticeNode& root = lat.nodes()[static_cast<size_t>(lat.level_node_begin(0))];
  const PathPose start = tree.world().path(lat.path_index()).PoseAt(root.state.s_m);
  std::vector<TrackSample> out{{0.0, start.position.x(), start.position.y(), start.heading_rad, root.state.v_mps}};
  std::vector<int> members(static_cast<size_t>(tree.vehicle_count()));
  for (size_t k = 0; k < o.actions.size(); ++k) {
    tree.ActionMembers(static_cast<int>(k), o.nodes[k], o.actions[k], members.data());
    for (const TrajectorySample& x : lat.trajectories()[static_cast<size_t>(members[static_cast<size_t>(vehicle)])].step)
      out.push_back({static_cast<double>(k) * dt_p + x.t_s, x.x_m, x.y_m, x.heading_rad, x.v_mps});
  }
  return out;
}

std::string ManeuverText(const Scenario& s, const RolloutOutcome& o) {
  std::string out;
  for (size_t i = 0; i < o.maneuvers.size(); ++i) {
    out += (i ? " " : "") + std::to_string(s.vehicles[i].id) + ":";
    for (Maneuver m : o.maneuvers[i]) out += m == Maneuver::kWait ? "W" : "P";
  }
  return out;
}

}  // namespace gdch
