// The game tree as an outline of the reached nodes: node statistics, the shown path, each
// vehicle's chosen joint actions; selecting a node shows it on the canvas.
#include <imgui.h>

#include <cstdio>
#include <set>

#include "app/studio/studio_ui.h"

namespace gdch::studio {

namespace {

void NodeOutline(Studio& studio, const SolveOutput& out, int index) {
  const ReachedNode& r = out.play.nodes[static_cast<size_t>(index)];
  const GameTree& tree = *out.tree;
  char label[128];
  std::snprintf(label, sizeof label, "level %d node %lld (%lld joint actions)##%d", r.level, static_cast<long long>(r.node),
                static_cast<long long>(tree.action_count(r.level, r.node)), index);
  const bool here = studio.state.cursor.level == r.level && studio.state.cursor.node == r.node;
  ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_DefaultOpen;
  if (here) flags |= ImGuiTreeNodeFlags_Selected;
  if (r.level + 1 >= tree.levels()) flags |= ImGuiTreeNodeFlags_Leaf;
  const bool open = ImGui::TreeNodeEx(label, flags);
  if (ImGui::IsItemClicked()) {
    studio.state.cursor.level = r.level;
    studio.state.cursor.node = r.node;
  }
  if (!open) return;
  // the chosen sets, then the reached children
  for (size_t i = 0; i < r.solutions.size(); ++i) {
    std::string chosen;
    for (int t : PlayedTrajectories(r.solutions[i])) chosen += (chosen.empty() ? "" : ",") + std::to_string(t);
    ImGui::BulletText("%s plays {%s}", studio.state.scenario().vehicles[i].name.c_str(), chosen.c_str());
  }
  if (r.level + 1 < tree.levels()) {
    std::vector<std::set<int>> played_sets;
    for (const Solution& sol : r.solutions) {
      const std::vector<int> p = PlayedTrajectories(sol);
      played_sets.emplace_back(p.begin(), p.end());
    }
    for (int64_t a = 0; a < tree.action_count(r.level, r.node); ++a) {
      // only children reached through this node's played actions
      std::vector<int> members(static_cast<size_t>(tree.vehicle_count()));
      tree.ActionMembers(r.level, r.node, a, members.data());
      bool played = true;
      for (size_t i = 0; i < r.solutions.size() && played; ++i) played = played_sets[i].count(members[i]) > 0;
      if (!played) continue;
      const int c = out.Find(r.level + 1, tree.Child(r.level, r.node, a));
      if (c >= 0) NodeOutline(studio, out, c);
    }
  }
  ImGui::TreePop();
}

}  // namespace

void DrawTreePanel(Studio& studio) {
  if (!ImGui::Begin("Tree")) {
    ImGui::End();
    return;
  }
  const SolveOutput* out = studio.state.Solved();
  if (!out) {
    ImGui::TextDisabled("solve to see the tree (F5)");
  } else {
    const GameTree& tree = *out->tree;
    for (int k = 0; k < tree.levels(); ++k)
      ImGui::Text("level %d: %lld nodes, %lld joint actions", k, static_cast<long long>(tree.node_count(k)),
                  static_cast<long long>(tree.edge_count(k)));
    ImGui::Text("%zu nodes reached by the played branches%s", out->play.nodes.size(), out->play.truncated ? " (truncated)" : "");
    ImGui::Separator();
    if (!out->play.nodes.empty()) NodeOutline(studio, *out, 0);
  }
  ImGui::End();
}

}  // namespace gdch::studio
