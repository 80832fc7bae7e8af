// The joint-action utility matrix of the cursor node as a heat map (render/utility_view):
// hover for the values, click a cell to show that joint action on the canvas.
#include <imgui.h>

#include <cstdio>

#include "app/studio/studio_ui.h"
#include "render/utility_view.h"

namespace gdch::studio {

namespace {

// a combo of the scenario's vehicles by name
void VehicleCombo(const char* label, const Scenario& s, int* v) {
  if (ImGui::BeginCombo(label, s.vehicles[static_cast<size_t>(*v)].name.c_str())) {
    for (int i = 0; i < static_cast<int>(s.vehicles.size()); ++i)
      if (ImGui::Selectable(s.vehicles[static_cast<size_t>(i)].name.c_str(), i == *v)) *v = i;
    ImGui::EndCombo();
  }
}

// the joint action of the cell (row, column): those two vehicles' local trajectories, every
// other vehicle at its first trajectory of the node
std::vector<int> CellJointAction(const GameTree& tree, const render::UtilityViewOptions& o, int row,
                                 int column) {
  const int n = tree.vehicle_count();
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
  return action;
}

// the two trajectories of a cell, both vehicles' step safety and their gap
void CellTooltip(const GameTree& tree, const Scenario& s, const render::UtilityViewOptions& o,
                 const std::vector<int>& action) {
  const int ra = action[static_cast<size_t>(o.row_vehicle)];
  const int ca = action[static_cast<size_t>(o.column_vehicle)];
  const Trajectory& a = tree.lattice(o.row_vehicle).trajectories()[static_cast<size_t>(ra)];
  const Trajectory& b = tree.lattice(o.column_vehicle).trajectories()[static_cast<size_t>(ca)];
  const char* row_name = s.vehicles[static_cast<size_t>(o.row_vehicle)].name.c_str();
  const char* column_name = s.vehicles[static_cast<size_t>(o.column_vehicle)].name.c_str();
  ImGui::BeginTooltip();
  ImGui::Text("%s %s %.1f m/s  x  %s %s %.1f m/s", row_name, ManeuverName(a.maneuver),
              a.target_speed_mps, column_name, ManeuverName(b.maneuver), b.target_speed_mps);
  ImGui::Text("u_s of %s: %.3f, of %s: %.3f; gap %.2f m", row_name,
              tree.PairSafety(o.level, o.row_vehicle, o.column_vehicle, ra, ca), column_name,
              tree.PairSafety(o.level, o.column_vehicle, o.row_vehicle, ca, ra),
              tree.PairGap(o.level, o.row_vehicle, o.column_vehicle, ra, ca));
  ImGui::TextDisabled("click: show on the canvas");
  ImGui::EndTooltip();
}

}  // namespace

void DrawUtilitiesPanel(Studio& studio) {
  const SolveOutput* out = studio.state.Solved();
  if (!out || out->tree->vehicle_count() < 2) {
    ImGui::TextDisabled(out ? "needs two vehicles or more" : "solve to see the utilities (F5)");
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
  ImGui::SetNextItemWidth(140);
  VehicleCombo("rows", s, &studio.utility_row);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(140);
  VehicleCombo("columns", s, &studio.utility_column);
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
    const std::vector<int> action = CellJointAction(tree, o, row, column);
    CellTooltip(tree, s, o, action);
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) studio.PickAction(action);
  }
  if (!studio.picked_action.empty()) {
    if (ImGui::Button("Show the solution again")) studio.picked_action.clear();
  }
}

}  // namespace gdch::studio
