#include "core/pipeline/odometry_map_builder.h"

#include <cmath>

namespace cicerone::pipeline {

OdometryMapBuilder::OdometryMapBuilder(OdometryMapOptions options) : options_(options) {
  occupied_cells_.reserve(1 << 16);
}

std::uint64_t OdometryMapBuilder::cellKey(const Eigen::Vector2d& p) const {
  const auto ix = static_cast<std::int64_t>(std::floor(p.x() / options_.point_resolution));
  const auto iy = static_cast<std::int64_t>(std::floor(p.y() / options_.point_resolution));
  return (static_cast<std::uint64_t>(ix) << 32) ^ (static_cast<std::uint64_t>(iy) & 0xffffffffULL);
}

void OdometryMapBuilder::addOdometry(const sensors::Odometry& odometry) {
  const geometry::Pose2& p = odometry.pose;
  const geometry::Pose2* last = trajectory_.last();
  const bool moved = !last || p.distanceTo(*last) >= options_.trajectory_min_step ||
                     std::abs(geometry::angleDiff(p.theta(), last->theta())) >=
                         2.0 * options_.trajectory_min_step;
  latest_pose_ = p;
  has_pose_ = true;
  if (moved) trajectory_.append(p);
}

void OdometryMapBuilder::addScan(const sensors::LaserScan& scan) {
  geometry::Pose2 T_odom_base;
  if (scan.has_odometry_pose) {
    T_odom_base = scan.odometry_pose;
  } else if (has_pose_) {
    T_odom_base = latest_pose_;
  } else {
    return;  // no idea where the robot is yet
  }
  if (scan.has_odometry_pose && !has_pose_) {
    latest_pose_ = T_odom_base;
    has_pose_ = true;
    trajectory_.append(T_odom_base);
  }
  const geometry::Pose2 T_odom_laser = T_odom_base * scan.T_base_laser;
  const float max_range = float(options_.max_point_range);
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.isValid(i) || scan.ranges[i] > max_range) continue;
    const Eigen::Vector2f pl = scan.point(i);
    const Eigen::Vector2d p = T_odom_laser * Eigen::Vector2d(pl.x(), pl.y());
    if (occupied_cells_.insert(cellKey(p)).second) points_.append(p.cast<float>());
  }
}

}  // namespace cicerone::pipeline
