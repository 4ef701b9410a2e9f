#pragma once

#include <optional>
#include <vector>

#include "core/geometry/pose2.h"

namespace cicerone::texturing {

/// The base pose at time t, interpolated in a trajectory (stamps ascending): linear in x and y,
/// along the shorter way in theta. Nothing outside the trajectory, nor between two poses more
/// than `max_gap` seconds apart (the robot's pose is not known there).
std::optional<geometry::Pose2> poseAtTime(const std::vector<double>& stamps,
                                          const std::vector<geometry::Pose2>& poses, double t,
                                          double max_gap = 1.0);

}  // namespace cicerone::texturing
