#include "app/studio/app_state.h"

#include <cmath>
#include <stdexcept>

#include "app/studio/user_messages.h"
#include "core/base/input_error.h"
#include "core/io/scenario_json.h"
#include "core/check/scenario_check.h"
#include "core/scenario/scenario_fields.h"

namespace gdch::studio {

AppState::AppState(Scenario scenario)
    : scenario_(std::move(scenario)),
      world_(std::make_unique<World>(scenario_.road)),
      solve_job_(std::make_unique<SolveJob>()) {}

void AppState::Replace(const Scenario& s, std::unique_ptr<World> world) {
  if (!world) world = std::make_unique<World>(s.road);
  scenario_ = s;
  world_ = std::move(world);
  if (selected >= static_cast<int>(scenario_.vehicles.size())) selected = -1;
  cursor.level = 0;
  cursor.node = 0;
  if (cursor.types.size() != scenario_.vehicles.size()) cursor.types.clear();
}

void AppState::Open(const std::string& path) {
  const Scenario s = LoadScenarioFile(path);
  Reset(s);
  file_path_ = path;
}

void AppState::Save(const std::string& path) {
  const std::string target = path.empty() ? file_path_ : path;
  if (target.empty()) throw std::runtime_error("no file name: use Save As");
  SaveScenarioFile(scenario_, target);
  file_path_ = target;
  saved_revision_ = history_.revision();
}

void AppState::Reset(Scenario scenario) {
  solve_job_->Cancel();
  solve_job_->Wait();
  solve_job_ = std::make_unique<SolveJob>();
  history_ = UndoStack();
  saved_revision_ = history_.revision();
  started_solve_key_.clear();
  file_path_.clear();
  selected = -1;
  cursor = GameCursor();
  Replace(scenario);
}

std::string AppState::Apply(const std::string& label, const std::string& merge_key,
                            const Scenario& edited) {
  std::unique_ptr<World> world;
  try {
    CheckScenario(edited);
    world = std::make_unique<World>(edited.road);
  } catch (const std::exception& e) {
    return InUserTerms(edited, e.what());
  }
  EditCommand c{label, merge_key, scenario_, edited};
  Replace(edited, std::move(world));
  history_.Push(std::move(c));
  return "";
}

std::string AppState::SetNumber(const std::string& pointer, double value,
                                const std::string& merge_key) {
  Scenario s = scenario_;
  std::string error;
  if (!SetNumericField(s, pointer, value, &error)) return InUserTerms(scenario_, pointer + ": " + error);
  char label[160];
  std::snprintf(label, sizeof label, "set %s = %g", pointer.c_str(), value);
  return Apply(label, merge_key.empty() ? "" : merge_key, s);
}

std::string AppState::SetModel(int vehicle, const std::string& model) {
  if (vehicle < 0 || vehicle >= static_cast<int>(scenario_.vehicles.size()))
    return "no vehicle " + std::to_string(vehicle);
  Scenario s = scenario_;
  s.vehicles[static_cast<size_t>(vehicle)].model = model;
  s.vehicles[static_cast<size_t>(vehicle)].options.clear();  // options belong to the old model
  return Apply("model of " + s.vehicles[static_cast<size_t>(vehicle)].name + " = " + model, "", s);
}

std::string AppState::SetGamma(int vehicle, double gamma) {
  if (vehicle < 0 || vehicle >= static_cast<int>(scenario_.vehicles.size()))
    return "no vehicle " + std::to_string(vehicle);
  const double snapped = NearestType(scenario_.game.type_grid, gamma);
  Scenario s = scenario_;
  s.vehicles[static_cast<size_t>(vehicle)].gamma = snapped;
  char label[96];
  std::snprintf(label, sizeof label, "gamma of %s = %g",
                s.vehicles[static_cast<size_t>(vehicle)].name.c_str(), snapped);
  return Apply(label, "gamma:" + std::to_string(vehicle), s);
}

std::string AppState::MoveVehicle(int vehicle, double s_m) {
  if (vehicle < 0 || vehicle >= static_cast<int>(scenario_.vehicles.size()))
    return "no vehicle " + std::to_string(vehicle);
  Scenario s = scenario_;
  VehicleDef& v = s.vehicles[static_cast<size_t>(vehicle)];
  const int p = world_->PathIndex(v.path);
  v.s0_m = std::clamp(s_m, 0.0, world_->path(p).length());
  return Apply("move " + v.name, "move:" + std::to_string(vehicle), s);
}

std::string AppState::AddVehicle(const std::string& path, double s_m) {
  if (scenario_.vehicles.size() >= static_cast<size_t>(kMaxVehicles))
    return "at most " + std::to_string(kMaxVehicles) + " vehicles";
  const int p = world_->PathIndex(path);
  if (p < 0) return "no path \"" + path + "\"";
  Scenario s = scenario_;
  VehicleDef v;
  for (const VehicleDef& o : s.vehicles) v.id = std::max(v.id, o.id);
  v.id += 1;
  v.name = "V" + std::to_string(v.id);
  v.path = path;
  v.s0_m = std::clamp(s_m, 0.0, world_->path(p).length());
  v.speed_mps = 8.0;
  s.vehicles.push_back(v);
  // the default lattice depends on the vehicle count (docs/paper-notes.md, "The game")
  s.game.trajectories = DefaultTrajectoryCounts(static_cast<int>(s.vehicles.size()));
  const std::string error = Apply("add " + v.name + " on " + path, "", s);
  if (error.empty()) selected = static_cast<int>(scenario_.vehicles.size()) - 1;
  return error;
}

std::string AppState::DeleteVehicle(int vehicle) {
  if (vehicle < 0 || vehicle >= static_cast<int>(scenario_.vehicles.size()))
    return "no vehicle " + std::to_string(vehicle);
  // a vehicle still named elsewhere is not deleted: say where, so the user can change it
  const std::vector<std::string> refs = VehicleReferences(scenario_, vehicle);
  if (!refs.empty()) {
    std::string where;
    for (size_t k = 0; k < refs.size(); ++k) where += (k ? (k + 1 == refs.size() ? " and " : ", ") : "") + refs[k];
    return InUserTerms(scenario_, "/vehicles/" + std::to_string(vehicle) + ": ") + "cannot be deleted while " + where +
           (refs.size() > 1 ? " name it" : " names it") +
           "; point them at another vehicle (or remove them) in the scenario file first";
  }
  Scenario s = scenario_;
  const std::string name = s.vehicles[static_cast<size_t>(vehicle)].name;
  s.vehicles.erase(s.vehicles.begin() + vehicle);
  if (s.vehicles.empty()) return "a scenario needs a vehicle";
  // sweep axes of the vehicles after it keep naming the same vehicles
  for (SweepAxis& axis : s.sweep) {
    std::string rest;
    const int k = VehicleIndexOf(axis.field, &rest);
    if (k > vehicle) axis.field = "/vehicles/" + std::to_string(k - 1) + (rest.empty() ? "" : "/" + rest);
  }
  const std::string error = Apply("delete " + name, "", s);
  if (error.empty()) selected = -1;
  return error;
}

void AppState::Undo() {
  if (const Scenario* s = history_.Undo()) Replace(*s);
}

void AppState::Redo() {
  if (const Scenario* s = history_.Redo()) Replace(*s);
}

std::vector<double> AppState::CursorTypes() const {
  if (cursor.types.size() == scenario_.vehicles.size()) return cursor.types;
  std::vector<double> types;
  for (const VehicleDef& v : scenario_.vehicles) types.push_back(v.gamma);
  return types;
}

std::string AppState::SolveKey() const {
  std::string key = std::to_string(history_.revision()) + "|" + cursor.model +
                    (cursor.compare_models ? "|all|" : "|");
  for (double t : CursorTypes()) key += std::to_string(t) + ",";
  return key;
}

void AppState::StartSolve() {
  cursor.level = 0;
  cursor.node = 0;
  started_solve_key_ = SolveKey();
  solve_job_->Start(scenario_, cursor.model, CursorTypes(), started_solve_key_,
                    cursor.compare_models);
}

const SolveOutput* AppState::Solved() const {
  const SolveOutput* out = solve_job_->output();
  if (!out) return nullptr;
  // stale once the document, model or types changed (revisions name document states:
  // undoing back to the solved state makes it current again)
  return out->key == SolveKey() ? out : nullptr;
}

std::vector<int64_t> AppState::PathToCursor() const {
  const SolveOutput* out = Solved();
  if (!out) return {};
  const GameTree& tree = *out->tree;
  std::vector<int64_t> path(static_cast<size_t>(cursor.level) + 1);
  std::vector<int> members(static_cast<size_t>(tree.vehicle_count()));
  tree.NodeMembers(cursor.level, cursor.node, members.data());
  for (int k = cursor.level; k >= 0; --k) {
    path[static_cast<size_t>(k)] = tree.NodeOf(k, members.data());
    if (k == 0) break;
    // each vehicle's lattice node one level up
    for (int i = 0; i < tree.vehicle_count(); ++i) {
      const LatticeNode& n =
          tree.lattice(i).nodes()[static_cast<size_t>(members[static_cast<size_t>(i)])];
      members[static_cast<size_t>(i)] = tree.lattice(i).node_of(n.parent_trajectory);
    }
  }
  return path;
}

int AppState::FirstReachedChild() const {
  const SolveOutput* out = Solved();
  if (!out) return -1;
  const GameTree& tree = *out->tree;
  if (cursor.level + 1 >= tree.levels() || out->Find(cursor.level, cursor.node) < 0) return -1;
  const size_t n = static_cast<size_t>(tree.vehicle_count());
  std::vector<int> here(n), child(n);
  tree.NodeMembers(cursor.level, cursor.node, here.data());
  for (size_t k = 0; k < out->play.nodes.size(); ++k) {
    const ReachedNode& r = out->play.nodes[k];
    if (r.level != cursor.level + 1) continue;
    // a child of the cursor node: its lattice nodes' parents lead from the cursor's
    tree.NodeMembers(r.level, r.node, child.data());
    bool is_child = true;
    for (size_t i = 0; i < n && is_child; ++i) {
      const LatticeNode& c = tree.lattice(static_cast<int>(i)).nodes()[static_cast<size_t>(child[i])];
      is_child = tree.lattice(static_cast<int>(i)).node_of(c.parent_trajectory) == here[i];
    }
    if (is_child) return static_cast<int>(k);
  }
  return -1;
}

bool AppState::Step(int steps) {
  const SolveOutput* out = Solved();
  if (!out) return false;
  const GameTree& tree = *out->tree;
  while (steps != 0) {
    if (steps > 0) {
      const int child = FirstReachedChild();
      if (child < 0) return false;
      cursor.level = out->play.nodes[static_cast<size_t>(child)].level;
      cursor.node = out->play.nodes[static_cast<size_t>(child)].node;
      --steps;
    } else {
      if (cursor.level == 0) return false;
      std::vector<int> members(static_cast<size_t>(tree.vehicle_count()));
      tree.NodeMembers(cursor.level, cursor.node, members.data());
      for (int i = 0; i < tree.vehicle_count(); ++i) {
        const LatticeNode& n =
            tree.lattice(i).nodes()[static_cast<size_t>(members[static_cast<size_t>(i)])];
        members[static_cast<size_t>(i)] = tree.lattice(i).node_of(n.parent_trajectory);
      }
      cursor.level -= 1;
      cursor.node = tree.NodeOf(cursor.level, members.data());
      ++steps;
    }
  }
  return true;
}

std::vector<int> AppState::StepTrajectories() const {
  const SolveOutput* out = Solved();
  if (!out) return {};
  const GameTree& tree = *out->tree;
  const size_t n = static_cast<size_t>(tree.vehicle_count());
  std::vector<int> members(n), out_trajectories(n, -1);
  const int child = FirstReachedChild();
  if (child >= 0) {
    const ReachedNode& r = out->play.nodes[static_cast<size_t>(child)];
    tree.NodeMembers(r.level, r.node, members.data());
    for (size_t i = 0; i < n; ++i)
      out_trajectories[i] = tree.lattice(static_cast<int>(i)).nodes()[static_cast<size_t>(members[i])].parent_trajectory;
    return out_trajectories;
  }
  // the last level, or a node off the played branches: each vehicle's first played member,
  // else its node's first trajectory
  tree.NodeMembers(cursor.level, cursor.node, members.data());
  const int k = out->Find(cursor.level, cursor.node);
  for (size_t i = 0; i < n; ++i) {
    const LatticeNode& ln = tree.lattice(static_cast<int>(i)).nodes()[static_cast<size_t>(members[i])];
    std::vector<int> played;
    if (k >= 0) played = PlayedTrajectories(out->play.nodes[static_cast<size_t>(k)].solutions[i]);
    out_trajectories[i] = !played.empty() ? played.front() : ln.trajectory_count > 0 ? ln.first_trajectory : -1;
  }
  return out_trajectories;
}

namespace {

// a vehicle `t_s` into a trajectory from its node's pose: the node's pose at 0, then linear
// between the trajectory's samples (every sample_dt), its last sample after the step
PathPose PoseAlong(const Trajectory& tr, const PathPose& start, double t_s) {
  const std::vector<TrajectorySample>& x = tr.step;
  if (x.empty() || t_s <= 0.0) return start;
  if (t_s >= x.back().t_s) return {Vec2(x.back().x_m, x.back().y_m), x.back().heading_rad, 0.0};
  size_t k = 0;
  while (x[k].t_s < t_s) ++k;
  const Vec2 a = k == 0 ? start.position : Vec2(x[k - 1].x_m, x[k - 1].y_m);
  const double ta = k == 0 ? 0.0 : x[k - 1].t_s, ha = k == 0 ? start.heading_rad : x[k - 1].heading_rad;
  const double w = (t_s - ta) / (x[k].t_s - ta);
  const double dh = std::remainder(x[k].heading_rad - ha, 2.0 * M_PI);
  return {a + w * (Vec2(x[k].x_m, x[k].y_m) - a), ha + w * dh, 0.0};
}

}  // namespace

std::vector<PathPose> AppState::PosesWithinStep(double within_s) const {
  const SolveOutput* out = Solved();
  if (!out) return {};
  const GameTree& tree = *out->tree;
  const std::vector<int> step = StepTrajectories();
  std::vector<int> members(static_cast<size_t>(tree.vehicle_count()));
  tree.NodeMembers(cursor.level, cursor.node, members.data());
  std::vector<PathPose> poses;
  for (int i = 0; i < tree.vehicle_count(); ++i) {
    const VehicleLattice& lat = tree.lattice(i);
    const Path& path = tree.world().path(lat.path_index());
    const PathPose start = path.PoseAt(lat.nodes()[static_cast<size_t>(members[static_cast<size_t>(i)])].state.s_m);
    const int t = step[static_cast<size_t>(i)];
    poses.push_back(t < 0 ? start : PoseAlong(lat.trajectories()[static_cast<size_t>(t)], start, within_s));
  }
  return poses;
}

std::vector<std::vector<Vec2>> AppState::DrivenTrails(double within_s) const {
  const SolveOutput* out = Solved();
  if (!out) return {};
  const GameTree& tree = *out->tree;
  std::vector<int> members(static_cast<size_t>(tree.vehicle_count()));
  tree.NodeMembers(cursor.level, cursor.node, members.data());
  const std::vector<PathPose> now = PosesWithinStep(within_s);
  const std::vector<int> step = StepTrajectories();
  std::vector<std::vector<Vec2>> trails(static_cast<size_t>(tree.vehicle_count()));
  for (int i = 0; i < tree.vehicle_count(); ++i) {
    const VehicleLattice& lat = tree.lattice(i);
    // the trajectories that led to the cursor, last first
    std::vector<int> taken;
    for (int n = members[static_cast<size_t>(i)]; lat.nodes()[static_cast<size_t>(n)].parent_trajectory >= 0;
         n = lat.node_of(taken.back()))
      taken.push_back(lat.nodes()[static_cast<size_t>(n)].parent_trajectory);
    std::vector<Vec2>& trail = trails[static_cast<size_t>(i)];
    trail.push_back(tree.world().path(lat.path_index()).PoseAt(lat.nodes()[static_cast<size_t>(lat.level_node_begin(0))].state.s_m).position);
    for (auto t = taken.rbegin(); t != taken.rend(); ++t)
      for (const TrajectorySample& x : lat.trajectories()[static_cast<size_t>(*t)].step) trail.emplace_back(x.x_m, x.y_m);
    const int t = step[static_cast<size_t>(i)];
    if (t >= 0)
      for (const TrajectorySample& x : lat.trajectories()[static_cast<size_t>(t)].step)
        if (x.t_s < within_s) trail.emplace_back(x.x_m, x.y_m);
    trail.push_back(now[static_cast<size_t>(i)].position);
  }
  return trails;
}

}  // namespace gdch::studio
