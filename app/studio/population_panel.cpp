// A population estimate (gdch estimate's estimate.json): the weights of the groups of tied
// cells with their bootstrap intervals (render/population_view), a group's cells on hover,
// the models' weights and the fits compared.
#include <imgui.h>

#include <filesystem>

#include "app/studio/studio_ui.h"
#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/io/estimate_files.h"
#include "render/population_view.h"

namespace gdch::studio {

bool Studio::OpenEstimate(const std::string& path) {
  const std::string file =
      std::filesystem::is_directory(path) ? (std::filesystem::path(path) / "estimate.json").string() : path;
  try {
    estimate = ParseEstimateJson(ReadFile(file), file);
  } catch (const InputError& e) {
    estimate_error = e.what();
    return false;
  } catch (const std::exception& e) {
    estimate_error = file + ": " + e.what();
    return false;
  }
  estimate_path = file;
  estimate_error.clear();
  return true;
}

namespace {

// the cells of the group under the mouse, one per line
void GroupTooltip(const PopulationEstimate& e, const std::string& tag) {
  // "ROLE:bar:GROUP"
  const size_t colon = tag.find(":bar:");
  if (colon == std::string::npos) return;
  const std::string role = tag.substr(0, colon);
  const int group = std::atoi(tag.c_str() + colon + 5);
  for (const RoleMixture& r : e.roles) {
    if (r.role != role || group < 0 || group >= static_cast<int>(r.groups.size())) continue;
    const CellGroup& g = r.groups[size_t(group)];
    ImGui::BeginTooltip();
    ImGui::Text("%.1f %% (95 %% interval %.1f to %.1f %%)", 100 * g.weight, 100 * g.ci_low, 100 * g.ci_high);
    if (g.cells.size() > 1) ImGui::TextUnformatted("cells tied on the data (one weight for all):");
    for (int c : g.cells) ImGui::BulletText("%s", CellLabel(e, c).c_str());
    ImGui::EndTooltip();
  }
}

void FitsTable(const PopulationEstimate& e) {
  if (!ImGui::BeginTable("fits", 5, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) return;
  for (const char* h : {"fit", "log-likelihood", "parameters", "AIC", "BIC"}) ImGui::TableSetupColumn(h);
  ImGui::TableHeadersRow();
  auto row = [](const std::string& name, double ll, int k, double aic, double bic) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name.c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", ll);
    ImGui::TableNextColumn();
    ImGui::Text("%d", k);
    ImGui::TableNextColumn();
    ImGui::Text("%.1f", aic);
    ImGui::TableNextColumn();
    ImGui::Text("%.1f", bic);
  };
  row("mixture", e.log_likelihood, e.parameters, e.aic, e.bic);
  for (const ModelFit& f : e.single_models) row(f.model + " alone", f.log_likelihood, f.parameters, f.aic, f.bic);
  ImGui::EndTable();
}

}  // namespace

void DrawPopulationPanel(Studio& studio) {
  ImGui::SetNextItemWidth(-140);
  const bool entered = ImGui::InputTextWithHint("##estimate", "estimate.json or the folder gdch estimate wrote",
                                                studio.estimate_path_buffer, sizeof studio.estimate_path_buffer,
                                                ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if ((ImGui::Button("Open estimate") || entered) && studio.estimate_path_buffer[0])
    studio.OpenEstimate(studio.estimate_path_buffer);
  if (!studio.estimate_error.empty())
    ImGui::TextColored(ImVec4(0.9f, 0.2f, 0.2f, 1), "%s", studio.estimate_error.c_str());
  const PopulationEstimate& e = studio.estimate;
  if (e.roles.empty()) {
    ImGui::TextDisabled("No estimate open: run gdch estimate GAMES --out DIR, then open DIR here.");
    return;
  }
  ImGui::Text("%s: %d games, tremble %.3g%s, log-likelihood %.2f, BIC %.1f", studio.estimate_path.c_str(), e.games,
              e.tremble, e.tremble_fitted ? " (fitted)" : "", e.log_likelihood, e.bic);
  for (const RoleMixture& r : e.roles)
    if (!r.converged) ImGui::TextColored(ImVec4(0.9f, 0.5f, 0.1f, 1), "EM did not converge for %s", r.role.c_str());
  // the figure over most of the panel, the fits beneath
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float table_h = ImGui::GetTextLineHeightWithSpacing() * (2.5f + e.single_models.size());
  const int w = std::max(400, static_cast<int>(avail.x)),
            h = std::max(260, static_cast<int>(avail.y - std::min(table_h, 0.4f * avail.y)));
  const render::Scene figure = render::BuildPopulationFigure(e, w, h);
  Vec2 mouse;
  if (DrawFigure(figure, w, h, &mouse)) GroupTooltip(e, TagAt(figure, mouse));
  FitsTable(e);
}

}  // namespace gdch::studio
