#include "app/studio/studio_ui.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

#include "core/geom/polyline.h"
#include "core/base/atomic_file.h"
#include "render/canvas.h"
#include "render/figure.h"
#include "render/imgui_canvas.h"
#include "render/offscreen_renderer.h"
#include "render/plot.h"

namespace gdch::studio {

Studio::Studio(Scenario scenario) : state(std::move(scenario)) {}

namespace {

// the windows of the fixed layout: placed every frame, never moved, collapsed or saved
constexpr ImGuiWindowFlags kFixedWindow = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                          ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                                          ImGuiWindowFlags_NoSavedSettings |
                                          ImGuiWindowFlags_NoBringToFrontOnFocus;

void Place(const LayoutRect& r) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h), ImGuiCond_Always);
}

// the panel functions by name
void DrawPanel(Studio& studio, const std::string& name) {
  static const std::pair<const char*, void (*)(Studio&)> kPanels[] = {
      {"Inspector", DrawInspectorPanel}, {"Game", DrawGamePanel},         {"Road", DrawRoadPanel},
      {"Tree", DrawTreePanel},           {"Beliefs", DrawBeliefsPanel},   {"History", DrawHistoryPanel},
      {"Utilities", DrawUtilitiesPanel}, {"Sweep", DrawSweepPanel},
      {"Population", DrawPopulationPanel}};
  for (const auto& p : kPanels)
    if (name == p.first) p.second(studio);
}

// an area: a window with a tab bar of its visible panels; a tab's close button hides it
// (View shows it again), its context menu moves it to the other area
void DrawArea(Studio& studio, const char* id, const LayoutRect& rect, PanelArea area) {
  const std::vector<std::string> panels = studio.layout.VisibleIn(area);
  if (panels.empty() || rect.w <= 0 || rect.h <= 0) return;
  Place(rect);
  if (ImGui::Begin(id, nullptr, kFixedWindow) && ImGui::BeginTabBar(id, ImGuiTabBarFlags_FittingPolicyScroll)) {
    const std::string select = studio.layout.TakeSelectRequest(area);
    std::string move;
    for (const std::string& name : panels) {
      bool open = true;
      const ImGuiTabItemFlags flags = name == select ? ImGuiTabItemFlags_SetSelected : 0;
      const bool shown = ImGui::BeginTabItem(name.c_str(), &open, flags);
      if (ImGui::BeginPopupContextItem()) {
        if (ImGui::MenuItem(area == PanelArea::kSide ? "Move to the bottom area" : "Move to the side area"))
          move = name;
        if (ImGui::MenuItem("Hide")) open = false;
        ImGui::EndPopup();
      }
      if (shown) {
        studio.layout.selected[area == PanelArea::kSide ? 0 : 1] = name;
        ImGui::BeginChild("content");
        // fields leave their labels 9 em, at any text size
        ImGui::PushItemWidth(-9.0f * ImGui::GetFontSize());
        DrawPanel(studio, name);
        ImGui::PopItemWidth();
        ImGui::EndChild();
        ImGui::EndTabItem();
      }
      if (!open) studio.layout.SetVisible(name, false);
    }
    if (!move.empty()) studio.layout.MoveToOtherArea(move);
    ImGui::EndTabBar();
  }
  ImGui::End();
}

// a splitter: a strip that moves its boundary while dragged
void DrawSplitter(const char* id, const LayoutRect& r, bool vertical, const std::function<void(float)>& drag) {
  if (r.w <= 0 || r.h <= 0) return;
  Place(r);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin(id, nullptr, kFixedWindow | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoScrollbar);
  ImGui::InvisibleButton("grab", ImVec2(r.w, r.h));
  if (ImGui::IsItemHovered() || ImGui::IsItemActive())
    ImGui::SetMouseCursor(vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
  if (ImGui::IsItemActive()) drag(vertical ? ImGui::GetIO().MouseDelta.x : ImGui::GetIO().MouseDelta.y);
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace

void Studio::Frame() {
  state.solve_job().Poll();
  // keep the shown solution current: a changed document, model or type combination
  // starts a solve (the previous one is cancelled)
  if (auto_solve && state.SolveKey() != state.started_solve_key()) state.StartSolve();
  if (!open_panel.empty()) layout.Show(open_panel);  // the script's `open`
  open_panel.clear();
  HandleShortcuts(*this);
  DrawMenuBar(*this);
  // the fixed layout fills the window: the Scene, the side and bottom tab areas, splitters
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  const float top = ImGui::GetFrameHeight();
  const LayoutRects r = layout.Arrange(size.x, size.y, top);
  Place(r.scene);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(4, 4));
  if (ImGui::Begin("Scene", nullptr, kFixedWindow)) DrawCanvasPanel(*this);
  ImGui::End();
  ImGui::PopStyleVar();
  DrawArea(*this, "side", r.side, PanelArea::kSide);
  DrawArea(*this, "bottom", r.bottom, PanelArea::kBottom);
  DrawSplitter("##side splitter", r.side_splitter, true,
               [&](float d) { layout.DragSideSplitter(d, size.x); });
  DrawSplitter("##bottom splitter", r.bottom_splitter, false,
               [&](float d) { layout.DragBottomSplitter(d, size.y - top); });
  DrawDialogs(*this);
}

render::SceneViewOptions Studio::SceneOptions() const {
  render::SceneViewOptions o;
  o.palette = palette;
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
  // within a step: the vehicles where they are by then, and the paths they drove
  if (WithinStep() > 0.0) {
    o.poses = state.PosesWithinStep(WithinStep());
    o.trails = state.DrivenTrails(WithinStep());
    return o;
  }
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

void PushMonospace() {
  ImFontAtlas* fonts = ImGui::GetIO().Fonts;
  ImGui::PushFont(fonts->Fonts.Size > 1 ? fonts->Fonts[1] : ImGui::GetFont());
}

void PopMonospace() { ImGui::PopFont(); }

void ModelTooltip(const ModelRegistry& models, const std::string& name) {
  if (!ImGui::IsItemHovered()) return;
  if (const BehaviourModel* m = models.Find(name))
    ImGui::SetTooltip("%s (%s): %s", name.c_str(), m->layer().c_str(), m->summary().c_str());
}

bool Studio::ShowTime(double t_s) {
  const SolveOutput* out = state.Solved();
  if (!out) return false;
  const double dt_p = state.scenario().game.dt_p_s;
  const int level = std::min(out->tree->levels() - 1, static_cast<int>(std::floor(t_s / dt_p + 1e-9)));
  state.Step(level - state.cursor.level);
  SetWithinStep(std::clamp(t_s - state.cursor.level * dt_p, 0.0, dt_p));
  return true;
}

void Studio::Notify(const std::string& text) {
  notice = text;
  notice_until_s = ImGui::GetTime() + 5.0;
}

std::string Studio::ProposedExportPath() const {
  const std::filesystem::path file(state.file_path());
  const std::string stem = file.empty() ? std::string("scenario") : file.stem().string();
  return (file.parent_path() / (stem + "-scene.png")).string();
}

void Studio::RequestDocumentAction(DocumentAction action) {
  if (std::optional<DocumentAction> now = guard.Request(state.dirty(), std::move(action))) RunDocumentAction(*now);
}

void Studio::RunDocumentAction(const DocumentAction& action) {
  try {
    if (CarryOut(state, action)) {
      requests.quit = true;
      return;
    }
  } catch (const std::exception& e) {
    error = e.what();
    return;
  }
  fit_pending = true;
  template_values.clear();
  template_name = action.kind == DocumentAction::Kind::kNewFromTemplate ? action.argument : "";
  if (action.kind == DocumentAction::Kind::kOpen) AddRecent(action.argument);
}

render::OverlayOptions Studio::Overlay() const {
  render::OverlayOptions o = render::ScenarioOverlay(state.scenario(), ShownTime());
  o.palette = palette;
  o.trajectories = show_candidates && WithinStep() <= 0.0;
  return o;
}

void Studio::ExportFigure(const std::string& path, int width_px, int height_px) const {
  const auto ends_with = [&](const char* tail) {
    return path.size() > 4 && path.compare(path.size() - 4, 4, tail) == 0;
  };
  if (!ends_with(".png") && !ends_with(".svg"))
    throw std::runtime_error("export: expected a file name ending in .svg or .png, got \"" + path + "\"");
  // what the canvas frames (vehicles or road), at the export's size (publication: 8.5 cm at
  // 300 dpi), with its legend when the canvas shows one
  render::FigureFrame frame;
  frame.width_px = width_px;
  frame.height_px = height_px;
  frame.fit = this->fit;
  frame.publication = export_publication;
  const render::OverlayOptions overlay = Overlay();
  // a PNG in the window's own GL context: a second (EGL) context beside a GLX window is not
  // available everywhere (Mesa under Xvfb refuses a surfaceless EGL context then)
  const render::FigureBytes figure = render::DrawSceneFigure(
      render::BuildScenarioScene(state.scenario(), state.world(), SceneOptions()), show_legend ? &overlay : nullptr,
      frame, palette.background, ends_with(".png") ? render::FigureFormat::kPng : render::FigureFormat::kSvg,
      render::OffscreenRenderer::Context::kCurrent);
  WriteFileAtomic(path, figure.bytes);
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
