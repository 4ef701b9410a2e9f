#pragma once

#include <Eigen/Core>
#include <string>

#include "core/topology/dump_recorder.h"
#include "core/topology/hybrid_map.h"
#include "core/topology/r_node_planner.h"

namespace cicerone::topology {

/// The curator's guidance (the "User's Guidance" process of Human Augmented Mapping): while the
/// robot follows, it dumps its data along the path; CREATE-A-NODE-HERE and -THERE register a
/// U-node, and each U-node makes the robot place R-nodes on the path since the previous node;
/// QUIT ends it. Not thread-safe: one thread (the engine's mapping worker) owns it.
class GuidedSession {
 public:
  explicit GuidedSession(DumpOptions dumps = {}, RNodeOptions r_nodes = {})
      : recorder_(dumps), r_options_(r_nodes) {}

  /// The robot's odometry pose at a time (every scan), and where it hangs on the SLAM
  /// trajectory: dumps are taken from here.
  /// `scan` and `image` (the front camera's newest) are what a dump taken now keeps.
  void onPose(sensors::Timestamp t, const geometry::Pose2& odometry_pose, const Anchor& anchor = {},
              std::shared_ptr<const sensors::LaserScan> scan = nullptr,
              std::shared_ptr<const sensors::CameraFrame> image = nullptr);

  /// A U-node at the curator's position, seen from the robot (base frame, m). Returns its id.
  /// `trajectory` (the SLAM trajectory by anchor key; empty: none yet) is where the R-nodes
  /// placed on the path since the previous node judge its turns; without it, odometry.
  int createNodeHere(sensors::Timestamp t, const Eigen::Vector2d& curator_in_base,
                     const std::string& label, NodeCategory category, const std::string& notes = {},
                     const HybridMap::PoseAt& trajectory = {});
  /// A U-node at the robot's own position. Returns its id.
  int createNodeThere(sensors::Timestamp t, const std::string& label, NodeCategory category,
                      const std::string& notes = {}, const HybridMap::PoseAt& trajectory = {});
  /// Ends the guidance: no more dumps or nodes (the map stays for review).
  void quit() { active_ = false; }
  /// While the robot looks around at a node it is not on its way: no dumps (a turn in place
  /// there is not a turn of the path).
  void setLookingAround(bool looking) { looking_around_ = looking; }
  bool active() const { return active_; }

  HybridMap& map() { return map_; }
  const HybridMap& map() const { return map_; }
  const std::vector<DumpPoint>& dumps() const { return recorder_.dumps(); }

 private:
  int createUserNode(sensors::Timestamp t, const geometry::Pose2& offset, const std::string& label,
                     NodeCategory category, const std::string& notes, const HybridMap::PoseAt& trajectory);

  DumpRecorder recorder_;
  RNodeOptions r_options_;
  HybridMap map_;
  bool active_ = true;
  bool looking_around_ = false;
  std::optional<geometry::Pose2> last_pose_;
  Anchor last_anchor_;
  std::shared_ptr<const sensors::LaserScan> last_scan_;
  std::shared_ptr<const sensors::CameraFrame> last_image_;
  sensors::Timestamp last_time_ = 0.0;
  int last_node_dump_ = -1;  ///< dump index of the newest U-node (-1: none yet)
  int r_nodes_made_ = 0;
};

}  // namespace cicerone::topology
