#include "app/studio/undo_stack.h"

namespace gdch::studio {

void UndoStack::Push(EditCommand command) {
  undone_.clear();
  undone_revisions_.clear();
  if (!sealed_ && !done_.empty() && !command.merge_key.empty() &&
      done_.back().merge_key == command.merge_key) {
    // a continued drag: keep the first before, take the newest after
    done_.back().after = std::move(command.after);
    done_.back().label = std::move(command.label);
  } else {
    done_.push_back(std::move(command));
    done_revisions_.push_back(0);
  }
  sealed_ = false;
  revision_ = next_revision_++;
  done_revisions_.back() = revision_;
}

const Scenario* UndoStack::Undo() {
  if (done_.empty()) return nullptr;
  undone_.push_back(std::move(done_.back()));
  undone_revisions_.push_back(done_revisions_.back());
  done_.pop_back();
  done_revisions_.pop_back();
  revision_ = done_revisions_.empty() ? 0 : done_revisions_.back();
  sealed_ = true;
  return &undone_.back().before;
}

const Scenario* UndoStack::Redo() {
  if (undone_.empty()) return nullptr;
  done_.push_back(std::move(undone_.back()));
  done_revisions_.push_back(undone_revisions_.back());
  undone_.pop_back();
  undone_revisions_.pop_back();
  revision_ = done_revisions_.back();
  sealed_ = true;
  return &done_.back().after;
}

std::vector<std::string> UndoStack::DoneLabels() const {
  std::vector<std::string> out;
  for (const EditCommand& c : done_) out.push_back(c.label);
  return out;
}

std::vector<std::string> UndoStack::UndoneLabels() const {
  std::vector<std::string> out;
  for (auto it = undone_.rbegin(); it != undone_.rend(); ++it) out.push_back(it->label);
  return out;
}

}  // namespace gdch::studio
