// gdch_scaling: time and memory of the game tree and the models against one factor at a time
// (trajectories per maneuver, vehicles, depth), and k type combinations solved in one
// session against k solves from scratch. Writes a CSV and SVG plots drawn by render/.
//   gdch_scaling [--out DIR] [--quick]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/base/input_error.h"
#include "core/data/text_table.h"
#include "core/base/atomic_file.h"
#include "core/io/scenario_json.h"
#include "core/model/solve_play.h"
#include "core/check/scenario_check.h"
#include "core/tree/game_tree.h"
#include "core/tree/tree_budget.h"
#include "render/canvas.h"
#include "render/palette.h"
#include "render/plot.h"
#include "render/svg_canvas.h"

using namespace gdch;

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a) {
  return std::chrono::duration<double>(Clock::now() - a).count();
}

Scenario Load(const std::string& name) {
  return LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/" + name + ".json");
}

// the models a sweep runs
const std::vector<std::string> kModels = {"l1", "sspe", "mspe", "qlk", "robust"};

struct Point {
  std::string factor;
  double value = 0;
  bool refused = false;
  std::string note;
  int64_t joint_actions = 0;
  double tree_s = 0, tree_mib = 0, solve_s = 0;
};

// builds the tree and solves every sweep model for one type combination (types 0)
Point Measure(const std::string& factor, double value, const Scenario& s) {
  Point p;
  p.factor = factor;
  p.value = value;
  try {
    CheckScenario(s);
    const auto t0 = Clock::now();
    const GameTree tree(s);
    p.tree_s = Seconds(t0);
    p.tree_mib = static_cast<double>(tree.memory_bytes()) / (1024.0 * 1024.0);
    for (int k = 0; k < tree.levels(); ++k) p.joint_actions += tree.edge_count(k);
    SolveSession session(tree);
    const std::vector<double> types(s.vehicles.size(), 0.0);
    const auto t1 = Clock::now();
    for (const std::string& m : kModels) SolvePlay(session, HomogeneousAssignment(s, m), types, 64);
    p.solve_s = Seconds(t1);
  } catch (const ResourceError& e) {
    p.refused = true;
    p.note = e.what();
  } catch (const InputError& e) {
    p.refused = true;
    p.note = e.what();
  }
  std::fprintf(stderr, "%-12s %5g: %s\n", factor.c_str(), value,
               p.refused ? ("refused: " + p.note.substr(0, 120)).c_str()
                         : (std::to_string(p.joint_actions) + " joint actions, tree " +
                            std::to_string(p.tree_s) + " s, " + std::to_string(p.tree_mib) +
                            " MiB, models " + std::to_string(p.solve_s) + " s")
                               .c_str());
  return p;
}

void WritePlot(const std::string& path, const std::string& title, const std::string& x_label,
               const std::vector<Point>& points, const std::string& factor) {
  render::PlotPanel time, memory;
  time.title = title + ": time";
  time.x_label = x_label;
  time.y_label = "seconds";
  memory.title = title + ": tree memory";
  memory.x_label = x_label;
  memory.y_label = "MiB";
  render::PlotSeries tree{"tree build", render::Palette().Vehicle(0), {}, true, {}},
      solve{"5 models, 1 type combination", render::Palette().Vehicle(1), {}, true, {}},
      mib{"tree arrays", render::Palette().Vehicle(2), {}, true, {}};
  double x_min = 1e300, x_max = -1e300, t_max = 0.01, m_max = 1;
  for (const Point& p : points) {
    if (p.factor != factor || p.refused) continue;
    tree.points.push_back(Vec2(p.value, p.tree_s));
    solve.points.push_back(Vec2(p.value, p.solve_s));
    mib.points.push_back(Vec2(p.value, p.tree_mib));
    x_min = std::min(x_min, p.value);
    x_max = std::max(x_max, p.value);
    t_max = std::max({t_max, p.tree_s, p.solve_s});
    m_max = std::max(m_max, p.tree_mib);
  }
  if (tree.points.empty()) return;
  if (x_max <= x_min) x_max = x_min + 1;
  time.x_min = memory.x_min = x_min;
  time.x_max = memory.x_max = x_max;
  time.y_min = memory.y_min = 0;
  time.y_max = t_max * 1.1;
  memory.y_max = m_max * 1.1;
  time.series = {tree, solve};
  memory.series = {mib};
  const int w = 900, h = 360;
  render::SvgCanvas svg(w, h, render::Color{255, 255, 255, 255});
  render::DrawScene(render::BuildPlotFigure({time, memory}, w, h), render::FigureView(w, h), svg);
  WriteFileAtomic(path, svg.Finish());
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = std::string(GDCH_SOURCE_DIR) + "/docs/performance";
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      out = argv[++i];
    else if (a == "--quick")
      quick = true;
    else {
      std::fprintf(stderr, "usage: gdch_scaling [--out DIR] [--quick]\n");
      return 2;
    }
  }
  std::filesystem::create_directories(out);
  std::vector<Point> points;
  // trajectories per maneuver (wait = proceed = m), LT: 2 vehicles, 3 levels
  for (int m = 1; m <= (quick ? 2 : 6); ++m) {
    Scenario s = Load("lt");
    s.game.trajectories.wait = s.game.trajectories.proceed = m;
    points.push_back(Measure("trajectories", m, s));
  }
  // vehicles: IC without its third vehicle, IC, IC with an eastbound car (2 + 3 trajectories)
  {
    Scenario ic = Load("ic");
    Scenario two = ic;
    two.vehicles.pop_back();
    two.sweep.clear();  // its axes name the removed vehicle
    two.game.trajectories = ic.game.trajectories;
    points.push_back(Measure("vehicles", 2, two));
    points.push_back(Measure("vehicles", 3, ic));
    if (!quick) {
      Scenario four = ic;
      VehicleDef v = ic.vehicles.back();
      v.id = 4;
      v.name = "eastbound";
      v.path = "eb_thru_0";
      v.s0_m = 25.0;
      v.speed_mps = 9.0;
      four.vehicles.push_back(v);
      points.push_back(Measure("vehicles", 4, four));
    }
  }
  // depth: decision levels 2, 3, 4 (dt_p 2 s), LT
  for (int levels = 2; levels <= (quick ? 3 : 4); ++levels) {
    Scenario s = Load("lt");
    s.game.dt_h_s = 2.0 * levels;
    points.push_back(Measure("levels", levels, s));
  }
  // k type combinations in one session against k solves from scratch (sspe, LT)
  TextTable shared_table({"k", "one_session_s", "from_scratch_s", "ratio"});
  {
    const Scenario s = Load("lt");
    const std::vector<std::vector<double>> combos = AllTypeCombinations(s.game.type_grid, 2);
    const size_t k_max = quick ? 5 : combos.size();
    std::vector<size_t> ks = {1, 5};
    if (k_max > 5) ks.push_back(k_max);
    for (size_t k : ks) {
      auto t0 = Clock::now();
      {
        const GameTree tree(s);
        SolveSession session(tree);
        for (size_t c = 0; c < k; ++c)
          SolvePlay(session, HomogeneousAssignment(s, "sspe"), combos[c], 64);
      }
      const double shared = Seconds(t0);
      t0 = Clock::now();
      for (size_t c = 0; c < k; ++c) {
        const GameTree tree(s);
        SolveSession session(tree);
        SolvePlay(session, HomogeneousAssignment(s, "sspe"), combos[c], 64);
      }
      const double scratch = Seconds(t0);
      shared_table.Row({std::to_string(k), TextTable::Num(shared), TextTable::Num(scratch),
                        TextTable::Num(scratch / shared)});
      std::fprintf(stderr, "k = %zu type combinations: one session %.3f s, from scratch %.3f s\n",
                   k, shared, scratch);
    }
  }
  // the files
  TextTable table(
      {"factor", "value", "refused", "joint_actions", "tree_s", "tree_mib", "models_s", "note"});
  for (const Point& p : points) {
    std::string note = p.note;
    for (char& c : note)
      if (c == ',' || c == '\n') c = ';';
    table.Row({p.factor, TextTable::Num(p.value), p.refused ? "1" : "0",
               std::to_string(p.joint_actions), TextTable::Num(p.tree_s),
               TextTable::Num(p.tree_mib), TextTable::Num(p.solve_s), note});
  }
  WriteFileAtomic(out + "/scaling.csv", table.str());
  WriteFileAtomic(out + "/shared_types.csv", shared_table.str());
  WritePlot(out + "/scaling_trajectories.svg", "LT", "trajectories per maneuver", points,
            "trajectories");
  WritePlot(out + "/scaling_vehicles.svg", "IC family", "vehicles", points, "vehicles");
  WritePlot(out + "/scaling_levels.svg", "LT", "decision levels", points, "levels");
  std::fprintf(stderr, "wrote %s/scaling.csv, shared_types.csv and scaling_*.svg\n", out.c_str());
  return 0;
}
