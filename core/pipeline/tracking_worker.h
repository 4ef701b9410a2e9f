#pragma once

#include <memory>
#include <mutex>
#include <optional>

#include "core/people/follow_controller.h"
#include "core/people/people_tracker.h"
#include "core/sensors/message.h"

namespace cicerone::pipeline {

struct TrackingWorkerOptions {
  people::PeopleTrackerOptions tracker;
  people::FollowOptions follow;
};

/// The engine's low-latency people path: legs → people → follow request. Messages come from the
/// tracking thread; the follow switches and the readers may be called from any thread.
class TrackingWorker {
 public:
  explicit TrackingWorker(TrackingWorkerOptions options = {});

  /// Feeds one message (scans and odometry matter). Returns true when a scan was processed.
  bool process(const sensors::Message& message);
  /// The follow request to hand to the governor, when FOLLOW is engaged (or e-stop latched).
  std::optional<sensors::VelocityCommand> followRequest() const;
  /// The newest sonar ring, heard no more than `max_age` before `t` (the control step's
  /// time), watches behind the robot and hears nothing within `clearance` there: FOLLOW may
  /// back away from her.
  bool rearWatched(double t, double max_age, double clearance) const;
  /// Every command the engine sent, for the stop-time bookkeeping.
  void commandSent(const sensors::VelocityCommand& command);

  void setFollow(bool engaged);
  void selectTarget(int id);
  /// See PeopleTracker::holdIdentity.
  void holdIdentity(int id);
  void setEmergencyStop(bool engaged);

  std::shared_ptr<const people::PeopleFrame> latestFrame() const;
  people::FollowStatus followStatus() const;

 private:
  mutable std::mutex mutex_;
  people::PeopleTracker tracker_;
  people::FollowController follow_;
  std::optional<geometry::Pose2> odometry_pose_;
  std::optional<sensors::SonarRing> sonar_;
  std::shared_ptr<const people::PeopleFrame> frame_;
  std::optional<sensors::VelocityCommand> request_;
};

}  // namespace cicerone::pipeline
