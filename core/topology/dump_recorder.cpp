#include "core/topology/dump_recorder.h"

#include <cmath>

namespace cicerone::topology {

std::optional<DumpPoint> DumpRecorder::offer(sensors::Timestamp t, const geometry::Pose2& pose,
                                            const Anchor& anchor) {
  if (last_pose_) path_length_ += (pose.translation() - last_pose_->translation()).norm();
  last_pose_ = pose;
  if (!dumps_.empty()) {
    const DumpPoint& last = dumps_.back();
    const double travelled = path_length_ - last.path_length;
    const double turned = std::abs(geometry::wrapAngle(pose.theta() - last.odometry_pose.theta()));
    if (travelled < options_.min_distance && turned < options_.min_turn) return std::nullopt;
  }
  DumpPoint d{int(dumps_.size()), t, pose, anchor, path_length_};
  dumps_.push_back(d);
  return d;
}

DumpPoint DumpRecorder::dumpNow(sensors::Timestamp t, const geometry::Pose2& pose,
                                  const Anchor& anchor) {
  if (last_pose_) path_length_ += (pose.translation() - last_pose_->translation()).norm();
  last_pose_ = pose;
  DumpPoint d{int(dumps_.size()), t, pose, anchor, path_length_};
  dumps_.push_back(d);
  return d;
}

}  // namespace cicerone::topology
