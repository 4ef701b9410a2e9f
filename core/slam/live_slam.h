#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <mutex>

#include "core/slam/local_slam.h"
#include "core/slam/map_compositor.h"
#include "core/slam/pose_graph.h"
#include "core/slam/slam_map_view.h"

namespace cicerone::slam {

/// SLAM in a running session: local matching in the caller's thread (the engine's mapping
/// worker), loop closure and optimisation in the pose graph's own threads, applied as soon as
/// they are ready (never waited for). Publishes an immutable SlamMapView for the views.
class LiveSlam {
 public:
  explicit LiveSlam(SlamOptions options);
  ~LiveSlam();

  /// Matches and inserts one scan (the engine's mapping thread).
  void addScan(const sensors::LaserScan& scan);
  /// Publishes what is not published yet, e.g. when a replay is flushed; any thread.
  void publishPending();
  /// The latest picture; safe from any thread.
  std::shared_ptr<const SlamMapView> view() const;

  /// Where the latest scan's robot pose hangs on the trajectory: the newest pose-graph node and
  /// the robot's pose relative to it, which stays right however the graph is optimised later.
  struct TrajectoryAnchor {
    int node = -1;  ///< -1: no node yet
    geometry::Pose2 relative;
  };
  TrajectoryAnchor latestAnchor();

  /// The curator's corrections as node positions (see PoseGraph::setPriors); mapping thread.
  /// The optimisation they ask for starts at the next poll().
  void setPriors(std::vector<PosePrior> priors);
  /// Applies what background work finished without a scan to carry it (the optimisation for
  /// new priors, a composite of moved submaps) and publishes; never waits. Mapping thread.
  void poll();
  /// Waits for the optimisation new priors asked for, and publishes.
  void settle();
  /// The mapping is over for now: see PoseGraph::requestFullOptimization(). Mapping thread;
  /// poll() carries it out without waiting, settle() waits for it.
  void requestFullOptimization();

 private:
  void publish(bool force);
  void requestComposite(std::vector<SubmapImage>& finished,
                        const std::vector<geometry::Pose2>& poses);

  SlamOptions options_;
  std::mutex state_mutex_;  ///< the matching state below; held while a scan is added
  LocalSlam local_;
  PoseGraph graph_;
  std::string laser_;
  int last_node_ = -1;
  geometry::Pose2 last_local_pose_;
  TrajectoryAnchor anchor_;
  std::size_t scans_ = 0;
  double match_seconds_ = 0.0;
  std::size_t nodes_at_publish_ = 0;
  std::size_t nodes_at_full_optimization_ = 0;  ///< graph size at the last requestFullOptimization
  bool dirty_ = false;  ///< scans added since the last publish
  std::chrono::steady_clock::time_point last_publish_;
  /// Finished submaps never change: their images are rendered once, keyed by submap id.
  std::map<int, SubmapImage> finished_images_;
  MapCompositor compositor_;
  std::size_t composited_submaps_ = 0;            ///< finished submaps in the last request
  std::vector<geometry::Pose2> composited_poses_; ///< their poses then
  std::uint64_t published_versions_ = 0;
  bool composite_outdated_ = false;  ///< submaps moved, the request held back by the rate limit
  std::shared_ptr<const CompositeImage> published_composite_;
  std::chrono::steady_clock::time_point last_composite_request_;

  mutable std::mutex view_mutex_;
  std::shared_ptr<const SlamMapView> view_;
};

}  // namespace cicerone::slam
