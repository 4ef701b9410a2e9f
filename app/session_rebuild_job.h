#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <thread>

#include "core/pipeline/session_rebuild.h"

namespace cicerone::app {

/// Rebuilds a reopened session's map from its journal (pipeline::rebuildFromJournal) in a
/// thread of its own, with progress and cancel; the result comes back on the GUI thread.
class SessionRebuildJob : public QObject {
  Q_OBJECT
 public:
  explicit SessionRebuildJob(QObject* parent = nullptr);
  ~SessionRebuildJob() override;

  /// False if a run is going on.
  bool start(const QString& session_path);
  void cancel() { cancel_ = true; }
  bool isRunning() const { return running_; }

 signals:
  void progress(int percent);
  void finished(std::shared_ptr<const cicerone::pipeline::RebuiltSession> rebuilt);
  void failed(const QString& why);
  void cancelled();

 private:
  void run(std::string path);
  std::thread thread_;
  std::atomic<bool> cancel_{false};
  bool running_ = false;  ///< GUI thread only
};

}  // namespace cicerone::app
