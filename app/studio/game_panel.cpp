// Game controls: solve in the background, step through levels, the shown model and types,
// the timeline, and each vehicle's chosen set at the cursor.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/studio_ui.h"
#include "core/traj/trajectory_name.h"

namespace gdch::studio {

namespace {

// the model every vehicle plays ("scenario": each its own) and the type combination
void ModelAndTypes(AppState& state) {
  const Scenario& s = state.scenario();
  const char* shown =
      state.cursor.model.empty() ? "scenario (each vehicle its own)" : state.cursor.model.c_str();
  if (ImGui::BeginCombo("model", shown)) {
    if (ImGui::Selectable("scenario (each vehicle its own)", state.cursor.model.empty()))
      state.cursor.model.clear();
    for (const std::string& m : state.models().Names()) {
      if (ImGui::Selectable(m.c_str(), m == state.cursor.model)) state.cursor.model = m;
      ModelTooltip(state.models(), m);
    }
    ImGui::EndCombo();
  }
  // the type combination
  std::vector<double> types = state.CursorTypes();
  bool changed = false;
  for (size_t k = 0; k < types.size(); ++k) {
    float t = static_cast<float>(types[k]);
    const std::string label = "type of " + s.vehicles[k].name;
    if (ImGui::SliderFloat(label.c_str(), &t, -1.0f, 1.0f, "%.2f")) {
      types[k] = NearestType(s.game.type_grid, t);
      changed = true;
    }
  }
  if (changed) state.cursor.types = types;
}

// solve, with progress and cancel; the window stays live meanwhile
void SolveControls(Studio& studio) {
  AppState& state = studio.state;
  SolveJob& job = state.solve_job();
  if (job.running()) {
    // the phase, how far it is where that can be counted, and the time so far
    const double f = job.progress();
    char label[96];
    if (f >= 0)
      std::snprintf(label, sizeof label, "%s: %.0f %% (%.1f s)", job.phase().c_str(), 100.0 * f, job.elapsed_s());
    else
      std::snprintf(label, sizeof label, "%s... (%.1f s)", job.phase().c_str(), job.elapsed_s());
    ImGui::ProgressBar(f >= 0 ? static_cast<float>(f) : 0.0f, ImVec2(-90, 0), label);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) job.Cancel();
  } else {
    if (ImGui::Button("Solve (F5)")) state.StartSolve();
    ImGui::SameLine();
    ImGui::Checkbox("re-solve on every change", &studio.auto_solve);
    if (!job.error().empty())
      ImGui::TextColored(ImVec4(0.9f, 0.2f, 0.2f, 1), "%s", job.error().c_str());
  }
}

// step back and forth along the played branch; the timeline scrubs in seconds and plays
void Stepping(Studio& studio, const GameTree& tree) {
  AppState& state = studio.state;
  const Scenario& s = state.scenario();
  ImGui::BeginDisabled(state.cursor.level == 0);
  if (ImGui::ArrowButton("back", ImGuiDir_Left)) state.Step(-1);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::Text("level %d of %d (t = %.1f s), node %lld", state.cursor.level, tree.levels() - 1,
              state.cursor.level * s.game.dt_p_s, static_cast<long long>(state.cursor.node));
  ImGui::SameLine();
  ImGui::BeginDisabled(state.cursor.level + 1 >= tree.levels());
  if (ImGui::ArrowButton("forward", ImGuiDir_Right)) state.Step(1);
  ImGui::EndDisabled();
  // the timeline in seconds over the played branch: the vehicles move within each step
  const double dt_p = s.game.dt_p_s, end_s = tree.levels() * dt_p;
  float t = static_cast<float>(studio.ShownTime());
  if (ImGui::SliderFloat("time [s]", &t, 0.0f, static_cast<float>(end_s), "%.1f s")) {
    studio.playing = false;
    studio.ShowTime(t);
  }
  ImGui::SameLine();
  if (ImGui::Button(studio.playing ? "Pause" : "Play")) {
    if (!studio.playing && studio.ShownTime() >= end_s - 1e-9) studio.ShowTime(0.0);  // from the start again
    studio.playing = !studio.playing;
  }
  if (studio.playing) {
    const double next = studio.ShownTime() + ImGui::GetIO().DeltaTime;
    if (next >= end_s) studio.playing = false;
    studio.ShowTime(std::min(next, end_s));
  }
}

// each vehicle's solution at the cursor, by maneuver
void SolutionsAtCursor(const AppState& state, const SolveOutput& out) {
  const Scenario& s = state.scenario();
  const GameTree& tree = *out.tree;
  const int k = out.Find(state.cursor.level, state.cursor.node);
  ImGui::Separator();
  if (k < 0) {
    ImGui::TextDisabled("this node is not on a played branch");
  } else {
    const ReachedNode& r = out.play.nodes[static_cast<size_t>(k)];
    std::vector<int> members(static_cast<size_t>(tree.vehicle_count()));
    tree.NodeMembers(r.level, r.node, members.data());
    for (int i = 0; i < tree.vehicle_count(); ++i) {
      const VehicleLattice& lat = tree.lattice(i);
      const LatticeNode& n = lat.nodes()[static_cast<size_t>(members[static_cast<size_t>(i)])];
      ImGui::Text("%s (%s):", s.vehicles[static_cast<size_t>(i)].name.c_str(),
                  out.assignment[static_cast<size_t>(i)].model.c_str());
      for (int t = n.first_trajectory; t < n.first_trajectory + n.trajectory_count; ++t) {
        const Trajectory& tr = lat.trajectories()[static_cast<size_t>(t)];
        const bool chosen = r.solutions[static_cast<size_t>(i)].Contains(t);
        ImGui::SameLine();
        ImGui::TextColored(chosen ? ImVec4(0.1f, 0.6f, 0.1f, 1) : ImVec4(0.5f, 0.5f, 0.5f, 1), "%s%s",
                           TrajectoryName(tr, t).c_str(), chosen ? "*" : "");
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", TrajectoryDescription(tr, t).c_str());
      }
    }
    ImGui::TextDisabled("* chosen; W wait, P proceed with its target speed [m/s], #index in the lattice");
  }
}

}  // namespace

void DrawGamePanel(Studio& studio) {
  AppState& state = studio.state;
  ModelAndTypes(state);
  SolveControls(studio);
  const SolveOutput* out = state.Solved();
  if (!out) {
    ImGui::TextDisabled(state.solve_job().output()
                            ? "the scenario changed since the last solve: solve again"
                            : "not solved yet");
    return;
  }
  const GameTree& tree = *out->tree;
  ImGui::Text("tree %d levels, %lld leaf joint actions; solved in %.2f s", tree.levels(),
              static_cast<long long>(tree.edge_count(tree.levels() - 1)), out->seconds);
  Stepping(studio, tree);
  SolutionsAtCursor(state, *out);
}

}  // namespace gdch::studio
