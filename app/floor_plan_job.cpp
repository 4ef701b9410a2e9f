#include "app/floor_plan_job.h"

#include <QMetaObject>

#include "app/worker_delivery.h"
#include "core/common/thread_role.h"
#include "core/export/session_cache.h"
#include "core/io/session_store.h"
#include "core/pipeline/offline_plan.h"
#include "core/slam/slam_map_view.h"

namespace cicerone::app {

FloorPlanJob::FloorPlanJob(QObject* parent) : QObject(parent) {}

FloorPlanJob::~FloorPlanJob() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

bool FloorPlanJob::start(pipeline::SnapshotPtr snapshot, modeling::ExtractionOptions options,
                         modeling::LiveScanOptions cast, QString journal) {
  if (running_ || !snapshot || !snapshot->slam || snapshot->slam->trajectory.empty()) return false;
  if (thread_.joinable()) thread_.join();  // the last run has signalled its end already
  cancel_ = false;
  running_ = true;
  fallback_reason_.clear();
  if (journal.isEmpty())
    thread_ = std::thread(&FloorPlanJob::run, this, std::move(snapshot), options, cast, QString());
  else
    thread_ = std::thread(&FloorPlanJob::runOnJournal, this, journal.toStdString(), std::move(snapshot), options);
  return true;
}

void FloorPlanJob::cancel() { cancel_ = true; }

void FloorPlanJob::report(int percent, const QString& stage) {
  QMetaObject::invokeMethod(
      this, [this, percent, stage] { emit progress(percent, stage); }, Qt::QueuedConnection);
}

void FloorPlanJob::run(pipeline::SnapshotPtr snapshot, modeling::ExtractionOptions options,
                       modeling::LiveScanOptions cast, QString fallback) {
  // The curator waits for this, but the safety loop and the sensors come first.
  threads::setCurrentThreadRole(threads::Role::Mapping, "floorplan");
  report(0, tr("Reading the SLAM map"));
  const slam::ProbabilityGrid grid = modeling::gridFromSlamView(*snapshot->slam);
  if (cancel_) return deliverFromWorker(this, running_, [this] { emit cancelled(); });
  report(10, tr("Scanning the map from the trajectory"));
  cast.max_range = options.selection.max_range;
  const auto scans = modeling::castScans(
      grid, snapshot->slam->trajectory, cast, [&](std::size_t done, std::size_t total) {
        if (done % 16 == 0 || done == total)
          report(10 + int(60 * done / std::max<std::size_t>(total, 1)),
                 tr("Scanning the map from the trajectory"));
        return !cancel_;
      });
  if (cancel_) return deliverFromWorker(this, running_, [this] { emit cancelled(); });
  report(70, tr("Fitting walls"));
  modeling::ExtractionReport result_report;
  auto plan = modeling::extractFloorPlan(scans, &grid, options, &result_report);
  modeling::removeWallsOnLongerWalls(plan);
  if (cancel_) return deliverFromWorker(this, running_, [this] { emit cancelled(); });
  deliverFromWorker(this, running_, [this, plan = std::move(plan), result_report, fallback] {
    fallback_reason_ = fallback;
    emit progress(100, tr("Done"));
    emit finished(plan, result_report, {});
  });
}

void FloorPlanJob::runOnJournal(std::string journal, pipeline::SnapshotPtr snapshot,
                                modeling::ExtractionOptions options) {
  threads::setCurrentThreadRole(threads::Role::Mapping, "floorplan");
  report(0, tr("Reading the journal"));
  auto store = io::SessionStore::open(journal, io::SessionStore::Mode::ReadOnly);
  auto messages = store ? (*store)->readAllMessages() : Result<std::vector<sensors::Message>>(store.error());
  if (!messages) {
    // The live map still gives a plan; the progress line names why it is the less accurate one.
    const QString why = tr("the journal is unreadable (%1)").arg(QString::fromStdString(messages.error().message));
    report(0, tr("Extracting from the live map: %1").arg(why));
    return run(std::move(snapshot), options, {}, why);
  }
  if (cancel_) return deliverFromWorker(this, running_, [this] { emit cancelled(); });
  report(5, tr("Re-optimising the map"));
  const auto live = exporting::trajectoryFromSlam(*snapshot->slam);
  auto offline = pipeline::offlinePlan(*messages, live, options, {}, [this](double fraction) {
    report(5 + int(90 * fraction), fraction < 0.9 ? tr("Re-optimising the map") : tr("Fitting walls"));
    return !cancel_;
  });
  if (offline.cancelled || cancel_) return deliverFromWorker(this, running_, [this] { emit cancelled(); });
  // Without a live trajectory to fit (none yet), the plan would be in another frame: dropped.
  if (!offline.frame) {
    const QString why = tr("the live map has no trajectory to fit the re-optimised one to");
    report(0, tr("Extracting from the live map: %1").arg(why));
    return run(std::move(snapshot), options, {}, why);
  }
  // Only what the window takes: the SLAM result (its map) is dropped here, on the worker.
  deliverFromWorker(this, running_,
                    [this, plan = std::move(offline.plan), extraction = offline.extraction,
                     trajectory = std::move(offline.trajectory)] {
                      emit progress(100, tr("Done"));
                      emit finished(plan, extraction, trajectory);
                    });
}

}  // namespace cicerone::app
