// The critical-scenario sweep of the open scenario in the background: progress, then the
// mean-success-vs-SD plot (render/plot, the paper's Fig. 4) and the summary table.
#include <imgui.h>

#include <thread>

#include "app/studio/studio_ui.h"
#include "render/plot.h"

namespace gdch::studio {

void DrawSweepPanel(Studio& studio) {
  SweepJob& job = studio.sweep_job;
  const Scenario& s = studio.state.scenario();
  ImGui::Text("%zu sweep axis(es) in the scenario; models:", s.sweep.size());
  // which models the homogeneous populations play: check boxes that wrap at the panel's edge
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  bool first = true;
  for (const std::string& m : studio.state.models().Names()) {
    bool on = std::find(studio.sweep_options.models.begin(), studio.sweep_options.models.end(),
                        m) != studio.sweep_options.models.end();
    const ImGuiStyle& style = ImGui::GetStyle();
    const float w = ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + ImGui::CalcTextSize(m.c_str()).x;
    if (!first) {
      ImGui::SameLine();
      if (ImGui::GetCursorScreenPos().x + w > right) ImGui::NewLine();
    }
    first = false;
    if (ImGui::Checkbox(m.c_str(), &on)) {
      auto& ms = studio.sweep_options.models;
      if (on)
        ms.push_back(m);
      else
        ms.erase(std::remove(ms.begin(), ms.end(), m), ms.end());
    }
  }
  if (job.running()) {
    const float f =
        job.total() > 0 ? static_cast<float>(job.done()) / static_cast<float>(job.total()) : 0.0f;
    char label[64];
    std::snprintf(label, sizeof label, "%lld / %lld rollouts", static_cast<long long>(job.done()),
                  static_cast<long long>(job.total()));
    ImGui::ProgressBar(f, ImVec2(-80, 0), label);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) job.Cancel();
  } else {
    ImGui::BeginDisabled(studio.sweep_options.models.empty());
    if (ImGui::Button("Run sweep")) {
      studio.sweep_options.threads =
          static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      job.Start(s, studio.sweep_options);
    }
    ImGui::EndDisabled();
    if (!job.error().empty())
      ImGui::TextColored(ImVec4(0.9f, 0.2f, 0.2f, 1), "%s", job.error().c_str());
  }
  const std::vector<SummaryRow> summary = job.summary();
  if (!summary.empty()) {
    // the table
    if (ImGui::BeginTable("summary", 5, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
      for (const char* h :
           {"population", "mean success", "SD across types", "crash rate", "rollouts"})
        ImGui::TableSetupColumn(h);
      ImGui::TableHeadersRow();
      for (const SummaryRow& r : summary) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(r.population.c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%.3f", r.mean_success);
        ImGui::TableNextColumn();
        ImGui::Text("%.3f", r.sd_success);
        ImGui::TableNextColumn();
        ImGui::Text("%.3f", r.crash_rate);
        ImGui::TableNextColumn();
        ImGui::Text("%lld", static_cast<long long>(r.count));
      }
      ImGui::EndTable();
    }
    // the plot
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const int w = std::max(300, static_cast<int>(avail.x)),
              h = std::max(220, static_cast<int>(avail.y));
    DrawFigure(render::BuildPlotFigure(render::SweepPanels(summary), w, h), w, h, nullptr);
  }
}

}  // namespace gdch::studio
