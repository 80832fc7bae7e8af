// Beliefs at the cursor: for l1 and robust vehicles the consistent (model, type) cells about
// every other vehicle, and for every vehicle what it chose.
#include <imgui.h>

#include <cstdio>

#include "app/studio/studio_ui.h"

namespace gdch::studio {

void DrawBeliefsPanel(Studio& studio) {
  if (!ImGui::Begin("Beliefs")) {
    ImGui::End();
    return;
  }
  const SolveOutput* out = studio.state.Solved();
  const int k = out ? out->Find(studio.state.cursor.level, studio.state.cursor.node) : -1;
  if (k < 0) {
    ImGui::TextDisabled(out ? "the cursor node is not on a played branch" : "solve to see beliefs");
    ImGui::End();
    return;
  }
  const ReachedNode& r = out->play.nodes[static_cast<size_t>(k)];
  const Scenario& s = out->scenario;
  const std::vector<double>& grid = s.game.type_grid;
  bool any = false;
  for (size_t i = 0; i < r.beliefs.size(); ++i) {
    for (const VehicleBelief& b : r.beliefs[i].about) {
      any = true;
      ImGui::Text("%s (%s) about %s%s", s.vehicles[i].name.c_str(), out->assignment[i].model.c_str(),
                  s.vehicles[static_cast<size_t>(b.vehicle)].name.c_str(), b.reset ? "  [reset: nothing stayed consistent]" : "");
      // the model x type grid, consistent cells filled
      if (ImGui::BeginTable(("cells" + std::to_string(i) + "_" + std::to_string(b.vehicle)).c_str(), static_cast<int>(grid.size()) + 1,
                            ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextDisabled("model \\ type");
        for (double g : grid) {
          ImGui::TableNextColumn();
          ImGui::Text("%.2f", g);
        }
        for (size_t m = 0; m < b.models.size(); ++m) {
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::Text("%s", b.models[m].c_str());
          for (size_t t = 0; t < grid.size(); ++t) {
            ImGui::TableNextColumn();
            const bool consistent = (b.masks[m] >> t) & 1u;
            if (consistent) ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, IM_COL32(90, 160, 90, 255));
            ImGui::Text(consistent ? "yes" : " ");
          }
        }
        ImGui::EndTable();
      }
    }
  }
  if (!any) ImGui::TextDisabled("no belief-forming vehicle (l1, robust) at this node");
  ImGui::Separator();
  // what each vehicle chose, with its probability
  for (size_t i = 0; i < r.solutions.size(); ++i) {
    const Solution& sol = r.solutions[i];
    std::string text;
    for (size_t j = 0; j < sol.trajectories.size(); ++j) {
      if (sol.mixed && sol.probabilities[j] < 1e-3) continue;
      char buf[48];
      std::snprintf(buf, sizeof buf, "%s%d (p %.2f)", text.empty() ? "" : ", ", sol.trajectories[j], sol.probabilities[j]);
      text += buf;
    }
    ImGui::TextWrapped("%s chose %s", s.vehicles[i].name.c_str(), text.c_str());
  }
  ImGui::End();
}

}  // namespace gdch::studio
