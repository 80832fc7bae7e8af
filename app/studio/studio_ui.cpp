#include "app/studio/studio_ui.h"

#include <imgui.h>

#include <algorithm>

#include "core/io/atomic_file.h"
#include "render/canvas.h"
#include "render/svg_canvas.h"

namespace gdch::studio {

Studio::Studio(Scenario scenario) : state(std::move(scenario)) {}

void Studio::Frame() {
  state.solve_job().Poll();
  HandleShortcuts(*this);
  DrawMenuBar(*this);
  // a fixed layout (ImGui 1.86 has no docking): canvas in the middle, inspector and game
  // on the right, tree and beliefs below; windows can still be moved and resized
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  const float top = ImGui::GetFrameHeight(), right_w = std::max(300.0f, size.x * 0.28f), bottom_h = std::max(180.0f, size.y * 0.3f);
  ImGui::SetNextWindowPos(ImVec2(0, top), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(size.x - right_w, size.y - top - bottom_h), ImGuiCond_FirstUseEver);
  DrawCanvasPanel(*this);
  ImGui::SetNextWindowPos(ImVec2(size.x - right_w, top), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(right_w, (size.y - top) * 0.5f), ImGuiCond_FirstUseEver);
  DrawInspectorPanel(*this);
  ImGui::SetNextWindowPos(ImVec2(size.x - right_w, top + (size.y - top) * 0.5f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(right_w, (size.y - top) * 0.5f), ImGuiCond_FirstUseEver);
  DrawGamePanel(*this);
  ImGui::SetNextWindowPos(ImVec2(0, size.y - bottom_h), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2((size.x - right_w) * 0.4f, bottom_h), ImGuiCond_FirstUseEver);
  DrawTreePanel(*this);
  ImGui::SetNextWindowPos(ImVec2((size.x - right_w) * 0.4f, size.y - bottom_h), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2((size.x - right_w) * 0.35f, bottom_h), ImGuiCond_FirstUseEver);
  DrawBeliefsPanel(*this);
  ImGui::SetNextWindowPos(ImVec2((size.x - right_w) * 0.75f, size.y - bottom_h), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2((size.x - right_w) * 0.25f, bottom_h), ImGuiCond_FirstUseEver);
  DrawHistoryPanel(*this);
  DrawDialogs(*this);
}

render::SceneViewOptions Studio::SceneOptions() const {
  render::SceneViewOptions o;
  const SolveOutput* out = state.Solved();
  if (!out) return o;
  o.tree = out->tree.get();
  o.level = state.cursor.level;
  o.node = state.cursor.node;
  const int k = out->Find(o.level, o.node);
  if (k >= 0)
    for (const Solution& s : out->play.nodes[static_cast<size_t>(k)].solutions) o.chosen.push_back(PlayedTrajectories(s));
  if (!show_candidates) o.tree = nullptr;
  return o;
}

void Studio::AddRecent(const std::string& path) {
  recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
  recent.insert(recent.begin(), path);
  if (recent.size() > 10) recent.resize(10);
}

void Studio::ExportSvg(const std::string& path, int width_px, int height_px) const {
  const render::Scene scene = render::BuildScenarioScene(state.scenario(), state.world(), SceneOptions());
  const render::ViewTransform fit = render::ViewTransform::Fit(scene.min, scene.max, width_px, height_px);
  render::SvgCanvas svg(width_px, height_px, render::Color{255, 255, 255, 255});
  render::DrawScene(scene, fit, svg);
  WriteFileAtomic(path, svg.Finish());
}

}  // namespace gdch::studio
