#pragma once

#include <memory>
#include <optional>

#include "core/sensors/velocity_command.h"
#include "core/topology/node_views.h"

namespace cicerone::topology {

struct LookAroundOptions {
  int stops = 8;                  ///< views, evenly spread over a full turn (every 45°)
  double turn_rate = 0.8;         ///< rad/s between stops (the base allows 60°/s)
  double slow_within = 0.25;      ///< rad before a stop: slow down to land on it
  double stop_tolerance = 0.02;   ///< rad: close enough to the stop's heading
  double settle = 0.3;            ///< s standing before the picture (no motion blur)
  double camera_wait = 1.0;       ///< s to wait for an image at a stop before going on without
  double stall_timeout = 6.0;     ///< s without progress: give up (something holds the base)
  /// m the base may drift while turning in place; beyond it something else is moving it (a log
  /// replayed, a push): the look-around gives up.
  double max_drift = 0.10;
};

/// The look-around at a new U-node: the robot turns in place through a full turn, stopping
/// every 45° to take an image and a scan (Human Augmented Mapping: the node's local map).
/// Pure logic on source time; the engine feeds it odometry, scans and images and sends what it
/// asks for through the governor, so speed limits and the emergency stop still apply.
class LookAround {
 public:
  explicit LookAround(LookAroundOptions options = {}) : options_(options) {}

  void start(int node_id, double t, const geometry::Pose2& odometry_pose);
  /// Ends it now (emergency stop, the curator drives by hand): the views taken stay.
  void abort();
  bool active() const { return active_; }
  int node() const { return node_; }

  /// The velocity wanted at time t, given the base's odometry pose.
  sensors::VelocityCommand update(double t, const geometry::Pose2& odometry_pose);
  void onScan(const std::shared_ptr<const sensors::LaserScan>& scan);
  void onImage(const std::shared_ptr<const sensors::CameraFrame>& image);

  /// The finished (or aborted) look-around's views, taken once.
  std::optional<std::pair<int, NodeViews>> takeFinished();

 private:
  enum class Phase { Turning, Settling };
  double targetHeading() const;
  void takeView(double t);
  void finish(bool complete);

  LookAroundOptions options_;
  bool active_ = false;
  int node_ = 0;
  Phase phase_ = Phase::Turning;
  int stop_ = 0;  ///< the stop being turned to or taken
  geometry::Pose2 start_pose_;
  geometry::Pose2 last_pose_;
  double turned_ = 0.0;  ///< rad since the start, summed (not wrapped)
  double last_theta_ = 0.0;
  double phase_since_ = 0.0;
  double last_progress_ = 0.0;
  std::shared_ptr<const sensors::LaserScan> scan_;
  std::shared_ptr<const sensors::CameraFrame> image_;
  NodeViews views_;
  std::optional<std::pair<int, NodeViews>> finished_;
};

}  // namespace cicerone::topology
