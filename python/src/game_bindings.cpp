// A scenario's game from Python: the tree (gdch.tree), every vehicle's solutions and beliefs
// along the played branches (gdch.solve), and rollouts with their motion (gdch.simulate).
#include "python/src/opaque.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "core/api/gdch.h"
#include "core/io/trajectories_csv.h"
#include "core/traj/trajectory_name.h"
#include "python/src/arguments.h"
#include "python/src/bindings.h"
#include "python/src/interruptible.h"
#include "python/src/py_tree.h"

namespace gdch::python {

namespace {

// [SECTION] results held by the tree they came from

struct PySolution {
  int vehicle = 0;
  std::vector<int> trajectories;
  std::vector<double> probabilities;
  bool mixed = false;
  std::vector<std::string> names;
};

struct PyBelief {
  int observer = 0, about = 0;
  std::vector<std::string> models;
  std::vector<uint64_t> masks;
  std::vector<double> type_grid;
  bool reset = false;
};

struct SolveData {
  TreePtr tree;
  PlayResult play;
};

struct PyNode {
  std::shared_ptr<const SolveData> data;
  size_t index = 0;
  const ReachedNode& at() const { return data->play.nodes[index]; }
};

struct PySolve {
  std::shared_ptr<const SolveData> data;
};

struct PySimulation {
  TreePtr tree;
  SimulationResult result;
  std::string model;
};

struct PyOutcome {
  std::shared_ptr<const PySimulation> sim;
  size_t index = 0;
  const RolloutOutcome& at() const { return sim->result.outcomes[index]; }
};

std::vector<PySolution> Solutions(const PyNode& n) {
  const GameTree& tree = n.data->tree->game.tree();
  std::vector<PySolution> out;
  for (size_t i = 0; i < n.at().solutions.size(); ++i) {
    const Solution& s = n.at().solutions[i];
    PySolution p{static_cast<int>(i), s.trajectories, s.probabilities, s.mixed, {}};
    for (int t : s.trajectories)
      p.names.push_back(TrajectoryName(tree.lattice(static_cast<int>(i)).trajectories()[static_cast<size_t>(t)], t));
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<std::vector<PyBelief>> Beliefs(const PyNode& n) {
  const std::vector<double>& grid = n.data->tree->game.scenario().game.type_grid;
  std::vector<std::vector<PyBelief>> out;
  for (size_t i = 0; i < n.at().beliefs.size(); ++i) {
    out.emplace_back();
    for (const VehicleBelief& b : n.at().beliefs[i].about)
      out.back().push_back({static_cast<int>(i), b.vehicle, b.models, b.masks, grid, b.reset});
  }
  return out;
}

// a belief's cells as a (models, types) bool array
py::array_t<bool> Consistent(const PyBelief& b) {
  py::array_t<bool> a({b.masks.size(), b.type_grid.size()});
  auto v = a.mutable_unchecked<2>();
  for (size_t m = 0; m < b.masks.size(); ++m)
    for (size_t g = 0; g < b.type_grid.size(); ++g) v(m, g) = (b.masks[m] >> g) & 1u;
  return a;
}

// an outcome's motion of vehicle i: (samples, 5) float64 columns t_s, x_m, y_m, heading_rad, speed_mps
py::array_t<double> Motion(const PyOutcome& o, int vehicle) {
  const GameTree& tree = o.sim->tree->game.tree();
  if (vehicle < 0 || vehicle >= tree.vehicle_count())
    throw InputError("vehicle", "expected a vehicle index 0 to " + std::to_string(tree.vehicle_count() - 1));
  const std::vector<TrackSample> motion = OutcomeMotion(tree, o.at(), vehicle);
  py::array_t<double> a({motion.size(), size_t{5}});
  auto v = a.mutable_unchecked<2>();
  for (size_t k = 0; k < motion.size(); ++k) {
    v(k, 0) = motion[k].t_s;
    v(k, 1) = motion[k].x_m;
    v(k, 2) = motion[k].y_m;
    v(k, 3) = motion[k].heading_rad;
    v(k, 4) = motion[k].speed_mps;
  }
  return a;
}

// [SECTION] the classes

void BindTree(py::module_& m) {
  py::class_<PyTree, TreePtr>(m, "Tree", "A scenario's game tree and the solve session its calls share.")
      .def_property_readonly("scenario", [](const PyTree& t) { return t.game.scenario(); }, "The scenario (a copy).")
      .def_property_readonly("levels", [](const PyTree& t) { return t.game.tree().levels(); }, "Decision levels.")
      .def_property_readonly("vehicle_count", [](const PyTree& t) { return t.game.tree().vehicle_count(); })
      .def_property_readonly("build_seconds", [](const PyTree& t) { return t.game.tree().build_seconds(); },
                             "Time the tree took to build [s].")
      .def_property_readonly("memory_bytes", [](const PyTree& t) { return t.game.tree().memory_bytes(); },
                             "Memory of the tree's arrays [bytes].")
      .def("node_count", [](const PyTree& t, int level) { return t.game.tree().node_count(level); }, py::arg("level"),
           "Joint nodes at a decision level.")
      .def("edge_count", [](const PyTree& t, int level) { return t.game.tree().edge_count(level); }, py::arg("level"),
           "Joint actions at a decision level.")
      .def_property_readonly("sizes", [](const PyTree& t) {
        py::list out;
        for (int k = 0; k < t.game.tree().levels(); ++k) {
          py::dict d;
          d["level"] = k;
          d["nodes"] = t.game.tree().node_count(k);
          d["joint_actions"] = t.game.tree().edge_count(k);
          out.append(d);
        }
        return out;
      }, "Per level: nodes and joint actions (what gdch tree prints).")
      .def("trajectory_name", [](const PyTree& t, int vehicle, int trajectory) {
        const auto& ts = t.game.tree().lattice(vehicle).trajectories();
        if (trajectory < 0 || trajectory >= static_cast<int>(ts.size())) throw InputError("trajectory", "no such trajectory");
        return TrajectoryName(ts[static_cast<size_t>(trajectory)], trajectory);
      }, py::arg("vehicle"), py::arg("trajectory"), "A trajectory's name, as every gdch output writes it (P5.5#403).")
      .def("__repr__", [](const PyTree& t) {
        return "<gdch.Tree " + t.game.scenario().name + ": " + std::to_string(t.game.tree().levels()) + " levels, " +
               std::to_string(t.game.tree().edge_count(t.game.tree().levels() - 1)) + " joint actions at the last>";
      });
}

void BindSolveResults(py::module_& m) {
  py::class_<PySolution>(m, "Solution", "What one vehicle's model chose at a node.")
      .def_readonly("vehicle", &PySolution::vehicle, "The vehicle's index.")
      .def_readonly("trajectories", &PySolution::trajectories, "Lattice-wide trajectory indices.")
      .def_readonly("probabilities", &PySolution::probabilities, "One per trajectory (uniform over a set).")
      .def_readonly("mixed", &PySolution::mixed, "True for a distribution (QLk).")
      .def_readonly("names", &PySolution::names, "The trajectories' names (W#401, P5.5#403).");
  py::class_<PyBelief>(m, "Belief", "What a belief-forming vehicle (l1, robust) believes about another at a node.")
      .def_readonly("observer", &PyBelief::observer, "The believing vehicle's index.")
      .def_readonly("about", &PyBelief::about, "The index of the vehicle believed about.")
      .def_readonly("models", &PyBelief::models, "The cells' models (rows of consistent).")
      .def_readonly("type_grid", &PyBelief::type_grid, "The types (columns of consistent).")
      .def_readonly("reset", &PyBelief::reset, "True when nothing stayed consistent and the belief was reset.")
      .def_property_readonly("consistent", &Consistent, "bool array (models, types): the cells consistent with the history.");
  py::class_<PyNode>(m, "Node", "A node reached along the played branches.")
      .def_property_readonly("level", [](const PyNode& n) { return n.at().level; })
      .def_property_readonly("node", [](const PyNode& n) { return n.at().node; }, "The joint node within the level.")
      .def_property_readonly("solutions", &Solutions, "Per vehicle, its solution.")
      .def_property_readonly("beliefs", &Beliefs, "Per vehicle, its beliefs about the others (empty for non-belief models).");
  py::class_<PySolve>(m, "SolveResult", "Every vehicle's solution and beliefs at each node reached from the root.")
      .def_property_readonly("truncated", [](const PySolve& s) { return s.data->play.truncated; },
                             "True when max_nodes cut the exploration short.")
      .def("__len__", [](const PySolve& s) { return s.data->play.nodes.size(); })
      .def("__getitem__", [](const PySolve& s, size_t k) {
        if (k >= s.data->play.nodes.size()) throw py::index_error();
        return PyNode{s.data, k};
      })
      .def_property_readonly("nodes", [](const PySolve& s) {
        std::vector<PyNode> out;
        for (size_t k = 0; k < s.data->play.nodes.size(); ++k) out.push_back({s.data, k});
        return out;
      }, "The reached nodes, breadth first (the root first).")
      .def("find", [](const PySolve& s, int level, int64_t node) -> py::object {
        for (size_t k = 0; k < s.data->play.nodes.size(); ++k)
          if (s.data->play.nodes[k].level == level && s.data->play.nodes[k].node == node) return py::cast(PyNode{s.data, k});
        return py::none();
      }, py::arg("level"), py::arg("node"), "The reached node (level, node), or None.");
}

void BindSimulation(py::module_& m) {
  py::class_<PyOutcome>(m, "Outcome", "One played path through the tree.")
      .def_property_readonly("weight", [](const PyOutcome& o) { return o.at().weight; }, "Its probability (or 1/samples).")
      .def_property_readonly("crash", [](const PyOutcome& o) { return o.at().crash; })
      .def_property_readonly("crash_time_s", [](const PyOutcome& o) { return o.at().crash_time_s; }, "First crash [s].")
      .def_property_readonly("crash_vehicles", [](const PyOutcome& o) -> py::object {
        if (!o.at().crash) return py::none();
        const auto& v = o.sim->tree->game.scenario().vehicles;
        return py::make_tuple(v[static_cast<size_t>(o.at().crash_a)].id, v[static_cast<size_t>(o.at().crash_b)].id);
      }, "The ids of the first crash's vehicles, or None.")
      .def_property_readonly("min_gap_m", [](const PyOutcome& o) { return o.at().min_gap_m; },
                             "Smallest footprint gap between any two vehicles [m].")
      .def_property_readonly("success", [](const PyOutcome& o) { return o.at().success; })
      .def_property_readonly("nodes", [](const PyOutcome& o) { return o.at().nodes; },
                             "The joint node at every level (SolveResult.find(level, node) gives its solutions and beliefs).")
      .def_property_readonly("actions", [](const PyOutcome& o) { return o.at().actions; },
                             "The joint action played at every level.")
      .def_property_readonly("maneuvers", [](const PyOutcome& o) {
        py::dict d;
        const auto& v = o.sim->tree->game.scenario().vehicles;
        for (size_t i = 0; i < o.at().maneuvers.size(); ++i) {
          std::string text;
          for (Maneuver x : o.at().maneuvers[i]) text += x == Maneuver::kWait ? 'W' : 'P';
          d[py::int_(v[i].id)] = text;
        }
        return d;
      }, "Vehicle id -> its maneuvers, one letter per level (\"WPP\").")
      .def("motion", &Motion, py::arg("vehicle"),
           "Vehicle (index) motion: float64 array (samples, 5) of t_s, x_m, y_m, heading_rad, speed_mps.")
      .def_property_readonly("trajectories", [](const PyOutcome& o) {
        py::dict d;
        const auto& v = o.sim->tree->game.scenario().vehicles;
        for (size_t i = 0; i < v.size(); ++i) d[py::int_(v[i].id)] = Motion(o, static_cast<int>(i));
        return d;
      }, "Vehicle id -> its motion (see motion).");
  py::class_<PySimulation, std::shared_ptr<PySimulation>>(m, "Simulation", "The outcomes of one rollout.")
      .def_property_readonly("mode", [](const PySimulation& s) {
        return s.result.mode == ChoiceMode::kEnumerate ? "enumerated" : "sampled";
      })
      .def_property_readonly("fell_back", [](const PySimulation& s) { return s.result.fell_back; },
                             "True when enumeration exceeded max_outcomes and sampling was used.")
      .def_property_readonly("success_probability", [](const PySimulation& s) { return s.result.success_probability; })
      .def_property_readonly("crash_probability", [](const PySimulation& s) { return s.result.crash_probability; })
      .def_property_readonly("expected_min_gap_m", [](const PySimulation& s) { return s.result.expected_min_gap_m; })
      .def_property_readonly("min_gap_m", [](const PySimulation& s) { return s.result.min_gap_m; })
      .def_property_readonly("most_probable", [](const PySimulation& s) { return s.result.most_probable; },
                             "The index of the most probable outcome.")
      .def_property_readonly("outcomes", [](const std::shared_ptr<PySimulation>& s) {
        std::vector<PyOutcome> out;
        for (size_t k = 0; k < s->result.outcomes.size(); ++k) out.push_back({s, k});
        return out;
      })
      .def("trajectories_csv", [](const PySimulation& s, bool all_outcomes, const std::string& label) {
        return TrajectoriesCsv(s.tree->game.tree(), s.result, all_outcomes ? OutcomeSelection::kAll : OutcomeSelection::kMostProbable,
                               label.empty() ? s.tree->game.scenario().name : label);
      }, py::arg("all_outcomes") = false, py::arg("label") = "",
         "The tidy motion table gdch simulate --trajectories writes (label: the scenario column, default its name).");
}

}  // namespace

void BindGame(py::module_& m) {
  BindTree(m);
  BindSolveResults(m);
  BindSimulation(m);
  m.def("tree", [](const Scenario& s, int threads, const std::string& source) {
    TreePtr tree;
    std::atomic<bool> cancel{false};
    // Ctrl-C abandons the build: the next progress report throws (KeyboardInterrupt follows)
    const auto progress = [&](double) {
      if (cancel.load()) throw std::runtime_error("the tree's build was interrupted");
    };
    RunInterruptible([&] { tree = std::make_shared<PyTree>(s, source, threads, progress); }, &cancel);
    return tree;
  }, py::arg("scenario"), py::arg("threads") = 0, py::arg("source") = "scenario",
     "Checks the scenario and builds its game tree (threads: 0 one per core). ValueError \"SOURCE: /pointer: message\"; "
     "gdch.ResourceError over game.memory_budget_mib. Ctrl-C abandons the build (KeyboardInterrupt).");
  m.def("solve", [](const TreePtr& tree, const std::string& model, const std::vector<double>& types, size_t max_nodes) {
    auto data = std::make_shared<SolveData>();
    data->tree = tree;
    {
      py::gil_scoped_release release;
      const std::lock_guard<std::mutex> hold(tree->lock);
      data->play = tree->game.Solve(model, types, max_nodes);
    }
    return PySolve{data};
  }, py::arg("tree"), py::arg("model") = "", py::arg("types") = std::vector<double>{}, py::arg("max_nodes") = 10000,
     "Every vehicle's solution and beliefs at the nodes reached from the root when each plays its solution. "
     "model: \"\" each vehicle its own, else every vehicle this one (\"qlk:lambda=0.5\" with options); "
     "types: one per vehicle, default the file's.");
  m.def("simulate", [](const TreePtr& tree, const std::string& model, const std::vector<double>& types,
                       const std::string& mode, int samples, uint64_t seed, const std::string& play, int64_t max_outcomes) {
    auto sim = std::make_shared<PySimulation>();
    sim->tree = tree;
    sim->model = model;
    const RolloutOptions options = ParseRolloutOptions(mode, samples, seed, play, max_outcomes);
    {
      py::gil_scoped_release release;
      const std::lock_guard<std::mutex> hold(tree->lock);
      sim->result = tree->game.Simulate(model, types, options);
    }
    return sim;
  }, py::arg("tree"), py::arg("model") = "", py::arg("types") = std::vector<double>{}, py::arg("mode") = "enumerate",
     py::arg("samples") = 200, py::arg("seed") = 1, py::arg("play") = "uniform", py::arg("max_outcomes") = 20000,
     "The game played forward (gdch simulate): outcomes with weights, motion, crash and success probabilities.");
}

}  // namespace gdch::python
