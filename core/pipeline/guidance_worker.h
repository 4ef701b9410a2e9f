#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/people/people_frame.h"
#include "core/sensors/laser_scan.h"
#include "core/slam/pose_prior.h"
#include "core/slam/slam_map_view.h"
#include "core/topology/guided_session.h"
#include "core/topology/topology_edit.h"

namespace cicerone::pipeline {

/// The curator's guidance inside the engine: the guided session fed with every scan (on the
/// mapping thread, where the SLAM anchors are), the curator's commands from any thread, and an
/// immutable hybrid map with poses from the latest optimised trajectory for the views.
class GuidanceWorker {
 public:
  enum class Where { Here, There, AtMapPoint };
  struct Command {
    Where where = Where::There;
    std::string label;
    topology::NodeCategory category = topology::NodeCategory::Other;
    std::string notes;
    Eigen::Vector2d map_point = Eigen::Vector2d::Zero();  ///< for AtMapPoint
  };

  /// Queues a node for the next scan (any thread).
  void request(Command command);
  void quit();

  /// The mapping thread, after SLAM has taken the scan. `people` and `target_id` give the
  /// curator's position for CREATE-A-NODE-HERE.
  /// `kept_scan` (the same scan, shared) and `front_image` (the camera's newest) are what a
  /// dump taken at this scan keeps.
  void onScan(const sensors::LaserScan& scan, const geometry::Pose2& odometry_pose,
              const topology::Anchor& anchor, const slam::SlamMapView* slam,
              const people::PeopleFrame* people, int target_id,
              std::shared_ptr<const sensors::LaserScan> kept_scan = nullptr,
              std::shared_ptr<const sensors::CameraFrame> front_image = nullptr);

  /// The curator's corrections, all of them in order (the undo stack's current list; any
  /// thread). The view shows them at once, and after every later update of the map.
  void setEdits(std::vector<topology::TopologyEdit> edits);

  /// Where the SLAM nodes that moved nodes hang on must be for the nodes to stand where she put
  /// them (priors for the pose graph, so that the map around a moved node follows it); only
  /// when the edits changed since the last call. Any thread.
  std::optional<std::vector<slam::PosePrior>> takeAnchorPriors();
  /// Takes poses from a re-optimised trajectory when no scan brings one (the mapping thread,
  /// idle).
  void refresh(const slam::SlamMapView* slam) { publish(slam); }

  /// U-nodes made since the last call (the engine looks around at each), mapping thread.
  std::vector<int> takeNewUserNodes();
  /// The look-around at a node is under way (no dumps meanwhile) or over; any thread.
  void setLookingAround(bool looking);
  /// The look-around's views for a node; shown from the next scan on. Any thread.
  void attachViews(int node_id, topology::NodeViews views);
  /// Map completion reached an R-node: it hangs on the robot's pose at the next scan. Any thread.
  void reanchor(int node_id);
  /// A message for the curator (a refused command and why). Any thread.
  void addMessage(std::string message);

  /// The computed map with the curator's edits, poses from the latest optimised trajectory.
  std::shared_ptr<const topology::HybridMap> view() const;
  /// The map as the robot computed it, without the curator's edits.
  std::shared_ptr<const topology::HybridMap> computedView() const;
  /// Messages for the curator (a refused command and why), taken once.
  std::vector<std::string> takeMessages();

 private:
  void publish(const slam::SlamMapView* slam);
  /// view_ from computed_ and edits_; the caller holds mutex_.
  void applyEditsLocked();

  mutable std::mutex mutex_;
  std::vector<Command> pending_;
  std::vector<std::string> messages_;
  bool quit_requested_ = false;
  std::optional<bool> looking_around_;  ///< a change for the session, not yet applied
  std::vector<std::pair<int, std::shared_ptr<const topology::NodeViews>>> pending_views_;
  std::vector<int> pending_reanchors_;
  std::vector<int> new_user_nodes_;  // mapping thread only
  topology::GuidedSession session_;  // mapping thread only
  std::shared_ptr<const topology::HybridMap> computed_ = std::make_shared<topology::HybridMap>();
  std::vector<topology::TopologyEdit> edits_;
  std::shared_ptr<const topology::HybridMap> view_ = std::make_shared<topology::HybridMap>();
  bool priors_changed_ = false;
  std::size_t published_trajectory_size_ = 0;
  std::uint64_t published_slam_version_ = 0;
  bool changed_ = false;
};

}  // namespace cicerone::pipeline
