#include "core/io/tree_dump.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/base/input_error.h"
#include "core/model/node_view.h"

namespace gdch {

using Json = nlohmann::ordered_json;

namespace {

std::string NodeId(int level, int64_t node) { return std::to_string(level) + ":" + std::to_string(node); }

}  // namespace

void DumpTree(const GameTree& tree, const std::vector<SolveRun>& runs, const TreeDumpOptions& options, const std::string& path) {
  const Scenario& s = tree.scenario();
  const int levels = options.depth > 0 ? std::min(options.depth, tree.levels()) : tree.levels();
  const int n = tree.vehicle_count();

  // which runs reached which node, with their solutions there
  std::map<std::pair<int, int64_t>, std::vector<std::pair<size_t, const ReachedNode*>>> reached;
  for (size_t r = 0; r < runs.size(); ++r)
    for (const ReachedNode& node : runs[r].play.nodes) reached[{node.level, node.node}].push_back({r, &node});

  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  std::ofstream out(tmp, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  size_t written = 0;
  auto emit = [&](const std::string& text) {
    written += text.size();
    if (written > options.max_bytes) {
      out.close();
      std::remove(tmp.c_str());
      char buf[300];
      std::snprintf(buf, sizeof buf,
                    "the tree dump would exceed %zu MiB; dump fewer levels with --depth K (the tree has %d levels) or raise "
                    "--max-dump-mib",
                    options.max_bytes >> 20, tree.levels());
      throw ResourceError(buf);
    }
    out << text;
  };

  // header
  Json head;
  head["schema"] = "gdch-tree/1";
  head["scenario"] = s.name;
  head["levels"] = tree.levels();
  head["dumped_levels"] = levels;
  head["dt_p_s"] = s.game.dt_p_s;
  head["sample_dt_s"] = s.game.sample_dt_s;
  head["type_grid"] = s.game.type_grid;
  Json vehicles = Json::array();
  for (const VehicleDef& v : s.vehicles)
    vehicles.push_back({{"id", v.id}, {"name", v.name}, {"path", v.path}, {"length_m", v.length_m}, {"width_m", v.width_m}});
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
  emit(text + ",\"nodes\":[\n");

  bool first = true;
  for (int level = 0; level < levels; ++level) {
    for (int64_t node = 0; node < tree.node_count(level); ++node) {
      const NodeView view = MakeNodeView(tree, level, node);
      Json jn;
      jn["id"] = NodeId(level, node);
      jn["level"] = level;
      jn["t_s"] = level * s.game.dt_p_s;
      Json state = Json::array(), trajectories = Json::array();
      for (int i = 0; i < n; ++i) {
        const VehicleLattice& lat = tree.lattice(i);
        const LatticeNode& ln = lat.nodes()[view.member[i]];
        const PathPose pose = tree.world().path(lat.path_index()).PoseAt(ln.state.s_m);
        state.push_back({{"s_m", ln.state.s_m}, {"v_mps", ln.state.v_mps}, {"a_mps2", ln.state.a_mps2},
                         {"x_m", pose.position.x()}, {"y_m", pose.position.y()}, {"heading_rad", pose.heading_rad}});
        Json set = Json::array();
        for (int a = 0; a < view.count[i]; ++a) {
          const int t = view.first[i] + a;
          const Trajectory& tr = lat.trajectories()[t];
          Json samples = Json::array();
          for (const TrajectorySample& x : tr.step) samples.push_back({x.t_s, x.x_m, x.y_m, x.heading_rad, x.v_mps});
          set.push_back({{"index", t}, {"maneuver", ManeuverName(tr.maneuver)}, {"aggressive", tr.aggressive},
                         {"target_speed_mps", tr.target_speed_mps}, {"progress", tree.progress(i, t)}, {"samples", samples}});
        }
        trajectories.push_back(set);
      }
      jn["state"] = state;
      jn["trajectories"] = trajectories;
      Json actions = Json::array();
      const bool last = level + 1 == tree.levels();
      for (int64_t a = 0; a < view.actions; ++a) {
        Json members = Json::array(), safety = Json::array();
        for (int i = 0; i < n; ++i) {
          members.push_back(view.Trajectory(i, a));
          safety.push_back(tree.safety(level, view.edge_begin + a, i));
        }
        Json ja = {{"members", members}, {"safety", safety}, {"min_gap_m", tree.EdgeMinGap(level, node, a)}};
        if (last) {
          Json cont = Json::array();
          for (int i = 0; i < n; ++i) cont.push_back(tree.continuation_safety(view.edge_begin + a, i));
          ja["continuation_safety"] = cont;
        } else {
          ja["child"] = NodeId(level + 1, tree.Child(level, node, a));
        }
        actions.push_back(ja);
      }
      jn["actions"] = actions;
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
      emit(std::string(first ? "" : ",\n") + jn.dump());
      first = false;
    }
  }
  emit("\n]}\n");
  out.close();
  if (!out || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path);
  }
}

}  // namespace gdch
