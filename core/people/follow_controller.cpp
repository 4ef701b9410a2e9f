#include "core/people/follow_controller.h"

#include "core/geometry/angle.h"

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
  backing_off_ = status_.backing_off = false;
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
    backing_off_ = status_.backing_off = false;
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
  status_.detouring = false;
  status_.turning_to_last_seen = false;
  status_.creeping_along_trail = false;
  status_.backing_off = false;
  backing_off_ = false;
  return {t, 0.0, 0.0};
}

bool FollowController::rearIsFree(const sensors::SonarRing* sonar, double t) const {
  if (!sonar || !sensors::isFresh(*sonar, t, options_.sonar_max_age) ||
      !sensors::hearsTheWayBehindFree(*sonar, options_.rear_clearance))
    return false;
  // What else it knows of behind it: echoes of the side sonars, and near laser returns it has
  // turned away from (a door jamb it passed).
  const double half_width = options_.robot_radius + options_.way_margin;
  for (const Eigen::Vector2d& p : obstacles_)
    if (p.x() < 0.0 && p.x() > -(options_.robot_radius + options_.rear_clearance) &&
        std::abs(p.y()) < half_width)
      return false;
  return true;
}

std::optional<sensors::VelocityCommand> FollowController::backOff(double t, const Eigen::Vector2d& her,
                                                                  const sensors::SonarRing* sonar) {
  const double d = her.norm();
  // Short of the distance it keeps, whatever that is set to: no backing off to where it would
  // drive forwards again.
  const double distance = std::clamp(options_.distance, 1.0, 2.5);
  const double within = std::min(options_.back_off_within, distance - 0.2);
  const double until = std::min(options_.back_off_until, distance - 0.05);
  backing_off_ = options_.back_off && d < (backing_off_ ? until : within);
  status_.backing_off = false;
  if (!backing_off_ || !rearIsFree(sonar, t)) return std::nullopt;
  // Slow, and slower as she is nearly far enough: no lurch away from someone who stopped.
  const double v = -std::min(options_.back_off_speed, options_.distance_gain * (until - d) + 0.05);
  const double bearing = std::atan2(her.y(), her.x());
  // Facing her keeps her in the laser's view; turning fast while reversing would swing the
  // rear through space the sonars have not heard, so the turn is gentle.
  const double w = std::clamp(options_.bearing_gain * bearing, -options_.wait_turn_rate,
                              options_.wait_turn_rate);
  status_.state = FollowState::Following;
  status_.backing_off = true;
  status_.detouring = false;
  loss_time_ = -1.0;
  return sensors::VelocityCommand{t, v, w};
}

void FollowController::commandSent(const sensors::VelocityCommand& c) {
  if (loss_time_ >= 0.0 && c.linear == 0.0 && c.timestamp >= loss_time_) {
    status_.last_stop_time = c.timestamp - loss_time_;
    status_.max_stop_time = std::max(status_.max_stop_time, status_.last_stop_time);
    loss_time_ = -1.0;
  }
}

namespace {

/// Whether `base` (base frame) lies within `half_beam` of the transducer's axis, and how far
/// from it: the echo of anything there could be what it heard.
std::optional<double> inCone(const geometry::Pose2& T_base_sonar, const Eigen::Vector2d& base,
                             double half_beam) {
  const Eigen::Vector2d q = T_base_sonar.inverse() * base;
  if (q.x() <= 0.0 || std::abs(std::atan2(q.y(), q.x())) >= half_beam) return std::nullopt;
  return q.norm();
}

}  // namespace

void FollowController::addSonarEchoes(const sensors::SonarRing& sonar, size_t laser_returns,
                                      const std::function<bool(const Eigen::Vector2d&)>& in_view) {
  // A sonar hears the nearest echo anywhere in its cone and is drawn on its axis. Beside and
  // behind the robot, where the laser does not look, that is all there is. Where the laser
  // looks, an echo its returns explain (one of them in the cone, no farther than the echo)
  // only blurs what it measured to a beam's width; one they do not explain is something the
  // laser misses (a glass case, a plinth below its plane) and counts.
  for (size_t i = 0; i < sonar.ranges.size() && i < sonar.T_base_sonar.size(); ++i) {
    const float r = sonar.ranges[i];
    if (!std::isfinite(r) || r >= sonar.max_range) continue;
    const geometry::Pose2& T = sonar.T_base_sonar[i];
    const Eigen::Vector2d p = T * Eigen::Vector2d(double(r), 0.0);
    bool explained = false;
    if (in_view(p)) {
      for (size_t k = 0; k < laser_returns && !explained; ++k) {
        const auto d = inCone(T, obstacles_[k], options_.sonar_explain_half_beam);
        explained = d && *d < double(r) + options_.sonar_explained_margin;
      }
    }
    if (!explained) obstacles_.push_back(p);
  }
}

bool FollowController::heardGone(const sensors::SonarRing* sonar, double t,
                                 const Eigen::Vector2d& base) const {
  // Only an echo from beyond it says the space is empty: a sonar can miss a surface met at a
  // slant, so silence proves nothing.
  if (!sonar || !sensors::isFresh(*sonar, t, options_.sonar_max_age)) return false;
  for (size_t i = 0; i < sonar->ranges.size() && i < sonar->T_base_sonar.size(); ++i) {
    const float r = sonar->ranges[i];
    if (!std::isfinite(r) || r >= sonar->max_range) continue;
    const auto d = inCone(sonar->T_base_sonar[i], base, options_.sonar_half_beam);
    if (d && *d < double(r) - options_.sonar_gone_margin) return true;
  }
  return false;
}

void FollowController::collectObstacles(const sensors::LaserScan& scan,
                                        const geometry::Pose2& T_odom_base,
                                        const sensors::SonarRing* sonar) {
  const double t = scan.timestamp;
  const geometry::Pose2 T_base_odom = T_odom_base.inverse();
  const geometry::Pose2 T_laser_base = scan.T_base_laser.inverse();
  obstacles_.clear();
  for (size_t i = 0; i < scan.ranges.size(); ++i)
    if (scan.isValid(i)) obstacles_.push_back(scan.T_base_laser * Eigen::Vector2d(scan.point(i).cast<double>()));
  const size_t seen_now = obstacles_.size();
  const bool has_view = !scan.ranges.empty();
  // What the laser looks at now it has just measured (a person who stood there may have gone);
  // what lies outside its view stays as it was last seen.
  const double fov_min = has_view ? scan.angle_min : 0.0;
  const double fov_max = has_view ? scan.angle(scan.ranges.size() - 1) : 0.0;
  const auto inView = [&](const Eigen::Vector2d& base) {
    if (!has_view) return false;
    const Eigen::Vector2d l = T_laser_base * base;
    const double a = std::atan2(l.y(), l.x());
    return a >= fov_min && a <= fov_max;
  };
  if (sonar && sensors::isFresh(*sonar, t, options_.sonar_max_age))
    addSonarEchoes(*sonar, seen_now, inView);
  if (!has_view) {  // no view (a broken scan): nothing seen, nothing known gone
    for (const Remembered& m : remembered_) obstacles_.push_back(T_base_odom * m.odom);
    return;
  }
  std::erase_if(remembered_, [&](const Remembered& m) {
    const Eigen::Vector2d base = T_base_odom * m.odom;
    return t - m.t > options_.remember_for || t < m.t || base.norm() > options_.remember_within ||
           inView(base) || heardGone(sonar, t, base);
  });
  for (const Remembered& m : remembered_) obstacles_.push_back(T_base_odom * m.odom);
  for (size_t i = 0; i < seen_now; ++i)
    if (obstacles_[i].norm() <= options_.remember_within)
      remembered_.push_back({t, T_odom_base * obstacles_[i]});
}

sensors::VelocityCommand FollowController::update(const PeopleFrame& frame,
                                                  const sensors::LaserScan& scan,
                                                  const geometry::Pose2& T_odom_base,
                                                  const sensors::SonarRing* sonar) {
  const double t = frame.timestamp;
  const geometry::Pose2 T_base_odom = T_odom_base.inverse();

  // Obstacles: every laser return (and sonar echo) in the base frame, and what it saw near it
  // that is now out of the laser's view.
  double clearance = std::numeric_limits<double>::infinity();
  double free_ahead = std::numeric_limits<double>::infinity();
  const TrackedPerson* target = target_ ? frame.find(target_) : nullptr;
  const Eigen::Vector2d target_base =
      target ? Eigen::Vector2d(T_base_odom * target->position) : Eigen::Vector2d::Zero();
  collectObstacles(scan, T_odom_base, sonar);
  for (const Eigen::Vector2d& p : obstacles_) {
    const double r = p.norm();
    clearance = std::min(clearance, r);
    // The way ahead: a corridor as wide as the robot plus a margin. She herself is not in the
    // way: the distance control keeps the robot off her.
    if (p.x() > 0.0 && std::abs(p.y()) < options_.robot_radius + 0.08 &&
        !(target && (p - target_base).norm() < options_.her_radius))
      free_ahead = std::min(free_ahead, p.x() - options_.robot_radius);
  }
  status_.clearance = clearance;
  free_ahead_ = free_ahead;
  unconfirmed_legs_.clear();
  if (options_.stop_for_unconfirmed_legs) {
    const double reach = options_.robot_radius + options_.person_radius + options_.person_margin;
    for (const LegCandidate& c : frame.candidates) {
      if (c.person || c.clutter) continue;
      const Eigen::Vector2d b = scan.T_base_laser * c.position;
      if (b.x() > 0.0 && b.norm() < reach) unconfirmed_legs_.push_back(b);
    }
  }

  if (emergency_stop_) return stop(t, FollowState::EmergencyStop);
  if (!engaged_) {
    status_.state = FollowState::Off;
    backing_off_ = status_.backing_off = false;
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
  // Seen: where and how she walked, for the wait if she is lost later (stopped for her or not).
  last_seen_ = target->last_seen;
  last_position_ = target->position;
  last_velocity_ = target->velocity;
  has_last_ = true;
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
  // Someone's body near the front: any forward move brings the base closer to her.
  Eigen::Vector2d person_near = Eigen::Vector2d::Zero();
  if (!intruder) {
    const double reach = options_.robot_radius + options_.person_radius + options_.person_margin;
    for (const TrackedPerson& p : frame.people) {
      if (t - p.last_seen > 0.5) continue;  // coasting for long: her place is a guess
      const Eigen::Vector2d b = T_base_odom * p.position;
      if (b.x() > 0.0 && b.norm() < reach && (!intruder || b.norm() < intruder->norm())) {
        person_near = b;
        intruder = &person_near;
      }
    }
    for (const Eigen::Vector2d& b : unconfirmed_legs_)
      if (!intruder || b.norm() < intruder->norm()) intruder = &b;
  }
  if (intruder) {
    // Stopped; it may turn on the spot (a round base sweeps nothing new) away from what is
    // ahead, so that a door jamb it came too near ends up beside it and it can crawl past.
    // When what came too near is she (she turned back and walks past the robot), it turns
    // towards her instead, as fast as it may: she must not leave the laser's view beside it.
    const bool is_her = (*intruder - her).norm() < options_.her_radius;
    if (is_her)
      if (const auto away = backOff(t, her, sonar)) return *away;
    sensors::VelocityCommand cmd = stop(t, FollowState::ObstacleStop);
    if (is_her)
      cmd.angular = std::clamp(options_.bearing_gain * status_.bearing, -options_.max_angular, options_.max_angular);
    else if (options_.turn_away_when_blocked)
      cmd.angular = intruder->y() > 0.0 ? -options_.wait_turn_rate : options_.wait_turn_rate;
    return cmd;
  }
  const bool crawling = clearance < options_.safety_radius;
  // She came too near (walked back to the robot): back away from her if the way behind is free.
  updateTrail(target->position, T_base_odom);
  if (const auto away = backOff(t, her, sonar)) return *away;

  // Aim at the farthest point of her trail the robot can drive to in a straight line (her
  // herself when nothing is in between): it cuts her wiggles, never a door frame. The points
  // before it stay until they are reached: one scan that sees past a jamb (a wall seen edge-on
  // from the doorway, a dropout) must not make the robot forget the way round it.
  const size_t aim_index = farthestReachable(T_base_odom, her);
  const Eigen::Vector2d aim =
      trail_.empty() ? her : Eigen::Vector2d(T_base_odom * trail_[aim_index]);
  const bool aim_free = wayIsFree(aim, her);
  double heading_error = std::atan2(aim.y(), aim.x());
  // No straight way to the aim (a jamb between): head for the free gap nearest to it.
  status_.detouring = false;
  if (!aim_free) {
    const double length =
        std::clamp(aim.norm(), options_.detour_min_length, options_.detour_length);
    if (const auto gap = freeHeading(heading_error, length, her)) {
      status_.detouring = std::abs(*gap - heading_error) > 1e-9;
      heading_error = *gap;
    }
  }
  const double face_error = status_.bearing;

  double v = options_.distance_gain * (status_.distance - options_.distance);
  v = std::clamp(v, 0.0, options_.max_linear);  // forwards only: backing off is decided above
  v *= std::max(0.0, std::cos(heading_error));  // turn first, then go
  v = std::min(v, std::max(0.0, options_.slow_gain * (free_ahead - options_.slow_margin)));
  if (crawling) v = std::min(v, options_.crawl_speed);
  // Driving, or held back from her by something ahead (turn on the spot towards the way
  // round it): steer along her trail; standing at distance: face her.
  const bool held_back = status_.distance - options_.distance > options_.held_back;
  double err = v > 0.05 || held_back ? heading_error : face_error;
  // Keep her in the laser's view: when she walks off to the side (a sharp turn of her path
  // while the robot is still on the last stretch), slow down and turn towards her; a person
  // who leaves the 180° view is lost, and finding her again costs far more.
  // Only, though, with nothing between them: with a jamb in between (she went through a door
  // and turned behind it) turning towards her takes the robot off the way round it, and into
  // the jamb (the museum's survey tour, room E's door: it turned to her and away again for
  // ever). The jamb hides her soon anyway; her trail round it brings her back into view.
  if (std::abs(face_error) > options_.keep_in_view && wayIsFree(her, her)) {
    v *= std::max(0.0, std::cos(face_error));
    err = face_error;
  }
  const double w =
      std::clamp(options_.bearing_gain * err, -options_.max_angular, options_.max_angular);
  status_.state = FollowState::Following;
  status_.backing_off = false;
  loss_time_ = -1.0;
  return {t, v, w};
}

size_t FollowController::farthestReachable(const geometry::Pose2& T_base_odom,
                                           const Eigen::Vector2d& her) const {
  for (size_t i = trail_.size(); i-- > 1;)
    if (wayIsFree(T_base_odom * trail_[i], her)) return i;
  return 0;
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
    if ((p - her).norm() < options_.her_radius) continue;  // her own legs: the robot stops short of her anyway
    if (std::abs(u.x() * p.y() - u.y() * p.x()) < half_width) return false;
  }
  return true;
}

std::optional<double> FollowController::freeHeading(double bearing, double length,
                                                    const Eigen::Vector2d& her) {
  // The headings the laser sees (±90°), nearest to `bearing` first; on a tie the side of the
  // last detour (no dithering between two gaps). A heading is free when the footprint (plus
  // detour_margin) swept straight along it for `length` touches no return: what lies beside or
  // behind the robot now is not in the way of a forward move.
  const double half = options_.robot_radius + options_.detour_margin;
  const double step = options_.detour_step;
  const double limit = M_PI / 2;
  auto free = [&](double phi) {
    const Eigen::Vector2d u(std::cos(phi), std::sin(phi));
    const Eigen::Vector2d end = length * u;
    for (const Eigen::Vector2d& p : obstacles_) {
      if ((p - her).norm() < options_.her_radius) continue;  // her own legs
      const double along = p.dot(u);
      // Turned to it, nothing in the safety radius may lie ahead of the axle (it would stop
      // the robot there: the heading is no way on), with 3 cm to spare: the nearest free
      // heading lies on that edge, and one turned to within a hair of it must be free too.
      if (p.norm() < options_.safety_radius && along > options_.beside - 0.03) return false;
      if (along <= 0.02) continue;
      if ((along < length && std::abs(u.x() * p.y() - u.y() * p.x()) < half) ||
          (p - end).norm() < half)
        return false;
    }
    return true;
  };
  const double first = last_detour_side_ >= 0.0 ? 1.0 : -1.0;
  for (int k = 0; k * step <= 2.0 * limit; ++k) {
    for (double side : {first, -first}) {
      const double phi = bearing + side * k * step;
      if (std::abs(phi) > limit) continue;
      if (free(phi)) {
        if (k > 0) last_detour_side_ = side;
        return phi;
      }
      if (k == 0) break;
    }
  }
  return std::nullopt;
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
  if (wait_since_ < 0.0) {
    wait_since_ = t;
    looked_ = false;
  }
  if (!options_.turn_while_waiting || !has_last_ || t - wait_since_ < options_.wait_settle)
    return cmd;
  // The safety radius as when following: something in it ahead of the axle stops any creeping
  // (turning on the spot sweeps nothing new); a jamb beside the robot only slows it.
  bool blocked_ahead = false;
  for (const Eigen::Vector2d& p : obstacles_)
    blocked_ahead |= p.norm() < options_.safety_radius && p.x() > options_.beside;
  blocked_ahead |= !unconfirmed_legs_.empty();  // someone not yet confirmed, within a body's reach
  const bool crawling = status_.clearance < options_.safety_radius;
  auto turnTowards = [&](double bearing) {
    return std::clamp(options_.wait_turn_gain * bearing, -options_.wait_turn_rate,
                      options_.wait_turn_rate);
  };
  // Where she is now, as far as anyone can tell: the tracker's prediction while it still
  // coasts her, else her last sighting carried on along her last velocity for a moment.
  const Eigen::Vector2d predicted =
      coasting ? coasting->position
               : Eigen::Vector2d(last_position_ +
                                 last_velocity_ * std::min(t - last_seen_, options_.wait_predict));
  const Eigen::Vector2d b = T_base_odom * predicted;
  const double bearing = std::atan2(b.y(), b.x());
  // (1) She walked off out of the laser's view: look there first, turning on the spot (once
  // per wait, so that the creep below does not fight it).
  if (!looked_ && std::abs(bearing) > options_.keep_in_view) {
    cmd.angular = turnTowards(bearing);
    status_.turning_to_last_seen = true;
    return cmd;
  }
  looked_ = true;
  // (2) Predict her through the door: creep along her trail (where she walked, seen free)
  // towards where she was last seen, so that the robot looks round the frame she turned
  // behind. It aims at the farthest trail point it can reach in a straight line, or, with a
  // jamb in between, at the free gap nearest to that way (seen free by the laser ahead).
  if (options_.creep_while_waiting && !trail_.empty()) {
    pruneTrail(T_base_odom);
    const Eigen::Vector2d last = T_base_odom * trail_.back();
    if (last.norm() > options_.creep_stop_short) {
      const Eigen::Vector2d nobody(1e9, 1e9);
      const Eigen::Vector2d aim = T_base_odom * trail_[farthestReachable(T_base_odom, nobody)];
      double err = std::atan2(aim.y(), aim.x());
      bool free = wayIsFree(aim, nobody);
      if (!free && std::abs(err) < M_PI / 2) {
        const double length =
            std::clamp(aim.norm(), options_.detour_min_length, options_.detour_length);
        if (const auto gap = freeHeading(err, length, nobody)) {
          err = *gap;
          free = true;
        }
      }
      cmd.angular = turnTowards(err);
      if (std::abs(err) < options_.creep_heading && free && !blocked_ahead &&
          free_ahead_ > options_.slow_margin + 0.1)
        cmd.linear = std::min(options_.creep_speed * std::cos(err),
                              crawling ? options_.crawl_speed : options_.creep_speed);
      status_.turning_to_last_seen = true;
      status_.creeping_along_trail = cmd.linear > 0.0;
      // A free way a little off its heading (round a pedestal it stands before): turn on until
      // it faces it, then creep; looking towards her meanwhile turned it away again, and back,
      // for ever (the guided tour's seed 3, pedestal B1).
      const double aligned = free ? options_.creep_aligned : options_.wait_aligned;
      if (cmd.linear > 0.0 || std::abs(err) >= aligned) return cmd;
      // Facing a way it cannot take: fall through and look towards her instead.
    }
  }
  // (3) No trail left (or none to take): turn on the spot towards where she went.
  if (std::abs(bearing) < options_.wait_aligned) return cmd;
  cmd.angular = turnTowards(bearing);
  status_.turning_to_last_seen = true;
  return cmd;
}

}  // namespace cicerone::people
