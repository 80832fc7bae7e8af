// Sweeps from Python: every initial state x type combination x model of critical scenarios,
// their tidy tables (the files gdch sweep writes, byte for byte), shards and their merge.
#include "python/src/opaque.h"

#include <pybind11/stl.h>

#include <atomic>
#include <mutex>

#include "core/api/gdch.h"
#include "core/io/sweep_files.h"
#include "core/model/model_spec.h"
#include "python/src/arguments.h"
#include "python/src/bindings.h"
#include "python/src/interruptible.h"

namespace gdch::python {

namespace {

struct PySweep {
  std::vector<SweepRow> rows;
  bool interrupted = false;
};

SweepOptions ParseSweepOptions(const std::vector<std::pair<std::string, Scenario>>& scenarios,
                               const std::vector<std::string>& models, const std::vector<double>& types,
                               const std::string& population, const std::vector<double>& speeds, int threads,
                               uint64_t seed, const std::string& mode, int samples, int64_t max_outcomes,
                               const std::string& play, const std::vector<int>& shard, bool trajectories) {
  SweepOptions o;
  o.trajectories = trajectories;
  if (!models.empty()) {
    const ModelRegistry registry = BuiltinModels();
    for (const std::string& m : models) ParseModelSpec(m, registry, "models");
    o.models = models;
  }
  if (population != "homogeneous" && population != "mixed" && population != "both")
    throw InputError("population", "expected \"homogeneous\", \"mixed\" or \"both\", got \"" + population + "\"");
  o.homogeneous = population != "mixed";
  o.mixed = population != "homogeneous";
  if (!types.empty()) {
    o.all_types = false;
    o.types = types;
    for (const auto& [name, s] : scenarios)
      if (s.vehicles.size() != types.size())
        throw InputError("types", name + " has " + std::to_string(s.vehicles.size()) + " vehicles, got " +
                                      std::to_string(types.size()) + " types");
    for (double t : types)
      if (!(t >= -1 && t <= 1)) throw InputError("types", "expected types in [-1, 1]");
  }
  if (!speeds.empty()) {
    if (speeds.size() != 3 || !(speeds[0] >= 0 && speeds[1] >= speeds[0] && speeds[2] >= 1) ||
        speeds[2] != static_cast<int>(speeds[2]))
      throw InputError("speeds", "expected (lo, hi, n) with 0 <= lo <= hi and a whole n >= 1");
    o.speeds = RangeAxis("", speeds[0], speeds[1], static_cast<int>(speeds[2]));
  }
  if (!shard.empty()) {
    if (shard.size() != 2 || shard[1] < 1 || shard[0] < 1 || shard[0] > shard[1])
      throw InputError("shard", "expected (k, n) with 1 <= k <= n");
    o.shard_index = shard[0] - 1;
    o.shard_count = shard[1];
  }
  if (threads < 1) throw InputError("threads", "expected at least 1");
  o.threads = threads;
  o.rollout = ParseRolloutOptions(mode, samples, seed, play, max_outcomes);
  return o;
}

}  // namespace

void BindSweep(py::module_& m) {
  py::class_<PySweep>(m, "SweepResult", "A sweep's rollouts: its tables as gdch sweep writes them.")
      .def("__len__", [](const PySweep& s) { return s.rows.size(); })
      .def_readonly("interrupted", &PySweep::interrupted, "True when Ctrl-C stopped it (the rows finished are kept).")
      .def("runs_csv", [](const PySweep& s) { return RunsCsv(s.rows); }, "runs.csv: one row per rollout.")
      .def("vehicles_csv", [](const PySweep& s) { return RunVehiclesCsv(s.rows); }, "runs_vehicles.csv: per rollout and vehicle.")
      .def("state_values_csv", [](const PySweep& s) { return StateValuesCsv(s.rows); }, "state_values.csv: per swept field.")
      .def("summary_csv", [](const PySweep& s) { return SummaryCsv(Summarize(s.rows)); }, "summary.csv: per scenario and population.")
      .def("summary_json", [](const PySweep& s) { return SummaryJson(Summarize(s.rows)); })
      .def("trajectories_csv", [](const PySweep& s) { return SweepTrajectoriesCsv(s.rows); },
           "trajectories.csv: each rollout's most probable outcome's motion (a sweep run with trajectories=True).")
      .def("states_csv", [](const PySweep& s) { return StatesCsv(SummarizeStates(s.rows)); }, "states.csv: per initial state.")
      .def("write", [](const PySweep& s, const std::string& folder) { WriteSweep(folder, s.rows); }, py::arg("folder"),
           "Writes the six files of gdch sweep into folder (created).");
  m.def("_sweep", [](const std::vector<std::pair<std::string, Scenario>>& scenarios, const std::vector<std::string>& models,
                     const std::vector<double>& types, const std::string& population, const std::vector<double>& speeds,
                     int threads, uint64_t seed, const std::string& mode, int samples, int64_t max_outcomes,
                     const std::string& play, const std::vector<int>& shard, bool trajectories) {
    const SweepOptions o = ParseSweepOptions(scenarios, models, types, population, speeds, threads, seed, mode, samples,
                                             max_outcomes, play, shard, trajectories);
    for (const auto& [name, s] : scenarios) ValidateScenario(s, name);
    PySweep out;
    std::atomic<bool> cancel{false};
    RunInterruptible([&] { out.rows = Sweep(scenarios, o, {}, &cancel); }, &cancel, &out.interrupted);
    return out;
  });
  m.def("_merge", [](const std::vector<std::string>& folders) {
    PySweep out;
    py::gil_scoped_release release;
    out.rows = MergeSweeps(folders);
    return out;
  });
}

}  // namespace gdch::python
