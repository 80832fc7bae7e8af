// Road editing: the template's parameters with the road regenerated live, lanes (width and
// centreline points: drag on the canvas, or edit, insert and delete here) and paths as
// sequences of lanes. Every change is one undoable edit, checked like any other.
#include <imgui.h>

#include <cstdio>

#include "app/studio/studio_ui.h"
#include "core/scenario/scenario_templates.h"

namespace gdch::studio {

namespace {

void Report(Studio& studio, const std::string& error) {
  if (!error.empty()) studio.error = error;
}

void TemplateSection(Studio& studio) {
  const ScenarioTemplate* t = nullptr;
  for (const ScenarioTemplate& c : ScenarioTemplates())
    if (c.name == studio.template_name) t = &c;
  if (!t) {
    ImGui::TextDisabled("not from a template in this session (File > New from template)");
    return;
  }
  ImGui::Text("template %s", t->name.c_str());
  for (const TemplateParam& p : t->params) {
    double v =
        studio.template_values.count(p.name) ? studio.template_values[p.name] : p.default_value;
    double lo = p.lo, hi = p.hi;
    if (ImGui::SliderScalar(p.name.c_str(), ImGuiDataType_Double, &v, &lo, &hi,
                            p.integer ? "%.0f" : "%.2f")) {
      if (p.integer) v = std::round(v);
      std::map<std::string, double> values = studio.template_values;
      values[p.name] = v;
      try {
        // the new road under the current vehicles
        const Scenario fresh = BuildScenarioFromTemplate(t->name, values);
        Scenario edited = studio.state.scenario();
        edited.road = fresh.road;
        const std::string e = studio.state.Apply("template " + p.name + " = " + std::to_string(v),
                                                 "template:" + p.name, edited);
        if (e.empty())
          studio.template_values = values;
        else
          studio.error = "the road with " + p.name + " = " + std::to_string(v) +
                         " does not fit the vehicles: " + e;
      } catch (const std::exception& e) {
        studio.error = e.what();
      }
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) studio.state.SealHistory();
    if (ImGui::IsItemHovered() && !p.help.empty()) ImGui::SetTooltip("%s", p.help.c_str());
  }
}

void LaneSection(Studio& studio) {
  const Scenario& s = studio.state.scenario();
  int& lane = studio.road_lane;
  if (s.road.lanes.empty()) {
    ImGui::TextDisabled("no lanes (paths are explicit polylines)");
    return;
  }
  lane = std::clamp(lane, 0, static_cast<int>(s.road.lanes.size()) - 1);
  if (ImGui::BeginCombo("lane", s.road.lanes[static_cast<size_t>(lane)].id.c_str())) {
    for (size_t k = 0; k < s.road.lanes.size(); ++k)
      if (ImGui::Selectable(s.road.lanes[k].id.c_str(), static_cast<int>(k) == lane))
        lane = static_cast<int>(k);
    ImGui::EndCombo();
  }
  const Lane& l = s.road.lanes[static_cast<size_t>(lane)];
  double width = l.width_m, lo = 2.0, hi = 6.0;
  if (ImGui::SliderScalar("width [m]", ImGuiDataType_Double, &width, &lo, &hi, "%.2f")) {
    Scenario e = s;
    e.road.lanes[static_cast<size_t>(lane)].width_m = width;
    Report(studio, studio.state.Apply("width of " + l.id, "lanewidth:" + l.id, e));
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) studio.state.SealHistory();
  ImGui::Text("centreline (%zu points; drag them on the canvas with Edit road on):",
              l.centreline.size());
  for (size_t k = 0; k < l.centreline.size(); ++k) {
    ImGui::PushID(static_cast<int>(k));
    double xy[2] = {l.centreline[k].x(), l.centreline[k].y()};
    ImGui::SetNextItemWidth(160);
    if (ImGui::DragScalarN("##p", ImGuiDataType_Double, xy, 2, 0.1f)) {
      Scenario e = s;
      e.road.lanes[static_cast<size_t>(lane)].centreline[k] = Vec2(xy[0], xy[1]);
      Report(studio, studio.state.Apply("move point of " + l.id,
                                        "lanepoint:" + l.id + ":" + std::to_string(k), e));
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) studio.state.SealHistory();
    ImGui::SameLine();
    if (ImGui::SmallButton("insert after")) {
      Scenario e = s;
      auto& pts = e.road.lanes[static_cast<size_t>(lane)].centreline;
      const Vec2 next =
          k + 1 < pts.size() ? pts[k + 1] : pts[k] + (pts[k] - pts[k > 0 ? k - 1 : k]);
      pts.insert(pts.begin() + static_cast<long>(k) + 1, 0.5 * (pts[k] + next));
      Report(studio, studio.state.Apply("insert point in " + l.id, "", e));
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("delete")) {
      Scenario e = s;
      e.road.lanes[static_cast<size_t>(lane)].centreline.erase(
          e.road.lanes[static_cast<size_t>(lane)].centreline.begin() + static_cast<long>(k));
      Report(studio, studio.state.Apply("delete point of " + l.id, "", e));
    }
    ImGui::PopID();
  }
}

void PathSection(Studio& studio) {
  const Scenario& s = studio.state.scenario();
  int& path = studio.road_path;
  if (s.road.paths.empty()) return;
  path = std::clamp(path, 0, static_cast<int>(s.road.paths.size()) - 1);
  if (ImGui::BeginCombo("path", s.road.paths[static_cast<size_t>(path)].id.c_str())) {
    for (size_t k = 0; k < s.road.paths.size(); ++k)
      if (ImGui::Selectable(s.road.paths[k].id.c_str(), static_cast<int>(k) == path))
        path = static_cast<int>(k);
    ImGui::EndCombo();
  }
  const PathDef& p = s.road.paths[static_cast<size_t>(path)];
  if (ImGui::BeginCombo("kind", PathKindName(p.kind))) {
    for (PathKind k : {PathKind::kThrough, PathKind::kLeftTurn, PathKind::kRightTurn,
                       PathKind::kMerge, PathKind::kExit})
      if (ImGui::Selectable(PathKindName(k), k == p.kind)) {
        Scenario e = s;
        e.road.paths[static_cast<size_t>(path)].kind = k;
        Report(studio, studio.state.Apply("kind of " + p.id, "", e));
      }
    ImGui::EndCombo();
  }
  if (p.lanes.empty()) {
    ImGui::TextDisabled("an explicit polyline of %zu points", p.points.size());
    return;
  }
  ImGui::Text("lanes in order:");
  for (size_t k = 0; k < p.lanes.size(); ++k) {
    ImGui::PushID(static_cast<int>(k));
    ImGui::BulletText("%s", p.lanes[k].c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("remove") && p.lanes.size() > 1) {
      Scenario e = s;
      e.road.paths[static_cast<size_t>(path)].lanes.erase(
          e.road.paths[static_cast<size_t>(path)].lanes.begin() + static_cast<long>(k));
      Report(studio, studio.state.Apply("remove lane from " + p.id, "", e));
    }
    ImGui::PopID();
  }
  if (ImGui::BeginCombo("append lane", "...")) {
    for (const Lane& l : s.road.lanes)
      if (ImGui::Selectable(l.id.c_str())) {
        Scenario e = s;
        e.road.paths[static_cast<size_t>(path)].lanes.push_back(l.id);
        Report(studio, studio.state.Apply("append " + l.id + " to " + p.id, "", e));
      }
    ImGui::EndCombo();
  }
}

}  // namespace

void DrawRoadPanel(Studio& studio) {
  ImGui::Checkbox("Edit road on the canvas (drag lane points)", &studio.edit_road);
  if (ImGui::CollapsingHeader("Template", ImGuiTreeNodeFlags_DefaultOpen)) TemplateSection(studio);
  if (ImGui::CollapsingHeader("Lanes", ImGuiTreeNodeFlags_DefaultOpen)) LaneSection(studio);
  if (ImGui::CollapsingHeader("Paths", ImGuiTreeNodeFlags_DefaultOpen)) PathSection(studio);
}

}  // namespace gdch::studio
