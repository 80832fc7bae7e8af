// The canvas: road and vehicles drawn by render/, pan, zoom, select, drag along the path,
// add on a path, and a tooltip on hovered candidate trajectories.
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "app/studio/studio_ui.h"
#include "core/traj/trajectory_name.h"
#include "render/canvas.h"
#include "render/imgui_canvas.h"

namespace gdch::studio {

namespace {

// the transform into absolute screen pixels of a canvas at `origin` of height `h`
render::ViewTransform OnScreen(const render::ViewTransform& v, ImVec2 origin, float h) {
  render::ViewTransform s = v;
  s.offset_px = Vec2(v.offset_px.x() + origin.x, v.offset_px.y());
  s.height_px = static_cast<int>(origin.y + h);
  return s;
}

void TrajectoryTooltip(const Studio& studio, const render::ViewTransform& screen,
                       const Vec2& mouse_px) {
  const SolveOutput* out = studio.state.Solved();
  if (!out || !studio.show_candidates) return;
  const GameTree& tree = *out->tree;
  std::vector<int> members(static_cast<size_t>(tree.vehicle_count()));
  tree.NodeMembers(studio.state.cursor.level, studio.state.cursor.node, members.data());
  int best_v = -1, best_t = -1;
  double best = 7.0;  // px
  for (int i = 0; i < tree.vehicle_count(); ++i) {
    const LatticeNode& n =
        tree.lattice(i).nodes()[static_cast<size_t>(members[static_cast<size_t>(i)])];
    for (int t = n.first_trajectory; t < n.first_trajectory + n.trajectory_count; ++t)
      for (const TrajectorySample& s :
           tree.lattice(i).trajectories()[static_cast<size_t>(t)].step) {
        const double d = (screen.ToPixel(Vec2(s.x_m, s.y_m)) - mouse_px).norm();
        if (d < best) {
          best = d;
          best_v = i;
          best_t = t;
        }
      }
  }
  if (best_v < 0) return;
  const Trajectory& tr = tree.lattice(best_v).trajectories()[static_cast<size_t>(best_t)];
  const int local = best_t - tree.lattice(best_v)
                                 .nodes()[static_cast<size_t>(members[static_cast<size_t>(best_v)])]
                                 .first_trajectory;
  const FloatSpan safety = out->session->StepSafety(
      StepSafetyReference::kBestCase, studio.state.cursor.level, studio.state.cursor.node, best_v);
  ImGui::BeginTooltip();
  ImGui::Text("%s %s", studio.state.scenario().vehicles[static_cast<size_t>(best_v)].name.c_str(),
              TrajectoryDescription(tr, best_t).c_str());
  ImGui::Text("step length %.1f m, ends at %.1f m/s", tr.step_length_m(), tr.end().v_mps);
  ImGui::Text("safety u_s %.3f (best case), progress u_p %.3f",
              local < static_cast<int>(safety.size()) ? safety[static_cast<size_t>(local)] : 0.0f,
              tree.progress(best_v, best_t));
  ImGui::EndTooltip();
}

// the toolbar above the canvas: candidates, Fit and what a click does now
void CanvasToolbar(Studio& studio) {
  ImGui::Checkbox("candidates", &studio.show_candidates);
  ImGui::SameLine();
  if (ImGui::Button("Fit (F)")) studio.FitTo(render::FitTarget::kVehicles);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("frame the vehicles, their trajectories and the intersection");
  ImGui::SameLine();
  if (ImGui::Button("Road")) studio.FitTo(render::FitTarget::kRoad);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("frame the whole road");
  ImGui::SameLine();
  ImGui::Checkbox("legend", &studio.show_legend);
  ImGui::SameLine();
  if (studio.adding_vehicle)
    ImGui::TextColored(ImVec4(1, 0.8f, 0.2f, 1), "click on path %s to add a vehicle (Esc cancels)",
                       studio.add_path.c_str());
  else
    ImGui::TextDisabled("drag: pan / move vehicle, wheel: zoom");
}

// one frame's canvas: where it is on screen, the view from world to pixels, the scene's
// options at the cursor and the mouse in pixels and metres
struct CanvasFrame {
  ImVec2 origin, avail;
  bool hovered = false;
  render::ViewTransform screen;
  render::SceneViewOptions options;
  Vec2 mouse, mouse_world;
};

// the scene at the cursor, the road's handles when editing it, the selection ring
void DrawCanvasScene(Studio& studio, CanvasFrame& f) {
  AppState& state = studio.state;
  const ImVec2 origin = f.origin, avail = f.avail;
  ImDrawList* list = ImGui::GetWindowDrawList();
  const render::Color bg = studio.palette.background;
  list->AddRectFilled(origin, ImVec2(origin.x + avail.x, origin.y + avail.y), IM_COL32(bg.r, bg.g, bg.b, bg.a));
  list->PushClipRect(origin, ImVec2(origin.x + avail.x, origin.y + avail.y), true);
  f.options = studio.SceneOptions();
  const render::SceneViewOptions& options = f.options;
  const render::Scene scene = render::BuildScenarioScene(state.scenario(), state.world(), options);
  if (studio.fit_pending) {
    const double ui_scale = studio.view.pixel_scale;  // the canvas's text and lines, as the interface's
    studio.view = render::FitView(scene, studio.fit, static_cast<int>(avail.x), static_cast<int>(avail.y), 8.0,
                                  studio.show_legend ? render::LegendWidth_px(studio.Overlay(), ui_scale) : 0.0);
    studio.view.pixel_scale = ui_scale;
    studio.fit_pending = false;
  }
  studio.view.width_px = static_cast<int>(avail.x);
  studio.view.height_px = static_cast<int>(avail.y);
  f.screen = OnScreen(studio.view, origin, avail.y);
  const render::ViewTransform& screen = f.screen;
  render::ImGuiCanvas canvas(list);
  if (studio.show_grid) render::DrawScene(render::BuildGrid(studio.view, 0.0, studio.palette), screen, canvas);  // under the scene
  render::DrawScene(scene, screen, canvas);
  // the legend, the scale bar and the time, placed in the canvas's own pixels
  if (studio.show_legend)
    render::DrawScene(render::BuildOverlay(studio.view, studio.Overlay()), screen, canvas);
  // adding a vehicle: the path it will be placed on, highlighted under the cursor's click
  if (studio.adding_vehicle) {
    const int p = state.world().PathIndex(studio.add_path);
    if (p >= 0) {
      std::vector<ImVec2> pts;
      for (const Vec2& q : state.world().path(p).points()) {
        const Vec2 px = screen.ToPixel(q);
        pts.emplace_back(static_cast<float>(px.x()), static_cast<float>(px.y()));
      }
      list->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(255, 190, 0, 200), 0, 6.0f);
    }
  }
  if (studio.edit_road)
    for (const Lane& lane : state.scenario().road.lanes)
      for (const Vec2& p : lane.centreline) {
        const Vec2 q = screen.ToPixel(p);
        list->AddCircleFilled(ImVec2(static_cast<float>(q.x()), static_cast<float>(q.y())), 4.0f,
                              IM_COL32(40, 90, 200, 255));
      }
  if (state.selected >= 0) {
    const Vec2 c = screen.ToPixel(
        render::VehicleCentre(state.scenario(), state.world(), options, state.selected));
    list->AddCircle(ImVec2(static_cast<float>(c.x()), static_cast<float>(c.y())), 18.0f,
                    IM_COL32(255, 170, 0, 255), 24, 2.5f);
  }
  list->PopClipRect();
}

// the wheel zooms around the cursor: the world point under it stays fixed
void Zoom(Studio& studio, const CanvasFrame& f) {
  const ImGuiIO& io = ImGui::GetIO();
  if (!(f.hovered && io.MouseWheel != 0.0f)) return;
  const double factor = std::pow(1.15, io.MouseWheel);
  studio.view.scale_px_per_m *= factor;
  const render::ViewTransform after = OnScreen(studio.view, f.origin, f.avail.y);
  const Vec2 moved = after.ToPixel(f.mouse_world) - f.mouse;
  studio.view.offset_px.x() -= moved.x();
  studio.view.offset_px.y() += moved.y();
}

// road editing: a click picks the lane point under the cursor (within 7 px), a drag moves it
void DragRoadPoint(Studio& studio, const CanvasFrame& f) {
  AppState& state = studio.state;
  const bool hovered = f.hovered;
  const render::ViewTransform& screen = f.screen;
  const Vec2& mouse = f.mouse;
  const Vec2& mouse_world = f.mouse_world;
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && studio.edit_road) {
    // the lane point under the cursor (within 7 px)
    studio.dragged_lane = studio.dragged_point = -1;
    double best = 7.0;
    const auto& lanes = state.scenario().road.lanes;
    for (size_t l = 0; l < lanes.size(); ++l)
      for (size_t k = 0; k < lanes[l].centreline.size(); ++k) {
        const double d = (screen.ToPixel(lanes[l].centreline[k]) - mouse).norm();
        if (d < best) {
          best = d;
          studio.dragged_lane = static_cast<int>(l);
          studio.dragged_point = static_cast<int>(k);
        }
      }
  }
  if (studio.dragged_lane >= 0 && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    Scenario e = state.scenario();
    Lane& lane = e.road.lanes[static_cast<size_t>(studio.dragged_lane)];
    lane.centreline[static_cast<size_t>(studio.dragged_point)] = mouse_world;
    const std::string label = "move point of " + lane.id;
    const std::string err =
        state.Apply(label, "lanepoint:" + lane.id + ":" + std::to_string(studio.dragged_point), e);
    (void)err;  // a point that breaks the road (lanes no longer connect) is refused while dragging
  }
  if (studio.dragged_lane >= 0 && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    studio.dragged_lane = studio.dragged_point = -1;
    state.SealHistory();
  }
}

// a click adds a vehicle (in add mode) or selects the nearest vehicle within reach
void ClickOnCanvas(Studio& studio, const CanvasFrame& f) {
  AppState& state = studio.state;
  const bool hovered = f.hovered;
  const render::SceneViewOptions& options = f.options;
  const Vec2& mouse_world = f.mouse_world;
  if (studio.dragged_lane < 0 && hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    if (studio.adding_vehicle) {
      const int p = state.world().PathIndex(studio.add_path);
      if (p >= 0) {
        const std::string e =
            state.AddVehicle(studio.add_path, state.world().path(p).Project(mouse_world));
        if (!e.empty()) studio.error = e;
      }
      studio.adding_vehicle = false;
    } else {
      // the nearest vehicle within its footprint's reach
      int hit = -1;
      double best = std::numeric_limits<double>::infinity();
      for (size_t k = 0; k < state.scenario().vehicles.size(); ++k) {
        const VehicleDef& v = state.scenario().vehicles[k];
        const double d =
            (render::VehicleCentre(state.scenario(), state.world(), options, static_cast<int>(k)) -
             mouse_world)
                .norm();
        if (d < 0.6 * v.length_m + 0.5 && d < best) {
          best = d;
          hit = static_cast<int>(k);
        }
      }
      state.selected = hit;
      studio.dragging = hit;
    }
  }
}

// a drag moves the selected vehicle along its path, or pans the view
void DragVehicleOrPan(Studio& studio, const CanvasFrame& f) {
  AppState& state = studio.state;
  const ImGuiIO& io = ImGui::GetIO();
  const bool hovered = f.hovered;
  const Vec2& mouse_world = f.mouse_world;
  if (studio.dragging >= 0 && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    // snap to the path: the arc position of the mouse's nearest path point
    const VehicleDef& v = state.scenario().vehicles[static_cast<size_t>(studio.dragging)];
    const Path& path = state.world().path(state.world().PathIndex(v.path));
    const std::string e =
        state.MoveVehicle(studio.dragging, path.ProjectNear(mouse_world, v.s0_m, 30.0));
    (void)e;  // an overlap refuses the move; the vehicle stays where it was
  } else if (studio.dragged_lane < 0 && hovered &&
             (ImGui::IsMouseDragging(ImGuiMouseButton_Right) ||
              (studio.dragging < 0 && ImGui::IsMouseDragging(ImGuiMouseButton_Left)))) {
    studio.view.offset_px.x() += io.MouseDelta.x;
    studio.view.offset_px.y() -= io.MouseDelta.y;
  }
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && studio.dragging >= 0) {
    studio.dragging = -1;
    state.SealHistory();
  }
}

}  // namespace

void DrawCanvasPanel(Studio& studio) {
  CanvasToolbar(studio);
  CanvasFrame f;
  f.origin = ImGui::GetCursorScreenPos();
  f.avail = ImGui::GetContentRegionAvail();
  f.avail.x = std::max(f.avail.x, 50.0f);
  f.avail.y = std::max(f.avail.y, 50.0f);
  ImGui::InvisibleButton("canvas", f.avail,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  f.hovered = ImGui::IsItemHovered();
  DrawCanvasScene(studio, f);
  // input: zoom around the cursor, pan, select, drag, add
  const ImGuiIO& io = ImGui::GetIO();
  f.mouse = Vec2(io.MousePos.x, io.MousePos.y);
  f.mouse_world = f.screen.ToWorld(f.mouse);
  Zoom(studio, f);
  DragRoadPoint(studio, f);
  ClickOnCanvas(studio, f);
  DragVehicleOrPan(studio, f);
  if (f.hovered && studio.dragging < 0) TrajectoryTooltip(studio, f.screen, f.mouse);
}

}  // namespace gdch::studio
