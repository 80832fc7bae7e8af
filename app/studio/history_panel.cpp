// The undo history: done edits (click one to undo back to it) and undone ones.
#include <imgui.h>

#include "app/studio/studio_ui.h"

namespace gdch::studio {

void DrawHistoryPanel(Studio& studio) {
  const std::vector<std::string> done = studio.state.history().DoneLabels();
  const std::vector<std::string> undone = studio.state.history().UndoneLabels();
  if (ImGui::Selectable("(opened)", done.empty())) {
    for (size_t k = 0; k < done.size(); ++k) studio.state.Undo();
  }
  for (size_t k = 0; k < done.size(); ++k)
    if (ImGui::Selectable((done[k] + "##d" + std::to_string(k)).c_str(), k + 1 == done.size()))
      for (size_t j = k + 1; j < done.size(); ++j) studio.state.Undo();
  for (size_t k = 0; k < undone.size(); ++k) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.55f, 0.55f, 0.55f, 1));
    if (ImGui::Selectable((undone[k] + "##u" + std::to_string(k)).c_str(), false))
      for (size_t j = 0; j <= k; ++j) studio.state.Redo();
    ImGui::PopStyleColor();
  }
}

}  // namespace gdch::studio
