#pragma once

#include <memory>

#include "core/geometry/pose2.h"
#include "core/slam/probability_grid.h"

namespace cicerone::slam {

/// A small probability grid built from consecutive scans in the local SLAM frame. Once
/// finished it never changes, so it can be shared between threads and moved as a whole by the
/// pose graph. Its frame is `local_pose()` (a translation only): constraints are relative to it.
class Submap {
 public:
  Submap(const geometry::Pose2& local_pose, double resolution);

  const geometry::Pose2& localPose() const { return local_pose_; }
  const ProbabilityGrid& grid() const { return grid_; }
  ProbabilityGrid& mutableGrid() { return grid_; }
  int numRangeData() const { return num_range_data_; }
  void countRangeData() { ++num_range_data_; }
  bool finished() const { return finished_; }
  void finish();

 private:
  geometry::Pose2 local_pose_;
  ProbabilityGrid grid_;
  int num_range_data_ = 0;
  bool finished_ = false;
};

}  // namespace cicerone::slam
