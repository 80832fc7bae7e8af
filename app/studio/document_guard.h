// The unsaved-changes guard: every action that replaces or closes the document waits for a
// Save / Discard / Cancel answer while there are unsaved edits. No ImGui here: the flow is
// tested without a window, the menu bar only draws the question.
#pragma once

#include <optional>
#include <string>

#include "app/studio/app_state.h"
#include "core/data/commonroad_import.h"

namespace gdch::studio {

/// An action that replaces or closes the document.
struct DocumentAction {
  enum class Kind {
    kNewFromTemplate,  // argument: the template's name
    kOpen,             // argument: the file (Open, Open recent, Shipped scenarios)
    kRestore,          // argument: the recovery file
    kImport,           // argument: a CommonRoad file, imported with `import_options`
    kQuit,             // also closing the window
  };
  DocumentAction() = default;
  DocumentAction(Kind kind_, std::string argument_, CommonRoadImportOptions import_options_ = {})
      : kind(kind_), argument(std::move(argument_)), import_options(std::move(import_options_)) {}
  Kind kind = Kind::kQuit;
  std::string argument;
  /// kImport: which obstacles become vehicles, and when.
  CommonRoadImportOptions import_options;
  /// What the question names: "open pp.json", "start a new left_turn scenario", "quit".
  std::string Describe() const;
};

/// Holds at most one action while the user answers. Request() either lets the action run now
/// (the document has no unsaved edits) or keeps it pending; the answer releases or drops it.
class DocumentGuard {
 public:
  /// The action to run now when `dirty` is false; otherwise none, and the action waits (a
  /// second request while one waits replaces it).
  std::optional<DocumentAction> Request(bool dirty, DocumentAction action);
  /// True while an action waits for an answer.
  bool asking() const { return pending_.has_value(); }
  const std::optional<DocumentAction>& pending() const { return pending_; }
  /// Discard: the edits are dropped, the waiting action runs.
  std::optional<DocumentAction> Discard();
  /// The document was saved (after Save, or Save As for an unnamed document): the waiting
  /// action runs. A failed save should call neither this nor Discard: the action stays
  /// pending until the user answers again.
  std::optional<DocumentAction> Saved();
  /// Cancel: the action is dropped, the document and its edits stay.
  void Cancel() { pending_.reset(); }

 private:
  std::optional<DocumentAction> Release();
  std::optional<DocumentAction> pending_;
};

/// Carries out a released action on the document: Open (the file), New from template (a new
/// unsaved document), Restore (the recovery file's scenario as an unsaved document), Import
/// (the CommonRoad file's scenario, checked, as an unsaved document); Quit
/// changes nothing. Returns true for Quit. Throws InputError/runtime_error when the file or
/// template cannot be loaded, the document unchanged.
bool CarryOut(AppState& state, const DocumentAction& action);

}  // namespace gdch::studio
