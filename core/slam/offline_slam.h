#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/sensors/message.h"
#include "core/slam/local_slam.h"
#include "core/slam/pose_graph.h"

namespace cicerone::slam {

struct TrajectoryPose {
  sensors::Timestamp time = 0.0;
  geometry::Pose2 pose;  ///< T_map_base, final (optimised)
};

struct OfflineSlamReport {
  std::size_t scans = 0;
  std::size_t skipped_other_lasers = 0;  ///< scans of a second laser (not used yet)
  LocalSlamStats local;
  PoseGraphStats graph;
  double log_seconds = 0.0;   ///< last minus first scan time
  double wall_seconds = 0.0;
  double local_seconds = 0.0; ///< time spent in local SLAM (matching and insertion)
  bool cancelled = false;     ///< the progress callback asked to stop
  /// The first node's pose in the optimised map, where its scan fits best: the map frame was
  /// moved by its inverse (identity when the fit was implausible or there was no node).
  geometry::Pose2 reanchor;
  double realTimeFactor() const { return wall_seconds > 0 ? log_seconds / wall_seconds : 0.0; }
  std::string toString() const;
};

struct OfflineSlamResult {
  std::vector<TrajectoryPose> trajectory;  ///< one per scan of the first laser, in log order
  OfflineSlamReport report;
  ProbabilityGrid map{0.05, Eigen::Vector2d::Zero(), 1};
};

/// Runs local and global SLAM over messages sorted by time (as io::readCarmenLog gives them):
/// the scans of the first laser seen, with their odometry poses. Deterministic for a given
/// input and options. `progress(done, total)` is called now and then, if given; when it
/// returns false the run stops at once and the result is empty, with `report.cancelled` set.
OfflineSlamResult runOfflineSlam(const std::vector<sensors::Message>& messages,
                                 const SlamOptions& options,
                                 const std::function<bool(std::size_t, std::size_t)>& progress = {});

/// Re-inserts every node's scan at its global pose into one grid: the final map.
ProbabilityGrid renderMap(const PoseGraph& graph, const GridOptions& options,
                          const geometry::Pose2& T_out_map = {});

/// Where the first node's scan fits best in the finished `map` (its pose in the map frame); its
/// optimised pose when the fit moves it implausibly far (more than 0.15 m or 1.1°).
geometry::Pose2 reanchorOnFirstNode(const PoseGraph& graph, const ProbabilityGrid& map,
                                    const SlamOptions& options);

/// "timestamp x y theta" per line, timestamps with 6 decimals.
Status writeTrajectory(const std::vector<TrajectoryPose>& trajectory, const std::string& path);

}  // namespace cicerone::slam
