#include "core/io/tree_dump.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "core/base/input_error.h"
#include "core/io/scenario_json.h"
#include "core/model/node_view.h"
#include "core/scenario/world.h"

namespace gdch {

using Json = nlohmann::ordered_json;

namespace {

std::string NodeId(int level, int64_t node) {
  return std::to_string(level) + ":" + std::to_string(node);
}

// which runs reached which node, with their solutions there
using ReachedBy =
    std::map<std::pair<int, int64_t>, std::vector<std::pair<size_t, const ReachedNode*>>>;

// the document's head: the scenario, its vehicles and the runs (without the closing brace)
std::string DumpHead(const GameTree& tree, const std::vector<SolveRun>& runs, int levels) {
  const Scenario& s = tree.scenario();
  Json head;
  head["schema"] = "gdch-tree/1";
  head["scenario"] = s.name;
  head["levels"] = tree.levels();
  head["dumped_levels"] = levels;
  head["dt_p_s"] = s.game.dt_p_s;
  head["sample_dt_s"] = s.game.sample_dt_s;
  head["type_grid"] = s.game.type_grid;
  // every game setting a model reads (steps, discount, aggregation, value rule, safety
  // curve, lattice counts, stop window, ...), as the scenario file states them
  head["game"] = Json::parse(ScenarioToJson(s))["game"];
  Json vehicles = Json::array();
  for (size_t k = 0; k < s.vehicles.size(); ++k) {
    const VehicleDef& v = s.vehicles[k];
    const PathDef& path = tree.world().road().paths[static_cast<size_t>(tree.world().PathIndex(v.path))];
    vehicles.push_back({{"id", v.id},
                        {"name", v.name},
                        {"path", v.path},
                        {"length_m", v.length_m},
                        {"width_m", v.width_m},
                        {"progress_length_m", ProgressLength(path, s.game.progress)}});
  }
  head["vehicles"] = vehicles;
  Json jruns = Json::array();
  for (const SolveRun& r : runs) {
    Json models = Json::array();
    for (const VehicleModel& m : r.assignment) models.push_back(m.model);
    jruns.push_back({{"label", r.label}, {"models", models}, {"types", r.types}});
  }
  head["runs"] = jruns;
  std::string text = head.dump();
  text.pop_back();
  return text;
}

// vehicle i's state at a node and its trajectories there with their samples
void AddVehicle(const GameTree& tree, const NodeView& view, int i, Json* state,
                Json* trajectories) {
  const VehicleLattice& lat = tree.lattice(i);
  const LatticeNode& ln = lat.nodes()[view.member[i]];
  const PathPose pose = tree.world().path(lat.path_index()).PoseAt(ln.state.s_m);
  state->push_back({{"s_m", ln.state.s_m},
                    {"v_mps", ln.state.v_mps},
                    {"a_mps2", ln.state.a_mps2},
                    {"x_m", pose.position.x()},
                    {"y_m", pose.position.y()},
                    {"heading_rad", pose.heading_rad}});
  Json set = Json::array();
  for (int a = 0; a < view.count[i]; ++a) {
    const int t = view.first[i] + a;
    const Trajectory& tr = lat.trajectories()[t];
    Json samples = Json::array();
    for (const TrajectorySample& x : tr.step)
      samples.push_back({x.t_s, x.x_m, x.y_m, x.heading_rad, x.v_mps});
    Json jt = {{"index", t},
               {"maneuver", ManeuverName(tr.maneuver)},
               {"aggressive", tr.aggressive},
               {"target_speed_mps", tr.target_speed_mps},
               {"capped_for_curve", tr.capped_for_curve},
               // the profile: where and when the speed transient ends (a wait comes to rest there)
               {"s_transient_end_m", tr.s_transient_end_m},
               {"transient_s", tr.profile.transient_duration_s()},
               {"peak_lat_accel_mps2", tr.peak_lat_accel_mps2},
               {"progress", tree.progress(i, t)}};
    if (view.level + 1 == tree.levels()) jt["continuation_progress"] = tree.continuation_progress(i, t);
    jt["samples"] = samples;
    set.push_back(jt);
  }
  trajectories->push_back(set);
}

// a node's joint actions: members, safety, gap, and the child or the continuation's safety
Json ActionsJson(const GameTree& tree, const NodeView& view) {
  const int n = tree.vehicle_count();
  const int level = view.level;
  const bool last = level + 1 == tree.levels();
  Json actions = Json::array();
  for (int64_t a = 0; a < view.actions; ++a) {
    Json members = Json::array(), safety = Json::array();
    for (int i = 0; i < n; ++i) {
      members.push_back(view.Trajectory(i, a));
      safety.push_back(tree.row_safety(level, view.utility_row + a, i));
    }
    Json ja = {{"members", members},
               {"safety", safety},
               {"min_gap_m", tree.EdgeMinGap(level, view.node, a)}};
    if (last) {
      Json cont = Json::array();
      for (int i = 0; i < n; ++i) cont.push_back(tree.row_continuation_safety(view.utility_row + a, i));
      ja["continuation_safety"] = cont;
      // the smallest footprint gap over the continuation, of any pair [m]
      float gap = std::numeric_limits<float>::infinity();
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          gap = std::min(gap, tree.PairContinuationGap(i, j, view.Trajectory(i, a), view.Trajectory(j, a)));
      ja["continuation_min_gap_m"] = n > 1 ? Json(gap) : Json(nullptr);
    } else {
      ja["child"] = NodeId(level + 1, tree.Child(level, view.node, a));
    }
    actions.push_back(ja);
  }
  return actions;
}

// one node of the dump: its states, trajectories, joint actions and the runs' solutions there
Json NodeJson(const GameTree& tree, int level, int64_t node, const ReachedBy& reached) {
  const NodeView view = MakeNodeView(tree, level, node);
  Json jn;
  jn["id"] = NodeId(level, node);
  jn["level"] = level;
  jn["t_s"] = level * tree.scenario().game.dt_p_s;
  Json state = Json::array(), trajectories = Json::array();
  for (int i = 0; i < tree.vehicle_count(); ++i) AddVehicle(tree, view, i, &state, &trajectories);
  jn["state"] = state;
  jn["trajectories"] = trajectories;
  jn["actions"] = ActionsJson(tree, view);
  auto it = reached.find({level, node});
  if (it != reached.end()) {
    Json sols = Json::array();
    for (const auto& [run, rn] : it->second) {
      Json per = Json::array();
      for (const Solution& sol : rn->solutions) per.push_back(sol.trajectories);
      sols.push_back({{"run", run}, {"vehicles", per}});
    }
    jn["solutions"] = sols;
  }
  return jn;
}

// the dump's file, written beside `path` and renamed over it when complete; refuses to grow
// past `max_bytes`, removing what it wrote
class DumpFile {
 public:
  DumpFile(const std::string& path, size_t max_bytes, int levels)
      : path_(path),
        tmp_(path + ".tmp-" + std::to_string(::getpid())),
        max_bytes_(max_bytes),
        levels_(levels),
        out_(tmp_, std::ios::binary) {
    if (!out_) throw std::runtime_error("cannot write " + path);
  }
  void Emit(const std::string& text) {
    written_ += text.size();
    if (written_ > max_bytes_) {
      out_.close();
      std::remove(tmp_.c_str());
      char buf[300];
      std::snprintf(buf, sizeof buf,
                    "the tree dump would exceed %zu MiB; dump fewer levels with --depth K (the "
                    "tree has %d levels) or raise "
                    "--max-dump-mib",
                    max_bytes_ >> 20, levels_);
      throw ResourceError(buf);
    }
    out_ << text;
  }
  void Finish() {
    out_.close();
    if (!out_ || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
      std::remove(tmp_.c_str());
      throw std::runtime_error("cannot write " + path_);
    }
  }

 private:
  const std::string path_, tmp_;
  const size_t max_bytes_;
  const int levels_;
  std::ofstream out_;
  size_t written_ = 0;
};

}  // namespace

void DumpTree(const GameTree& tree, const std::vector<SolveRun>& runs,
              const TreeDumpOptions& options, const std::string& path) {
  const int levels = options.depth > 0 ? std::min(options.depth, tree.levels()) : tree.levels();
  ReachedBy reached;
  for (size_t r = 0; r < runs.size(); ++r)
    for (const ReachedNode& node : runs[r].play.nodes)
      reached[{node.level, node.node}].push_back({r, &node});
  DumpFile out(path, options.max_bytes, tree.levels());
  // one document {head..., "nodes": [...]}, or JSON Lines: the head, then a node per line
  out.Emit(DumpHead(tree, runs, levels) + (options.json_lines ? "}\n" : ",\"nodes\":[\n"));
  bool first = true;
  for (int level = 0; level < levels; ++level)
    for (int64_t node = 0; node < tree.node_count(level); ++node) {
      const std::string text = NodeJson(tree, level, node, reached).dump();
      out.Emit(options.json_lines ? text + "\n" : std::string(first ? "" : ",\n") + text);
      first = false;
    }
  if (!options.json_lines) out.Emit("\n]}\n");
  out.Finish();
}

}  // namespace gdch
