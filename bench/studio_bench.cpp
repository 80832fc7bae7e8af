// The studio's frame (building the whole UI and its draw lists, no GL) and the match rate
// over synthetic games. Lattices are in the names.
#include <benchmark/benchmark.h>
#include <imgui.h>

#include "app/studio/studio_ui.h"
#include "core/data/game_extraction.h"
#include "core/data/match_rate.h"
#include "core/data/synthetic_traffic.h"
#include "core/io/scenario_json.h"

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

// match rate of the non-strategic models over synthetic games (4 + 4 trajectories)
void MatchRate(benchmark::State& bench, int games) {
  SynthOptions o;
  o.games = games;
  o.seed = 3;
  o.models = {"ac", "nac"};
  const SynthResult synth = SynthesizeTraffic(o, 10.0);
  std::vector<Scenario> scenarios;
  for (ExtractedGame& g : ExtractGames(synth.recording, ExtractionOptions{}).games)
    scenarios.push_back(std::move(g.scenario));
  MatchOptions mo;
  mo.models = {"ac", "nac", "maxmax", "maxmin"};
  for (auto _ : bench) {
    const MatchRun run = MatchGames(scenarios, mo, 0, {}, nullptr);
    benchmark::DoNotOptimize(run.results.size());
  }
  bench.counters["games"] = static_cast<double>(scenarios.size());
  bench.counters["games_per_s"] = benchmark::Counter(static_cast<double>(scenarios.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_CAPTURE(MatchRate, games_1000_4w4p_4models, 1000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
