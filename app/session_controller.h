#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "core/pipeline/guidance_worker.h"
#include "core/pipeline/snapshot.h"
#include "core/sim/simulator.h"

namespace cicerone::drivers {
class DataSource;
class SimulatorSource;
}
namespace cicerone::pipeline {
class Engine;
class SessionRecorder;
}

namespace cicerone::app {

/// The one place where a data source, the engine and the GUI meet. It owns the source and the
/// engine, moves engine output to the GUI thread without blocking either side, and turns the
/// curator's controls into source and engine calls.
class SessionController : public QObject {
  Q_OBJECT
 public:
  explicit SessionController(QObject* parent = nullptr);
  ~SessionController() override;

  /// Opens the simulator on a world (built-in name or file), recording the session into
  /// `record_path` (a new *.cicerone file) unless it is empty. Returns an error text or empty.
  QString openSimulator(const QString& world, const sim::SimulatorOptions& options,
                        const QString& record_path = {});
  /// Plays a session's journal back like a log (read only; nothing is recorded).
  QString openSessionReplay(const QString& path);
  /// Opens a CARMEN log for playback. Returns an error text or empty.
  QString openLog(const QString& path);
  void close();

  bool hasSource() const { return source_ != nullptr; }
  /// The session being recorded (null when none): its file, edits and layout.
  pipeline::SessionRecorder* recorder() const { return recorder_.get(); }
  /// Copies the recorded session to a new file and goes on recording there.
  QString saveSessionAs(const QString& path);
  QString sourceName() const;
  /// The simulated world, when the source is the simulator.
  const sim::World* world() const { return world_ ? &*world_ : nullptr; }

  void start();
  void setPaused(bool paused);
  void stepOnce();
  void setSpeed(double factor);
  bool isRunning() const;
  bool isPaused() const;
  double speed() const;

  /// Fractions of the teleoperation speeds (-1..1); repeated by the controller while held.
  void setTeleop(double forward, double turn);
  void setEmergencyStop(bool engaged);
  /// FOLLOW on or off; while on, the follow controller drives instead of teleoperation.
  void setFollow(bool engaged);
  /// Follow this person (a track identity from the lidar view); engages FOLLOW.
  void selectFollowTarget(int id);
  people::FollowStatus followStatus() const;
  /// CREATE-A-NODE-HERE/-THERE or a node at a map point (made on the next scan).
  void requestNode(const pipeline::GuidanceWorker::Command& command);
  /// QUIT: the guidance ends, the map stays.
  void quitGuidance();
  /// The map optimised to convergence now (Engine::optimiseMapNow); false without a session.
  bool optimiseMapNow();
  /// Map completion (after QUIT): the robot revisits the R-nodes for their 8 views.
  void startCompletion();
  void stopCompletion();
  /// The simulated curator's tour commands (nodes with labels, QUIT) are carried out as if she
  /// pressed the buttons: a guided session without a person at the laptop (demonstrations).
  void setScriptedCurator(bool on) { scripted_curator_ = on; }
  /// The curator's corrections of the hybrid map, all of them in order (the undo stack's).
  void setTopologyEdits(std::vector<topology::TopologyEdit> edits);
  /// A reviewed session (no source): its computed hybrid map, on which her edits then apply.
  void setReviewTopology(topology::HybridMap computed);
  /// The hybrid map as computed (without her edits): for the session's cache.
  std::shared_ptr<const topology::HybridMap> computedTopology() const;
  /// The hybrid map as shown: computed, with her edits.
  std::shared_ptr<const topology::HybridMap> topology() const;
  bool emergencyStopEngaged() const;

  pipeline::SnapshotPtr latestSnapshot() const;
  unsigned long long sourceErrors() const;

  static constexpr double kTeleopLinear = 0.4;   ///< m/s at full pad deflection
  static constexpr double kTeleopAngular = 0.8;  ///< rad/s

 signals:
  void snapshotReady(cicerone::pipeline::SnapshotPtr snapshot);
  void scanReady(std::shared_ptr<const cicerone::sensors::LaserScan> scan);
  void peopleReady(std::shared_ptr<const cicerone::people::PeopleFrame> frame);
  void sonarReady(std::shared_ptr<const cicerone::sensors::SonarRing> ring);
  void followStatusChanged(cicerone::people::FollowStatus status);
  /// The engine refused a guidance command, and why.
  void guidanceMessage(QString message);
  /// QUIT: the guidance is over (pressed, or said by the scripted curator).
  void guidanceEnded();
  /// The hybrid map changed by an edit (snapshots bring the robot's own changes).
  void topologyChanged(std::shared_ptr<const cicerone::topology::HybridMap> map);
  void sourceChanged();
  void runStateChanged();

 private:
  void installSource(std::unique_ptr<drivers::DataSource> source,
                     std::unique_ptr<pipeline::SessionRecorder> recorder = nullptr);
  /// Caches the map in the session file, on a thread of its own (the GUI never waits for it).
  void cacheResults();
  void deliverSnapshot();
  void pollFastPath();

  std::unique_ptr<pipeline::SessionRecorder> recorder_;  ///< outlives nothing the engine uses
  /// A reviewed session's map as computed, and with her edits (made when either changes).
  std::shared_ptr<const topology::HybridMap> review_computed_, review_shown_;
  std::vector<topology::TopologyEdit> review_edits_;
  std::unique_ptr<pipeline::Engine> engine_;
  QTimer cache_timer_;      ///< the results cache, every few seconds
  std::thread cache_thread_;
  std::atomic<bool> caching_{false};
  std::unique_ptr<drivers::DataSource> source_;
  std::optional<sim::World> world_;
  drivers::SimulatorSource* simulator_ = nullptr;  ///< the source, when it is the simulator
  bool scripted_curator_ = false;
  bool started_ = false;
  double teleop_forward_ = 0.0, teleop_turn_ = 0.0;

  QTimer fast_timer_;    ///< newest scan and teleop refresh, 40 Hz
  std::mutex pending_mutex_;
  pipeline::SnapshotPtr pending_snapshot_;
  std::shared_ptr<const sensors::LaserScan> last_scan_;
  std::shared_ptr<const people::PeopleFrame> last_people_;
  std::shared_ptr<const sensors::SonarRing> last_sonar_;
  people::FollowStatus last_follow_;
};

}  // namespace cicerone::app
