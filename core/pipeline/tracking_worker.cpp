#include "core/pipeline/tracking_worker.h"

namespace cicerone::pipeline {

TrackingWorker::TrackingWorker(TrackingWorkerOptions options)
    : tracker_(options.tracker), follow_(options.follow) {}

bool TrackingWorker::process(const sensors::Message& message) {
  if (const auto* o = std::get_if<sensors::Odometry>(&message)) {
    std::lock_guard lock(mutex_);
    odometry_pose_ = o->pose;
    return false;
  }
  if (const auto* s = std::get_if<sensors::SonarRing>(&message)) {
    std::lock_guard lock(mutex_);
    sonar_ = *s;
    return false;
  }
  const auto* scan = std::get_if<sensors::LaserScan>(&message);
  if (!scan) return false;
  std::lock_guard lock(mutex_);
  // Ego-motion: the pose recorded with the scan (CARMEN), else the newest wheel odometry.
  const geometry::Pose2 T_odom_base =
      scan->has_odometry_pose ? scan->odometry_pose : odometry_pose_.value_or(geometry::Pose2{});
  const auto& frame = tracker_.update(*scan, T_odom_base);
  frame_ = std::make_shared<const people::PeopleFrame>(frame);
  // The tracker's frame has odometry's heading refined by scan alignment: the controller must
  // see the robot in that same frame as the people.
  const geometry::Pose2 T_tracker_base = frame.T_odom_laser * scan->T_base_laser.inverse();
  const auto cmd = follow_.update(frame, *scan, T_tracker_base, sonar_ ? &*sonar_ : nullptr);
  if (follow_.engaged())
    request_ = cmd;
  else
    request_.reset();
  return true;
}

bool TrackingWorker::rearWatched(double t, double max_age, double clearance) const {
  std::lock_guard lock(mutex_);
  return sonar_ && sensors::isFresh(*sonar_, t, max_age) &&
         sensors::hearsTheWayBehindFree(*sonar_, clearance);
}

std::optional<sensors::VelocityCommand> TrackingWorker::followRequest() const {
  std::lock_guard lock(mutex_);
  return request_;
}

void TrackingWorker::commandSent(const sensors::VelocityCommand& command) {
  std::lock_guard lock(mutex_);
  follow_.commandSent(command);
}

void TrackingWorker::setFollow(bool engaged) {
  std::lock_guard lock(mutex_);
  if (engaged) {
    follow_.engage();
  } else {
    follow_.disengage();
    request_.reset();
  }
}

void TrackingWorker::selectTarget(int id) {
  std::lock_guard lock(mutex_);
  follow_.selectTarget(id);
}

void TrackingWorker::holdIdentity(int id) {
  std::lock_guard lock(mutex_);
  tracker_.holdIdentity(id);
}

void TrackingWorker::setEmergencyStop(bool engaged) {
  std::lock_guard lock(mutex_);
  follow_.setEmergencyStop(engaged);
  if (engaged && request_) request_ = sensors::VelocityCommand{request_->timestamp, 0.0, 0.0};
}

std::shared_ptr<const people::PeopleFrame> TrackingWorker::latestFrame() const {
  std::lock_guard lock(mutex_);
  return frame_;
}

people::FollowStatus TrackingWorker::followStatus() const {
  std::lock_guard lock(mutex_);
  return follow_.status();
}

}  // namespace cicerone::pipeline
