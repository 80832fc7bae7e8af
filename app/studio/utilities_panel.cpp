// The joint-action utility matrix of the cursor node as a heat map (render/utility_view):
// hover for the values, click a cell to show that joint action on the canvas.
#include <imgui.h>

#include <cstdio>

#include "app/studio/studio_ui.h"
#include "render/utility_view.h"

namespace gdch::studio {

void DrawUtilitiesPanel(Studio& studio) {
  if (!ImGui::Begin("Utilities")) {
    ImGui::End();
    return;
  }
  const SolveOutput* out = studio.state.Solved();
  if (!out || out->tree->vehicle_count() < 2) {
    ImGui::TextDisabled(out ? "needs two vehicles or more" : "solve to see the utilities (F5)");
    ImGui::End();
    return;
  }
  const GameTree& tree = *out->tree;
  const Scenario& s = out->scenario;
  const int n = tree.vehicle_count();
  studio.utility_row = std::clamp(studio.utility_row, 0, n - 1);
  studio.utility_column = std::clamp(studio.utility_column, 0, n - 1);
  if (studio.utility_column == studio.utility_row)
    studio.utility_column = (studio.utility_row + 1) % n;
  // which vehicles are rows and columns
  auto vehicle_combo = [&](const char* label, int* v) {
    if (ImGui::BeginCombo(label, s.vehicles[static_cast<size_t>(*v)].name.c_str())) {
      for (int i = 0; i < n; ++i)
        if (ImGui::Selectable(s.vehicles[static_cast<size_t>(i)].name.c_str(), i == *v)) *v = i;
      ImGui::EndCombo();
    }
  };
  ImGui::SetNextItemWidth(140);
  vehicle_combo("rows", &studio.utility_row);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(140);
  vehicle_combo("columns", &studio.utility_column);
  ImGui::TextDisabled("cells: the row vehicle's step safety u_s (raw, before types)");
  render::UtilityViewOptions o;
  o.tree = &tree;
  o.level = studio.state.cursor.level;
  o.node = studio.state.cursor.node;
  o.row_vehicle = studio.utility_row;
  o.column_vehicle = studio.utility_column;
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const int w = std::max(200, static_cast<int>(avail.x)),
            h = std::max(200, static_cast<int>(avail.y) - 30);
  const render::Scene scene = render::BuildUtilityMatrix(o, w, h);
  Vec2 mouse;
  const bool hovered = DrawFigure(scene, w, h, &mouse);
  const std::string tag = hovered ? TagAt(scene, mouse) : "";
  int row = -1, column = -1;
  if (tag.rfind("cell:", 0) == 0 && std::sscanf(tag.c_str(), "cell:%d:%d", &row, &column) == 2) {
    // the joint action with these two local trajectories (the others at 0)
    std::vector<int> members(static_cast<size_t>(n));
    tree.NodeMembers(o.level, o.node, members.data());
    std::vector<int> action(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
      action[static_cast<size_t>(i)] =
          tree.lattice(i)
              .nodes()[static_cast<size_t>(members[static_cast<size_t>(i)])]
              .first_trajectory;
    action[static_cast<size_t>(o.row_vehicle)] += row;
    action[static_cast<size_t>(o.column_vehicle)] += column;
    const Trajectory& a =
        tree.lattice(o.row_vehicle)
            .trajectories()[static_cast<size_t>(action[static_cast<size_t>(o.row_vehicle)])];
    const Trajectory& b =
        tree.lattice(o.column_vehicle)
            .trajectories()[static_cast<size_t>(action[static_cast<size_t>(o.column_vehicle)])];
    ImGui::BeginTooltip();
    ImGui::Text("%s %s %.1f m/s  x  %s %s %.1f m/s",
                s.vehicles[static_cast<size_t>(o.row_vehicle)].name.c_str(),
                ManeuverName(a.maneuver), a.target_speed_mps,
                s.vehicles[static_cast<size_t>(o.column_vehicle)].name.c_str(),
                ManeuverName(b.maneuver), b.target_speed_mps);
    ImGui::Text("u_s of %s: %.3f, of %s: %.3f; gap %.2f m",
                s.vehicles[static_cast<size_t>(o.row_vehicle)].name.c_str(),
                tree.PairSafety(o.level, o.row_vehicle, o.column_vehicle,
                                action[static_cast<size_t>(o.row_vehicle)],
                                action[static_cast<size_t>(o.column_vehicle)]),
                s.vehicles[static_cast<size_t>(o.column_vehicle)].name.c_str(),
                tree.PairSafety(o.level, o.column_vehicle, o.row_vehicle,
                                action[static_cast<size_t>(o.column_vehicle)],
                                action[static_cast<size_t>(o.row_vehicle)]),
                tree.PairGap(o.level, o.row_vehicle, o.column_vehicle,
                             action[static_cast<size_t>(o.row_vehicle)],
                             action[static_cast<size_t>(o.column_vehicle)]));
    ImGui::TextDisabled("click: show on the canvas");
    ImGui::EndTooltip();
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) studio.PickAction(action);
  }
  if (!studio.picked_action.empty()) {
    if (ImGui::Button("Show the solution again")) studio.picked_action.clear();
  }
  ImGui::End();
}

}  // namespace gdch::studio
