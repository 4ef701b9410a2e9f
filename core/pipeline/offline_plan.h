#pragma once
// The floor plan of a finished drive from the offline re-optimisation of its scans (better than
// the live map: docs/texture.md, session 13), moved into the frame of the live map's trajectory
// so that it fits the session's nodes, map and images.

#include <functional>
#include <optional>
#include <vector>

#include "core/export/session_results.h"
#include "core/export/trajectory_frames.h"
#include "core/modeling/extraction_options.h"
#include "core/modeling/floor_plan_extractor.h"
#include "core/sensors/message.h"
#include "core/slam/offline_slam.h"

namespace cicerone::pipeline {

struct OfflinePlan {
  modeling::FloorPlan plan;  ///< in the live trajectory's frame when `frame` is set
  /// The offline trajectory, one pose per scan, in the same frame as the plan.
  std::vector<exporting::TrajectoryPose> trajectory;
  std::optional<exporting::FrameChange> frame;  ///< offline -> live; none without a live trajectory to fit
  slam::OfflineSlamResult slam;                 ///< in the offline frame (its map, its report)
  modeling::ExtractionReport extraction;
  bool cancelled = false;
};

/// Offline SLAM over `messages` (sorted by time), the plan extracted from its scans and map,
/// then both moved into the frame of `live_trajectory` (left in the offline frame when it is
/// empty or cannot be fitted). `progress(fraction)` now and then; returning false cancels.
/// `use_map` false: the extraction does not confirm points by the occupancy map.
OfflinePlan offlinePlan(const std::vector<sensors::Message>& messages,
                        const std::vector<exporting::TrajectoryPose>& live_trajectory,
                        const modeling::ExtractionOptions& options = {}, const slam::SlamOptions& slam_options = {},
                        const std::function<bool(double)>& progress = {}, bool use_map = true);

}  // namespace cicerone::pipeline
