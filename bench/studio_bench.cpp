// The studio's frame (building the whole UI and its draw lists, no GL), an edit replayed
// through AppState until its solution is current, and the match rate and the population
// estimate over synthetic games, and the trees of a match's games.
// Lattices are in the names.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <imgui.h>

#include "app/studio/app_state.h"
#include "app/studio/studio_ui.h"
#include "core/data/game_extraction.h"
#include "core/data/match_rate.h"
#include "core/data/population_estimate.h"
#include "core/model/model_spec.h"
#include "core/data/synthetic_traffic.h"
#include "core/io/scenario_json.h"
#include "core/tree/game_tree.h"

namespace {

using namespace gdch;

// one studio frame on a solved scenario, every candidate trajectory at the node shown
void StudioFrame(benchmark::State& bench, const std::string& name) {
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(1400, 900);
  io.DeltaTime = 1.0f / 60.0f;
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  studio::Studio studio(
      LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/" + name + ".json"));
  studio.state.StartSolve();
  studio.state.solve_job().Wait();
  if (!studio.state.Solved())
    bench.SkipWithError(("solve failed: " + studio.state.solve_job().error()).c_str());
  studio.show_candidates = true;
  size_t vertices = 0;
  for (auto _ : bench) {
    ImGui::NewFrame();
    studio.Frame();
    ImGui::Render();
    vertices = static_cast<size_t>(ImGui::GetDrawData()->TotalVtxCount);
  }
  bench.counters["vertices"] = static_cast<double>(vertices);
  ImGui::DestroyContext();
}
BENCHMARK_CAPTURE(StudioFrame, ic_3veh_2w3p, std::string("ic"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(StudioFrame, lt_2veh_4w4p, std::string("lt"))->Unit(benchmark::kMillisecond);

// an edit replayed through AppState: a vehicle dragged 0.5 m along its path (back and forth,
// so every iteration solves a changed document), then the wait until the picture's solution
// is current again; `model` empty plays the scenario's models
void StudioEdit(benchmark::State& bench, const std::string& name, const std::string& model,
                bool compare_models) {
  studio::AppState state(
      LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/" + name + ".json"));
  state.cursor.model = model;
  state.cursor.compare_models = compare_models;
  state.StartSolve();
  state.solve_job().Wait();
  const double s0 = state.scenario().vehicles[0].s0_m;
  int edits = 0;
  for (auto _ : bench) {
    const std::string error = state.MoveVehicle(0, s0 + ((++edits % 2) ? 0.5 : 0.0));
    if (!error.empty()) bench.SkipWithError(error.c_str());
    state.StartSolve();
    state.solve_job().Wait();
    if (!state.Solved()) bench.SkipWithError(("solve failed: " + state.solve_job().error()).c_str());
  }
}
BENCHMARK_CAPTURE(StudioEdit, ic_scenario_models, std::string("ic"), std::string(""), false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(StudioEdit, ic_robust, std::string("ic"), std::string("robust"), false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(StudioEdit, ic_compare_models, std::string("ic"), std::string(""), true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(StudioEdit, lt_scenario_models, std::string("lt"), std::string(""), false)
    ->Unit(benchmark::kMillisecond);

// the games extracted from `games` synthetic INTERACTION games at 10 Hz (ac and nac drivers,
// seed 3; 4 + 4 trajectories)
std::vector<Scenario> SyntheticMatchGames(int games) {
  SynthOptions o;
  o.games = games;
  o.seed = 3;
  o.models = {"ac", "nac"};
  const SynthResult synth = SynthesizeTraffic(o, 10.0);
  std::vector<Scenario> scenarios;
  for (ExtractedGame& g : ExtractGames(synth.recording, ExtractionOptions{}).games)
    scenarios.push_back(std::move(g.scenario));
  return scenarios;
}

// match rate of the non-strategic models over synthetic games (4 + 4 trajectories)
void MatchRate(benchmark::State& bench, int games, const std::vector<std::string>& models) {
  const std::vector<Scenario> scenarios = SyntheticMatchGames(games);
  MatchOptions mo;
  mo.models = models;
  for (auto _ : bench) {
    const MatchRun run = MatchGames(scenarios, mo, 0, {}, nullptr);
    benchmark::DoNotOptimize(run.results.size());
  }
  bench.counters["games"] = static_cast<double>(scenarios.size());
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  bench.counters["peak_rss_MiB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  bench.counters["games_per_s"] = benchmark::Counter(static_cast<double>(scenarios.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_CAPTURE(MatchRate, games_1000_4w4p_4models, 1000, std::vector<std::string>{"ac", "nac", "maxmax", "maxmin"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
// the paper's corpus size, every built-in model
BENCHMARK_CAPTURE(MatchRate, games_1678_4w4p_all_models, 1678, BuiltinModels().Names())
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// the trees a match builds: every game of 40 synthetic ones, one after another on one
// thread, as each of the match's threads builds its games' trees (the half of a match's time
// that does not depend on the models)
void MatchTrees(benchmark::State& bench) {
  const std::vector<Scenario> scenarios = SyntheticMatchGames(40);
  for (auto _ : bench)
    for (const Scenario& s : scenarios) {
      const GameTree tree(s, 1);
      benchmark::DoNotOptimize(tree.memory_bytes());
    }
  bench.counters["games"] = static_cast<double>(scenarios.size());
  bench.counters["trees_per_s"] = benchmark::Counter(static_cast<double>(scenarios.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(MatchTrees)->Unit(benchmark::kMillisecond);

// the population estimate over 1,000 synthetic games of a known mixture: every model (a bare
// impatient is its patiences) at the 5 types, each game solved once for the match and the
// likelihoods, then EM with the fitted tremble, 200 bootstrap resamples and the single-model
// fits; 2 cores
void PopulationEstimate(benchmark::State& bench, int games) {
  SynthOptions o;
  o.games = games;
  o.seed = 3;
  o.population = {{"ac", -0.5, 2}, {"nac", 0.0, 1}, {"l1", 0.5, 1}, {"impatient:patience=1", 0.0, 1}};
  const SynthResult synth = SynthesizeTraffic(o, 10.0);
  std::vector<Scenario> scenarios;
  for (ExtractedGame& g : ExtractGames(synth.recording, ExtractionOptions{}).games)
    scenarios.push_back(std::move(g.scenario));
  const ModelRegistry registry = BuiltinModels();
  MatchOptions mo;
  mo.models = ExpandEstimateModels(registry.Names(), registry, 3);
  mo.likelihoods = true;
  std::vector<ModelSpec> specs;
  for (const std::string& m : mo.models) specs.push_back(ParseModelSpec(m, registry, "models"));
  const std::vector<double> grid = GameSettings{}.type_grid;
  const std::vector<LikelihoodCell> cells = LikelihoodCells(specs, registry, static_cast<int>(grid.size()));
  double match_s = 0, fit_s = 0;
  for (auto _ : bench) {
    const auto t0 = std::chrono::steady_clock::now();
    const MatchRun run = MatchGames(scenarios, mo, 0, {}, nullptr);
    std::vector<GameLikelihoods> likelihoods;
    for (const GameMatch& g : run.results)
      if (!g.dropped) likelihoods.push_back(g.likelihoods);
    const auto t1 = std::chrono::steady_clock::now();
    const gdch::PopulationEstimate e = EstimatePopulation(likelihoods, mo.models, cells, grid, EstimateOptions{});
    benchmark::DoNotOptimize(e.log_likelihood);
    match_s = std::chrono::duration<double>(t1 - t0).count();
    fit_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  }
  bench.counters["games"] = static_cast<double>(scenarios.size());
  bench.counters["cells"] = static_cast<double>(cells.size());
  bench.counters["match_s"] = match_s;
  bench.counters["fit_s"] = fit_s;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  bench.counters["peak_rss_MiB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}
BENCHMARK_CAPTURE(PopulationEstimate, games_1000_all_models_5types, 1000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
