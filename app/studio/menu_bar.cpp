// The menu bar (File, Edit, Game, View) with the shortcuts shown, the file dialogs, the
// error dialog, the quit confirmation and the recovery offer; and the keyboard shortcuts.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>  // key codes only: io.KeysDown is indexed by GLFW key (1.86)
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "app/studio/studio_ui.h"
#include "core/io/scenario_json.h"
#include "core/scenario/scenario_templates.h"

namespace gdch::studio {

namespace {

void OpenFile(Studio& studio, const std::string& path) {
  try {
    studio.state.Open(path);
    studio.template_name.clear();
    studio.AddRecent(path);
    studio.fit_pending = true;
  } catch (const std::exception& e) {
    studio.error = e.what();
  }
}

void SaveFile(Studio& studio, const std::string& path) {
  try {
    studio.state.Save(path);
    studio.AddRecent(studio.state.file_path());
  } catch (const std::exception& e) {
    studio.error = std::string("save failed, the file on disk is unchanged: ") + e.what();
  }
}

void FromTemplate(Studio& studio, const ScenarioTemplate& t) {
  try {
    studio.state.Reset(BuildScenarioFromTemplate(t.name, {}));
    studio.template_name = t.name;
    studio.template_values.clear();
    studio.fit_pending = true;
  } catch (const std::exception& e) {
    studio.error = e.what();
  }
}

// a folder browser under the path field: folders (click to enter) and the .json files of
// the folder of the path (click to pick)
void FileBrowser(char* buffer, size_t size) {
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
    else if (e.path().extension() == ".json")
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
    if (ImGui::BeginMenu("New from template")) {
      for (const ScenarioTemplate& t : ScenarioTemplates())
        if (ImGui::MenuItem(t.name.c_str())) FromTemplate(studio, t);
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
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) studio.confirm_quit = true;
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
    if (ImGui::MenuItem("Fit to scene", "F")) studio.fit_pending = true;
    ImGui::MenuItem("Candidate trajectories", "C", &studio.show_candidates);
    ImGui::EndMenu();
  }
  // the document and its state on the right
  const std::string title =
      (state.file_path().empty() ? std::string("(unsaved)") : state.file_path()) +
      (state.dirty() ? " *" : "");
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 20);
  ImGui::TextUnformatted(title.c_str());
  ImGui::EndMainMenuBar();
}

namespace {

// a path dialog: a text field with the path (no native dialog on a bare X server)
template <typename OnAccept>
void PathDialog(Studio& studio, bool* open, const char* title, const char* action,
                OnAccept on_accept) {
  if (*open) {
    ImGui::OpenPopup(title);
    *open = false;
    std::snprintf(studio.path_buffer, sizeof studio.path_buffer, "%s",
                  studio.state.file_path().c_str());
  }
  if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::SetNextItemWidth(480);
    const bool enter = ImGui::InputText("path", studio.path_buffer, sizeof studio.path_buffer,
                                        ImGuiInputTextFlags_EnterReturnsTrue);
    FileBrowser(studio.path_buffer, sizeof studio.path_buffer);
    if (ImGui::Button(action) || enter) {
      on_accept(std::string(studio.path_buffer));
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

void PathDialogs(Studio& studio) {
  PathDialog(studio, &studio.open_dialog, "Open scenario", "Open",
             [&](const std::string& p) { OpenFile(studio, p); });
  PathDialog(studio, &studio.save_as_dialog, "Save scenario as", "Save",
             [&](const std::string& p) { SaveFile(studio, p); });
  PathDialog(studio, &studio.export_dialog, "Export figure (.svg or .png)", "Export",
             [&](const std::string& p) { studio.requests.export_path = p; });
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

// quitting with unsaved changes asks
void QuitDialog(Studio& studio) {
  if (studio.confirm_quit) {
    studio.confirm_quit = false;
    if (studio.state.dirty())
      ImGui::OpenPopup("Unsaved changes");
    else
      studio.requests.quit = true;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The scenario has unsaved changes.");
    if (ImGui::Button("Save and quit")) {
      if (studio.state.file_path().empty())
        studio.save_as_dialog = true;
      else {
        SaveFile(studio, "");
        studio.requests.quit = studio.error.empty();
      }
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard and quit")) {
      studio.requests.quit = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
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
      try {
        Scenario s = LoadScenarioFile(studio.recovery_offer);
        studio.state.Reset(s);
        studio.fit_pending = true;
      } catch (const std::exception& e) {
        studio.error = e.what();
      }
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
  QuitDialog(studio);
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
  if (ctrl && pressed(GLFW_KEY_E)) studio.export_dialog = true;
  if (ctrl && pressed(GLFW_KEY_Q)) studio.confirm_quit = true;
  if (ctrl) return;
  if (pressed(GLFW_KEY_F5) && !state.solve_job().running()) state.StartSolve();
  if (pressed(GLFW_KEY_ESCAPE)) {
    studio.adding_vehicle = false;
    state.solve_job().Cancel();
  }
  if (pressed(GLFW_KEY_RIGHT)) state.Step(1);
  if (pressed(GLFW_KEY_LEFT)) state.Step(-1);
  if (pressed(GLFW_KEY_F)) studio.fit_pending = true;
  if (pressed(GLFW_KEY_C)) studio.show_candidates = !studio.show_candidates;
  if (pressed(GLFW_KEY_DELETE) && state.selected >= 0) {
    const std::string e = state.DeleteVehicle(state.selected);
    if (!e.empty()) studio.error = e;
  }
}

}  // namespace gdch::studio
