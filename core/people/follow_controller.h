#pragma once

#include <deque>
#include <functional>
#include <optional>
#include <vector>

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
  double safety_radius = 0.42;  ///< m from the base centre: anything nearer stops the robot...
  double beside = 0.1;          ///< ...when more than this ahead of the axle (m); else it crawls
  double crawl_speed = 0.1;     ///< m/s past something beside it inside the safety radius
  /// People are wider than their legs (the laser sees the legs; the torso, arms and bag reach
  /// further): a tracked person whose centre is within robot_radius + person_radius +
  /// person_margin of the base centre and ahead of the axle stops the robot like an obstacle
  /// in the safety radius, although her legs may lie outside it.
  double person_radius = 0.25;  ///< m from a person's centre that her body may reach
  double person_margin = 0.1;   ///< m kept between the base and a person's body
  /// The same reach for a leg that is neither a confirmed person's nor on the clutter map:
  /// someone the tracker has not confirmed yet (she stood, or has just come into view, or
  /// walks back to the robot) has a body as wide as anybody's.
  bool stop_for_unconfirmed_legs = true;
  /// Stopped by something ahead in the safety radius: turn on the spot away from it (slowly).
  bool turn_away_when_blocked = true;
  /// m: a return this near her tracked centre is one of her legs (she is what came too near).
  double her_radius = 0.35;
  double slow_margin = 0.35;   ///< m of free way ahead, beyond the footprint, at which v = 0
  double slow_gain = 1.0;      ///< (m/s) per m of free way beyond slow_margin
  double lookahead = 0.6;      ///< m: the robot steers to her trail this far ahead
  double trail_spacing = 0.1;  ///< m between remembered points of her path
  double way_margin = 0.2;     ///< m beside the footprint that a straight way must leave free
  /// Returns seen within this far of the base centre are remembered while they lie outside
  /// the laser's view: the laser sits ahead of the axle, so a door jamb the robot turns past
  /// ends up beside its front, where a forward move sweeps but no beam looks.
  double remember_within = 0.8;  ///< m
  double remember_for = 30.0;    ///< s at most
  // No straight way to the aim (a door jamb between the robot and her): the robot heads for the
  // free direction nearest to it, among those the laser sees (a gap-following detour).
  double detour_margin = 0.08;     ///< m beside the footprint that a detour heading leaves free
  double detour_length = 1.0;      ///< m a detour heading must be free for (at most)...
  double detour_min_length = 0.5;  ///< ...and at least (nearer aims: their distance)
  double detour_step = 0.05;       ///< rad between the headings tried
  /// m beyond the set distance at which the robot, stopped by what is ahead, turns on the spot
  /// towards the way round it instead of facing her (she waits for it, it must come closer).
  double held_back = 0.25;
  /// rad of her bearing beyond which the robot turns towards her (and slows) to keep her in the
  /// laser's view; when waiting, it first looks where she went if that is farther off than this.
  double keep_in_view = 1.0;
  // Waiting: after the stop, turn in place (never translate) towards where she was last seen,
  // or where she was heading, so that a curator who stepped out of the 180° view round a door
  // frame comes back into it. A turn on the spot is not driving into the unseen.
  bool turn_while_waiting = true;
  double wait_settle = 0.5;     ///< s stopped before the turn starts (the stop comes first)
  double wait_turn_rate = 0.4;  ///< rad/s, slow: someone may be standing beside the robot
  double wait_turn_gain = 1.0;  ///< (rad/s) per rad of her predicted bearing
  double wait_aligned = 0.2;  ///< rad: she is predicted this close to straight ahead: stop turning
  double wait_predict = 1.0;  ///< s her last velocity is carried forward (she walked on)
  // ...and before turning, creep forward along her trail (space she walked through, seen free)
  // towards where she was last seen: the robot looks round the door frame she turned behind.
  bool creep_while_waiting = true;
  double creep_speed = 0.15;      ///< m/s
  double creep_stop_short = 0.8;  ///< m before her last sighting
  double creep_heading = 0.5;     ///< rad: turn in place first when the trail is farther off
  double creep_aligned = 0.05;    ///< rad: facing a free way this well, it creeps or looks on
  // Backing off: she came nearer than back_off_within (she walked back to the robot, or to a
  // painting it stands before). With a sonar ring that hears the way behind it free, the robot
  // backs away slowly, facing her, until she is back_off_until away. Without fresh rear echoes
  // it never reverses: the laser looks forward only.
  bool back_off = true;
  double back_off_within = 1.0;  ///< m (the inner edge of the distance she expects)
  double back_off_until = 1.2;   ///< m
  double back_off_speed = 0.25;  ///< m/s at most
  double rear_clearance = 0.5;   ///< m behind the footprint that must be free of echoes
  /// s: an older ring watches nothing (at 1 rad/s, 0.15 s turns it by half a beam)
  double sonar_max_age = 0.15;
  /// rad either side of a sonar's axis taken as what it hears: narrower than a Pioneer's
  /// +-15 deg beam, so that what is judged by its echo surely lay in it.
  double sonar_half_beam = 0.2;
  /// m: a remembered return this much nearer than an echo from beyond it is heard gone (a
  /// visitor who stood behind the robot has walked on)...
  double sonar_gone_margin = 0.1;
  /// ...and an echo where the laser looks is explained by a laser return no farther than the
  /// echo plus this, within sonar_explain_half_beam of its axis: wider than the beam, since an
  /// echo from its edge must not stand, unexplained, on its axis (a phantom in the way).
  double sonar_explained_margin = 0.15;
  double sonar_explain_half_beam = 0.35;  ///< rad
};

/// The people-following control loop (Milella et al. §3.2): locks on to one identity, keeps a
/// set distance along her path (so it goes through doors where she went), slows for what is
/// ahead, stops for anything in the safety radius and when she is lost, and reverses only to
/// back away from her when she comes too near, over a way its rear sonars hear free.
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
  /// Waiting: stopped, then turning in place towards her predicted position.
  sensors::VelocityCommand wait(double t, const TrackedPerson* coasting,
                                const geometry::Pose2& T_base_odom);
  /// Nothing in a corridor as wide as the robot (plus way_margin) from the robot to `to`,
  /// apart from her legs (both in the base frame).
  bool wayIsFree(const Eigen::Vector2d& to, const Eigen::Vector2d& her) const;
  /// The free heading (base frame, within the laser's ±90°) nearest to `bearing`: the footprint
  /// plus detour_margin swept `length` along it touches no return except her legs.
  std::optional<double> freeHeading(double bearing, double length, const Eigen::Vector2d& her);
  /// The rear sonars (fresh, looking backwards) hear nothing within rear_clearance, and no
  /// return the robot knows of lies in the way straight behind it.
  bool rearIsFree(const sensors::SonarRing* sonar, double t) const;
  /// Backing away from her at `her` (base frame), facing her: the command, or none when she is
  /// not too near or the way behind is not known to be free.
  std::optional<sensors::VelocityCommand> backOff(double t, const Eigen::Vector2d& her,
                                                  const sensors::SonarRing* sonar);
  /// The index of the farthest trail point with a free straight way (wayIsFree); 0 if none.
  size_t farthestReachable(const geometry::Pose2& T_base_odom, const Eigen::Vector2d& her) const;
  void pruneTrail(const geometry::Pose2& T_base_odom);
  void updateTrail(const Eigen::Vector2d& her_odom, const geometry::Pose2& T_base_odom);

  FollowOptions options_;
  FollowStatus status_;
  bool engaged_ = false;
  bool emergency_stop_ = false;
  int target_ = 0;
  std::deque<Eigen::Vector2d> trail_;  ///< odom frame, her path not yet reached
  double loss_time_ = -1.0;            ///< when the current stop started; < 0: none pending
  double last_seen_ = 0.0;             ///< the target's last sighting while following
  Eigen::Vector2d last_position_ = Eigen::Vector2d::Zero();  ///< odom, at that sighting
  Eigen::Vector2d last_velocity_ = Eigen::Vector2d::Zero();
  bool has_last_ = false;
  /// Collects this scan's returns (and sonar echoes) and the remembered ones the laser cannot
  /// see now into obstacles_ (base frame), and remembers the near ones of this scan.
  void collectObstacles(const sensors::LaserScan& scan, const geometry::Pose2& T_odom_base,
                        const sensors::SonarRing* sonar);
  /// The echoes that add to the first `laser_returns` of obstacles_ (the laser's, base frame).
  void addSonarEchoes(const sensors::SonarRing& sonar, size_t laser_returns,
                      const std::function<bool(const Eigen::Vector2d&)>& in_view);
  /// A sonar heard an echo from beyond `base` (base frame) within its cone.
  bool heardGone(const sensors::SonarRing* sonar, double t, const Eigen::Vector2d& base) const;

  std::vector<Eigen::Vector2d> obstacles_;  ///< this scan's returns, base frame
  /// This scan's legs of nobody confirmed and not clutter, ahead of the axle and within a
  /// body's reach of the base (base frame).
  std::vector<Eigen::Vector2d> unconfirmed_legs_;
  struct Remembered {
    double t;
    Eigen::Vector2d odom;
  };
  std::vector<Remembered> remembered_;  ///< near returns, while out of the laser's view
  double free_ahead_ = 0.0;                 ///< m of free way straight ahead, this scan
  double wait_since_ = -1.0;                ///< when the current wait began; < 0: not waiting
  bool backing_off_ = false;                ///< she came within back_off_within, not yet back_off_until
  bool looked_ = false;            ///< this wait has turned towards where she went (or had no need)
  double last_detour_side_ = 1.0;  ///< +1 left, −1 right: the side of the last detour
};

}  // namespace cicerone::people
