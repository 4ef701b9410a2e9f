#pragma once

#include <variant>

#include "app/edit_list_command.h"
#include "core/modeling/plan_edit.h"

namespace cicerone::app {

/// One correction of the floor plan on the undo stack (see EditListCommand). Successive height
/// changes of one wall (typing in the inspector) merge into one command.
class PlanEditCommand : public EditListCommand<modeling::PlanEdit> {
 public:
  using EditListCommand::EditListCommand;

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
};

}  // namespace cicerone::app
