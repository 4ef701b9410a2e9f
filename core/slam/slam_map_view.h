#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/slam/local_slam.h"
#include "core/slam/pose_graph.h"

namespace cicerone::slam {

/// One submap as an image for the views: 8-bit occupancy, rows from the grid's lowest y up,
/// 0 = occupied … 254 = free, kUnknownPixel = never seen.
struct SubmapImage {
  static constexpr std::uint8_t kUnknownPixel = 255;
  int id = 0;
  bool finished = false;
  int width = 0;
  int height = 0;
  double resolution = 0.05;
  /// Map position of pixel (0, 0)'s outer corner is T_map_grid * (0, 0).
  geometry::Pose2 T_map_grid;
  std::shared_ptr<const std::vector<std::uint8_t>> pixels;
};

struct CompositeImage;  // core/slam/map_compositor.h

/// What live SLAM looks like at one moment: immutable, shared with the views.
struct SlamMapView {
  /// Every submap; the pixels are left out (null) of those already in `composite`.
  std::vector<SubmapImage> submaps;
  /// The finished submaps 0 … composite->submaps - 1 pasted into one image at their poses.
  std::shared_ptr<const CompositeImage> composite;
  std::vector<geometry::Pose2> trajectory;  ///< optimised node poses, map frame
  std::vector<double> trajectory_stamps;    ///< the scan time of each trajectory pose
  /// Loop-closure constraints as segments from the submap centre to the node (map frame).
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> loop_closures;
  geometry::Pose2 current_pose;  ///< T_map_base of the latest scan
  bool has_pose = false;
  LocalSlamStats local;
  PoseGraphStats graph;
  double mean_match_ms = 0.0;  ///< local SLAM time per scan
  std::uint64_t version = 0;   ///< counts publications: a newer view has a larger one
};

/// Renders a submap's grid (known cells only) into an image placed by the submap's map pose.
SubmapImage renderSubmapImage(const Submap& submap, const geometry::Pose2& T_map_submap, int id);

}  // namespace cicerone::slam
