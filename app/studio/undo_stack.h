// Edits as command objects, and the undo/redo history of the studio.
#pragma once

#include <string>
#include <vector>

#include "core/scenario/scenario.h"

namespace gdch::studio {

/// One edit of the scenario: the states before and after it. Scenarios are small (a few
/// kilobytes), so a command keeps both whole; that makes every edit undoable the same way,
/// including road edits that touch many fields.
struct EditCommand {
  /// What the history list shows ("move vehicle 1").
  std::string label;
  /// Consecutive commands with the same non-empty key merge into one (a drag is one edit).
  std::string merge_key;
  Scenario before;
  Scenario after;
};

/// The history: commands done (undo pops them) and undone (redo replays them).
class UndoStack {
 public:
  /// Records a command that has been applied; clears the redo side. Merges with the last
  /// command when both have the same non-empty merge key.
  void Push(EditCommand command);
  bool CanUndo() const { return !done_.empty(); }
  bool CanRedo() const { return !undone_.empty(); }
  /// The scenario to restore, moving the command to the redo side; nullptr when empty.
  const Scenario* Undo();
  /// The scenario to restore, moving the command back; nullptr when empty.
  const Scenario* Redo();
  /// Labels of the done commands, oldest first, and of the undone ones, next first.
  std::vector<std::string> DoneLabels() const;
  std::vector<std::string> UndoneLabels() const;
  /// A counter that changes with every push, undo and redo (for the unsaved-changes mark).
  long revision() const { return revision_; }
  /// Ends merging: the next command never merges with the last (a drag was released).
  void Seal() { sealed_ = true; }

 private:
  std::vector<EditCommand> done_, undone_;
  long revision_ = 0;
  long next_revision_ = 1;
  std::vector<long> done_revisions_, undone_revisions_;
  bool sealed_ = false;
};

}  // namespace gdch::studio
