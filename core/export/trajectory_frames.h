#pragma once
// Two estimates of the same drive in two map frames (the live map and its offline
// re-optimisation each start from their own anchor): the rigid change of frame between them,
// so that what one produced (a floor plan, a trajectory) can be used with the other's results.

#include <optional>
#include <vector>

#include "core/export/session_results.h"

namespace cicerone::exporting {

struct FrameChange {
  geometry::Pose2 T_to_from;  ///< maps a point of `from`'s frame into `to`'s
  int poses = 0;              ///< poses with the same timestamp in both
  double rms = 0.0;           ///< m: their positions' disagreement left after the fit
};

/// The least-squares rigid motion (positions; Umeyama, no scale) taking the poses of `from`
/// onto the poses of `to` with the same timestamp (within 1 microsecond); nullopt when fewer
/// than 3 timestamps are shared or they do not spread out enough to fix a rotation.
std::optional<FrameChange> fitFrameChange(const std::vector<TrajectoryPose>& from, const std::vector<TrajectoryPose>& to);

/// The trajectory moved by T (positions and headings).
std::vector<TrajectoryPose> transformTrajectory(const std::vector<TrajectoryPose>& trajectory, const geometry::Pose2& T);

}  // namespace cicerone::exporting
