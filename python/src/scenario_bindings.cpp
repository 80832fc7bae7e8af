// Scenarios from Python: read, edited field by field (or by JSON pointer), checked, saved.
#include "python/src/opaque.h"

#include <pybind11/stl.h>
#include <pybind11/stl_bind.h>

#include "core/api/gdch.h"
#include "core/scenario/scenario_fields.h"
#include "python/src/bindings.h"

namespace gdch::python {

namespace {

std::string VehicleRepr(const VehicleDef& v) {
  return "<gdch.Vehicle V" + std::to_string(v.id) + (v.name.empty() ? "" : " " + v.name) + " on " + v.path +
         ", " + v.model + ", gamma " + std::to_string(v.gamma).substr(0, 5) + ">";
}

void BindVehicle(py::module_& m) {
  py::class_<VehicleDef>(m, "Vehicle", "One vehicle of a scenario (edits reach the scenario it belongs to).")
      .def(py::init<>())
      .def_readwrite("id", &VehicleDef::id, "Unique id; also the tie-break key between vehicles.")
      .def_readwrite("name", &VehicleDef::name)
      .def_readwrite("path", &VehicleDef::path, "Id of its reference path in the road.")
      .def_readwrite("s0_m", &VehicleDef::s0_m, "Initial arc position of the footprint centre along the path [m].")
      .def_readwrite("speed_mps", &VehicleDef::speed_mps, "Initial speed [m/s], >= 0.")
      .def_readwrite("accel_mps2", &VehicleDef::accel_mps2, "Initial longitudinal acceleration [m/s^2].")
      .def_readwrite("length_m", &VehicleDef::length_m, "Footprint length [m].")
      .def_readwrite("width_m", &VehicleDef::width_m, "Footprint width [m].")
      .def_readwrite("model", &VehicleDef::model, "Behaviour model name (gdch.models()).")
      .def_readwrite("gamma", &VehicleDef::gamma, "Safety aspiration (type) in [-1, 1].")
      .def_readwrite("options", &VehicleDef::options, "The model's options by name (a copy; assign a dict to change).")
      .def("__repr__", &VehicleRepr);
  py::bind_vector<std::vector<VehicleDef>>(m, "VehicleList", "A scenario's vehicles, in scenario order.")
      .def("__repr__", [](const std::vector<VehicleDef>& vs) {
        std::string out = "[";
        for (const VehicleDef& v : vs) out += (out.size() > 1 ? ", " : "") + VehicleRepr(v);
        return out + "]";
      });
}

void BindGameSettings(py::module_& m) {
  py::class_<GameSettings>(m, "GameSettings", "The game's timing, type grid, lattice and budget.")
      .def_readwrite("dt_p_s", &GameSettings::dt_p_s, "Decision period [s].")
      .def_readwrite("dt_h_s", &GameSettings::dt_h_s, "Horizon [s]; levels = dt_h_s / dt_p_s.")
      .def_readwrite("sample_dt_s", &GameSettings::sample_dt_s, "Trajectory sample spacing [s].")
      .def_readwrite("discount", &GameSettings::discount, "Discount of later levels' utilities.")
      .def_readwrite("type_grid", &GameSettings::type_grid, "The types (gamma) models reason over (a copy; assign a list).")
      .def_readwrite("crash_gap_m", &GameSettings::crash_gap_m, "Footprint gap below which two vehicles crash [m].")
      .def_readwrite("memory_budget_mib", &GameSettings::memory_budget_mib, "Largest tree built [MiB].")
      .def_property(
          "wait_trajectories", [](const GameSettings& g) { return g.trajectories.wait; },
          [](GameSettings& g, int n) { g.trajectories.wait = n; }, "Wait trajectories per vehicle and node.")
      .def_property(
          "proceed_trajectories", [](const GameSettings& g) { return g.trajectories.proceed; },
          [](GameSettings& g, int n) { g.trajectories.proceed = n; }, "Proceed trajectories per vehicle and node.");
}

// a field's error, located at its pointer unless the message names it already
InputError FieldError(const std::string& pointer, const std::string& error) {
  return InputError(error.find(pointer) == std::string::npos ? pointer : "", error);
}

// a numeric field by JSON pointer: ValueError naming the field and its range
double GetField(const Scenario& s, const std::string& pointer) {
  double value = 0.0;
  std::string error;
  if (!GetNumericField(s, pointer, &value, &error)) throw FieldError(pointer, error);
  return value;
}

void SetField(Scenario& s, const std::string& pointer, double value) {
  std::string error;
  if (!SetNumericField(s, pointer, value, &error)) throw FieldError(pointer, error);
}

void BindScenarioClass(py::module_& m) {
  py::class_<Scenario>(m, "Scenario", "A scenario: road, vehicles, game settings, success condition, sweep.")
      .def_readwrite("name", &Scenario::name)
      .def_readwrite("description", &Scenario::description)
      .def_readwrite("vehicles", &Scenario::vehicles, "The vehicles (edit in place: s.vehicles[0].speed_mps = 9).")
      .def_readwrite("game", &Scenario::game, "The game settings (edit in place).")
      .def_property_readonly("observed", [](const Scenario& s) { return s.observed.has_value(); },
                             "True for a naturalistic game (observed tracks and maneuvers).")
      .def_property_readonly("source", [](const Scenario& s) { return s.observed ? s.observed->source : std::string(); },
                             "A naturalistic game's recording and tracks (\"\" otherwise).")
      .def_property_readonly("path_ids", [](const Scenario& s) {
        std::vector<std::string> ids;
        for (const PathDef& p : s.road.paths) ids.push_back(p.id);
        return ids;
      }, "The road's path ids.")
      .def_property_readonly("lane_ids", [](const Scenario& s) {
        std::vector<std::string> ids;
        for (const Lane& l : s.road.lanes) ids.push_back(l.id);
        return ids;
      }, "The road's lane ids.")
      .def("get", &GetField, py::arg("pointer"),
           "A numeric field by JSON pointer (\"/vehicles/0/speed_mps\", \"/game/discount\"); ValueError for no such field.")
      .def("set", &SetField, py::arg("pointer"), py::arg("value"),
           "Sets a numeric field by JSON pointer; ValueError naming the field's range when out of it.")
      .def("to_json", &ScenarioJson, "The scenario as the JSON text of a file.")
      .def("save", &SaveScenario, py::arg("path"), "Writes the scenario file (what gdch new writes).")
      .def("validate", [](const Scenario& s, const std::string& source) { ValidateScenario(s, source); },
           py::arg("source") = "scenario", "Checks the scenario as a file is checked; ValueError \"SOURCE: /pointer: message\".")
      .def("copy", [](const Scenario& s) { return Scenario(s); }, "An independent copy.")
      .def("__copy__", [](const Scenario& s) { return Scenario(s); })
      .def("__deepcopy__", [](const Scenario& s, py::dict) { return Scenario(s); })
      .def("__repr__", [](const Scenario& s) {
        return "<gdch.Scenario " + s.name + ": " + std::to_string(s.vehicles.size()) + " vehicles>";
      });
}

}  // namespace

void BindScenario(py::module_& m) {
  BindVehicle(m);
  BindGameSettings(m);
  BindScenarioClass(m);
  m.def("load_scenario", &LoadScenario, py::arg("path"),
        "Reads and checks a scenario file; ValueError \"PATH: /pointer: message\".");
  m.def("parse_scenario", &ParseScenario, py::arg("json_text"), py::arg("source") = "<string>",
        "Parses and checks scenario JSON text; ValueError \"SOURCE: /pointer: message\".");
  m.def("models", &ModelNames, "The built-in models' names.");
  m.def("settable_vehicle_fields", &SettableVehicleFields, "A vehicle's numeric fields Scenario.set takes.");
  m.def("settable_game_fields", &SettableGameFields, "The game's numeric fields Scenario.set takes.");
}

}  // namespace gdch::python
