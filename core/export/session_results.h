#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/modeling/floor_plan.h"
#include "core/sensors/timestamp.h"
#include "core/slam/map_compositor.h"
#include "core/topology/hybrid_map.h"

namespace cicerone::exporting {

/// One pose of the robot's optimised trajectory, in the map frame.
struct TrajectoryPose {
  sensors::Timestamp timestamp = 0.0;
  geometry::Pose2 pose;
};

/// What a session has produced, as every exporter takes it: the curator's edits already applied
/// (the plan and the hybrid map as she sees them). All in metres, in the map frame (z up).
struct SessionResults {
  std::string title;  ///< the site or session name, for title blocks and file metadata
  std::vector<TrajectoryPose> trajectory;
  /// The offline re-optimisation of the same drive that the cached floor plan was extracted
  /// from, moved into the map frame (empty when the plan came from the live map). Images posed
  /// by it lie on that plan as well as SLAM can put them (docs/texture.md).
  std::vector<TrajectoryPose> refined_trajectory;
  /// The occupancy map (null when the session has none yet), SubmapImage pixel convention.
  std::shared_ptr<const slam::CompositeImage> occupancy;
  modeling::FloorPlan plan;
  topology::HybridMap topology;
};

}  // namespace cicerone::exporting
