// Beliefs at the cursor: for l1 and robust vehicles the consistent (model, type) cells about
// every other vehicle, and for every vehicle what it chose.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "app/studio/studio_ui.h"
#include "core/traj/trajectory_name.h"
#include "core/model/level_k_beliefs.h"
#include "core/model/robust.h"
#include "render/belief_view.h"

namespace gdch::studio {

namespace {

// the model x type grid of one belief, its consistent cells filled
void CellTable(const VehicleBelief& b, size_t i, const std::vector<double>& grid) {
  // the model x type grid, consistent cells filled
  if (ImGui::BeginTable(("cells" + std::to_string(i) + "_" + std::to_string(b.vehicle)).c_str(),
                        static_cast<int>(grid.size()) + 1,
                        ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame)) {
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
        if (consistent)
          ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, IM_COL32(90, 160, 90, 255));
        ImGui::Text(consistent ? "yes" : " ");
      }
    }
    ImGui::EndTable();
  }
}

// a level-k vehicle (k >= 2) about another: its belief, then what the level-(k-1) vehicle it
// believes in believes about it, and so on down to level 1, one header per level
void LevelChain(const SolveOutput& out, const ReachedNode& r, size_t i, const VehicleBelief& b) {
  const Scenario& s = out.scenario;
  const LevelKOptions options = out.assignment[i].options.As<LevelKOptions>();
  const std::vector<BeliefLevel> chain =
      LevelKBeliefChain(*out.session, options, static_cast<int>(i), b.vehicle, r.level, r.node);
  for (const BeliefLevel& step : chain) {
    const std::string& holder = s.vehicles[static_cast<size_t>(step.holder)].name;
    const std::string& subject = s.vehicles[static_cast<size_t>(step.belief.vehicle)].name;
    char title[256];
    if (step.level_k == options.level)
      std::snprintf(title, sizeof title, "reasoning level %d: %s believes %s is one of these%s###chain%zu_%d_%d", step.level_k,
                    holder.c_str(), subject.c_str(), step.belief.reset ? " [reset]" : "", i, b.vehicle, step.level_k);
    else
      std::snprintf(title, sizeof title, "reasoning level %d: what a level-%d %s believes about %s%s###chain%zu_%d_%d",
                    step.level_k, step.level_k, holder.c_str(), subject.c_str(), step.belief.reset ? " [reset]" : "",
                    i, b.vehicle, step.level_k);
    ImGui::SetNextItemOpen(step.level_k == options.level, ImGuiCond_Once);
    if (ImGui::TreeNode(title)) {
      CellTable(step.belief, i * 8 + static_cast<size_t>(step.level_k), s.game.type_grid);
      ImGui::TreePop();
    }
  }
}

// for robust vehicles: which believed cell of each other vehicle set the worst case
void WorstCells(const SolveOutput& out, const ReachedNode& r) {
  const Scenario& s = out.scenario;
  const std::vector<double>& grid = s.game.type_grid;
  for (size_t i = 0; i < r.beliefs.size(); ++i) {
    if (out.assignment[i].model != "robust") continue;
    const RobustSolver& solver = RobustFor(*out.session, static_cast<int>(i), out.types[i],
                                           out.assignment[i].options.As<RobustOptions>());
    const RobustNode& rn = solver.At(r.level, r.node);
    for (size_t j = 0; j < rn.worst_cell.size(); ++j) {
      const auto [m, g] = rn.worst_cell[j];
      if (m < 0 || g < 0) continue;
      ImGui::Text("%s's worst case about %s: the cell (%s, type %.2f)", s.vehicles[i].name.c_str(),
                  s.vehicles[j].name.c_str(),
                  solver.cell_models()[static_cast<size_t>(m)].c_str(),
                  grid[static_cast<size_t>(g)]);
    }
  }
}

// how one belief (picked by studio.belief_pick) evolved from the root to the cursor
void BeliefHistoryFigure(Studio& studio, const SolveOutput& out, const ReachedNode& r) {
  const Scenario& s = out.scenario;
  int& pick = studio.belief_pick;
  std::vector<std::pair<int, int>> pairs;  // (observer, about)
  for (size_t i = 0; i < r.beliefs.size(); ++i)
    for (const VehicleBelief& b : r.beliefs[i].about)
      pairs.push_back({static_cast<int>(i), b.vehicle});
  pick = std::clamp(pick, 0, static_cast<int>(pairs.size()) - 1);
  auto label = [&](const std::pair<int, int>& p) {
    return s.vehicles[static_cast<size_t>(p.first)].name + " about " +
           s.vehicles[static_cast<size_t>(p.second)].name;
  };
  if (ImGui::BeginCombo("belief", label(pairs[static_cast<size_t>(pick)]).c_str())) {
    for (size_t k = 0; k < pairs.size(); ++k)
      if (ImGui::Selectable(label(pairs[k]).c_str(), static_cast<int>(k) == pick))
        pick = static_cast<int>(k);
    ImGui::EndCombo();
  }
  const auto [observer, about] = pairs[static_cast<size_t>(pick)];
  render::BeliefHistory history;
  history.observer = s.vehicles[static_cast<size_t>(observer)].name + " (" +
                     out.assignment[static_cast<size_t>(observer)].model + ")";
  history.about = s.vehicles[static_cast<size_t>(about)].name;
  history.type_grid = s.game.type_grid;
  history.dt_p_s = s.game.dt_p_s;
  for (int64_t node : studio.state.PathToCursor()) {
    const int idx = out.Find(static_cast<int>(history.masks.size()), node);
    if (idx < 0) break;
    for (const VehicleBelief& b :
         out.play.nodes[static_cast<size_t>(idx)].beliefs[static_cast<size_t>(observer)].about)
      if (b.vehicle == about) {
        history.models = b.models;
        history.masks.push_back(b.masks);
        history.resets.push_back(b.reset);
      }
  }
  if (!history.masks.empty()) {
    // the chart takes the panel's width and, within limits, its height
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const int w = std::max(300, static_cast<int>(avail.x));
    const int h = std::clamp(static_cast<int>(0.6f * avail.y), 200, 600);
    DrawFigure(render::BuildBeliefView(history, w, h), w, h, nullptr);
  }
}

// the values the choices rest on: each trajectory's step safety against the others' best and
// worst case (what the automata and maxmax/maxmin compare) and its step progress
void ValuesAtNode(const SolveOutput& out, const ReachedNode& r) {
  const Scenario& s = out.scenario;
  const GameTree& tree = *out.tree;
  std::vector<int> members(static_cast<size_t>(tree.vehicle_count()));
  tree.NodeMembers(r.level, r.node, members.data());
  for (int i = 0; i < tree.vehicle_count(); ++i) {
    const LatticeNode& n =
        tree.lattice(i).nodes()[static_cast<size_t>(members[static_cast<size_t>(i)])];
    const FloatSpan best =
        out.session->StepSafety(StepSafetyReference::kBestCase, r.level, r.node, i);
    const FloatSpan worst =
        out.session->StepSafety(StepSafetyReference::kWorstCase, r.level, r.node, i);
    ImGui::Text("%s (%s, type %.2f)", s.vehicles[static_cast<size_t>(i)].name.c_str(),
                out.assignment[static_cast<size_t>(i)].model.c_str(),
                out.types[static_cast<size_t>(i)]);
    PushMonospace();  // the numbers' columns align
    if (ImGui::BeginTable(("values" + std::to_string(i)).c_str(), 6,
                          ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
      for (const char* h : {"trajectory", "maneuver", "target [m/s]", "u_s best", "u_s worst", "u_p"})
        ImGui::TableSetupColumn(h);
      ImGui::TableHeadersRow();
      for (int t = n.first_trajectory; t < n.first_trajectory + n.trajectory_count; ++t) {
        const Trajectory& tr = tree.lattice(i).trajectories()[static_cast<size_t>(t)];
        const size_t local = static_cast<size_t>(t - n.first_trajectory);
        ImGui::TableNextRow();
        if (r.solutions[static_cast<size_t>(i)].Contains(t))
          ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, IM_COL32(200, 235, 200, 255));
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(TrajectoryName(tr, t).c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(ManeuverName(tr.maneuver));
        ImGui::TableNextColumn();
        ImGui::Text("%.1f", tr.target_speed_mps);
        ImGui::TableNextColumn();
        ImGui::Text("%.3f", local < best.size() ? best[local] : 0.0f);
        ImGui::TableNextColumn();
        ImGui::Text("%.3f", local < worst.size() ? worst[local] : 0.0f);
        ImGui::TableNextColumn();
        ImGui::Text("%.3f", tree.progress(i, t));
      }
      ImGui::EndTable();
    }
    PopMonospace();
  }
  ImGui::TextDisabled("green rows: in the vehicle's solution");
}

// what each vehicle chose, with its probability
void Choices(const Scenario& s, const GameTree& tree, const ReachedNode& r) {
  for (size_t i = 0; i < r.solutions.size(); ++i) {
    const Solution& sol = r.solutions[i];
    std::string text;
    for (size_t j = 0; j < sol.trajectories.size(); ++j) {
      if (sol.mixed && sol.probabilities[j] < 1e-3) continue;
      const int t = sol.trajectories[j];
      char p[32];
      std::snprintf(p, sizeof p, " (p %.2f)", sol.probabilities[j]);
      text += (text.empty() ? "" : ", ") +
              TrajectoryName(tree.lattice(static_cast<int>(i)).trajectories()[static_cast<size_t>(t)], t) + p;
    }
    ImGui::TextWrapped("%s chose %s", s.vehicles[i].name.c_str(), text.c_str());
  }
}

}  // namespace

void DrawBeliefsPanel(Studio& studio) {
  const SolveOutput* out = studio.state.Solved();
  const int k = out ? out->Find(studio.state.cursor.level, studio.state.cursor.node) : -1;
  if (k < 0) {
    ImGui::TextDisabled(out ? "the cursor node is not on a played branch" : "solve to see beliefs");
    return;
  }
  const ReachedNode& r = out->play.nodes[static_cast<size_t>(k)];
  const Scenario& s = out->scenario;
  bool any = false;
  for (size_t i = 0; i < r.beliefs.size(); ++i) {
    for (const VehicleBelief& b : r.beliefs[i].about) {
      any = true;
      const bool chained =
          out->assignment[i].model == "l1" && out->assignment[i].options.As<LevelKOptions>().level >= 2;
      const std::string model =
          chained ? "l1, level " + std::to_string(out->assignment[i].options.As<LevelKOptions>().level)
                  : out->assignment[i].model;
      ImGui::Text("%s (%s) about %s%s", s.vehicles[i].name.c_str(), model.c_str(),
                  s.vehicles[static_cast<size_t>(b.vehicle)].name.c_str(),
                  b.reset ? "  [reset: nothing stayed consistent]" : "");
      if (chained)
        LevelChain(*out, r, i, b);  // grouped by reasoning level
      else
        CellTable(b, i, s.game.type_grid);
    }
  }
  WorstCells(*out, r);
  if (!any) ImGui::TextDisabled("no belief-forming vehicle (l1, robust) at this node");
  if (any &&
      ImGui::CollapsingHeader("Over the levels to this node", ImGuiTreeNodeFlags_DefaultOpen))
    BeliefHistoryFigure(studio, *out, r);
  ImGui::Separator();
  if (ImGui::CollapsingHeader("Values at this node")) ValuesAtNode(*out, r);
  Choices(s, *out->tree, r);
}

}  // namespace gdch::studio
