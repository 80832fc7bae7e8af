// Everything the studio edits and shows, in one object; no ImGui, GLFW or GL here, so the
// whole editing model is testable without a window.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/solve_job.h"
#include "app/studio/undo_stack.h"
#include "core/scenario/scenario.h"
#include "core/scenario/world.h"

namespace gdch::studio {

/// What the game panels show: the node, the model and the types.
struct GameCursor {
  int level = 0;
  int64_t node = 0;
  /// "" plays each vehicle's own model (the scenario's assignment); else every vehicle
  /// plays this model.
  std::string model;
  /// Types by vehicle index; empty: the vehicles' own gammas.
  std::vector<double> types;
  /// Also solve every built-in model at the reached nodes (the tree panel marks each
  /// model's branches).
  bool compare_models = false;
};

class AppState {
 public:
  /// Starts with `scenario` as an unsaved, unnamed document.
  explicit AppState(Scenario scenario);

  // [SECTION] document
  const Scenario& scenario() const { return scenario_; }
  const World& world() const { return *world_; }
  const std::string& file_path() const { return file_path_; }
  /// The behaviour models the studio offers (the built-in ones).
  const ModelRegistry& models() const { return models_; }
  /// True when the scenario differs from what was last saved or opened.
  bool dirty() const { return history_.revision() != saved_revision_; }
  /// Loads a scenario file (InputError/runtime_error on failure, the document unchanged).
  void Open(const std::string& path);
  /// Saves atomically to `path` (or the current path); on failure throws and stays dirty.
  void Save(const std::string& path = "");
  /// Replaces the document with a new unsaved one (a template).
  void Reset(Scenario scenario);

  // [SECTION] edits: each validates the result (CheckScenario and a World build) and
  // returns an error message without changing anything when it is invalid
  std::string Apply(const std::string& label, const std::string& merge_key, const Scenario& edited);
  /// Sets a numeric field by JSON pointer ("/vehicles/0/speed_mps").
  std::string SetNumber(const std::string& pointer, double value,
                        const std::string& merge_key = "");
  std::string SetModel(int vehicle, const std::string& model);
  /// Sets gamma, snapped to the nearest type of the grid.
  std::string SetGamma(int vehicle, double gamma);
  /// Moves a vehicle along its path to arc position s [m] (drags merge per vehicle).
  std::string MoveVehicle(int vehicle, double s_m);
  std::string AddVehicle(const std::string& path, double s_m);
  std::string DeleteVehicle(int vehicle);
  void Undo();
  void Redo();
  /// Ends merging of consecutive edits (a drag ended).
  void SealHistory() { history_.Seal(); }
  const UndoStack& history() const { return history_; }

  // [SECTION] selection and the game
  int selected = -1;  // vehicle index or -1
  GameCursor cursor;
  SolveJob& solve_job() { return *solve_job_; }
  /// Starts solving the current scenario with the cursor's model and types.
  void StartSolve();
  /// What a solve depends on (document revision, shown model, types), and what the last
  /// started solve was for: they differ when the shown solution is out of date.
  std::string SolveKey() const;
  const std::string& started_solve_key() const { return started_solve_key_; }
  /// The finished solve, if its scenario is still the document's.
  const SolveOutput* Solved() const;
  /// Moves the cursor `steps` levels along the played branch (first reached child) or back
  /// to the parent; false when it cannot move.
  bool Step(int steps);
  /// The joint nodes from the root to the cursor, one per level (empty when not solved).
  std::vector<int64_t> PathToCursor() const;
  /// The types the cursor uses (its own or the vehicles' gammas).
  std::vector<double> CursorTypes() const;
  /// Each vehicle's trajectory (lattice-wide) from the cursor node on: the one to the child
  /// Step(1) moves to; at the last level, or off the played branches, its solution's first
  /// played member. Empty when not solved.
  std::vector<int> StepTrajectories() const;
  /// Where each vehicle is `within_s` [s] into the cursor's step (0: the node's state; then
  /// linear between its step trajectory's samples; past dt_p, the step's end). Empty when
  /// not solved.
  std::vector<PathPose> PosesWithinStep(double within_s) const;
  /// Each vehicle's driven path from the start through the cursor node to `within_s` into
  /// its step [m].
  std::vector<std::vector<Vec2>> DrivenTrails(double within_s) const;

 private:
  /// The index in the play's reached nodes of the cursor's first reached child (-1: none).
  int FirstReachedChild() const;
  /// Makes `s` the document; `world` is its World when the caller already built it.
  void Replace(const Scenario& s, std::unique_ptr<World> world = nullptr);
  ModelRegistry models_ = BuiltinModels();
  Scenario scenario_;
  std::unique_ptr<World> world_;
  std::string file_path_;
  UndoStack history_;
  long saved_revision_ = 0;
  std::unique_ptr<SolveJob> solve_job_;
  std::string started_solve_key_;
};

}  // namespace gdch::studio
