#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "core/sim/world.h"

namespace cicerone::sim {

/// How one person looks to the sensors; drawn once per person from the simulator's seed.
struct PersonBody {
  double leg_radius = 0.06;         ///< legs are 0.10-0.14 m wide at lidar height
  double stance_half_width = 0.12;  ///< standing, leg centres are twice this apart
  double step_length = 0.65;        ///< at 1 m/s
  double body_radius = 0.2;         ///< torso, for collisions and the camera
  double height = 1.7;
  std::uint32_t clothing = 0x3050a0;
  std::uint32_t trousers = 0x303030;
  std::uint32_t skin = 0xd8a080;
};

/// A person walking a scripted walk with a two-legged gait: the stance leg stays planted while
/// the swing leg moves past it, and standing still both legs rest side by side.
class PersonWalker {
 public:
  /// `start` is where the person stands first (the curator's start, or the walk's first point).
  PersonWalker(Walk walk, Eigen::Vector2d start, PersonBody body, bool leaves_at_end);

  /// After a node command, she stands this long (the robot looks around); see SimulatorOptions.
  void setWaitAfterNodeCommands(double seconds) { wait_after_node_ = seconds; }

  /// Advances by dt seconds to simulation time t. `blocked`: something stands in the way (the
  /// robot), so the person waits where they are instead of walking on.
  void update(double t, double dt, bool blocked = false);

  /// Walks via these points before going on to the current waypoint (around the robot).
  void detour(const std::vector<Eigen::Vector2d>& via);

  /// People walk to places, not to points: a waypoint on the way (no pause, nothing said
  /// there, not the walk's end) that lies within `radius` of `centre` (where the robot stands)
  /// counts as reached once she is within `near` of it, and she walks on to the next, if
  /// `can_walk` says the straight way there from where she stands is free (a waypoint may turn
  /// a corner). True when it was passed so.
  bool passCoveredWaypoint(const Eigen::Vector2d& centre, double radius, double near,
                           const std::function<bool(const Eigen::Vector2d&, const Eigen::Vector2d&)>& can_walk);

  bool present() const { return present_; }
  /// Walking a detour (detour()) not yet done.
  bool detouring() const { return detour_left_ > 0; }
  /// Standing at a waypoint for its pause.
  bool pausing() const { return pause_left_ > 0.0; }
  /// Where she is going: towards the waypoint walked to now (a detour point included), else
  /// her heading.
  Eigen::Vector2d wayAhead() const {
    if (!finished_ && !walk_.waypoints.empty()) {
      const Eigen::Vector2d d = target().position - position_;
      if (d.norm() > 1e-3) return d.normalized();
    }
    return {std::cos(heading_), std::sin(heading_)};
  }
  /// The walk's own waypoint walked towards, past any detour (none when the walk is over).
  const Waypoint* walkingTo() const {
    const size_t at = size_t(target_ + detour_left_);
    return finished_ || at >= walk_.waypoints.size() ? nullptr : &walk_.waypoints[at];
  }
  /// The walk is over (for a loop: never).
  bool finished() const { return finished_; }
  const Eigen::Vector2d& position() const { return position_; }
  const Eigen::Vector2d& velocity() const { return velocity_; }
  double heading() const { return heading_; }
  const Eigen::Vector2d& leftLeg() const { return legs_[0]; }
  const Eigen::Vector2d& rightLeg() const { return legs_[1]; }
  const PersonBody& body() const { return body_; }
  /// The commands of the waypoints she has reached whose time (arrival + delay) has come by
  /// `now`, in order; each is given once.
  std::vector<CuratorCommand> takeCommands(double now);

 private:
  void move(double dt, bool blocked);
  void updateLegs(double dt);
  Eigen::Vector2d neutralLeg(int leg) const;
  /// The walk turns at waypoint `index` by more than she turns while walking.
  bool sharpTurnAt(int index) const;
  const Waypoint& target() const { return walk_.waypoints[size_t(target_)]; }

  Walk walk_;
  PersonBody body_;
  bool leaves_at_end_;
  bool present_ = false;
  bool finished_ = false;
  bool started_ = false;
  int target_ = 0;  ///< waypoint walked towards
  int detour_left_ = 0;  ///< detour points inserted at target_, not yet reached
  double pause_left_ = 0.0;
  double speed_ = 0.0;
  Eigen::Vector2d position_;
  Eigen::Vector2d velocity_ = Eigen::Vector2d::Zero();
  double heading_ = 0.0;
  // Gait: legs_[0] left, legs_[1] right; swing_ is the moving one.
  Eigen::Vector2d legs_[2];
  int swing_ = 0;
  bool striding_ = false;        ///< walking (else standing, feet being brought together)
  double gait_speed_ = 0.0;      ///< m/s, her speed smoothed for the gait
  double swing_travel_ = 0.0;    ///< m the body moved since this swing began
  double swing_progress_ = 0.0;  ///< of the walking swing, in [0, 1]
  double phase_ = 0.0;           ///< of a standing step, in [0, 1]
  Eigen::Vector2d swing_from_;
  double now_ = 0.0;
  double wait_after_node_ = 0.0;
  std::vector<std::pair<double, CuratorCommand>> said_;  ///< (when, what), not yet taken
};

}  // namespace cicerone::sim
