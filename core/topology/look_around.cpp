#include "core/topology/look_around.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/geometry/angle.h"

namespace cicerone::topology {

void LookAround::start(int node_id, double t, const geometry::Pose2& odometry_pose) {
  active_ = true;
  node_ = node_id;
  stop_ = 0;
  phase_ = Phase::Settling;  // the first view is straight ahead, where the robot stands
  phase_since_ = t;
  last_progress_ = t;
  start_pose_ = odometry_pose;
  last_pose_ = odometry_pose;
  turned_ = 0.0;
  last_theta_ = odometry_pose.theta();
  scan_.reset();
  image_.reset();
  views_ = {};
  finished_.reset();
}

void LookAround::abort() {
  if (active_) finish(false);
}

double LookAround::targetHeading() const { return 2.0 * M_PI * stop_ / options_.stops; }

void LookAround::onScan(const std::shared_ptr<const sensors::LaserScan>& scan) {
  if (active_) scan_ = scan;
}

void LookAround::onImage(const std::shared_ptr<const sensors::CameraFrame>& image) {
  if (active_) image_ = image;
}

sensors::VelocityCommand LookAround::update(double t, const geometry::Pose2& pose) {
  if (!active_) return {t, 0.0, 0.0};
  const double step = geometry::angleDiff(pose.theta(), last_theta_);
  turned_ += step;
  last_theta_ = pose.theta();
  last_pose_ = pose;
  if (pose.distanceTo(start_pose_) > options_.max_drift) {
    finish(false);
    return {t, 0.0, 0.0};
  }

  if (phase_ == Phase::Settling) {
    const double standing = t - phase_since_;
    // A sharp image taken after the base has stood still for a moment; without a camera (or
    // one that has gone quiet) the stop is made with the scan alone.
    const bool image_ok = image_ && image_->timestamp >= phase_since_ + options_.settle;
    const bool scan_ok = scan_ && scan_->timestamp >= phase_since_ + options_.settle;
    if (scan_ok && (image_ok || standing > options_.camera_wait)) {
      takeView(t);
      if (!active_) return {t, 0.0, 0.0};
    }
    return {t, 0.0, 0.0};
  }
  const double left = targetHeading() - turned_;
  if (left <= options_.stop_tolerance) {
    phase_ = Phase::Settling;
    phase_since_ = t;
    last_progress_ = t;
    return {t, 0.0, 0.0};
  }
  if (std::abs(step) > 1e-4) last_progress_ = t;
  if (t - last_progress_ > options_.stall_timeout) {
    finish(false);
    return {t, 0.0, 0.0};
  }
  // Slow down near the stop so that the governor's deceleration lands on it.
  const double rate = std::clamp(options_.turn_rate * left / options_.slow_within, 0.08, options_.turn_rate);
  return {t, 0.0, rate};
}

void LookAround::takeView(double t) {
  NodeView v;
  v.heading = targetHeading();
  v.T_start_base = start_pose_.between(last_pose_);
  v.image = image_ && image_->timestamp >= phase_since_ ? image_ : nullptr;
  v.scan = scan_;
  views_.views.push_back(std::move(v));
  if (++stop_ >= options_.stops) {
    finish(true);
    return;
  }
  phase_ = Phase::Turning;
  phase_since_ = t;
  last_progress_ = t;
}

void LookAround::finish(bool complete) {
  views_.complete = complete;
  finished_ = std::make_pair(node_, std::move(views_));
  views_ = {};
  active_ = false;
}

std::optional<std::pair<int, NodeViews>> LookAround::takeFinished() { return std::exchange(finished_, std::nullopt); }

}  // namespace cicerone::topology
