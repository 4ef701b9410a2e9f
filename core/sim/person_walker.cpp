#include "core/sim/person_walker.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/angle.h"

namespace cicerone::sim {
namespace {

constexpr double kAccel = 1.0;          // m/s^2, people start and stop gently
constexpr double kTurnRate = 3.0;       // rad/s while walking
constexpr double kTurnInPlace = 2.0;    // rad/s when turning around on the spot
constexpr double kTurnFirst = 1.2;      // rad: a sharper turn is made standing before walking on
constexpr double kStandingStep = 0.35;  // s to bring a foot beside the other
constexpr double kArrived = 1e-3;       // m
constexpr double kMinSwing = 0.1;       // m the body moves at least while a foot swings
constexpr double kMaxReach = 0.45;      // m from her centre to a planted foot, at most
constexpr double kGaitSpeedTime = 0.25;  // s over which the gait follows her speed
constexpr double kStrideStarts = 0.10;   // m/s of that speed: a stride starts above it
constexpr double kStrideEnds = 0.05;     // m/s: at this speed or slower she shuffles her feet

double smooth(double x) { return x * x * (3.0 - 2.0 * x); }

Eigen::Vector2d unit(double a) { return {std::cos(a), std::sin(a)}; }

}  // namespace

PersonWalker::PersonWalker(Walk walk, Eigen::Vector2d start, PersonBody body, bool leaves_at_end)
    : walk_(std::move(walk)), body_(body), leaves_at_end_(leaves_at_end), position_(start) {
  // Walk towards the first waypoint that is not where the person already stands.
  target_ = 0;
  while (target_ + 1 < int(walk_.waypoints.size()) &&
         (walk_.waypoints[size_t(target_)].position - start).norm() < kArrived) {
    ++target_;
  }
  if (!walk_.waypoints.empty()) {
    const Eigen::Vector2d d = walk_.waypoints[size_t(target_)].position - start;
    if (d.norm() > kArrived) heading_ = std::atan2(d.y(), d.x());
  }
  legs_[0] = neutralLeg(0);
  legs_[1] = neutralLeg(1);
  swing_from_ = legs_[0];
}

Eigen::Vector2d PersonWalker::neutralLeg(int leg) const {
  const double side = leg == 0 ? 1.0 : -1.0;  // left leg on the left of the heading
  return position_ + side * body_.stance_half_width * unit(heading_ + 1.5707963267948966);
}

void PersonWalker::detour(const std::vector<Eigen::Vector2d>& via) {
  if (walk_.waypoints.empty() || finished_) return;
  // A new detour replaces what is left of the last one, and detour points are walked once:
  // they must not become part of a loop's route (a visitor would wander via every place it
  // ever stepped aside).
  auto at = walk_.waypoints.begin() + target_;
  at = walk_.waypoints.erase(at, at + detour_left_);
  detour_left_ = 0;
  const double speed = std::min(0.6, walk_.waypoints[size_t(target_)].speed);
  for (auto it = via.rbegin(); it != via.rend(); ++it) {
    at = walk_.waypoints.insert(at, {*it, speed, 0.0, {}});
    ++detour_left_;
  }
}

bool PersonWalker::passCoveredWaypoint(
    const Eigen::Vector2d& centre, double radius, double near,
    const std::function<bool(const Eigen::Vector2d&, const Eigen::Vector2d&)>& can_walk) {
  if (walk_.waypoints.empty() || finished_ || detour_left_ > 0 || pause_left_ > 0.0) return false;
  const Waypoint& wp = target();
  const int n = int(walk_.waypoints.size());
  const bool last = target_ + 1 >= n && !walk_.loop;
  if (last || wp.pause > 0.0 || !wp.commands.empty()) return false;
  if ((wp.position - centre).norm() >= radius || (wp.position - position_).norm() >= near) return false;
  const int next = target_ + 1 < n ? target_ + 1 : 0;
  if (!can_walk(position_, walk_.waypoints[size_t(next)].position)) return false;
  target_ = next;
  return true;
}

void PersonWalker::update(double t, double dt, bool blocked) {
  const Eigen::Vector2d before = position_;
  now_ = t;
  if (t >= walk_.start_delay) started_ = true;
  present_ = started_ || !leaves_at_end_;  // a visitor appears at its start delay
  if (started_ && !finished_) move(dt, blocked);
  if (finished_ && leaves_at_end_) present_ = false;
  velocity_ = dt > 0.0 ? Eigen::Vector2d((position_ - before) / dt) : Eigen::Vector2d::Zero();
  updateLegs(dt);
}

std::vector<CuratorCommand> PersonWalker::takeCommands(double now) {
  std::vector<CuratorCommand> due;
  std::erase_if(said_, [&](const auto& when_what) {
    if (when_what.first > now) return false;
    due.push_back(when_what.second);
    return true;
  });
  return due;
}

void PersonWalker::move(double dt, bool blocked) {
  if (walk_.waypoints.empty()) {
    finished_ = true;
    return;
  }
  if (pause_left_ > 0.0) {
    pause_left_ -= dt;
    speed_ = 0.0;
    return;
  }
  if (blocked) {
    speed_ = 0.0;
    return;
  }
  const Waypoint& wp = target();
  Eigen::Vector2d to = wp.position - position_;
  double dist = to.norm();
  if (dist < kArrived && detour_left_ > 0) {
    position_ = wp.position;
    walk_.waypoints.erase(walk_.waypoints.begin() + target_);
    --detour_left_;
    return;
  }
  if (dist < kArrived) {
    // Already here (e.g. a waypoint equal to the previous one): take its pause and go on.
    position_ = wp.position;
    pause_left_ = wp.pause;
    for (const CuratorCommand& c : wp.commands) {
      said_.emplace_back(now_ + c.delay, c);
      const bool node = c.kind == CuratorCommand::Kind::NodeHere || c.kind == CuratorCommand::Kind::NodeThere;
      if (node) pause_left_ = std::max(pause_left_, c.delay + wait_after_node_);
    }
    const int n = int(walk_.waypoints.size());
    if (target_ + 1 < n) {
      ++target_;
    } else if (walk_.loop) {
      target_ = 0;
    } else {
      finished_ = true;
      speed_ = 0.0;
    }
    return;
  }
  const double wanted = std::atan2(to.y(), to.x());
  const double turn = geometry::angleDiff(wanted, heading_);
  if (std::abs(turn) > kTurnFirst && speed_ < 0.2) {
    // Turning around: stop, then turn on the spot.
    speed_ = std::max(0.0, speed_ - kAccel * dt);
    heading_ =
        geometry::wrapAngle(heading_ + std::clamp(turn, -kTurnInPlace * dt, kTurnInPlace * dt));
    return;
  }
  heading_ = geometry::wrapAngle(heading_ + std::clamp(turn, -kTurnRate * dt, kTurnRate * dt));
  // Slow down for a stop: a pause, the end of the walk, or a sharp corner.
  const int n = int(walk_.waypoints.size());
  const bool last = target_ + 1 >= n && !walk_.loop;
  double v_max = wp.speed;
  if (wp.pause > 0.0 || last || sharpTurnAt(target_)) {
    v_max = std::min(v_max, std::sqrt(2.0 * kAccel * dist));
  }
  speed_ = std::min(v_max, speed_ + kAccel * dt);
  if (std::abs(turn) > kTurnFirst) speed_ = std::max(0.0, speed_ - 2.0 * kAccel * dt);
  speed_ = std::max(speed_, 0.05);  // never stall short of the point
  const double stepped = speed_ * dt;
  if (stepped >= dist) {
    position_ = wp.position;
    dist = 0.0;
  } else {
    position_ += to / dist * stepped;
  }
}

bool PersonWalker::sharpTurnAt(int index) const {
  // Nobody takes a right angle at walking speed: she slows down, turns on the spot, walks on.
  const int n = int(walk_.waypoints.size());
  const int next = index + 1 < n ? index + 1 : (walk_.loop ? 0 : -1);
  if (next < 0 || next == index) return false;
  const Eigen::Vector2d here = walk_.waypoints[size_t(index)].position;
  const Eigen::Vector2d in = here - position_, out = walk_.waypoints[size_t(next)].position - here;
  if (in.norm() < kArrived || out.norm() < kArrived) return false;
  return std::abs(geometry::angleDiff(std::atan2(out.y(), out.x()), std::atan2(in.y(), in.x()))) >
         kTurnFirst;
}

void PersonWalker::updateLegs(double dt) {
  const double speed = velocity_.norm();
  // A stride ends as soon as she stops, but starts only once she has been walking for a moment
  // (her speed smoothed over a quarter of a second): someone held up who creeps on a
  // centimetre at a time (0 and 0.07 m/s in turn) shuffles her feet after her, instead of
  // restarting a stride at every flicker and never finishing one (a foot was left 0.3 m behind).
  gait_speed_ += (speed - gait_speed_) * std::min(1.0, dt / kGaitSpeedTime);
  if ((striding_ || gait_speed_ > kStrideStarts) && speed > kStrideEnds) {
    // A foot-placement gait: the stance foot stays planted until the body is half a step past
    // it, measured along the way the body goes now; the swing foot lands half a step ahead of
    // where the body will be then. Being geometric rather than timed, it keeps both feet under
    // her through turns, slow-downs and starts (a first step from standing is half a step).
    const Eigen::Vector2d fwd = velocity_ / speed;
    const Eigen::Vector2d left(-fwd.y(), fwd.x());
    const double half_step = 0.5 * body_.step_length * std::clamp(0.55 + 0.45 * speed, 0.6, 1.15);
    if (!striding_) {
      striding_ = true;
      swing_from_ = legs_[swing_];
      swing_travel_ = 0.0;
      swing_progress_ = 0.0;
    }
    swing_travel_ += speed * dt;
    const Eigen::Vector2d& stance = legs_[1 - swing_];
    const double to_go = std::max((stance - position_).dot(fwd) + half_step, kMinSwing - swing_travel_);
    const bool overstretched = (stance - position_).norm() > kMaxReach;
    const double lateral = (swing_ == 0 ? 1.0 : -1.0) * body_.stance_half_width;
    const Eigen::Vector2d landing = position_ + fwd * (std::max(to_go, 0.0) + half_step) + lateral * left;
    if (to_go <= 0.0 || overstretched) {
      legs_[swing_] = landing;
      swing_ = 1 - swing_;
      swing_from_ = legs_[swing_];
      swing_travel_ = 0.0;
      swing_progress_ = 0.0;
      return;
    }
    swing_progress_ = std::max(swing_progress_, swing_travel_ / (swing_travel_ + to_go));
    legs_[swing_] = swing_from_ + (landing - swing_from_) * smooth(swing_progress_);
    return;
  }
  if (striding_) {
    striding_ = false;
    swing_from_ = legs_[swing_];
    phase_ = 0.0;
  }
  // Standing: bring the swing foot beside the other, then the other if it is out of place.
  const Eigen::Vector2d home = neutralLeg(swing_);
  if ((legs_[swing_] - home).norm() > 0.01) {
    phase_ = std::min(1.0, phase_ + dt / kStandingStep);
    legs_[swing_] = swing_from_ + (home - swing_from_) * smooth(phase_);
    if (phase_ >= 1.0) {
      legs_[swing_] = home;
      swing_ = 1 - swing_;
      swing_from_ = legs_[swing_];
      phase_ = 0.0;
    }
  } else if ((legs_[1 - swing_] - neutralLeg(1 - swing_)).norm() > 0.03) {
    legs_[swing_] = home;
    swing_ = 1 - swing_;
    swing_from_ = legs_[swing_];
    phase_ = 0.0;
  } else {
    swing_from_ = legs_[swing_];
    phase_ = 0.0;
  }
}

}  // namespace cicerone::sim
