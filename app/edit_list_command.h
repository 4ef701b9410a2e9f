#pragma once

#include <QUndoCommand>
#include <functional>
#include <vector>

namespace cicerone::app {

/// One correction on the undo stack, as an edit over a computed result (the hybrid map, the
/// floor plan). The stack is linear, so the edits in force are always those of the commands
/// below its index: redo appends this command's edit, undo removes it, and `changed` hands the
/// list on (to the engine, or to the plan's view).
template <class Edit>
class EditListCommand : public QUndoCommand {
 public:
  EditListCommand(std::vector<Edit>* edits, Edit edit, std::function<void()> changed, const QString& text)
      : QUndoCommand(text), edits_(edits), edit_(std::move(edit)), changed_(std::move(changed)) {}

  void redo() override {
    edits_->push_back(edit_);
    changed_();
  }
  void undo() override {
    edits_->pop_back();
    changed_();
  }
  /// The correction itself (the session keeps the undo history).
  const Edit& edit() const { return edit_; }

 protected:
  std::vector<Edit>* edits_;
  Edit edit_;
  std::function<void()> changed_;
};

}  // namespace cicerone::app
