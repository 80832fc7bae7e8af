// Engine benchmarks (scripts/bench.sh). The lattice is part of each benchmark's name.
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <string>

#include "core/api/gdch.h"
#include "core/geom/footprint.h"
#include "core/io/scenario_json.h"
#include "core/model/solve_play.h"
#include "core/sim/sweep.h"
#include "core/tree/game_tree.h"
#include "core/tree/sample_gap.h"
#include "core/utility/safety_curve.h"

namespace {

using namespace gdch;

Scenario Load(const std::string& name) {
  return LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/" + name + ".json");
}

std::string Lattice(const Scenario& s) {
  return std::to_string(s.game.trajectories.wait) + "w" +
         std::to_string(s.game.trajectories.proceed) + "p";
}

// the runs of `assignments` at every combination on both cores, as `gdch solve` does (what the
// runs share solved ahead, then the runs); the number of nodes reached
int64_t SolveRuns(SolveSession& session, const std::vector<std::vector<VehicleModel>>& assignments,
                  const std::vector<std::vector<double>>& combos) {
  PrepareRuns(session, assignments, combos);
  std::vector<PlayRequest> runs;
  for (const auto& assignment : assignments)
    for (const auto& types : combos) runs.push_back({assignment, types});
  int64_t reached = 0;
  SolvePlays(session, runs, 64, 0,
             [&](size_t, PlayResult&& play) { reached += int64_t(play.nodes.size()); });
  return reached;
}

// every model's solution at every node reached, for every type combination, as `gdch solve
// --model all --types all` does
int64_t SolveAllModelsAllTypes(const GameTree& tree) {
  SolveSession session(tree);
  const auto combos = AllTypeCombinations(tree.scenario().game.type_grid, tree.vehicle_count());
  std::vector<std::vector<VehicleModel>> assignments;
  for (const std::string& model : BuiltinModels().Names())
    assignments.push_back(HomogeneousAssignment(tree.scenario(), model));
  return SolveRuns(session, assignments, combos);
}

void TreeBuild(benchmark::State& state, const std::string& name) {
  const Scenario s = Load(name);
  int64_t edges = 0;
  for (auto _ : state) {
    const GameTree tree(s);
    edges = static_cast<int64_t>(tree.estimate().total_edges);
    benchmark::DoNotOptimize(tree.edge_count(0));
  }
  state.counters["joint_actions"] = static_cast<double>(edges);
  state.counters["joint_actions_per_s"] =
      benchmark::Counter(static_cast<double>(edges), benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(Lattice(s));
}

// the process's peak resident memory so far [MiB] (run one benchmark per process, with
// --benchmark_filter, to read it as that benchmark's peak)
double PeakResidentMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// LT with a deeper or finer game: `levels` decision levels (dt_p 2 s), `per_maneuver` wait
// and proceed trajectories per node
Scenario LtVariant(int levels, int per_maneuver) {
  Scenario s = Load("lt");
  s.game.dt_h_s = s.game.dt_p_s * levels;
  s.game.trajectories.wait = s.game.trajectories.proceed = per_maneuver;
  return s;
}

void TreeAndAllModelsOf(benchmark::State& state, const Scenario& s) {
  int64_t edges = 0;
  double tree_mib = 0.0, tree_ms = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const GameTree tree(s);
    tree_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    edges = static_cast<int64_t>(tree.estimate().total_edges);
    tree_mib = static_cast<double>(tree.memory_bytes()) / (1024.0 * 1024.0);
    benchmark::DoNotOptimize(SolveAllModelsAllTypes(tree));
  }
  state.counters["joint_actions_per_s"] =
      benchmark::Counter(static_cast<double>(edges), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["tree_ms"] = tree_ms;
  state.counters["tree_MiB"] = tree_mib;
  state.counters["peak_rss_MiB"] = PeakResidentMiB();
  state.SetLabel(Lattice(s) + " " + std::to_string(std::lround(s.game.dt_h_s / s.game.dt_p_s)) + " levels");
}

void TreeAndAllModels(benchmark::State& state, const std::string& name) {
  TreeAndAllModelsOf(state, Load(name));
}

void TreeAndAllModelsLt(benchmark::State& state, int levels, int per_maneuver) {
  TreeAndAllModelsOf(state, LtVariant(levels, per_maneuver));
}

// one model for every type combination on a prebuilt tree (where the solve time goes)
void ModelAllTypes(benchmark::State& state, const std::string& name, const std::string& model) {
  const Scenario s = Load(name);
  const GameTree tree(s);
  const auto combos = AllTypeCombinations(s.game.type_grid, tree.vehicle_count());
  const std::vector<VehicleModel> assignment = HomogeneousAssignment(s, model);
  for (auto _ : state) {
    SolveSession session(tree);
    benchmark::DoNotOptimize(SolveRuns(session, {assignment}, combos));
  }
  state.SetLabel(Lattice(s) + " " + std::to_string(combos.size()) + " types");
}

void CriticalScenarioSweep(benchmark::State& state) {
  std::vector<std::pair<std::string, Scenario>> scenarios = {
      {"ic", Load("ic")}, {"mbi", Load("mbi")}, {"pp", Load("pp")}};
  SweepOptions o;
  o.threads = 2;
  int64_t rows = 0;
  for (auto _ : state)
    rows = static_cast<int64_t>(RunSweep(PlanSweep(scenarios, o), o, nullptr, nullptr).size());
  state.counters["rollouts"] = static_cast<double>(rows);
  state.counters["peak_rss_MiB"] = PeakResidentMiB();
}

// the inner loop: exact footprint gaps over paired samples, against the machine's arithmetic
void FootprintGapKernel(benchmark::State& state) {
  std::vector<TrajectorySample> a(20), b(20);
  for (int k = 0; k < 20; ++k) {
    a[k] = {0.1 * k, 0, 0, 0, 1.0 * k, 0.0, 0.0};
    b[k] = {0.1 * k, 0, 0, 0, 30.0 - 0.5 * k, 3.0 + 0.1 * k, 1.0};
  }
  VehicleDef v;
  for (auto _ : state) benchmark::DoNotOptimize(MinGapOverSamples(a, v, b, v).gap);
  state.counters["gap_samples_per_s"] =
      benchmark::Counter(20.0, benchmark::Counter::kIsIterationInvariantRate);
}

// the tree's kernel on packed samples: chunk bounds first, exact distances only where they can
// matter; a pair that comes close (the same input as FootprintGapKernel: the exact path) and
// one 50 m away (bounded out)
void BoundedGapKernel(benchmark::State& state, double offset_m) {
  std::vector<TrajectorySample> a(20), b(20);
  for (int k = 0; k < 20; ++k) {
    a[k] = {0.1 * k, 0, 0, 0, 1.0 * k, 0.0, 0.0};
    b[k] = {0.1 * k, 0, 0, 0, 30.0 - 0.5 * k, offset_m + 0.1 * k, 1.0};
  }
  PackedSamples pa, pb;
  pa.Add(a);
  pb.Add(b);
  VehicleDef v;
  const double far = SafetyCurve().SaturationDistance(), radii = CircumRadii(v, v);
  for (auto _ : state)
    benchmark::DoNotOptimize(MinGapPacked(pa, 0, v, pb, 0, v, far, false, radii).exact.gap);
  state.counters["gap_samples_per_s"] =
      benchmark::Counter(20.0, benchmark::Counter::kIsIterationInvariantRate);
}

void ExactRectangleGap(benchmark::State& state) {
  Footprint a{Vec2(0, 0), 0.3, 4.5, 1.8}, b{Vec2(6, 2), 1.2, 4.5, 1.8};
  for (auto _ : state) {
    b.centre.x() += 1e-9;
    benchmark::DoNotOptimize(FootprintGap(a, b));
  }
  state.counters["gaps_per_s"] =
      benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}

// the simple bound: a plain loop over centre distances (what the arithmetic allows)
void CentreDistanceBound(benchmark::State& state) {
  std::vector<float> ax(262144 * 20), ay(ax.size()), bx(ax.size()), by(ax.size());
  for (size_t k = 0; k < ax.size(); ++k) {
    ax[k] = static_cast<float>(k % 97);
    ay[k] = static_cast<float>(k % 89);
    bx[k] = static_cast<float>(k % 83);
    by[k] = static_cast<float>(k % 79);
  }
  for (auto _ : state) {
    float best = 1e30f;
    for (size_t k = 0; k < ax.size(); ++k) {
      const float dx = ax[k] - bx[k], dy = ay[k] - by[k];
      best = std::min(best, dx * dx + dy * dy);
    }
    benchmark::DoNotOptimize(best);
  }
  state.counters["distances_per_s"] = benchmark::Counter(
      static_cast<double>(ax.size()), benchmark::Counter::kIsIterationInvariantRate);
}

// the public API's solve for every model and type combination on a prebuilt tree, one call
// each, one after another (what a Python loop over gdch.solve does; bench/python_solve.py
// times that loop against this one): a fresh Game per iteration, its build not timed
void ApiSolveLoop(benchmark::State& state) {
  const Scenario s = Load("lt");
  const auto combos = AllTypeCombinations(s.game.type_grid, static_cast<int>(s.vehicles.size()));
  const std::vector<std::string> models = ModelNames();
  int64_t reached = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Game game(s, "lt");
    state.ResumeTiming();
    reached = 0;
    for (const std::string& m : models)
      for (const auto& types : combos) reached += static_cast<int64_t>(game.Solve(m, types).nodes.size());
    benchmark::DoNotOptimize(reached);
  }
  state.counters["reached_nodes"] = static_cast<double>(reached);
}

}  // namespace

BENCHMARK_CAPTURE(TreeBuild, lt_2veh_4w4p, std::string("lt"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(TreeBuild, ic_3veh_2w3p, std::string("ic"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(TreeAndAllModels, lt_2veh_4w4p_25types, std::string("lt"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(TreeAndAllModels, ic_3veh_2w3p_125types, std::string("ic"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(TreeAndAllModelsLt, lt_2veh_4w4p_4levels_25types, 4, 4)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(TreeAndAllModelsLt, lt_2veh_8w8p_25types, 3, 8)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
// one ModelAllTypes benchmark per registered model and tree, named <tree>_<model>
const bool kModelBenchmarksRegistered = [] {
  for (const std::string tree : {"lt", "ic"}) {
    for (const std::string& model : gdch::BuiltinModels().Names()) {
      auto* b = benchmark::RegisterBenchmark(("ModelAllTypes/" + tree + "_" + model).c_str(),
                                             ModelAllTypes, tree, model);
      b->Unit(benchmark::kMillisecond);
      if (tree == "ic") b->Iterations(1);  // seconds each
    }
  }
  return true;
}();
BENCHMARK(ApiSolveLoop)->Unit(benchmark::kMillisecond);
BENCHMARK(CriticalScenarioSweep)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(FootprintGapKernel);
BENCHMARK_CAPTURE(BoundedGapKernel, near_pair, 3.0);
BENCHMARK_CAPTURE(BoundedGapKernel, pair_50m_apart, 50.0);
BENCHMARK(ExactRectangleGap);
BENCHMARK(CentreDistanceBound)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
