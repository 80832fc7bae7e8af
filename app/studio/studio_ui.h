// The studio's user interface: one object holding the application state and the view
// state of the panels, and one function per panel (each in its own file). Builds ImGui
// draw lists only: no GLFW or GL, so a frame can be built headless (bench/, tests).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "app/studio/app_state.h"
#include "app/studio/document_guard.h"
#include "app/studio/layout.h"
#include "app/studio/sweep_job.h"
#include "core/data/population_estimate.h"
#include "render/palette.h"
#include "render/scene.h"
#include "render/scene_builder.h"
#include "render/scene_overlay.h"
#include "render/view_transform.h"

namespace gdch::studio {

/// Requests from the UI to the window layer (the one place that owns GLFW).
struct WindowRequests {
  bool quit = false;
  std::string screenshot_path;  // a PNG of the next frame
  std::string export_path;      // the canvas's scene as .svg or .png (render/, off-screen)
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
  /// What a fit frames (F: the vehicles, their trajectories and the intersection; Road).
  render::FitTarget fit = render::FitTarget::kVehicles;
  void FitTo(render::FitTarget target) {
    fit = target;
    fit_pending = true;
  }
  /// The legend, scale bar and time over the canvas (and in exports).
  bool show_legend = true;
  /// A metric grid under the canvas's scene, one line per scale bar length.
  bool show_grid = false;
  /// The scene's colours (the assets' palette.txt, read at start).
  render::Palette palette;
  /// The overlay at the cursor: the vehicles' names and colours, the time of the level (or
  /// of the timeline while it plays).
  render::OverlayOptions Overlay() const;
  /// Re-solve whenever the document, the shown model or the types change (the result shows
  /// as soon as it is ready; an edit during a solve restarts it).
  bool auto_solve = true;
  /// Folders searched for the shipped scenarios (File > Shipped scenarios).
  std::vector<std::string> scenario_dirs;
  /// Show every vehicle's candidate trajectories at the cursor node.
  bool show_candidates = true;
  /// Add-vehicle mode: the next click on a path adds a vehicle there.
  bool adding_vehicle = false;
  std::string add_path;
  /// Drag in progress (vehicle index) and pan in progress.
  int dragging = -1;
  /// The timeline: how far into the cursor's step the vehicles are drawn [s] (0: at the
  /// node, with its candidate trajectories), for the node it was set at; Play advances it in
  /// real time through the played branch.
  bool playing = false;
  void SetWithinStep(double within_s) {
    within_s_ = within_s;
    within_level_ = state.cursor.level;
    within_node_ = state.cursor.node;
  }
  /// The time into the cursor's step; 0 once the cursor moved by other means (arrows, tree).
  double WithinStep() const {
    return state.cursor.level == within_level_ && state.cursor.node == within_node_ ? within_s_ : 0.0;
  }
  /// Moves the cursor along the played branch to the level of `t_s` [s] and the vehicles
  /// into its step (past the last reached node they stay at its step's end); false when not
  /// solved.
  bool ShowTime(double t_s);
  /// The time of what the canvas shows: the cursor's level x dt_p plus the time into its step.
  double ShownTime() const { return state.cursor.level * state.scenario().game.dt_p_s + WithinStep(); }
  /// Where the panels are, which show and which tabs are selected (View menu, splitters).
  Layout layout;
  /// What View > Reset layout returns to: the assets' layout-default.txt, else the built-in.
  Layout default_layout;
  /// A panel to show and select in the next frame (script action `open`).
  std::string open_panel;
  /// The last error to show in the error dialog ("" none).
  std::string error;
  /// A confirmation shown in the menu bar for a few seconds ("exported ...").
  std::string notice;
  double notice_until_s = 0.0;  // ImGui time [s]
  void Notify(const std::string& text);
  /// What the export dialog proposes: `<scenario>-scene.png` beside the scenario file (in the
  /// working folder for an unsaved document).
  std::string ProposedExportPath() const;
  /// File dialog state.
  bool open_dialog = false, save_as_dialog = false, export_dialog = false;
  /// File > Import CommonRoad and File > Export played game (OpenSCENARIO, OpenDRIVE,
  /// CommonRoad), and the import's choices: obstacle ids ("12,40"; empty: all present), the
  /// time [s], and a point with a radius [m] (radius 0: no radius).
  bool import_dialog = false, exchange_dialog = false;
  char import_vehicles[256] = {0};
  float import_time_s = 0.0f, import_near[2] = {0.0f, 0.0f}, import_radius_m = 0.0f;
  /// Export as a publication figure (8.5 cm at 300 dpi, render/publication.h) instead of
  /// 1600 x 1200.
  bool export_publication = false;
  char path_buffer[1024] = {0};
  /// Recent files (most recent first).
  std::vector<std::string> recent;
  /// Actions that replace or close the document wait here for Save / Discard / Cancel while
  /// there are unsaved edits (RequestDocumentAction).
  DocumentGuard guard;
  /// The Save As dialog was opened to answer the guard's Save: its save runs the action.
  bool save_as_for_guard = false;
  /// An offered recovery file ("" none).
  std::string recovery_offer;

  /// A joint action of the cursor node picked in the utilities panel (its members are
  /// drawn as the chosen trajectories); empty: the solution's sets.
  std::vector<int> picked_action;
  /// The node the picked action belongs to (it is drawn only there).
  int picked_level = -1;
  int64_t picked_node = -1;
  /// Picks a joint action (its members, lattice-wide) at the cursor node.
  void PickAction(std::vector<int> members) {
    picked_action = std::move(members);
    picked_level = state.cursor.level;
    picked_node = state.cursor.node;
  }
  /// The utilities panel's row and column vehicles.
  int utility_row = 0, utility_column = 1;
  /// The belief whose history the Beliefs panel draws (index into the node's beliefs), and
  /// the lane and path the Road panel edits.
  int belief_pick = 0, road_lane = 0, road_path = 0;
  /// The population estimate the Population panel shows (gdch estimate's estimate.json),
  /// where it was read from, and what went wrong reading the last one ("" nothing).
  PopulationEstimate estimate;
  std::string estimate_path, estimate_error;
  char estimate_path_buffer[1024] = {0};
  /// Reads an estimate: `path` is an estimate.json or the folder holding one. False (the
  /// message in estimate_error, the estimate shown before kept) when it cannot be read.
  bool OpenEstimate(const std::string& path);
  /// The sweep of the open scenario.
  SweepJob sweep_job;
  SweepOptions sweep_options;
  /// Road editing on the canvas: lane centreline points become handles.
  bool edit_road = false;
  int dragged_lane = -1, dragged_point = -1;
  /// The template the document came from (live road parameters), "" none.
  std::string template_name;
  std::map<std::string, double> template_values;

  /// The scene options of the canvas at the cursor (solved tree, chosen sets).
  render::SceneViewOptions SceneOptions() const;
  /// Records a file in the recent list.
  void AddRecent(const std::string& path);
  /// Runs `action` now when the document has no unsaved edits, else asks first (the
  /// "Unsaved changes" dialog answers through `guard`).
  void RequestDocumentAction(DocumentAction action);
  /// Carries out an action the guard released: opens, starts from a template, restores or
  /// asks the window layer to quit; a failure shows in the error dialog.
  void RunDocumentAction(const DocumentAction& action);
  /// Writes the canvas's scene, fitted to width x height (or the publication size), as SVG
  /// (render/'s SVG canvas) or PNG (render/'s off-screen renderer in the current GL context,
  /// into a framebuffer object), with its legend. The format follows the extension.
  void ExportFigure(const std::string& path, int width_px, int height_px) const;

 private:
  double within_s_ = 0.0;
  int within_level_ = -1;
  int64_t within_node_ = -1;
};

// [SECTION] panels, one file each: each draws its contents into the area's current tab
// (the Scene into its own window); Studio::Frame draws the windows and tab bars
void DrawMenuBar(Studio& studio);
void DrawCanvasPanel(Studio& studio);
void DrawInspectorPanel(Studio& studio);
void DrawGamePanel(Studio& studio);
void DrawTreePanel(Studio& studio);
void DrawBeliefsPanel(Studio& studio);
void DrawHistoryPanel(Studio& studio);
void DrawUtilitiesPanel(Studio& studio);
void DrawSweepPanel(Studio& studio);
void DrawPopulationPanel(Studio& studio);
void DrawRoadPanel(Studio& studio);

/// Tables of numbers and trajectory names in the monospaced face (the second font of the
/// atlas, when loaded), so that their columns align; PopMonospace after.
void PushMonospace();
void PopMonospace();
/// The model's one-line description (its layer and summary) as the tooltip of the last item
/// while it is hovered.
void ModelTooltip(const ModelRegistry& models, const std::string& name);
/// Draws a figure scene (figure pixels, y up, w x h) at the cursor as an item; returns the
/// figure pixel under the mouse (y up) and whether the item is hovered.
bool DrawFigure(const render::Scene& scene, int width_px, int height_px, Vec2* mouse_px);
/// The tag of the topmost polygon of `scene` under a figure pixel ("" none).
std::string TagAt(const render::Scene& scene, const Vec2& figure_px);
void DrawDialogs(Studio& studio);
/// Keyboard shortcuts (read through io.KeysDown for keys ImGui 1.86 does not name).
void HandleShortcuts(Studio& studio);

}  // namespace gdch::studio
