#include "app/floor_plan_job.h"

#include <QMetaObject>

#include "core/common/thread_role.h"
#include "core/slam/slam_map_view.h"

namespace cicerone::app {

FloorPlanJob::FloorPlanJob(QObject* parent) : QObject(parent) {}

FloorPlanJob::~FloorPlanJob() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

bool FloorPlanJob::start(pipeline::SnapshotPtr snapshot, modeling::ExtractionOptions options,
                         modeling::LiveScanOptions cast) {
  if (running_ || !snapshot || !snapshot->slam || snapshot->slam->trajectory.empty()) return false;
  if (thread_.joinable()) thread_.join();  // the last run has signalled its end already
  cancel_ = false;
  running_ = true;
  thread_ = std::thread(&FloorPlanJob::run, this, std::move(snapshot), options, cast);
  return true;
}

void FloorPlanJob::cancel() { cancel_ = true; }

void FloorPlanJob::report(int percent, const QString& stage) {
  QMetaObject::invokeMethod(
      this, [this, percent, stage] { emit progress(percent, stage); }, Qt::QueuedConnection);
}

void FloorPlanJob::run(pipeline::SnapshotPtr snapshot, modeling::ExtractionOptions options,
                       modeling::LiveScanOptions cast) {
  // The curator waits for this, but the safety loop and the sensors come first.
  threads::setCurrentThreadRole(threads::Role::Mapping, "floorplan");
  auto end = [this](auto&& deliver) {
    QMetaObject::invokeMethod(
        this,
        [this, deliver = std::move(deliver)] {
          running_ = false;
          deliver();
        },
        Qt::QueuedConnection);
  };
  report(0, tr("Reading the SLAM map"));
  const slam::ProbabilityGrid grid = modeling::gridFromSlamView(*snapshot->slam);
  if (cancel_) return end([this] { emit cancelled(); });
  report(10, tr("Scanning the map from the trajectory"));
  cast.max_range = options.selection.max_range;
  const auto scans = modeling::castScans(
      grid, snapshot->slam->trajectory, cast, [&](std::size_t done, std::size_t total) {
        if (done % 16 == 0 || done == total)
          report(10 + int(60 * done / std::max<std::size_t>(total, 1)),
                 tr("Scanning the map from the trajectory"));
        return !cancel_;
      });
  if (cancel_) return end([this] { emit cancelled(); });
  report(70, tr("Fitting walls"));
  modeling::ExtractionReport result_report;
  auto plan = modeling::extractFloorPlan(scans, &grid, options, &result_report);
  modeling::removeWallsOnLongerWalls(plan);
  if (cancel_) return end([this] { emit cancelled(); });
  end([this, plan = std::move(plan), result_report] {
    emit progress(100, tr("Done"));
    emit finished(plan, result_report);
  });
}

}  // namespace cicerone::app
