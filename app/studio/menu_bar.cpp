// The menu bar (File, Edit, Game, View) with the shortcuts shown, the file dialogs, the
// error dialog, the unsaved-changes question and the recovery offer; and the keyboard shortcuts.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>  // key codes only: io.KeysDown is indexed by GLFW key (1.86)
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "app/studio/document_exchange.h"
#include "app/studio/studio_ui.h"
#include "core/io/exchange_files.h"
#include "core/io/scenario_json.h"
#include "core/scenario/scenario_templates.h"

namespace gdch::studio {

namespace {

// true when saved; a failure shows in the error dialog
bool SaveFile(Studio& studio, const std::string& path) {
  try {
    studio.state.Save(path);
    studio.AddRecent(studio.state.file_path());
    return true;
  } catch (const std::exception& e) {
    studio.error = std::string("save failed, the file on disk is unchanged: ") + e.what();
    return false;
  }
}

// a new document: the first template with its default parameters
void NewDocument(Studio& studio) {
  studio.RequestDocumentAction({DocumentAction::Kind::kNewFromTemplate, ScenarioTemplates().front().name});
}

void OpenFile(Studio& studio, const std::string& path) {
  studio.RequestDocumentAction({DocumentAction::Kind::kOpen, path});
}

// a folder browser under the path field: folders (click to enter) and the files of the
// folder of the path with one of `extensions` (click to pick)
void FileBrowser(char* buffer, size_t size, const std::vector<std::string>& extensions = {".json"}) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path current(buffer[0] ? buffer : ".");
  fs::path dir = fs::is_directory(current, ec) ? current : current.parent_path();
  if (dir.empty()) dir = ".";
  ImGui::TextDisabled("%s", fs::absolute(dir, ec).string().c_str());
  ImGui::BeginChild("files", ImVec2(480, 220), true);
  std::vector<fs::directory_entry> folders, files;
  for (const auto& e :
       fs::directory_iterator(dir, fs::directory_options::skip_permission_denied, ec)) {
    if (e.path().filename().string().rfind('.', 0) == 0) continue;  // hidden
    if (e.is_directory(ec))
      folders.push_back(e);
    else if (std::find(extensions.begin(), extensions.end(), e.path().extension().string()) != extensions.end())
      files.push_back(e);
  }
  auto by_name = [](const fs::directory_entry& a, const fs::directory_entry& b) {
    return a.path().filename() < b.path().filename();
  };
  std::sort(folders.begin(), folders.end(), by_name);
  std::sort(files.begin(), files.end(), by_name);
  auto set = [&](const fs::path& p) { std::snprintf(buffer, size, "%s", p.string().c_str()); };
  if (ImGui::Selectable("../")) set(fs::absolute(dir, ec).parent_path() / "");
  for (const auto& f : folders)
    if (ImGui::Selectable((f.path().filename().string() + "/").c_str())) set(f.path() / "");
  for (const auto& f : files)
    if (ImGui::Selectable(f.path().filename().string().c_str(), f.path() == current)) set(f.path());
  ImGui::EndChild();
}

}  // namespace

void DrawMenuBar(Studio& studio) {
  AppState& state = studio.state;
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New", "Ctrl+N")) NewDocument(studio);
    if (ImGui::BeginMenu("New from template")) {
      for (const ScenarioTemplate& t : ScenarioTemplates())
        if (ImGui::MenuItem(t.name.c_str()))
          studio.RequestDocumentAction({DocumentAction::Kind::kNewFromTemplate, t.name});
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Shipped scenarios")) {
      // the first folder of scenario_dirs that exists
      bool any = false;
      for (const std::string& dir : studio.scenario_dirs) {
        std::error_code ec;
        if (!std::filesystem::is_directory(dir, ec)) continue;
        std::vector<std::string> files;
        for (const auto& e : std::filesystem::directory_iterator(dir, ec))
          if (e.path().extension() == ".json") files.push_back(e.path().string());
        std::sort(files.begin(), files.end());
        for (const std::string& f : files)
          if (ImGui::MenuItem(std::filesystem::path(f).stem().string().c_str()))
            OpenFile(studio, f);
        any = !files.empty();
        if (any) break;
      }
      if (!any) ImGui::TextDisabled("no scenarios/ folder found");
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Open...", "Ctrl+O")) studio.open_dialog = true;
    if (ImGui::BeginMenu("Open recent", !studio.recent.empty())) {
      for (const std::string& r : studio.recent)
        if (ImGui::MenuItem(r.c_str())) OpenFile(studio, r);
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save", "Ctrl+S")) {
      if (state.file_path().empty())
        studio.save_as_dialog = true;
      else
        SaveFile(studio, "");
    }
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) studio.save_as_dialog = true;
    if (ImGui::MenuItem("Export figure (SVG/PNG)...", "Ctrl+E")) studio.export_dialog = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Import CommonRoad...")) studio.import_dialog = true;
    if (ImGui::MenuItem("Export played game (OpenSCENARIO, OpenDRIVE, CommonRoad)..."))
      studio.exchange_dialog = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) studio.RequestDocumentAction({DocumentAction::Kind::kQuit, ""});
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, state.history().CanUndo())) state.Undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z / Ctrl+Y", false, state.history().CanRedo()))
      state.Redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Delete vehicle", "Del", false, state.selected >= 0)) {
      const std::string e = state.DeleteVehicle(state.selected);
      if (!e.empty()) studio.error = e;
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Game")) {
    if (ImGui::MenuItem("Solve", "F5", false, !state.solve_job().running())) state.StartSolve();
    if (ImGui::MenuItem("Cancel solve", "Esc", false, state.solve_job().running()))
      state.solve_job().Cancel();
    if (ImGui::MenuItem("Step forward", "Right")) state.Step(1);
    if (ImGui::MenuItem("Step back", "Left")) state.Step(-1);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Fit to vehicles", "F")) studio.FitTo(render::FitTarget::kVehicles);
    if (ImGui::MenuItem("Fit to road")) studio.FitTo(render::FitTarget::kRoad);
    ImGui::MenuItem("Legend and scale bar", nullptr, &studio.show_legend);
    ImGui::MenuItem("Grid", "G", &studio.show_grid);
    ImGui::MenuItem("Candidate trajectories", "C", &studio.show_candidates);
    ImGui::Separator();
    // every panel, shown or hidden (a tab's close button hides it too)
    for (const PanelSlot& p : std::vector<PanelSlot>(studio.layout.panels())) {
      bool shown = p.visible;
      if (ImGui::MenuItem(p.name.c_str(), nullptr, &shown)) {
        if (shown)
          studio.layout.Show(p.name);
        else
          studio.layout.SetVisible(p.name, false);
      }
    }
    if (ImGui::BeginMenu("Text size")) {
      for (const float scale : {0.85f, 1.0f, 1.25f, 1.5f, 2.0f}) {
        char label[16];
        std::snprintf(label, sizeof label, "%.0f %%", 100.0f * scale);
        if (ImGui::MenuItem(label, nullptr, std::abs(studio.layout.ui_scale - scale) < 0.01f))
          studio.layout.ui_scale = scale;
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Reset layout")) {
      const float scale = studio.layout.ui_scale;  // the text size is not part of the layout
      studio.layout = studio.default_layout;
      studio.layout.ui_scale = scale;
    }
    ImGui::EndMenu();
  }
  // the document and its state on the right, or a confirmation for a few seconds
  const bool notice = !studio.notice.empty() && ImGui::GetTime() < studio.notice_until_s;
  const std::string title =
      notice ? studio.notice
             : (state.file_path().empty() ? std::string("(unsaved)") : state.file_path()) + (state.dirty() ? " *" : "");
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 20);
  ImGui::TextUnformatted(title.c_str());
  ImGui::EndMainMenuBar();
}

namespace {

// a path dialog: a text field with the path (no native dialog on a bare X server)
// the path field starts with `proposed` and has the keyboard: type a path, Enter accepts
template <typename OnAccept, typename OnCancel, typename Extra>
void PathDialog(Studio& studio, bool* open, const char* title, const char* action, const std::string& proposed,
                OnAccept on_accept, OnCancel on_cancel, Extra extra,
                const std::vector<std::string>& extensions = {".json"}) {
  if (*open) {
    ImGui::OpenPopup(title);
    *open = false;
    std::snprintf(studio.path_buffer, sizeof studio.path_buffer, "%s", proposed.c_str());
  }
  if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(480);
    const bool enter = ImGui::InputText("path", studio.path_buffer, sizeof studio.path_buffer,
                                        ImGuiInputTextFlags_EnterReturnsTrue);
    FileBrowser(studio.path_buffer, sizeof studio.path_buffer, extensions);
    extra();
    if (ImGui::Button(action) || enter) {
      on_accept(std::string(studio.path_buffer));
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      on_cancel();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

// the import's choices from the dialog's fields; `error` says what is wrong with them
CommonRoadImportOptions ImportChoices(const Studio& studio, std::string* error) {
  CommonRoadImportOptions o;
  std::stringstream ids(studio.import_vehicles);
  std::string item;
  while (std::getline(ids, item, ',')) {
    char* end = nullptr;
    const long long id = std::strtoll(item.c_str(), &end, 10);
    if (item.empty() || *end || id < 1) {
      *error = "obstacle ids: expected whole numbers >= 1 separated by commas, got \"" + std::string(studio.import_vehicles) + "\"";
      return o;
    }
    o.vehicles.push_back(id);
  }
  o.time_s = studio.import_time_s;
  if (studio.import_radius_m > 0 && o.vehicles.empty()) {
    o.near = Vec2(studio.import_near[0], studio.import_near[1]);
    o.radius_m = studio.import_radius_m;
  }
  return o;
}

void ImportChoicesFields(Studio& studio) {
  ImGui::SetNextItemWidth(240);
  ImGui::InputText("obstacle ids (empty: all present)", studio.import_vehicles, sizeof studio.import_vehicles);
  ImGui::SetNextItemWidth(240);
  ImGui::InputFloat("time [s]", &studio.import_time_s, 0.1f, 1.0f, "%.1f");
  ImGui::SetNextItemWidth(240);
  ImGui::InputFloat2("near x, y [m]", studio.import_near, "%.1f");
  ImGui::SetNextItemWidth(240);
  ImGui::InputFloat("radius [m] (0: none)", &studio.import_radius_m, 1.0f, 10.0f, "%.1f");
}

void PathDialogs(Studio& studio) {
  auto nothing = [] {};
  PathDialog(studio, &studio.open_dialog, "Open scenario", "Open", studio.state.file_path(),
             [&](const std::string& p) { OpenFile(studio, p); }, nothing, nothing);
  // a Save As that answers the unsaved-changes question runs the waiting action once saved;
  // cancelled, it drops the action (the edits stay)
  PathDialog(
      studio, &studio.save_as_dialog, "Save scenario as", "Save", studio.state.file_path(),
      [&](const std::string& p) {
        const bool saved = SaveFile(studio, p);
        if (!studio.save_as_for_guard) return;
        studio.save_as_for_guard = false;
        if (!saved) return;  // the question comes back with the error
        if (auto a = studio.guard.Saved()) studio.RunDocumentAction(*a);
      },
      [&] {
        if (!studio.save_as_for_guard) return;
        studio.save_as_for_guard = false;
        studio.guard.Cancel();
      },
      nothing);
  PathDialog(studio, &studio.export_dialog, "Export figure (.png or .svg)", "Export",
             studio.ProposedExportPath(), [&](const std::string& p) { studio.requests.export_path = p; }, nothing,
             [&] { ImGui::Checkbox("publication: 8.5 cm wide at 300 dpi (else 1600 x 1200 px)", &studio.export_publication); });
  PathDialog(
      studio, &studio.import_dialog, "Import CommonRoad (.xml)", "Import", "",
      [&](const std::string& p) {
        DocumentAction a{DocumentAction::Kind::kImport, p};
        std::string error;
        a.import_options = ImportChoices(studio, &error);
        if (!error.empty()) studio.error = error;
        else studio.RequestDocumentAction(a);
      },
      nothing, [&] { ImportChoicesFields(studio); }, {".xml"});
  PathDialog(
      studio, &studio.exchange_dialog, "Export played game (.xosc with .xodr, .xodr, or .xml for CommonRoad)",
      "Export", WithExtension(studio.ProposedExportPath(), ".xosc"),
      [&](const std::string& p) {
        try {
          studio.Notify(ExportDocument(studio.state, p));
        } catch (const std::exception& e) {
          studio.error = e.what();
        }
      },
      nothing, [] { ImGui::TextDisabled("the most probable outcome, as the Game panel's model and types play it"); },
      {".xosc", ".xodr", ".xml"});
}

// the last error, until acknowledged
void ErrorDialog(Studio& studio) {
  if (!studio.error.empty()) ImGui::OpenPopup("Error");
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(520);
    ImGui::TextUnformatted(studio.error.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK")) {
      studio.error.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

// an action that replaces or closes the document, asked while there are unsaved edits
void UnsavedChangesDialog(Studio& studio) {
  if (studio.guard.asking() && !ImGui::IsPopupOpen("Unsaved changes") && !studio.save_as_for_guard)
    ImGui::OpenPopup("Unsaved changes");
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const std::string what = studio.guard.pending() ? studio.guard.pending()->Describe() : "continue";
    ImGui::Text("The scenario has unsaved changes. Save them before you %s?", what.c_str());
    ImGui::TextDisabled("Enter: save, D: discard, Esc: cancel");
    const auto key = [](int glfw_key) { return ImGui::IsKeyPressed(glfw_key, false); };
    if (ImGui::Button("Save") || key(GLFW_KEY_ENTER) || key(GLFW_KEY_KP_ENTER)) {
      if (studio.state.file_path().empty()) {
        studio.save_as_for_guard = true;  // Save As answers; its save runs the action
        studio.save_as_dialog = true;
      } else if (SaveFile(studio, "")) {
        if (auto a = studio.guard.Saved()) studio.RunDocumentAction(*a);
      }
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard") || key(GLFW_KEY_D)) {
      if (auto a = studio.guard.Discard()) studio.RunDocumentAction(*a);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || key(GLFW_KEY_ESCAPE)) {
      studio.guard.Cancel();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

// a recovery file from a session that did not end cleanly
void RecoveryDialog(Studio& studio) {
  if (!studio.recovery_offer.empty()) ImGui::OpenPopup("Recover");
  if (ImGui::BeginPopupModal("Recover", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("An autosaved scenario from a session that did not end cleanly exists:\n%s",
                studio.recovery_offer.c_str());
    if (ImGui::Button("Restore")) {
      studio.RequestDocumentAction({DocumentAction::Kind::kRestore, studio.recovery_offer});
      studio.recovery_offer.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
      studio.recovery_offer.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace

void DrawDialogs(Studio& studio) {
  PathDialogs(studio);
  ErrorDialog(studio);
  UnsavedChangesDialog(studio);
  RecoveryDialog(studio);
}

void HandleShortcuts(Studio& studio) {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  AppState& state = studio.state;
  const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
  if (ctrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z)))
    shift ? state.Redo() : state.Undo();
  if (ctrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y))) state.Redo();
  auto pressed = [&](int glfw_key) {
    return glfw_key >= 0 && glfw_key < 512 && ImGui::IsKeyPressed(glfw_key);
  };
  if (ctrl && pressed(GLFW_KEY_S)) {
    if (shift || state.file_path().empty())
      studio.save_as_dialog = true;
    else
      SaveFile(studio, "");
  }
  if (ctrl && pressed(GLFW_KEY_O)) studio.open_dialog = true;
  if (ctrl && pressed(GLFW_KEY_N)) NewDocument(studio);
  if (ctrl && pressed(GLFW_KEY_E)) studio.export_dialog = true;
  if (ctrl && pressed(GLFW_KEY_Q)) studio.RequestDocumentAction({DocumentAction::Kind::kQuit, ""});
  if (ctrl) return;
  if (pressed(GLFW_KEY_F5) && !state.solve_job().running()) state.StartSolve();
  if (pressed(GLFW_KEY_ESCAPE)) {
    studio.adding_vehicle = false;
    state.solve_job().Cancel();
  }
  if (pressed(GLFW_KEY_RIGHT)) state.Step(1);
  if (pressed(GLFW_KEY_LEFT)) state.Step(-1);
  if (pressed(GLFW_KEY_F)) studio.FitTo(render::FitTarget::kVehicles);
  if (pressed(GLFW_KEY_C)) studio.show_candidates = !studio.show_candidates;
  if (pressed(GLFW_KEY_G)) studio.show_grid = !studio.show_grid;
  if (pressed(GLFW_KEY_DELETE) && state.selected >= 0) {
    const std::string e = state.DeleteVehicle(state.selected);
    if (!e.empty()) studio.error = e;
  }
}

}  // namespace gdch::studio
