#include "core/topology/route_driver.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/angle.h"

namespace cicerone::topology {

const char* driveStateName(DriveState state) {
  switch (state) {
    case DriveState::Idle:
      return "idle";
    case DriveState::Driving:
      return "driving";
    case DriveState::Blocked:
      return "blocked";
    case DriveState::Arrived:
      return "arrived";
    case DriveState::GaveUp:
      return "gave up";
  }
  return "?";
}

void RouteDriver::start(const Eigen::Vector2d& from, std::vector<Eigen::Vector2d> route, double t) {
  route_.clear();
  route_.push_back(from);
  for (const auto& p : route)
    if ((p - route_.back()).norm() > 1e-6) route_.push_back(p);
  segment_ = 0;
  fraction_ = 0.0;
  blocked_since_ = -1.0;
  state_ = DriveState::Driving;
  best_remaining_ = remaining();
  detour_side_ = 0;
  progress_time_ = t;
}

double RouteDriver::remaining() const {
  if (route_.size() < 2) return 0.0;
  double left = (1.0 - fraction_) * (route_[segment_ + 1] - route_[segment_]).norm();
  for (std::size_t k = segment_ + 1; k + 1 < route_.size(); ++k)
    left += (route_[k + 1] - route_[k]).norm();
  return left;
}

Eigen::Vector2d RouteDriver::ahead(std::size_t segment, double f, double distance) const {
  Eigen::Vector2d p = route_[segment] + f * (route_[segment + 1] - route_[segment]);
  for (std::size_t k = segment; k + 1 < route_.size(); ++k) {
    const Eigen::Vector2d end = route_[k + 1];
    const double left = (end - p).norm();
    if (left >= distance) return p + (end - p) * (distance / left);
    distance -= left;
    p = end;
  }
  return route_.back();
}

RouteDriver::Clearance RouteDriver::clearance(const sensors::LaserScan& scan,
                                              double heading) const {
  Clearance c;
  const double r = options_.robot_radius;
  const double half_width = r + options_.way_margin;
  const geometry::Pose2 turned(0.0, 0.0, heading);  // the base as it will be, turned
  const geometry::Pose2 T_turned_laser = turned.inverse() * scan.T_base_laser;
  // One obstacle point p, in the frame of the base as it will be, turned.
  auto consider = [&](const Eigen::Vector2d& p) {
    const bool near = p.norm() < options_.safety_radius && p.x() > options_.beside;
    if (p.x() <= options_.beside || std::abs(p.y()) >= half_width) {
      c.beside |= near;
      return;
    }
    c.too_near |= near;
    // How far the round base drives straight before it touches p (beside it, in the margin:
    // before it passes it).
    const double front = std::abs(p.y()) < r ? std::sqrt(r * r - p.y() * p.y()) : 0.0;
    c.free_ahead = std::min(c.free_ahead, p.x() - front);
  };
  for (std::size_t i = 0; i < scan.ranges.size(); ++i)
    if (scan.isValid(i)) consider(T_turned_laser * scan.point(i).cast<double>());
  // The rim of each person's body, every 15 degrees.
  const geometry::Pose2 T_turned_base = turned.inverse();
  for (const Eigen::Vector2d& centre : people_)
    for (int k = 0; k < 24; ++k) {
      const double a = 2.0 * M_PI * k / 24.0;
      consider(T_turned_base * Eigen::Vector2d(centre + options_.person_radius * Eigen::Vector2d(std::cos(a), std::sin(a))));
    }
  return c;
}

sensors::VelocityCommand RouteDriver::update(double t, const geometry::Pose2& map_pose,
                                             const sensors::LaserScan* scan) {
  sensors::VelocityCommand want{t, 0.0, 0.0};
  if (!active()) return want;
  if (route_.size() < 2) {
    state_ = DriveState::Arrived;
    return want;
  }
  // The nearest point on the route, searched forwards from the last one and within 1.5 m of
  // route, so that a path that passes the same place twice is not cut short.
  const Eigen::Vector2d here = map_pose.translation();
  double best = std::numeric_limits<double>::infinity(), searched = 0.0;
  std::size_t best_segment = segment_;
  double best_fraction = fraction_;
  for (std::size_t k = segment_; k + 1 < route_.size() && searched < 1.5; ++k) {
    const Eigen::Vector2d a = route_[k], d = route_[k + 1] - a;
    const double length2 = d.squaredNorm();
    double f = length2 > 0.0 ? std::clamp((here - a).dot(d) / length2, 0.0, 1.0) : 0.0;
    if (k == segment_) f = std::max(f, fraction_);
    const double distance = (a + f * d - here).norm();
    if (distance < best) {
      best = distance;
      best_segment = k;
      best_fraction = f;
    }
    searched += (k == segment_ ? 1.0 - fraction_ : 1.0) * std::sqrt(length2);
  }
  segment_ = best_segment;
  fraction_ = best_fraction;
  if (const double left = remaining(); left < best_remaining_ - 0.2) {
    best_remaining_ = left;
    progress_time_ = t;
  } else if (t - progress_time_ > options_.no_progress_timeout) {
    state_ = DriveState::GaveUp;
    return want;
  }
  const Eigen::Vector2d goal = route_.back();
  const double to_goal = (goal - here).norm();
  if (to_goal < options_.goal_reached) {
    state_ = DriveState::Arrived;
    return want;
  }
  if (!scan) return want;  // blind: stand
  const Eigen::Vector2d target = ahead(segment_, fraction_, options_.lookahead);
  const Eigen::Vector2d to = target - here;
  const double wanted = geometry::angleDiff(std::atan2(to.y(), to.x()), map_pose.theta());
  // The heading to the route if its way is free, else the nearest free detour heading (a
  // person, a pedestal the route passes close to): the robot goes round and picks the route up.
  const double need = std::min(options_.detour_length, to_goal);
  // Only headings whose way the laser sees can be judged; the rest is unknown, not free.
  const double fov_half =
      0.5 * std::abs(double(scan->angle_increment)) * double(scan->ranges.size());
  const double visible = fov_half - 0.17;
  auto free = [&](double heading) {
    if (std::abs(heading) > visible) return false;
    const Clearance c = clearance(*scan, heading);
    return !c.too_near && c.free_ahead - options_.slow_margin >= need;
  };
  double error = wanted;
  bool found = free(wanted);
  if (found) detour_side_ = 0;
  // A detour keeps to the side it took (no dithering in front of a post). Off a way the laser
  // does not see, it may not lead backwards from it: in the museum's door between rooms A and
  // B, with the way behind the robot, a free heading 143 degrees off it took it into room A
  // along the wall (the route's nearest point sliding along beside it, behind the wall) and
  // into a corner. Beside a post the way on lies well off the route's direction, but not
  // behind it.
  const double first = detour_side_ < 0 ? -1.0 : 1.0;
  const double widest = std::abs(wanted) > visible ? M_PI / 2 : options_.max_detour;
  for (double d = options_.detour_step; !found && d <= widest + 1e-9;
       d += options_.detour_step)
    for (double sign : {first, -first})
      if (!found && free(wanted + sign * d)) {
        error = geometry::angleDiff(wanted + sign * d, 0.0);
        detour_side_ = sign > 0 ? 1 : -1;
        found = true;
      }
  if (!found && std::abs(wanted) > visible) {
    // The way lies outside the laser's view and nothing seen near it is free: turn on the
    // spot until it can see the way (turning sweeps no new ground).
    blocked_since_ = -1.0;
    state_ = DriveState::Driving;
    want.angular = wanted > 0 ? options_.max_angular : -options_.max_angular;
    return want;
  }
  if (!found) {
    if (to_goal < options_.goal_near_enough) {
      state_ = DriveState::Arrived;  // as near as it can get: the node moves to here
      return want;
    }
    if (blocked_since_ < 0.0) blocked_since_ = t;
    state_ =
        t - blocked_since_ > options_.blocked_timeout ? DriveState::GaveUp : DriveState::Blocked;
    return want;  // stand and wait: whatever it is may be a person about to move on
  }
  blocked_since_ = -1.0;
  want.angular =
      std::clamp(options_.heading_gain * error, -options_.max_angular, options_.max_angular);
  if (std::abs(error) > options_.turn_in_place) {
    // Turning on the spot sweeps no new ground with a round base.
    state_ = DriveState::Driving;
    return want;
  }
  const Clearance c = clearance(*scan);
  double v = options_.max_linear * std::cos(error);
  v = std::min(v, options_.distance_gain * to_goal);
  const double room = options_.slow_gain * (c.free_ahead - options_.slow_margin);
  if (c.too_near || room <= 0.0) {
    // Not yet facing the free heading: turn on the spot towards it, briskly (a slow turn chases
    // a free heading that moves with it).
    state_ = DriveState::Driving;
    want.angular = std::copysign(
        std::clamp(std::abs(want.angular), options_.min_turn, options_.max_angular), error);
    return want;
  }
  state_ = DriveState::Driving;
  if (c.beside) v = std::min(v, options_.crawl_speed);
  want.linear = std::max(0.0, std::min(v, room));
  return want;
}

}  // namespace cicerone::topology
