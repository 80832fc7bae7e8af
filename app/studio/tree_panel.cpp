// The game tree as an outline of the reached nodes: node statistics, the shown path, each
// vehicle's chosen joint actions; selecting a node shows it on the canvas.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <set>

#include "app/studio/studio_ui.h"
#include "core/traj/trajectory_name.h"

namespace gdch::studio {

namespace {

// vehicle i's trajectories by name, "P5.5#403, W#401"
std::string Names(const GameTree& tree, size_t vehicle, const std::vector<int>& trajectories) {
  std::string text;
  for (size_t k = 0; k < trajectories.size(); ++k)
    text += (k ? ", " : "") +
            TrajectoryName(tree.lattice(static_cast<int>(vehicle)).trajectories()[static_cast<size_t>(trajectories[k])],
                           trajectories[k]);
  return text;
}

// a joint action as "(P5.5#403, W#12)", vehicle by vehicle
std::string MemberList(const GameTree& tree, const std::vector<int>& members) {
  std::string text = "(";
  for (size_t i = 0; i < members.size(); ++i) text += (i ? ", " : "") + Names(tree, i, {members[i]});
  return text + ")";
}

// every compared model's chosen sets at the node, a line per model
void ComparedChoices(const Studio& studio, const SolveOutput& out, int index) {
  const auto& here = out.compared[static_cast<size_t>(index)];
  for (size_t m = 0; m < here.size(); ++m) {
    std::string text;
    for (size_t i = 0; i < here[m].size(); ++i) {
      text += (i ? "  " : "") + studio.state.scenario().vehicles[i].name + " {" + Names(*out.tree, i, here[m][i]) + "}";
    }
    ImGui::TextDisabled("  %-7s %s", out.compared_models[m].c_str(), text.c_str());
  }
}

// which compared models also play the joint action `members` at the node
void ModelsAlsoChoosing(const SolveOutput& out, int index, const std::vector<int>& members) {
  std::string models;
  const auto& here = out.compared[static_cast<size_t>(index)];
  for (size_t m = 0; m < here.size(); ++m) {
    bool all = true;
    for (size_t i = 0; i < here[m].size() && all; ++i)
      all = std::find(here[m][i].begin(), here[m][i].end(), members[i]) != here[m][i].end();
    if (all) models += (models.empty() ? "" : ",") + out.compared_models[m];
  }
  ImGui::TextColored(ImVec4(0.2f, 0.45f, 0.8f, 1), "  branch also chosen by: %s",
                     models.empty() ? "(no other model)" : models.c_str());
}

// the joint action as a selectable line: clicking draws it on the canvas from this node
void JointActionSelectable(Studio& studio, const ReachedNode& r, int index, int64_t a,
                           const std::vector<int>& members) {
  const std::string label = "joint action " + std::to_string(a) + " " + MemberList(*studio.state.Solved()->tree, members) +
                            "##a" + std::to_string(index) + "_" + std::to_string(a);
  const bool picked = studio.state.cursor.level == r.level && studio.state.cursor.node == r.node &&
                      studio.picked_action == members;
  if (ImGui::Selectable(label.c_str(), picked)) {
    studio.state.cursor.level = r.level;
    studio.state.cursor.node = r.node;
    studio.PickAction(members);
  }
}

// the node's tree line; returns whether it is open
bool NodeLine(Studio& studio, const SolveOutput& out, int index) {
  const ReachedNode& r = out.play.nodes[static_cast<size_t>(index)];
  const GameTree& tree = *out.tree;
  char label[128];
  std::snprintf(label, sizeof label, "level %d node %lld (%lld joint actions)##%d", r.level,
                static_cast<long long>(r.node),
                static_cast<long long>(tree.action_count(r.level, r.node)), index);
  const bool here = studio.state.cursor.level == r.level && studio.state.cursor.node == r.node;
  ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_DefaultOpen;
  if (here) flags |= ImGuiTreeNodeFlags_Selected;
  if (r.level + 1 >= tree.levels()) flags |= ImGuiTreeNodeFlags_Leaf;
  const bool open = ImGui::TreeNodeEx(label, flags);
  if (ImGui::IsItemClicked()) {
    studio.state.cursor.level = r.level;
    studio.state.cursor.node = r.node;
    studio.picked_action.clear();
  }
  return open;
}

void NodeOutline(Studio& studio, const SolveOutput& out, int index);

// the reached children through this node's played actions, each under its joint action
void ReachedChildren(Studio& studio, const SolveOutput& out, int index) {
  const ReachedNode& r = out.play.nodes[static_cast<size_t>(index)];
  const GameTree& tree = *out.tree;
  std::vector<std::set<int>> played_sets;
  for (const Solution& sol : r.solutions) {
    const std::vector<int> p = PlayedTrajectories(sol);
    played_sets.emplace_back(p.begin(), p.end());
  }
  std::vector<int> members(static_cast<size_t>(tree.vehicle_count()));
  for (int64_t a = 0; a < tree.action_count(r.level, r.node); ++a) {
    tree.ActionMembers(r.level, r.node, a, members.data());
    bool played = true;
    for (size_t i = 0; i < r.solutions.size() && played; ++i)
      played = played_sets[i].count(members[i]) > 0;
    if (!played) continue;
    const int c = out.Find(r.level + 1, tree.Child(r.level, r.node, a));
    if (c < 0) continue;
    JointActionSelectable(studio, r, index, a, members);
    if (!out.compared.empty()) ModelsAlsoChoosing(out, index, members);
    NodeOutline(studio, out, c);
  }
}

void NodeOutline(Studio& studio, const SolveOutput& out, int index) {
  if (!NodeLine(studio, out, index)) return;
  const ReachedNode& r = out.play.nodes[static_cast<size_t>(index)];
  if (!out.compared.empty()) ComparedChoices(studio, out, index);
  // the chosen sets, then the reached children
  for (size_t i = 0; i < r.solutions.size(); ++i) {
    const std::string chosen = Names(*out.tree, i, PlayedTrajectories(r.solutions[i]));
    ImGui::BulletText("%s plays {%s}", studio.state.scenario().vehicles[i].name.c_str(),
                      chosen.c_str());
  }
  if (r.level + 1 < out.tree->levels()) ReachedChildren(studio, out, index);
  ImGui::TreePop();
}

}  // namespace

void DrawTreePanel(Studio& studio) {
  const SolveOutput* out = studio.state.Solved();
  if (!out) {
    ImGui::TextDisabled("solve to see the tree (F5)");
  } else {
    const GameTree& tree = *out->tree;
    for (int k = 0; k < tree.levels(); ++k)
      ImGui::Text("level %d: %lld nodes, %lld joint actions", k,
                  static_cast<long long>(tree.node_count(k)),
                  static_cast<long long>(tree.edge_count(k)));
    ImGui::Text("%zu nodes reached by the played branches%s", out->play.nodes.size(),
                out->play.truncated ? " (truncated)" : "");
    ImGui::Checkbox("compare every model at these nodes (solves each one: slower)",
                    &studio.state.cursor.compare_models);
    ImGui::Separator();
    if (!out->play.nodes.empty()) NodeOutline(studio, *out, 0);
  }
}

}  // namespace gdch::studio
