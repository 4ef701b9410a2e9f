#pragma once
// The last word of a job's worker thread: `what` (its final signal) runs on the job's own (GUI)
// thread, after the job has marked itself no longer running, so that a slot connected to that
// signal may start the job again.

#include <QMetaObject>
#include <QObject>
#include <utility>

namespace cicerone::app {

/// `running` is the job's GUI-thread-only flag; the job must outlive the queued call (each job
/// joins its worker in its destructor, and Qt drops calls queued to a deleted object).
template <class Deliver>
void deliverFromWorker(QObject* job, bool& running, Deliver&& what) {
  QMetaObject::invokeMethod(
      job,
      [&running, what = std::forward<Deliver>(what)]() {
        running = false;
        what();
      },
      Qt::QueuedConnection);
}

}  // namespace cicerone::app
