#include "app/completion_controller.h"

#include <QAction>
#include <QSignalBlocker>
#include <QTimer>
#include <utility>

#include "app/session_controller.h"

namespace cicerone::app {

CompletionController::CompletionController(SessionController* session, QObject* parent)
    : QObject(parent), session_(session), action_(new QAction(tr("Complete map"), this)) {
  action_->setCheckable(true);
  action_->setEnabled(false);  // after QUIT
  action_->setToolTip(
      tr("Map completion, after QUIT: the robot drives back to each R-node by "
         "itself and takes its 8 views there. Click again to stop."));
  connect(action_, &QAction::triggered, this, [this](bool on) {
    if (on) {
      emit starting();
      session_->startCompletion();
    } else {
      session_->stopCompletion();
    }
  });
}

void CompletionController::guidanceEnded() {
  action_->setEnabled(true);
  if (start_after_quit_)
    QTimer::singleShot(1000, this, [this] {
      if (!action_->isChecked()) action_->trigger();
    });
}

void CompletionController::show(const pipeline::CompletionStatus& st) {
  using Phase = pipeline::CompletionStatus::Phase;
  if (st.active()) {
    showing_ = true;
    QString phase;
    switch (st.phase) {
      case Phase::Planning:
        phase = tr("planning");
        break;
      case Phase::Blocked:
        phase = tr("blocked, waiting");
        break;
      case Phase::LookingAround:
        phase = tr("looking around");
        break;
      default:
        phase = tr("driving");
        break;
    }
    emit progress(
        st.node_id
            ? tr("R-node %1 (%2/%3) · %4").arg(st.node_id).arg(st.stop).arg(st.stops).arg(phase)
            : tr("completion · %1").arg(phase),
        st.phase == Phase::Blocked ? QStringLiteral("#ffa060") : QStringLiteral("#c9b6ff"));
    return;
  }
  if (!std::exchange(showing_, false)) return;
  {
    QSignalBlocker block(action_);
    action_->setChecked(false);
  }
  emit ended(tr("Map completion %1: %2")
                 .arg(QString::fromUtf8(pipeline::completionPhaseName(st.phase)),
                      QString::fromStdString(st.message)));
}

}  // namespace cicerone::app
