#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/sensors/laser_scan.h"
#include "core/sensors/velocity_command.h"

namespace cicerone::topology {

struct RouteDriverOptions {
  /// m/s: slower than FOLLOW's 0.5. Nobody walks ahead of the robot to clear the way, and the
  /// rooms hold artworks.
  double max_linear = 0.3;
  double max_angular = 0.8;    ///< rad/s
  double heading_gain = 1.5;   ///< (rad/s) per rad of heading error
  double distance_gain = 0.8;  ///< (m/s) per m to the goal, so that it lands on it
  double turn_in_place = 0.6;  ///< rad: a larger heading error is turned away standing
  double min_turn = 0.4;       ///< rad/s when turning on the spot to a free heading
  /// m along the route ahead of the robot's nearest point on it that it steers to (pure
  /// pursuit): it keeps to the way it drove before, through doors as it went through them.
  double lookahead = 0.4;
  double goal_reached = 0.08;  ///< m: arrived at the route's last point
  double robot_radius = 0.28;  ///< m, the base's footprint
  /// m from the base centre: anything nearer, ahead of the axle and in the way the base sweeps
  /// (with way_margin), stops the robot; nearer things beside the way slow it to crawl_speed
  /// (FOLLOW's rule: a door jamb passed 5 cm away is not an obstacle ahead).
  double safety_radius = 0.42;
  double beside = 0.1;       ///< m ahead of the axle before a near return counts as ahead
  double crawl_speed = 0.1;  ///< m/s past something beside it inside the safety radius
  double way_margin = 0.1;   ///< m beside the footprint that the way ahead must leave free
  double slow_margin = 0.3;  ///< m of free way beyond the footprint at which v = 0
  double slow_gain = 1.0;    ///< (m/s) per m of free way beyond slow_margin
  /// s stopped by an obstacle before the stop is given up (someone stays in the way).
  double blocked_timeout = 20.0;
  /// s without getting 0.2 m nearer to the goal (along the route) before the stop is given
  /// up: detours that lead nowhere (a closed door) end too.
  double no_progress_timeout = 40.0;
  /// Blocked within this of the goal: arrived (the R-node then hangs on where it stands).
  double goal_near_enough = 0.3;
  /// When the way to the route is not free, the headings up to this far either side are tried
  /// (nearest first, every detour_step, only those the laser sees) for one that is free for
  /// detour_length. Wide: beside a post the way on lies well off the route's direction.
  double max_detour = 2.5;  ///< rad (143 degrees)
  double detour_step = 0.1;
  double detour_length = 0.6;  ///< m
  /// People are wider than the legs the laser sees: each person handed to setPeople() counts
  /// as a disc of this radius (m) round her centre, for the way ahead and the safety radius.
  double person_radius = 0.25;
};

enum class DriveState { Idle, Driving, Blocked, Arrived, GaveUp };
const char* driveStateName(DriveState state);

/// Driving along a route (map frame) for map completion, by pure pursuit: it steers to the point
/// `lookahead` metres on along the route from its nearest point on it, turns on the spot when
/// that lies far off its heading, and stops on the route's last point. Stops for anything in the
/// safety radius and slows for what is ahead, never reverses, and gives up on a goal that stays
/// blocked. Pure logic on source time; the engine's governor still applies the base's limits
/// and the emergency stop.
class RouteDriver {
 public:
  explicit RouteDriver(RouteDriverOptions options = {}) : options_(options) {}

  /// `route` from the robot's position `from` on; the last point is the goal.
  void start(const Eigen::Vector2d& from, std::vector<Eigen::Vector2d> route, double t);
  void cancel() { state_ = DriveState::Idle; }
  DriveState state() const { return state_; }
  bool active() const { return state_ == DriveState::Driving || state_ == DriveState::Blocked; }
  /// Metres of route left from the robot's nearest point on it.
  double remaining() const;

  /// The people around the robot (their centres in the base frame, e.g. the tracker's), until
  /// the next call: their bodies are obstacles beside the scan's returns.
  void setPeople(std::vector<Eigen::Vector2d> centres_base) { people_ = std::move(centres_base); }

  /// The velocity wanted at `t` for the robot at `map_pose`, with the newest scan (may be null:
  /// then it does not move, as it cannot see).
  sensors::VelocityCommand update(double t, const geometry::Pose2& map_pose,
                                  const sensors::LaserScan* scan);

  /// The free way along `heading` (rad, base frame; m the base can drive before it touches
  /// something, less the margin) and whether something is inside the safety radius in that way
  /// or beside it, from a scan.
  struct Clearance {
    double free_ahead = 1e9;
    bool too_near = false;  ///< in the way, inside the safety radius
    bool beside = false;    ///< inside the safety radius, beside the way
  };
  Clearance clearance(const sensors::LaserScan& scan, double heading = 0.0) const;

 private:
  RouteDriverOptions options_;
  /// The point `distance` metres along the route from segment `segment` at fraction `f`.
  Eigen::Vector2d ahead(std::size_t segment, double f, double distance) const;

  std::vector<Eigen::Vector2d> people_;  ///< centres, base frame
  std::vector<Eigen::Vector2d> route_;  ///< starts where the robot stood at start()
  std::size_t segment_ = 0;             ///< the robot's nearest segment, never goes back
  double fraction_ = 0.0;               ///< along it, 0..1
  DriveState state_ = DriveState::Idle;
  double blocked_since_ = -1.0;
  int detour_side_ = 0;          ///< +1 left, -1 right of the route while going round something
  double best_remaining_ = 0.0;  ///< the least route left so far (m)...
  double progress_time_ = 0.0;   ///< ...and when it last shrank by 0.2 m
};

}  // namespace cicerone::topology
