#pragma once

#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "core/io/journal_sink.h"
#include "core/pipeline/bounded_queue.h"
#include "core/pipeline/command_governor.h"
#include "core/pipeline/odometry_map_builder.h"
#include "core/slam/slam_options.h"
#include "core/pipeline/rate_meter.h"
#include "core/pipeline/snapshot.h"
#include "core/pipeline/guidance_worker.h"
#include "core/pipeline/tracking_worker.h"
#include "core/topology/completion_planner.h"
#include "core/topology/look_around.h"
#include "core/topology/route_driver.h"

namespace cicerone::slam {
class LiveSlam;
struct SlamMapView;
}

namespace cicerone::pipeline {

struct EngineOptions {
  std::size_t mapping_queue_capacity = 512;
  /// Block: a log replayed at full speed waits for mapping (nothing lost). DropOldest: live
  /// sources never stall; drops are counted.
  OverflowPolicy mapping_overflow = OverflowPolicy::Block;
  std::size_t tracking_queue_capacity = 16;  ///< low latency: old scans are worthless
  double snapshot_rate_hz = 10.0;
  /// Teleoperation requests older than this (wall time) count as "let go": the robot stops.
  double teleop_timeout_seconds = 0.5;
  /// The base is stopped when no message has come for this long (wall time) while it moves.
  /// 0 turns it off: only for lock-step runs, where the simulated world waits for the engine
  /// and a slow optimisation is no silence of the source.
  double watchdog_seconds = 0.5;
  MotionLimits limits;
  OdometryMapOptions odometry_map;
  /// Live SLAM in the mapping worker (sessions in the GUI); off for plain replays.
  bool slam_enabled = false;
  slam::SlamOptions slam;
  TrackingWorkerOptions tracking;  ///< leg detection, people tracking, FOLLOW
  /// At each new U-node (HERE or THERE) the robot turns in place and takes 8 views.
  bool look_around = true;
  topology::LookAroundOptions look_around_options;
  /// Map completion: the routes back to the R-nodes and how the robot drives them.
  topology::CompletionOptions completion;
  topology::RouteDriverOptions route_driver;
};

/// The core engine: receives every message from a data source, runs the workers (tracking and
/// control at low latency, mapping), and publishes immutable snapshots for the views.
/// push() and the setters are thread-safe; listeners are called from engine threads.
class Engine {
 public:
  using SnapshotListener = std::function<void(SnapshotPtr)>;
  using CommandListener = std::function<void(const sensors::VelocityCommand&)>;

  explicit Engine(EngineOptions options = {});
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  void setSnapshotListener(SnapshotListener listener);
  /// Every accepted message and every curator command goes to the journal as it arrives
  /// (the session store). Set it before start().
  void setJournal(std::shared_ptr<io::JournalSink> journal) { journal_ = std::move(journal); }
  void setCommandListener(CommandListener listener);

  void start();
  /// Stops the workers after they have drained their queues; publishes a last snapshot.
  void stop();
  /// Waits until everything pushed so far has been processed, then publishes a snapshot.
  void flush();

  /// Hands a message to the engine (from the source's thread). A CuratorEvent (a replayed
  /// session) does what the curator's command did.
  void push(sensors::Message message);

  /// The curator's teleoperation request (from the GUI); must be repeated while held.
  void setTeleop(double linear, double angular);
  /// Latched emergency stop: commands are zero until released.
  void setEmergencyStop(bool engaged);
  bool emergencyStopEngaged() const { return emergency_stop_; }
  /// FOLLOW on/off (thread-safe). While on, the follow controller drives instead of teleop.
  void setFollow(bool engaged);
  /// The curator picked a person (track id) to follow; engages FOLLOW.
  void selectFollowTarget(int id);
  people::FollowStatus followStatus() const { return tracking_.followStatus(); }
  std::shared_ptr<const people::PeopleFrame> latestPeople() const { return tracking_.latestFrame(); }

  /// The curator's guidance (Human Augmented Mapping): CREATE-A-NODE-HERE/-THERE or a node at a
  /// map point, made on the next scan and anchored on the SLAM trajectory (thread-safe).
  void requestNode(GuidanceWorker::Command command);
  /// QUIT: the guidance ends; the map stays.
  void quitGuidance();
  /// The curator asks for the finished map now (a replay that ended, a pause to review): one
  /// optimisation to convergence on the mapping thread, re-anchored on the first scan unless she
  /// has moved nodes, as at QUIT. Nothing happens when no scan came since the last one. Thread-safe.
  void optimiseMapNow() { full_optimization_requested_ = true; }
  std::shared_ptr<const topology::HybridMap> topology() const { return guidance_.view(); }
  /// The hybrid map as the robot computed it, without the curator's edits.
  std::shared_ptr<const topology::HybridMap> computedTopology() const { return guidance_.computedView(); }
  /// The curator's corrections of the hybrid map, all of them, in order (see TopologyEdit).
  void setTopologyEdits(std::vector<topology::TopologyEdit> edits) { guidance_.setEdits(std::move(edits)); }
  /// Why commands were refused since the last call.
  std::vector<std::string> takeGuidanceMessages() { return guidance_.takeMessages(); }

  /// Map completion (after QUIT): plans the way back to every R-node without its 8 views and
  /// drives it, looking around at each; each R-node then hangs on where the robot arrived.
  /// FOLLOW goes off. Refused (a guidance message) while the guidance runs or without SLAM.
  void startCompletion();
  /// Ends the completion where the robot is (the views taken so far stay).
  void stopCompletion();
  CompletionStatus completionStatus() const;

  SnapshotPtr latestSnapshot() const;
  /// The newest scan as soon as it arrives (for the live lidar view, faster than snapshots).
  std::shared_ptr<const sensors::LaserScan> latestScan() const;
  /// The newest sonar ring (none from a source without sonars), for the lidar view.
  std::shared_ptr<const sensors::SonarRing> latestSonar() const;
  EngineStats stats() const;

 private:
  using Item = std::shared_ptr<const sensors::Message>;
  void mappingLoop();
  /// The curator's moved nodes to the pose graph, and what finished in the background to the
  /// views; the mapping thread (or flush()) under mapping_work_mutex_.
  void pollMap(bool wait);
  void trackingLoop();
  void publisherLoop();
  void publish();
  void control(double t);
  /// The look-around (control thread, under control_mutex_): starts a pending one, gives its
  /// command, and does what is due when it is over. False when it is not under way.
  bool lookAroundCommand(double t, sensors::VelocityCommand& want);
  void startLookAround(int node_id, double t);
  /// The completion drive (control thread, under control_mutex_): false when not under way.
  bool completionCommand(double t, sensors::VelocityCommand& want);
  /// Drives to the next stop of the plan, or ends the completion after the last.
  void nextCompletionStop(double t);
  void endCompletion(CompletionStatus::Phase phase, std::string message);
  /// T_map_odom from the newest SLAM view (mapping thread).
  void updateMapFromOdom(const sensors::LaserScan& scan, const geometry::Pose2& odom,
                         const slam::SlamMapView* view);
  /// The plan from the live map (mapping thread); handed to the control thread.
  void planCompletionNow(const slam::SlamMapView& slam, double t);
  bool accept(const sensors::Message& m);
  /// Journals what the curator said, stamped with the source time.
  void journalCuratorEvent(sensors::CuratorEvent event);
  void applyCuratorEvent(const sensors::CuratorEvent& event);

  const EngineOptions options_;
  std::shared_ptr<io::JournalSink> journal_;
  BoundedQueue<Item> mapping_queue_;
  BoundedQueue<Item> tracking_queue_;

  // Mapping state, owned by the mapping thread; the publisher copies views under the mutex.
  mutable std::mutex mapping_mutex_;
  OdometryMapBuilder odometry_map_;
  std::unique_ptr<slam::LiveSlam> slam_;  ///< fed by the mapping thread; its view() is thread-safe
  std::deque<std::pair<double, geometry::Pose2>> recent_odometry_;  ///< mapping thread: scan time, odometry
  /// Held by the mapping thread while it works on an item, and by flush() while it settles
  /// the map: the guidance and SLAM's priors have one user at a time.
  std::mutex mapping_work_mutex_;

  // Latest sensor data, for snapshots.
  mutable std::mutex latest_mutex_;
  std::shared_ptr<const sensors::LaserScan> latest_scan_;
  std::shared_ptr<const sensors::SonarRing> latest_sonar_;
  std::shared_ptr<const sensors::CameraFrame> latest_camera_;
  std::optional<sensors::Odometry> latest_odometry_;
  std::optional<sensors::GroundTruth> latest_ground_truth_;
  std::optional<sensors::Inclination> latest_inclination_;
  double source_time_ = 0.0;
  RateMeter scan_rate_, odometry_rate_, camera_rate_, ground_truth_rate_, other_rate_;
  unsigned long long messages_ = 0;
  unsigned long long invalid_messages_ = 0;

  // People tracking and FOLLOW (fed by the tracking thread).
  TrackingWorker tracking_;
  GuidanceWorker guidance_;  ///< fed by the mapping thread

  // Control.
  mutable std::mutex control_mutex_;
  CommandGovernor governor_;
  double teleop_linear_ = 0.0, teleop_angular_ = 0.0;
  std::chrono::steady_clock::time_point teleop_time_;
  std::atomic<bool> emergency_stop_{false};
  sensors::VelocityCommand last_command_;
  topology::LookAround look_around_;
  /// The base's odometry pose as the tracking thread has seen it (messages in order; the
  /// look-around steers by it). Guarded by control_mutex_.
  geometry::Pose2 control_odometry_;
  int held_target_ = 0;  ///< FOLLOW's target, whose identity the tracker holds after a look-around
  double reacquire_until_ = 0.0;
  /// A new U-node's id and its scan's time, from the mapping thread.
  std::optional<std::pair<int, double>> pending_look_around_;
  std::optional<int> look_around_for_completion_;  ///< the R-node the running look-around is for
  bool command_sent_once_ = false;
  // Map completion (control thread, under control_mutex_).
  topology::CompletionPlan completion_plan_;
  CompletionStatus completion_;
  topology::RouteDriver route_driver_;
  /// T_map_odom from the newest scan SLAM placed (mapping thread writes it): the robot's map
  /// pose is this times its odometry pose, at the control rate.
  geometry::Pose2 map_from_odom_;
  bool has_map_from_odom_ = false;
  std::shared_ptr<const sensors::LaserScan> control_scan_;  ///< the newest scan, for obstacles
  std::atomic<bool> guidance_ended_{false};
  std::atomic<bool> completion_requested_{false};
  /// The mapping is over for now (QUIT, the end of map completion): the mapping thread asks
  /// SLAM for an optimisation to convergence (LiveSlam::requestFullOptimization).
  std::atomic<bool> full_optimization_requested_{false};
  CommandListener command_listener_;

  std::mutex listener_mutex_;
  SnapshotListener snapshot_listener_;
  mutable std::mutex snapshot_mutex_;
  SnapshotPtr snapshot_;
  std::uint64_t sequence_ = 0;

  std::atomic<bool> running_{false};
  std::mutex publisher_mutex_;
  std::condition_variable publisher_wake_;
  std::chrono::steady_clock::time_point start_wall_;
  std::thread mapping_thread_, tracking_thread_, publisher_thread_;
};

}  // namespace cicerone::pipeline
