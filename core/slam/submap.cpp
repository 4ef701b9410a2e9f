#include "core/slam/submap.h"

namespace cicerone::slam {

Submap::Submap(const geometry::Pose2& local_pose, double resolution)
    : local_pose_(local_pose.x(), local_pose.y(), 0.0),
      grid_(resolution, local_pose.translation()) {}

void Submap::finish() {
  grid_.finishUpdates();
  finished_ = true;
}

}  // namespace cicerone::slam
