#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/slam/probability_grid.h"
#include "core/slam/range_data.h"
#include "core/slam/slam_options.h"

namespace cicerone::slam {

/// Re-inserts scans at their poses (moved by T_out_map) into one grid: the whole map.
ProbabilityGrid renderScans(const std::vector<geometry::Pose2>& poses,
                            const std::vector<std::shared_ptr<const RangeData>>& scans,
                            const GridOptions& options, const geometry::Pose2& T_out_map = {});

/// The map frame is the robot's first pose. The pose graph holds the first node there, but the
/// walls around it were placed by the scans matched against the young first submap, which can
/// all lean the same way (docs/slam.md, session 8: 0.2° and half a cell in the museum). The
/// first scan (seen at `pose`), matched against the finished `map`, says where the start really
/// lies in it. Nullopt when it has too few points or the fit moves it implausibly far (more than
/// 0.15 m or 1.1°: people around the robot, not a lean).
std::optional<geometry::Pose2> fitFirstScan(const geometry::Pose2& pose, const RangeData& data,
                                            const ProbabilityGrid& map, const SlamOptions& options);

}  // namespace cicerone::slam
