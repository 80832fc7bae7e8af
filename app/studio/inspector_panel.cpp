// The inspector: the selected vehicle's fields, model and type; every change is an edit.
#include <imgui.h>

#include <cstdio>
#include <cstdlib>

#include "app/studio/studio_ui.h"
#include "app/studio/user_messages.h"
#include "core/model/model_options.h"

namespace gdch::studio {

namespace {

// a numeric field bound to a JSON pointer: type a value (Enter applies it) or step with - and
// +; the tooltip gives the range. A value outside it is refused in the field's own words
// (NumberFieldRefusal) before it reaches the document; steps merge into one edit per field.
void NumberField(Studio& studio, const char* label, const std::string& pointer, double value,
                 double lo, double hi, const char* format) {
  double v = value;
  const double step = hi - lo > 20.0 ? 0.5 : 0.1, step_fast = 10.0 * step;
  if (ImGui::InputScalar(label, ImGuiDataType_Double, &v, &step, &step_fast, format,
                         ImGuiInputTextFlags_EnterReturnsTrue)) {
    const std::string refusal = NumberFieldRefusal(label, v, lo, hi);
    const std::string e = refusal.empty() ? studio.state.SetNumber(pointer, v, "field:" + pointer) : refusal;
    if (!e.empty()) studio.error = e;
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s: from %g to %g; type a value and press Enter, or step with - and +", label, lo, hi);
  if (ImGui::IsItemDeactivated()) studio.state.SealHistory();
}

// the vehicles, with Add and Delete
void VehicleList(Studio& studio) {
  AppState& state = studio.state;
  const Scenario& s = state.scenario();
  for (size_t k = 0; k < s.vehicles.size(); ++k) {
    char label[96];
    std::snprintf(label, sizeof label, "%s (id %d, %s, gamma %.2f)", s.vehicles[k].name.c_str(),
                  s.vehicles[k].id, s.vehicles[k].model.c_str(), s.vehicles[k].gamma);
    if (ImGui::Selectable(label, state.selected == static_cast<int>(k)))
      state.selected = static_cast<int>(k);
  }
  if (ImGui::Button("Add vehicle...")) ImGui::OpenPopup("add");
  if (ImGui::BeginPopup("add")) {
    for (const PathDef& p : s.road.paths)
      if (ImGui::MenuItem(p.id.c_str())) {
        studio.adding_vehicle = true;
        studio.add_path = p.id;
      }
    ImGui::EndPopup();
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(state.selected < 0);
  if (ImGui::Button("Delete (Del)")) {
    const std::string e = state.DeleteVehicle(state.selected);
    if (!e.empty()) studio.error = e;
  }
  ImGui::EndDisabled();
}

// the selected vehicle's name, path, position, motion and size
void VehicleFields(Studio& studio, int i) {
  AppState& state = studio.state;
  const Scenario& s = state.scenario();
  const VehicleDef& v = s.vehicles[static_cast<size_t>(i)];
  const std::string base = "/vehicles/" + std::to_string(i);
  ImGui::Text("%s on path %s", v.name.c_str(), v.path.c_str());
  // name and path
  char name[64];
  std::snprintf(name, sizeof name, "%s", v.name.c_str());
  if (ImGui::InputText("name", name, sizeof name, ImGuiInputTextFlags_EnterReturnsTrue)) {
    Scenario e = s;
    e.vehicles[static_cast<size_t>(i)].name = name;
    const std::string err = state.Apply("rename " + v.name, "", e);
    if (!err.empty()) studio.error = err;
  }
  if (ImGui::BeginCombo("path", v.path.c_str())) {
    for (const PathDef& p : s.road.paths)
      if (ImGui::Selectable(p.id.c_str(), p.id == v.path)) {
        Scenario e = s;
        e.vehicles[static_cast<size_t>(i)].path = p.id;
        e.vehicles[static_cast<size_t>(i)].s0_m = 0.0;
        const std::string err = state.Apply(v.name + " onto path " + p.id, "", e);
        if (!err.empty()) studio.error = err;
      }
    ImGui::EndCombo();
  }
  const double path_len = state.world().path(state.world().PathIndex(v.path)).length();
  NumberField(studio, "s0 [m]", base + "/s0_m", v.s0_m, 0.0, path_len, "%.2f");
  NumberField(studio, "speed [m/s]", base + "/speed_mps", v.speed_mps, 0.0,
              s.game.limits.max_speed_mps, "%.2f");
  NumberField(studio, "accel [m/s2]", base + "/accel_mps2", v.accel_mps2,
              -s.game.limits.max_accel_mps2, s.game.limits.max_accel_mps2, "%.2f");
  NumberField(studio, "length [m]", base + "/length_m", v.length_m, 1.0, 25.0, "%.2f");
  NumberField(studio, "width [m]", base + "/width_m", v.width_m, 0.5, 4.0, "%.2f");
}

// its behaviour model and its type, which snaps to the grid
void ModelAndType(Studio& studio, int i) {
  AppState& state = studio.state;
  const VehicleDef& v = state.scenario().vehicles[static_cast<size_t>(i)];
  if (ImGui::BeginCombo("model", v.model.c_str())) {
    for (const std::string& m : state.models().Names())
    {
      if (ImGui::Selectable(m.c_str(), m == v.model)) {
        const std::string err = state.SetModel(i, m);
        if (!err.empty()) studio.error = err;
      }
      ModelTooltip(state.models(), m);
    }
    ImGui::EndCombo();
  }
  ModelTooltip(state.models(), v.model);
  // the type snaps to the grid
  float gamma = static_cast<float>(v.gamma);
  if (ImGui::SliderFloat("gamma (type)", &gamma, -1.0f, 1.0f, "%.2f")) {
    const std::string err = state.SetGamma(i, gamma);
    if (!err.empty()) studio.error = err;
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) state.SealHistory();
}

// the type grid, editable as a list
void TypeGrid(Studio& studio) {
  AppState& state = studio.state;
  const Scenario& s = state.scenario();
  std::string text;
  for (double g : s.game.type_grid) {
    char b[32];
    std::snprintf(b, sizeof b, "%s%g", text.empty() ? "" : ", ", g);
    text += b;
  }
  char grid[256];
  std::snprintf(grid, sizeof grid, "%s", text.c_str());
  if (ImGui::InputText("type grid", grid, sizeof grid, ImGuiInputTextFlags_EnterReturnsTrue)) {
    std::vector<double> values;
    std::string item;
    bool ok = true;
    for (const char* c = grid;; ++c) {
      if (*c == ',' || *c == 0) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.find_first_not_of(" ") == std::string::npos ||
            (end && *end && std::string(end).find_first_not_of(" ") != std::string::npos))
          ok = false;
        values.push_back(v);
        item.clear();
        if (*c == 0) break;
      } else {
        item += *c;
      }
    }
    if (!ok) {
      studio.error =
          "type grid: expected numbers separated by commas, got \"" + std::string(grid) + "\"";
    } else {
      Scenario e = s;
      e.game.type_grid = values;
      const std::string err = state.Apply("type grid", "", e);
      if (!err.empty()) studio.error = err;
    }
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("increasing types in [-1, 1], Enter to apply");
}

// the model's options: every option it takes, blank for the default
void ModelOptionFields(Studio& studio, int i) {
  AppState& state = studio.state;
  const Scenario& s = state.scenario();
  const VehicleDef& v = s.vehicles[static_cast<size_t>(i)];
  ImGui::Text("options of %s:", v.model.c_str());
  const BehaviourModel* model = state.models().Find(v.model);
  for (const std::string& key : model ? model->option_names() : std::vector<std::string>{}) {
    const auto it = v.options.find(key);
    std::string shown;
    if (it != v.options.end()) {
      if (const double* d = std::get_if<double>(&it->second)) {
        char b[32];
        std::snprintf(b, sizeof b, "%g", *d);
        shown = b;
      } else if (const bool* b = std::get_if<bool>(&it->second)) {
        shown = *b ? "true" : "false";
      } else {
        shown = std::get<std::string>(it->second);
      }
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s", shown.c_str());
    if (ImGui::InputTextWithHint(key.c_str(), "default", buf, sizeof buf,
                                 ImGuiInputTextFlags_EnterReturnsTrue)) {
      Scenario e = s;
      auto& options = e.vehicles[static_cast<size_t>(i)].options;
      const std::string text = buf;
      char* end = nullptr;
      const double number = std::strtod(text.c_str(), &end);
      if (text.empty())
        options.erase(key);
      else if (text == "true" || text == "false")
        options[key] = text == "true";
      else if (end && *end == 0)
        options[key] = number;
      else
        options[key] = text;
      const std::string err = state.Apply("option " + key + " of " + v.name, "", e);
      if (!err.empty()) studio.error = err;
    }
  }
}

}  // namespace

void DrawInspectorPanel(Studio& studio) {
  AppState& state = studio.state;
  const Scenario& s = state.scenario();
  VehicleList(studio);
  ImGui::Separator();
  if (state.selected < 0 || state.selected >= static_cast<int>(s.vehicles.size())) {
    ImGui::TextDisabled("select a vehicle on the canvas or in the list");
    return;
  }
  const int i = state.selected;
  VehicleFields(studio, i);
  ModelAndType(studio, i);
  TypeGrid(studio);
  ModelOptionFields(studio, i);
}

}  // namespace gdch::studio
