#include "core/people/follow_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cicerone::people {

FollowController::FollowController(FollowOptions options) : options_(options) {
  options_.distance = std::clamp(options_.distance, 1.0, 2.5);
}

void FollowController::engage() {
  engaged_ = true;
  if (status_.state == FollowState::Off) status_.state = FollowState::Searching;
}

void FollowController::disengage() {
  engaged_ = false;
  has_last_ = false;
  wait_since_ = -1.0;
  target_ = 0;
  trail_.clear();
  status_.state = FollowState::Off;
  status_.target_id = 0;
}

void FollowController::selectTarget(int id) {
  engaged_ = true;
  if (id != target_) {
    trail_.clear();
    has_last_ = false;
  }
  target_ = id;
  status_.target_id = id;
  if (status_.state == FollowState::Off) status_.state = FollowState::Searching;
}

sensors::VelocityCommand FollowController::stop(double t, FollowState state) {
  // The stop is timed from the last scan that saw her moving on (what a bystander would time).
  if (status_.state == FollowState::Following && loss_time_ < 0.0)
    loss_time_ = state == FollowState::Waiting ? last_seen_ : t;
  status_.state = state;
  status_.turning_to_last_seen = false;
  status_.creeping_along_trail = false;
  return {t, 0.0, 0.0};
}

void FollowController::commandSent(const sensors::VelocityCommand& c) {
  if (loss_time_ >= 0.0 && c.linear == 0.0 && c.timestamp >= loss_time_) {
    status_.last_stop_time = c.timestamp - loss_time_;
    status_.max_stop_time = std::max(status_.max_stop_time, status_.last_stop_time);
    loss_time_ = -1.0;
  }
}

sensors::VelocityCommand FollowController::update(const PeopleFrame& frame,
                                                  const sensors::LaserScan& scan,
                                                  const geometry::Pose2& T_odom_base,
                                                  const sensors::SonarRing* sonar) {
  const double t = frame.timestamp;
  const geometry::Pose2 T_base_odom = T_odom_base.inverse();
  const geometry::Pose2 T_base_laser = scan.T_base_laser;

  // Obstacles: every laser return (and sonar echo) in the base frame.
  double clearance = std::numeric_limits<double>::infinity();
  double free_ahead = std::numeric_limits<double>::infinity();
  const TrackedPerson* target = target_ ? frame.find(target_) : nullptr;
  const Eigen::Vector2d target_base =
      target ? Eigen::Vector2d(T_base_odom * target->position) : Eigen::Vector2d::Zero();
  obstacles_.clear();
  auto consider = [&](const Eigen::Vector2d& p) {
    obstacles_.push_back(p);
    const double r = p.norm();
    clearance = std::min(clearance, r);
    // The way ahead: a corridor as wide as the robot plus a margin. She herself is not in the
    // way: the distance control keeps the robot off her.
    if (p.x() > 0.0 && std::abs(p.y()) < options_.robot_radius + 0.08 &&
        !(target && (p - target_base).norm() < 0.35))
      free_ahead = std::min(free_ahead, p.x() - options_.robot_radius);
  };
  for (size_t i = 0; i < scan.ranges.size(); ++i)
    if (scan.isValid(i)) consider(T_base_laser * Eigen::Vector2d(scan.point(i).cast<double>()));
  if (sonar) {
    for (size_t i = 0; i < sonar->ranges.size() && i < sonar->T_base_sonar.size(); ++i) {
      const float r = sonar->ranges[i];
      if (std::isfinite(r) && r < sonar->max_range)
        consider(sonar->T_base_sonar[i] * Eigen::Vector2d(double(r), 0.0));
    }
  }
  status_.clearance = clearance;
  free_ahead_ = free_ahead;

  if (emergency_stop_) return stop(t, FollowState::EmergencyStop);
  if (!engaged_) {
    status_.state = FollowState::Off;
    return {t, 0.0, 0.0};
  }

  // Choose a target: the closest moving person within reach in front of the robot.
  if (!target_) {
    double best = std::numeric_limits<double>::infinity();
    for (const TrackedPerson& p : frame.people) {
      if (!p.seen || p.velocity.norm() < 0.1) continue;
      const Eigen::Vector2d b = T_base_odom * p.position;
      const double d = b.norm();
      if (b.x() <= 0.0 || std::abs(std::atan2(b.y(), b.x())) > options_.acquire_bearing) continue;
      if (d - options_.robot_radius <= options_.acquire_range && d < best) {
        best = d;
        target_ = p.id;
      }
    }
    status_.target_id = target_;
    if (!target_) return stop(t, FollowState::Searching);
    target = frame.find(target_);
    trail_.clear();
  }

  // Lost (not seen, or gone from the tracker): stop and wait for the same identity.
  if (!target || t - target->last_seen > options_.lost_after) {
    if (status_.state == FollowState::Following) ++status_.losses;
    return wait(t, target, T_base_odom);
  }
  wait_since_ = -1.0;
  status_.turning_to_last_seen = false;
  status_.creeping_along_trail = false;
  const Eigen::Vector2d her = T_base_odom * target->position;
  status_.distance = her.norm();
  status_.bearing = std::atan2(her.y(), her.x());
  // The safety radius: a return in it ahead of the axle stops the robot. One beside or behind
  // it (a door jamb it is passing) does not lie in its way: it may crawl on, and turn.
  const Eigen::Vector2d* intruder = nullptr;
  for (const Eigen::Vector2d& p : obstacles_)
    if (p.norm() < options_.safety_radius && p.x() > options_.beside &&
        (!intruder || p.norm() < intruder->norm()))
      intruder = &p;
  if (intruder) {
    // Stopped; it may turn on the spot (a round base sweeps nothing new) away from what is
    // ahead, so that a door jamb it came too near ends up beside it and it can crawl past.
    sensors::VelocityCommand cmd = stop(t, FollowState::ObstacleStop);
    if (options_.turn_away_when_blocked)
      cmd.angular = intruder->y() > 0.0 ? -options_.wait_turn_rate : options_.wait_turn_rate;
    return cmd;
  }
  const bool crawling = clearance < options_.safety_radius;

  updateTrail(target->position, T_base_odom);
  // Aim at the farthest point of her trail the robot can drive to in a straight line (her
  // herself when nothing is in between): it cuts her wiggles, never a door frame.
  for (int i = int(trail_.size()) - 1; i > 0; --i) {
    if (wayIsFree(T_base_odom * trail_[size_t(i)], her)) {
      trail_.erase(trail_.begin(), trail_.begin() + i);
      break;
    }
  }
  const Eigen::Vector2d aim = trail_.empty() ? her : Eigen::Vector2d(T_base_odom * trail_.front());
  const double heading_error = std::atan2(aim.y(), aim.x());
  const double face_error = status_.bearing;

  double v = options_.distance_gain * (status_.distance - options_.distance);
  v = std::clamp(v, 0.0, options_.max_linear);  // never backwards: the laser looks forward
  v *= std::max(0.0, std::cos(heading_error));  // turn first, then go
  v = std::min(v, std::max(0.0, options_.slow_gain * (free_ahead - options_.slow_margin)));
  if (crawling) v = std::min(v, options_.crawl_speed);
  // Driving: steer along her trail; standing at distance: face her.
  const double err = v > 0.05 ? heading_error : face_error;
  const double w =
      std::clamp(options_.bearing_gain * err, -options_.max_angular, options_.max_angular);
  status_.state = FollowState::Following;
  loss_time_ = -1.0;
  last_seen_ = target->last_seen;
  last_position_ = target->position;
  last_velocity_ = target->velocity;
  has_last_ = true;
  return {t, v, w};
}

bool FollowController::wayIsFree(const Eigen::Vector2d& to, const Eigen::Vector2d& her) const {
  const double d = to.norm();
  if (d < 1e-6) return true;
  const Eigen::Vector2d u = to / d;
  const double half_width = options_.robot_radius + options_.way_margin;
  for (const Eigen::Vector2d& p : obstacles_) {
    // From just behind the base centre to a footprint beyond the aim: a jamb beside the robot
    // now counts, so near a door frame it keeps to her trail instead of cutting the corner.
    const double along = p.dot(u);
    if (along <= -0.1 || along >= d + options_.robot_radius) continue;
    if ((p - her).norm() < 0.35) continue;  // her own legs: the robot stops short of her anyway
    if (std::abs(u.x() * p.y() - u.y() * p.x()) < half_width) return false;
  }
  return true;
}

void FollowController::updateTrail(const Eigen::Vector2d& her, const geometry::Pose2& T_base_odom) {
  // Her trail, in the odom frame: the robot drives where she walked, not across corners.
  if (trail_.empty() || (trail_.back() - her).norm() >= options_.trail_spacing)
    trail_.push_back(her);
  pruneTrail(T_base_odom);
}

void FollowController::pruneTrail(const geometry::Pose2& T_base_odom) {
  // Pure pursuit along her path. Reached: everything up to the last point within the
  // lookahead (this also cuts a loop she walked round the robot), and everything before the
  // point nearest to the robot (where it left her path, e.g. to keep clear of a wall). Points
  // behind the robot stay: when she turns back past it, it turns round after her.
  int reached = -1, nearest = 0;
  double nearest_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < int(trail_.size()); ++i) {
    const double d = (T_base_odom * trail_[size_t(i)]).norm();
    if (d < options_.lookahead) reached = i;
    if (d < nearest_distance) nearest_distance = d, nearest = i;
  }
  const int drop = std::min(std::max(reached + 1, nearest), int(trail_.size()) - 1);
  trail_.erase(trail_.begin(), trail_.begin() + drop);
}

sensors::VelocityCommand FollowController::wait(double t, const TrackedPerson* coasting,
                                                const geometry::Pose2& T_base_odom) {
  sensors::VelocityCommand cmd = stop(t, FollowState::Waiting);
  status_.turning_to_last_seen = false;
  status_.creeping_along_trail = false;
  if (wait_since_ < 0.0) wait_since_ = t;
  if (!options_.turn_while_waiting || !has_last_ || t - wait_since_ < options_.wait_settle ||
      status_.clearance < options_.safety_radius)
    return cmd;
  // Where she is now, as far as anyone can tell: the tracker's prediction while it still
  // coasts her, else her last sighting carried on along her last velocity for a moment.
  const Eigen::Vector2d predicted =
      coasting ? coasting->position
               : Eigen::Vector2d(last_position_ +
                                 last_velocity_ * std::min(t - last_seen_, options_.wait_predict));
  // Predict her through the door: creep along her trail (where she walked, seen free) towards
  // where she was last seen, so that the robot looks round the frame she turned behind.
  if (options_.creep_while_waiting && !trail_.empty()) {
    pruneTrail(T_base_odom);
    const Eigen::Vector2d last = T_base_odom * trail_.back();
    if (last.norm() > options_.creep_stop_short) {
      const Eigen::Vector2d aim = T_base_odom * trail_.front();
      const double err = std::atan2(aim.y(), aim.x());
      const Eigen::Vector2d nobody(1e9, 1e9);
      cmd.angular =
          std::clamp(options_.wait_turn_gain * err, -options_.wait_turn_rate, options_.wait_turn_rate);
      if (std::abs(err) < options_.creep_heading && wayIsFree(aim, nobody) &&
          free_ahead_ > options_.slow_margin + 0.1)
        cmd.linear = options_.creep_speed * std::cos(err);
      status_.turning_to_last_seen = true;
      status_.creeping_along_trail = cmd.linear > 0.0;
      return cmd;
    }
  }
  const Eigen::Vector2d b = T_base_odom * predicted;
  const double bearing = std::atan2(b.y(), b.x());
  if (std::abs(bearing) < options_.wait_aligned) return cmd;
  cmd.angular = std::clamp(options_.wait_turn_gain * bearing, -options_.wait_turn_rate,
                           options_.wait_turn_rate);
  status_.turning_to_last_seen = true;
  return cmd;
}

}  // namespace cicerone::people
