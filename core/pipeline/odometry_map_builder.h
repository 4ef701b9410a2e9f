#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <unordered_set>

#include "core/geometry/pose2.h"
#include "core/pipeline/chunked_log.h"
#include "core/sensors/laser_scan.h"
#include "core/sensors/odometry.h"

namespace cicerone::pipeline {

struct OdometryMapOptions {
  double point_resolution = 0.05;  ///< m: one kept point per cell of this size
  double max_point_range = 30.0;   ///< m: farther returns are too noisy to accumulate
  double trajectory_min_step = 0.02;  ///< m or rad/2: skip poses that moved less
};

/// The odometry-only map: the trajectory and the scan points accumulated in the odom frame,
/// thinned to one point per cell. It is what the map canvas shows before SLAM runs, and what
/// SLAM is compared against.
class OdometryMapBuilder {
 public:
  explicit OdometryMapBuilder(OdometryMapOptions options = {});

  void addOdometry(const sensors::Odometry& odometry);
  void addScan(const sensors::LaserScan& scan);

  const ChunkedLog<geometry::Pose2>& trajectory() const { return trajectory_; }
  const ChunkedLog<Eigen::Vector2f>& points() const { return points_; }
  bool hasPose() const { return has_pose_; }
  const geometry::Pose2& latestPose() const { return latest_pose_; }

 private:
  std::uint64_t cellKey(const Eigen::Vector2d& p) const;

  OdometryMapOptions options_;
  ChunkedLog<geometry::Pose2> trajectory_;
  ChunkedLog<Eigen::Vector2f> points_;
  std::unordered_set<std::uint64_t> occupied_cells_;
  bool has_pose_ = false;
  geometry::Pose2 latest_pose_;
};

}  // namespace cicerone::pipeline
