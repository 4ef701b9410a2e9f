#pragma once

#include <QObject>
#include <QString>

#include "core/pipeline/completion_status.h"

class QAction;

namespace cicerone::app {

class SessionController;

/// Map completion in the window: the Complete map action (enabled after QUIT, checked while the
/// robot revisits the R-nodes), its progress for the state label, and its outcome.
class CompletionController : public QObject {
  Q_OBJECT
 public:
  CompletionController(SessionController* session, QObject* parent);

  QAction* action() const { return action_; }
  /// Completion starts by itself when the guidance ends (scripts, demonstrations).
  void setStartAfterQuit(bool on) { start_after_quit_ = on; }
  /// While true, the state label shows the completion, not FOLLOW.
  bool showing() const { return showing_; }

  /// Each snapshot's status.
  void show(const pipeline::CompletionStatus& status);
  /// QUIT: completion may start now.
  void guidanceEnded();

 signals:
  /// The curator asked for completion (the window lets FOLLOW go).
  void starting();
  /// The state label's text and background while completion runs.
  void progress(const QString& text, const QString& colour);
  /// It ended (done, stopped): a message for the status bar.
  void ended(const QString& message);

 private:
  SessionController* session_;
  QAction* action_;
  bool showing_ = false;
  bool start_after_quit_ = false;
};

}  // namespace cicerone::app
