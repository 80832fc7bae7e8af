// The studio's user interface: one object holding the application state and the view
// state of the panels, and one function per panel (each in its own file). Builds ImGui
// draw lists only: no GLFW or GL, so a frame can be built headless (bench/, tests).
#pragma once

#include <string>
#include <vector>

#include "app/studio/app_state.h"
#include "render/scene_builder.h"
#include "render/view_transform.h"

namespace gdch::studio {

/// Requests from the UI to the window layer (the one place that owns GLFW).
struct WindowRequests {
  bool quit = false;
  std::string screenshot_path;  // a PNG of the next frame
};

class Studio {
 public:
  explicit Studio(Scenario scenario);
  AppState state;
  WindowRequests requests;

  /// Builds one frame of the whole UI (between ImGui::NewFrame and ImGui::Render).
  void Frame();

  // [SECTION] shared view state
  /// The canvas transform [px per m, offsets]; refit when `fit_pending`.
  render::ViewTransform view;
  bool fit_pending = true;
  /// Show every vehicle's candidate trajectories at the cursor node.
  bool show_candidates = true;
  /// Add-vehicle mode: the next click on a path adds a vehicle there.
  bool adding_vehicle = false;
  std::string add_path;
  /// Drag in progress (vehicle index) and pan in progress.
  int dragging = -1;
  /// Timeline playback over the horizon [s] (negative: not playing).
  double play_time_s = -1.0;
  bool playing = false;
  /// The last error to show in the error dialog ("" none).
  std::string error;
  /// File dialog state.
  bool open_dialog = false, save_as_dialog = false, export_dialog = false;
  char path_buffer[1024] = {0};
  /// Recent files (most recent first) and the quit confirmation.
  std::vector<std::string> recent;
  bool confirm_quit = false;
  /// An offered recovery file ("" none).
  std::string recovery_offer;

  /// The scene options of the canvas at the cursor (solved tree, chosen sets).
  render::SceneViewOptions SceneOptions() const;
  /// Records a file in the recent list.
  void AddRecent(const std::string& path);
  /// Writes the current view's scene as SVG.
  void ExportSvg(const std::string& path, int width_px, int height_px) const;
};

// [SECTION] panels, one file each
void DrawMenuBar(Studio& studio);
void DrawCanvasPanel(Studio& studio);
void DrawInspectorPanel(Studio& studio);
void DrawGamePanel(Studio& studio);
void DrawTreePanel(Studio& studio);
void DrawBeliefsPanel(Studio& studio);
void DrawHistoryPanel(Studio& studio);
void DrawDialogs(Studio& studio);
/// Keyboard shortcuts (read through io.KeysDown for keys ImGui 1.86 does not name).
void HandleShortcuts(Studio& studio);

}  // namespace gdch::studio
