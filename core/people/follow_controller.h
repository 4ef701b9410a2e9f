#pragma once

#include <deque>

#include "core/geometry/pose2.h"
#include "core/people/follow_state.h"
#include "core/people/people_frame.h"
#include "core/sensors/laser_scan.h"
#include "core/sensors/sonar_ring.h"
#include "core/sensors/velocity_command.h"

namespace cicerone::people {

struct FollowOptions {
  double distance = 1.5;       ///< m kept to the target (clamped to 1–2.5 m)
  double robot_radius = 0.28;  ///< m, the base's footprint
  /// FOLLOW picks the closest moving person within this distance of the robot's front
  /// (Milella et al.: "the closest person in a range of 1 m").
  double acquire_range = 1.0;
  double acquire_bearing = 1.05;   ///< rad either side of straight ahead
  double max_linear = 0.5;         ///< m/s
  double max_angular = 1.0471976;  ///< rad/s (60°/s)
  double distance_gain = 1.0;      ///< (m/s) per m of distance error
  double bearing_gain = 1.8;       ///< (rad/s) per rad of heading error
  /// s the target may go unseen before the robot stops and waits: the first scan without her.
  double lost_after = 0.05;
  double safety_radius = 0.42;  ///< m from the base centre: anything nearer stops the robot
  double slow_margin = 0.35;    ///< m of free way ahead, beyond the footprint, at which v = 0
  double slow_gain = 1.0;       ///< (m/s) per m of free way beyond slow_margin
  double lookahead = 0.6;       ///< m: the robot steers to her trail this far ahead
  double trail_spacing = 0.1;   ///< m between remembered points of her path
};

/// The people-following control loop (Milella et al. §3.2): locks on to one identity, keeps a
/// set distance along her path (so it goes through doors where she went), slows for what is
/// ahead, stops for anything in the safety radius and when she is lost, and never reverses.
/// The command it returns is a request: the engine's CommandGovernor still limits it.
class FollowController {
 public:
  explicit FollowController(FollowOptions options = {});

  void engage();     ///< FOLLOW pressed: search for a target (or keep a chosen one)
  void disengage();  ///< FOLLOW released: Off, target forgotten
  /// The curator clicked a person: lock on to this identity (engages FOLLOW).
  void selectTarget(int id);
  void setEmergencyStop(bool engaged) { emergency_stop_ = engaged; }
  bool engaged() const { return engaged_; }

  /// One control step after a scan: the velocity wanted now.
  sensors::VelocityCommand update(const PeopleFrame& frame, const sensors::LaserScan& scan,
                                  const geometry::Pose2& T_odom_base,
                                  const sensors::SonarRing* sonar = nullptr);
  /// Bookkeeping of how fast a stop after a loss was: call with each command actually sent.
  void commandSent(const sensors::VelocityCommand& command);
  const FollowStatus& status() const { return status_; }
  const FollowOptions& options() const { return options_; }

 private:
  sensors::VelocityCommand stop(double t, FollowState state);

  FollowOptions options_;
  FollowStatus status_;
  bool engaged_ = false;
  bool emergency_stop_ = false;
  int target_ = 0;
  std::deque<Eigen::Vector2d> trail_;  ///< odom frame, her path not yet reached
  double loss_time_ = -1.0;            ///< when the current stop started; < 0: none pending
  double last_seen_ = 0.0;             ///< the target's last sighting while following
};

}  // namespace cicerone::people
