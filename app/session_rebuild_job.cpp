#include "app/session_rebuild_job.h"

#include <QMetaObject>

#include "app/worker_delivery.h"
#include "core/common/thread_role.h"

namespace cicerone::app {

SessionRebuildJob::SessionRebuildJob(QObject* parent) : QObject(parent) {}

SessionRebuildJob::~SessionRebuildJob() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

bool SessionRebuildJob::start(const QString& session_path) {
  if (running_) return false;
  if (thread_.joinable()) thread_.join();
  cancel_ = false;
  running_ = true;
  thread_ = std::thread(&SessionRebuildJob::run, this, session_path.toStdString());
  return true;
}

void SessionRebuildJob::run(std::string path) {
  threads::setCurrentThreadRole(threads::Role::Mapping, "cic-rebuild");
  // Read only: a rebuild never changes what was recorded (the cache is written by the caller).
  auto store = io::SessionStore::open(path, io::SessionStore::Mode::ReadOnly);
  if (!store) {
    const QString why = QString::fromStdString(store.error().message);
    return deliverFromWorker(this, running_, [this, why] { emit failed(why); });
  }
  pipeline::RebuildOptions options;
  int last_percent = -1;
  options.progress = [&](double fraction) {
    const int percent = int(100 * fraction);
    if (percent != last_percent) {
      last_percent = percent;
      QMetaObject::invokeMethod(this, [this, percent] { emit progress(percent); }, Qt::QueuedConnection);
    }
    return !cancel_;
  };
  auto rebuilt = pipeline::rebuildFromJournal(**store, options);
  if (!rebuilt) {
    const QString why = QString::fromStdString(rebuilt.error().message);
    return deliverFromWorker(this, running_, [this, why] { emit failed(why); });
  }
  if (rebuilt->cancelled) return deliverFromWorker(this, running_, [this] { emit cancelled(); });
  auto shared = std::make_shared<const pipeline::RebuiltSession>(std::move(rebuilt.value()));
  deliverFromWorker(this, running_, [this, shared] { emit finished(shared); });
}

}  // namespace cicerone::app
