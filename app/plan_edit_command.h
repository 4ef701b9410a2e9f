#pragma once

#include <QUndoCommand>
#include <functional>
#include <variant>
#include <vector>

#include "core/modeling/plan_edit.h"

namespace cicerone::app {

/// One correction of the floor plan on the undo stack. As with TopologyEditCommand, the stack is
/// linear, so the edits in force are those of the commands below its index: redo appends this
/// command's edit, undo removes it, and `changed` shows the plan again. Successive height changes
/// of one wall (typing in the inspector) merge into one command.
class PlanEditCommand : public QUndoCommand {
 public:
  PlanEditCommand(std::vector<modeling::PlanEdit>* edits, modeling::PlanEdit edit,
                  std::function<void()> changed, const QString& text)
      : QUndoCommand(text), edits_(edits), edit_(std::move(edit)), changed_(std::move(changed)) {}

  void redo() override {
    edits_->push_back(edit_);
    changed_();
  }
  void undo() override {
    edits_->pop_back();
    changed_();
  }
  int id() const override { return kId; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* next = static_cast<const PlanEditCommand*>(other);
    const auto* mine = std::get_if<modeling::edit::SetHeight>(&edit_);
    const auto* theirs = std::get_if<modeling::edit::SetHeight>(&next->edit_);
    if (!mine || !theirs || mine->wall != theirs->wall) return false;
    // The other command is already done: its edit is on the list after this one's.
    edits_->pop_back();
    edits_->back() = next->edit_;
    edit_ = next->edit_;
    setText(next->text());
    return true;
  }

 private:
  static constexpr int kId = 0x506c616e;  // "Plan"
  std::vector<modeling::PlanEdit>* edits_;
  modeling::PlanEdit edit_;
  std::function<void()> changed_;
};

}  // namespace cicerone::app
