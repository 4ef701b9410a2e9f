#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <thread>

#include "core/export/session_results.h"
#include "core/modeling/extraction_options.h"
#include "core/modeling/floor_plan.h"
#include "core/modeling/floor_plan_extractor.h"
#include "core/modeling/live_map_scans.h"
#include "core/pipeline/snapshot.h"

namespace cicerone::app {

/// The floor-plan extraction of a live session, in a thread of its own: the SLAM map of a
/// snapshot into a grid, virtual scans cast from the optimised trajectory, then
/// core/modeling's extraction. Or, given the session's file (after the guidance), the offline
/// re-optimisation of its journal and the plan from that, moved into the live map's frame
/// (pipeline::offlinePlan). Progress and the result come back as signals on the GUI thread.
/// Cancel stops the casting or the re-optimisation at once; the extraction itself (0.1–0.8 s)
/// runs to its end and its result is then dropped.
class FloorPlanJob : public QObject {
  Q_OBJECT
 public:
  explicit FloorPlanJob(QObject* parent = nullptr);
  ~FloorPlanJob() override;

  /// Starts on `snapshot` (it must hold a SLAM map); false if a run is going on or there is no map.
  /// `journal`: the session file whose journal is re-optimised (empty: the live map is used).
  bool start(pipeline::SnapshotPtr snapshot, modeling::ExtractionOptions options = {},
             modeling::LiveScanOptions cast = {}, QString journal = {});
  void cancel();
  bool isRunning() const { return running_; }

 signals:
  /// 0 … 100, with what is being done.
  void progress(int percent, const QString& stage);
  /// `trajectory`: the re-optimised trajectory the plan came from, in the live map's frame
  /// (empty when it came from the live map).
  void finished(const cicerone::modeling::FloorPlan& plan,
                const cicerone::modeling::ExtractionReport& report,
                const std::vector<cicerone::exporting::TrajectoryPose>& trajectory);
  void cancelled();

 public:
  /// After `finished`: why a plan asked of the journal came from the live map instead (the
  /// journal could not be read, or the live map had no trajectory to fit); empty otherwise.
  const QString& fallbackReason() const { return fallback_reason_; }

 private:
  /// `fallback`: why the live map is used although the journal was asked for (empty: it was asked).
  void run(pipeline::SnapshotPtr snapshot, modeling::ExtractionOptions options,
           modeling::LiveScanOptions cast, QString fallback = {});
  void runOnJournal(std::string journal, pipeline::SnapshotPtr snapshot, modeling::ExtractionOptions options);
  void report(int percent, const QString& stage);

  std::thread thread_;
  std::atomic<bool> cancel_{false};
  bool running_ = false;  ///< GUI thread only
  QString fallback_reason_;  ///< GUI thread only
};

}  // namespace cicerone::app
