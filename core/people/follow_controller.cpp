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
  target_ = 0;
  trail_.clear();
  status_.state = FollowState::Off;
  status_.target_id = 0;
}

void FollowController::selectTarget(int id) {
  engaged_ = true;
  if (id != target_) trail_.clear();
  target_ = id;
  status_.target_id = id;
  if (status_.state == FollowState::Off) status_.state = FollowState::Searching;
}

sensors::VelocityCommand FollowController::stop(double t, FollowState state) {
  // The stop is timed from the last scan that saw her moving on (what a bystander would time).
  if (status_.state == FollowState::Following && loss_time_ < 0.0)
    loss_time_ = state == FollowState::Waiting ? last_seen_ : t;
  status_.state = state;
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
  auto consider = [&](const Eigen::Vector2d& p) {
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
    return stop(t, FollowState::Waiting);
  }
  const Eigen::Vector2d her = T_base_odom * target->position;
  status_.distance = her.norm();
  status_.bearing = std::atan2(her.y(), her.x());
  if (clearance < options_.safety_radius) return stop(t, FollowState::ObstacleStop);

  // Her trail, in the odom frame: the robot drives where she walked, not across corners.
  if (trail_.empty() || (trail_.back() - target->position).norm() >= options_.trail_spacing)
    trail_.push_back(target->position);
  while (trail_.size() > 1 && (T_base_odom * trail_.front()).norm() < options_.lookahead)
    trail_.pop_front();
  while (trail_.size() > 1 && (T_base_odom * trail_.front()).x() < 0.0) trail_.pop_front();
  const Eigen::Vector2d aim = trail_.empty() ? her : Eigen::Vector2d(T_base_odom * trail_.front());
  const double heading_error = std::atan2(aim.y(), aim.x());
  const double face_error = status_.bearing;

  double v = options_.distance_gain * (status_.distance - options_.distance);
  v = std::clamp(v, 0.0, options_.max_linear);  // never backwards: the laser looks forward
  v *= std::max(0.0, std::cos(heading_error));  // turn first, then go
  v = std::min(v, std::max(0.0, options_.slow_gain * (free_ahead - options_.slow_margin)));
  // Driving: steer along her trail; standing at distance: face her.
  const double err = v > 0.05 ? heading_error : face_error;
  const double w =
      std::clamp(options_.bearing_gain * err, -options_.max_angular, options_.max_angular);
  status_.state = FollowState::Following;
  loss_time_ = -1.0;
  last_seen_ = target->last_seen;
  return {t, v, w};
}

}  // namespace cicerone::people
