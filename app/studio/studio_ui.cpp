#include "app/studio/studio_ui.h"

#include <imgui.h>

#include <algorithm>

#include "core/geom/polyline.h"
#include "core/base/atomic_file.h"
#include "render/canvas.h"
#include "render/imgui_canvas.h"
#include "render/offscreen_renderer.h"
#include "render/plot.h"
#include "render/svg_canvas.h"

namespace gdch::studio {

Studio::Studio(Scenario scenario) : state(std::move(scenario)) {}

void Studio::Frame() {
  state.solve_job().Poll();
  // keep the shown solution current: a changed document, model or type combination
  // starts a solve (the previous one is cancelled)
  if (auto_solve && state.SolveKey() != state.started_solve_key()) state.StartSolve();
  // a panel asked for by name opens in front
  auto Expand = [&](const char* name) {
    if (open_panel != name) return;
    ImGui::SetNextWindowCollapsed(false, ImGuiCond_Always);
    ImGui::SetNextWindowFocus();
  };
  HandleShortcuts(*this);
  DrawMenuBar(*this);
  // a fixed layout (ImGui 1.86 has no docking): canvas in the middle, inspector and game
  // on the right, tree and beliefs below; windows can still be moved and resized
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  const float top = ImGui::GetFrameHeight(), right_w = std::max(300.0f, size.x * 0.28f),
              bottom_h = std::max(180.0f, size.y * 0.3f);
  ImGui::SetNextWindowPos(ImVec2(0, top), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(size.x - right_w, size.y - top - bottom_h),
                           ImGuiCond_FirstUseEver);
  Expand("Scene");
  DrawCanvasPanel(*this);
  ImGui::SetNextWindowPos(ImVec2(size.x - right_w, top), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(right_w, (size.y - top) * 0.5f), ImGuiCond_FirstUseEver);
  Expand("Inspector");
  DrawInspectorPanel(*this);
  ImGui::SetNextWindowPos(ImVec2(size.x - right_w, top + (size.y - top) * 0.5f),
                          ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(right_w, (size.y - top) * 0.5f), ImGuiCond_FirstUseEver);
  Expand("Game");
  DrawGamePanel(*this);
  ImGui::SetNextWindowPos(ImVec2(0, size.y - bottom_h), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2((size.x - right_w) * 0.4f, bottom_h), ImGuiCond_FirstUseEver);
  Expand("Tree");
  DrawTreePanel(*this);
  ImGui::SetNextWindowPos(ImVec2((size.x - right_w) * 0.4f, size.y - bottom_h),
                          ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2((size.x - right_w) * 0.35f, bottom_h), ImGuiCond_FirstUseEver);
  Expand("Beliefs");
  DrawBeliefsPanel(*this);
  ImGui::SetNextWindowPos(ImVec2((size.x - right_w) * 0.75f, size.y - bottom_h),
                          ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2((size.x - right_w) * 0.25f, bottom_h), ImGuiCond_FirstUseEver);
  Expand("History");
  DrawHistoryPanel(*this);
  // the secondary panels start collapsed over the canvas
  ImGui::SetNextWindowPos(ImVec2(40, top + 60), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(520, 460), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
  Expand("Utilities");
  DrawUtilitiesPanel(*this);
  ImGui::SetNextWindowPos(ImVec2(60, top + 90), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(640, 460), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
  Expand("Sweep");
  DrawSweepPanel(*this);
  ImGui::SetNextWindowPos(ImVec2(80, top + 120), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(420, 460), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
  Expand("Road");
  DrawRoadPanel(*this);
  DrawDialogs(*this);
  open_panel.clear();
}

render::SceneViewOptions Studio::SceneOptions() const {
  render::SceneViewOptions o;
  // a naturalistic game: the observed tracks under the vehicles, from the start on
  if (state.scenario().observed)
    for (const VehicleDef& v : state.scenario().vehicles) {
      std::vector<Vec2> trail;
      for (const ObservedTrack& t : state.scenario().observed->tracks)
        if (t.vehicle == v.id)
          for (const TrackSample& p : t.samples) trail.push_back(Vec2(p.x_m, p.y_m));
      o.trails.push_back(trail);
    }
  const SolveOutput* out = state.Solved();
  if (!out) return o;
  o.tree = out->tree.get();
  o.level = state.cursor.level;
  o.node = state.cursor.node;
  const int k = out->Find(o.level, o.node);
  if (picked_action.size() == state.scenario().vehicles.size() && picked_level == o.level &&
      picked_node == o.node) {
    for (int t : picked_action) o.chosen.push_back({t});
  } else if (k >= 0) {
    for (const Solution& s : out->play.nodes[static_cast<size_t>(k)].solutions)
      o.chosen.push_back(PlayedTrajectories(s));
  }
  if (!show_candidates) o.tree = nullptr;
  return o;
}

void Studio::AddRecent(const std::string& path) {
  recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
  recent.insert(recent.begin(), path);
  if (recent.size() > 10) recent.resize(10);
}

void Studio::ExportFigure(const std::string& path, int width_px, int height_px) const {
  const render::Scene scene =
      render::BuildScenarioScene(state.scenario(), state.world(), SceneOptions());
  const render::ViewTransform fit =
      render::ViewTransform::Fit(scene.min, scene.max, width_px, height_px);
  const render::Color white{255, 255, 255, 255};
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".png") == 0) {
    // in the window's own GL context: a second (EGL) context beside a GLX window is not
    // available everywhere (Mesa under Xvfb refuses a surfaceless EGL context then)
    render::OffscreenRenderer renderer(render::OffscreenRenderer::Context::kCurrent);
    WriteFileAtomic(path, render::EncodePng(renderer.Render(scene, fit, white)));
    return;
  }
  if (path.size() < 4 || path.compare(path.size() - 4, 4, ".svg") != 0)
    throw std::runtime_error("export: expected a file name ending in .svg or .png, got \"" + path +
                             "\"");
  render::SvgCanvas svg(width_px, height_px, white);
  render::DrawScene(scene, fit, svg);
  WriteFileAtomic(path, svg.Finish());
}

bool DrawFigure(const render::Scene& scene, int width_px, int height_px, Vec2* mouse_px) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("figure",
                         ImVec2(static_cast<float>(width_px), static_cast<float>(height_px)));
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* list = ImGui::GetWindowDrawList();
  list->AddRectFilled(origin, ImVec2(origin.x + width_px, origin.y + height_px),
                      IM_COL32(255, 255, 255, 255));
  render::ViewTransform v = render::FigureView(width_px, height_px);
  v.offset_px = Vec2(origin.x, 0.0);
  v.height_px = static_cast<int>(origin.y) + height_px;
  render::ImGuiCanvas canvas(list);
  render::DrawScene(scene, v, canvas);
  const ImVec2 m = ImGui::GetIO().MousePos;
  if (mouse_px) *mouse_px = Vec2(m.x - origin.x, origin.y + height_px - m.y);
  return hovered;
}

std::string TagAt(const render::Scene& scene, const Vec2& p) {
  for (auto it = scene.items.rbegin(); it != scene.items.rend(); ++it)
    if (it->kind == render::PrimitiveKind::kPolygon && PointInPolygon(p, it->points))
      return it->tag;
  return "";
}

}  // namespace gdch::studio
