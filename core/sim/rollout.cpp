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
// it (0 at a node reached only by samples), keyed by PlayKey
struct CountedNode {
  std::vector<Choices> choices;
  int64_t outcomes = 0;
};
using CountedPlay = std::unordered_map<int64_t, CountedNode>;

// a node's key in a CountedPlay: node * levels + level
int64_t PlayKey(const GameTree& tree, int level, int64_t node) {
  return node * tree.levels() + level;
}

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
  const int64_t key = PlayKey(tree, level, node);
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

// depth-first enumeration of a play counted in full (CountOutcomes at most the budget):
// visit(path) for every outcome in canonical order, the path's nodes, actions and weight set
template <typename Visit>
void Enumerate(const GameTree& tree, const CountedPlay& counted, int level, int64_t node,
               double weight, RolloutOutcome& path, Visit& visit) {
  const NodeView view = MakeNodeView(tree, level, node);
  const std::vector<Choices>& choices = counted.at(PlayKey(tree, level, node)).choices;
  if (!HasJointAction(view, choices)) {
    // a dead end before the horizon: the outcome ends here
    path.weight = weight;
    visit(path);
    return;
  }
  std::vector<size_t> pick(view.vehicles, 0);
  do {
    double w = weight;
    const int64_t action = PickedAction(view, choices, pick, &w);
    path.nodes.push_back(node);
    path.actions.push_back(action);
    if (level + 1 == tree.levels()) {
      path.weight = w;
      visit(path);
    } else {
      Enumerate(tree, counted, level + 1, tree.Child(level, node, action), w, path, visit);
    }
    path.nodes.pop_back();
    path.actions.pop_back();
  } while (NextPick(choices, pick));
}

// the choices at a node, solved on its first visit and kept in `known` (with those the count
// solved): the samples of a play reach the same few nodes again and again
const std::vector<Choices>& ChoicesAt(SolveSession& session,
                                      const std::vector<VehicleModel>& assignment,
                                      const std::vector<double>& types, PlayRule play, int level,
                                      int64_t node, CountedPlay& known) {
  const int64_t key = PlayKey(session.tree(), level, node);
  auto it = known.find(key);
  if (it == known.end())
    it = known.emplace(key, CountedNode{NodeChoices(session, assignment, types, play, level, node), 0})
             .first;
  return it->second.choices;
}

RolloutOutcome SampleOne(SolveSession& session, const std::vector<VehicleModel>& assignment, const std::vector<double>& types,
                         PlayRule play, std::mt19937_64& rng, CountedPlay& known) {
  const GameTree& tree = session.tree();
  RolloutOutcome o;
  int64_t node = 0;
  for (int level = 0; level < tree.levels(); ++level) {
    const NodeView view = MakeNodeView(tree, level, node);
    const std::vector<Choices>& choices =
        ChoicesAt(session, assignment, types, play, level, node, known);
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

// how a play's outcomes come: enumerated (its choices counted) or sampled; `counted` holds
// the choices solved so far (by the count, then by the samples)
struct PlayPlan {
  ChoiceMode mode = ChoiceMode::kEnumerate;
  bool fell_back = false;
  int64_t outcomes = 0;
  CountedPlay counted;
};

PlayPlan PlanPlay(SolveSession& session, const std::vector<VehicleModel>& assignment,
                  const std::vector<double>& types, const RolloutOptions& options) {
  PlayPlan plan;
  plan.mode = options.mode;
  if (options.mode == ChoiceMode::kEnumerate) {
    // counted first: a play with more outcomes than the budget is sampled without being
    // enumerated, and the enumeration reads the choices the count solved
    const int64_t count = CountOutcomes(session, assignment, types, options.play, 0, 0,
                                        options.max_outcomes, plan.counted);
    if (count <= options.max_outcomes) {
      plan.outcomes = count;
    } else {
      plan.mode = ChoiceMode::kSample;
      plan.fell_back = true;
    }
  }
  if (plan.mode == ChoiceMode::kSample) plan.outcomes = std::max(0, options.samples);
  return plan;
}

// visit(outcome) for every outcome of the plan in canonical order, its path and weight set
template <typename Visit>
void PlayOutcomes(SolveSession& session, PlayPlan& plan,
                  const std::vector<VehicleModel>& assignment, const std::vector<double>& types,
                  const RolloutOptions& options, Visit&& visit) {
  if (plan.mode == ChoiceMode::kEnumerate) {
    RolloutOutcome path;
    Enumerate(session.tree(), plan.counted, 0, 0, 1.0, path, visit);
    return;
  }
  for (int k = 0; k < options.samples; ++k) {
    std::mt19937_64 rng(Mix(options.seed ^ Mix(static_cast<uint64_t>(k))));
    RolloutOutcome o = SampleOne(session, assignment, types, options.play, rng, plan.counted);
    o.weight = 1.0 / options.samples;
    visit(o);
  }
}

// the session's evaluated paths, or none for a frozen session (which may be read by several
// threads and keeps nothing: each path is evaluated afresh)
OutcomeEvaluations* EvaluationsOf(SolveSession& session) {
  return session.frozen() ? nullptr : &session.Cache<OutcomeEvaluations>();
}

void Evaluate(OutcomeEvaluations* evaluations, const GameTree& tree, RolloutOutcome* o) {
  if (evaluations)
    evaluations->Evaluate(o);
  else
    EvaluatePath(tree, o);
}

// a rollout's totals over its evaluated outcomes, added in order
struct OutcomeTotals {
  int64_t count = 0;
  double success = 0.0, crash = 0.0, expected_min_gap_m = 0.0;
  double min_gap_m = std::numeric_limits<double>::infinity();
  double best_weight = -1.0;
  size_t most_probable = 0;
  // true when `o` is the most probable so far (the first of the largest weight)
  bool Add(const RolloutOutcome& o) {
    success += o.weight * (o.success ? 1.0 : 0.0);
    crash += o.weight * (o.crash ? 1.0 : 0.0);
    expected_min_gap_m += o.weight * o.min_gap_m;
    min_gap_m = std::min(min_gap_m, o.min_gap_m);
    const bool best = o.weight > best_weight + 1e-12;
    if (best) {
      best_weight = o.weight;
      most_probable = static_cast<size_t>(count);
    }
    ++count;
    return best;
  }
  void WriteTo(RolloutTotals* r) const {
    r->success_probability = success;
    r->crash_probability = crash;
    r->expected_min_gap_m = expected_min_gap_m;
    r->min_gap_m = min_gap_m;
    r->most_probable = most_probable;
  }
};

}  // namespace

void FillManeuvers(const GameTree& tree, RolloutOutcome* o) {
  const int n = tree.vehicle_count();
  o->maneuvers.assign(n, {});
  std::vector<int> traj(n);
  for (size_t level = 0; level < o->actions.size(); ++level) {
    tree.ActionMembers(static_cast<int>(level), o->nodes[level], o->actions[level], traj.data());
    for (int i = 0; i < n; ++i)
      o->maneuvers[i].push_back(tree.lattice(i).trajectories()[traj[i]].maneuver);
  }
}

void EvaluatePath(const GameTree& tree, RolloutOutcome* o) {
  const Scenario& s = tree.scenario();
  const int n = tree.vehicle_count();
  const int played = static_cast<int>(o->actions.size());
  o->min_gap_m = std::numeric_limits<double>::infinity();
  o->crash = false;
  o->crash_time_s = 0.0;
  o->crash_a = o->crash_b = -1;
  PlayedMotion motion;
  motion.samples.assign(n, {});
  std::vector<int> traj(n);
  for (int level = 0; level < played; ++level) {
    tree.ActionMembers(level, o->nodes[level], o->actions[level], traj.data());
    for (int i = 0; i < n; ++i) {
      const Trajectory& t = tree.lattice(i).trajectories()[traj[i]];
      // (every step has the first one's number of samples: the motion's room at once)
      if (level == 0) motion.samples[i].reserve(size_t(played) * t.step.size());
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

void EvaluateOutcome(const GameTree& tree, RolloutOutcome* o) {
  FillManeuvers(tree, o);
  EvaluatePath(tree, o);
}

SimulationResult Simulate(SolveSession& session, const std::vector<VehicleModel>& assignment, const std::vector<double>& types,
                          const RolloutOptions& options) {
  const GameTree& tree = session.tree();
  PlayPlan plan = PlanPlay(session, assignment, types, options);
  SimulationResult r;
  r.mode = plan.mode;
  r.fell_back = plan.fell_back;
  r.outcomes.reserve(static_cast<size_t>(plan.outcomes));
  // paths evaluated by earlier rollouts on this session are looked up
  OutcomeEvaluations* evaluations = EvaluationsOf(session);
  OutcomeTotals totals;
  PlayOutcomes(session, plan, assignment, types, options, [&](RolloutOutcome& path) {
    RolloutOutcome& o = r.outcomes.emplace_back(path);
    Evaluate(evaluations, tree, &o);
    FillManeuvers(tree, &o);
    totals.Add(o);
  });
  totals.WriteTo(&r);
  return r;
}

SimulationSummary SimulateSummary(SolveSession& session,
                                  const std::vector<VehicleModel>& assignment,
                                  const std::vector<double>& types, const RolloutOptions& options) {
  const GameTree& tree = session.tree();
  PlayPlan plan = PlanPlay(session, assignment, types, options);
  SimulationSummary r;
  r.mode = plan.mode;
  r.fell_back = plan.fell_back;
  OutcomeEvaluations* evaluations = EvaluationsOf(session);
  OutcomeTotals totals;
  // each outcome evaluated where it is made, and only the most probable kept
  PlayOutcomes(session, plan, assignment, types, options, [&](RolloutOutcome& o) {
    Evaluate(evaluations, tree, &o);
    if (totals.Add(o)) r.most_probable_outcome = o;
  });
  if (totals.count > 0) FillManeuvers(tree, &r.most_probable_outcome);
  r.outcome_count = totals.count;
  totals.WriteTo(&r);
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
