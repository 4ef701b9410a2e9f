#pragma once

#include <QUndoCommand>
#include <functional>
#include <vector>

#include "core/topology/topology_edit.h"

namespace cicerone::app {

/// One correction of the hybrid map on the undo stack. The stack is linear, so the list of
/// edits in force is always the edits of the commands below its index: redo appends this
/// command's edit, undo removes it, and `changed` hands the list to the engine.
class TopologyEditCommand : public QUndoCommand {
 public:
  TopologyEditCommand(std::vector<topology::TopologyEdit>* edits, topology::TopologyEdit edit,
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

 private:
  std::vector<topology::TopologyEdit>* edits_;
  topology::TopologyEdit edit_;
  std::function<void()> changed_;
};

}  // namespace cicerone::app
