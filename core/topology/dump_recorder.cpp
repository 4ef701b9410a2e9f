#include "core/topology/dump_recorder.h"

#include <cmath>

namespace cicerone::topology {

void DumpRecorder::measurePath(const geometry::Pose2& pose) {
  // The path is measured in steps of at least kPathStep: summed pose to pose, odometry's jitter
  // while the robot turns on the spot (wheel slip moves its x, y by millimetres each message)
  // would add up to metres of path it never drove, and R-nodes would be spaced by it.
  constexpr double kPathStep = 0.02;  // m
  if (!counted_from_) counted_from_ = pose.translation();
  const double step = (pose.translation() - *counted_from_).norm();
  if (step >= kPathStep) {
    path_length_ += step;
    counted_from_ = pose.translation();
  }
}

std::optional<DumpPoint> DumpRecorder::offer(sensors::Timestamp t, const geometry::Pose2& pose,
                                             const Anchor& anchor,
                                             std::shared_ptr<const sensors::LaserScan> scan,
                                             std::shared_ptr<const sensors::CameraFrame> image) {
  measurePath(pose);
  if (!dumps_.empty()) {
    const DumpPoint& last = dumps_.back();
    const double travelled = path_length_ - last.path_length;
    const double turned = std::abs(geometry::wrapAngle(pose.theta() - last.odometry_pose.theta()));
    if (travelled < options_.min_distance && turned < options_.min_turn) return std::nullopt;
  }
  DumpPoint d{int(dumps_.size()), t, pose, anchor, path_length_, std::nullopt, std::move(scan),
              std::move(image)};
  dumps_.push_back(d);
  return d;
}

DumpPoint DumpRecorder::dumpNow(sensors::Timestamp t, const geometry::Pose2& pose,
                                const Anchor& anchor,
                                std::shared_ptr<const sensors::LaserScan> scan,
                                std::shared_ptr<const sensors::CameraFrame> image) {
  measurePath(pose);
  DumpPoint d{int(dumps_.size()), t, pose, anchor, path_length_, std::nullopt, std::move(scan),
              std::move(image)};
  dumps_.push_back(d);
  return d;
}

void DumpRecorder::releaseImages(int index) {
  for (int k = 0; k < index && k < int(dumps_.size()); ++k) dumps_[std::size_t(k)].image.reset();
}

}  // namespace cicerone::topology
