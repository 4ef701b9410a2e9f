#include "core/topology/guided_session.h"

namespace cicerone::topology {

void GuidedSession::onPose(sensors::Timestamp t, const geometry::Pose2& odometry_pose,
                           const Anchor& anchor, std::shared_ptr<const sensors::LaserScan> scan,
                           std::shared_ptr<const sensors::CameraFrame> image) {
  if (!active_) return;
  last_pose_ = odometry_pose;
  last_anchor_ = anchor;
  last_time_ = t;
  last_scan_ = scan;
  last_image_ = image;
  if (!looking_around_) recorder_.offer(t, odometry_pose, anchor, std::move(scan), std::move(image));
}

int GuidedSession::createNodeHere(sensors::Timestamp t, const Eigen::Vector2d& curator_in_base,
                                  const std::string& label, NodeCategory category,
                                  const std::string& notes, const HybridMap::PoseAt& trajectory) {
  return createUserNode(t, geometry::Pose2(curator_in_base.x(), curator_in_base.y(), 0.0), label,
                        category, notes, trajectory);
}

int GuidedSession::createNodeThere(sensors::Timestamp t, const std::string& label,
                                   NodeCategory category, const std::string& notes,
                                   const HybridMap::PoseAt& trajectory) {
  return createUserNode(t, geometry::Pose2(), label, category, notes, trajectory);
}

int GuidedSession::createUserNode(sensors::Timestamp t, const geometry::Pose2& offset,
                                  const std::string& label, NodeCategory category,
                                  const std::string& notes, const HybridMap::PoseAt& trajectory) {
  if (!active_ || !last_pose_) return 0;
  const DumpPoint here = recorder_.dumpNow(t, *last_pose_, last_anchor_, last_scan_, last_image_);
  // R-nodes on the path since the previous U-node (none before the first one).
  if (last_node_dump_ >= 0) {
    const auto& all = recorder_.dumps();
    std::vector<DumpPoint> path(all.begin() + last_node_dump_, all.begin() + here.index + 1);
    if (trajectory) resolveMapPoses(path, trajectory);
    for (int k : placeRobotNodes(path, r_options_)) {
      Node r;
      r.type = NodeType::Robot;
      r.label = "R" + std::to_string(++r_nodes_made_);
      r.created = path[k].timestamp;
      r.anchor = path[k].anchor;
      // Its local map until completion revisits it: the dump's front image and scan.
      auto front = std::make_shared<NodeViews>();
      front->views.push_back({0.0, geometry::Pose2(), path[k].image, path[k].scan});
      r.views = std::move(front);
      map_.addNode(r);
    }
  }
  recorder_.releaseImages(here.index);  // what no node holds (the journal has every image)
  Node u;
  u.type = NodeType::User;
  u.label = label;
  u.category = category;
  u.notes = notes;
  u.created = t;
  u.anchor = last_anchor_;
  u.offset = offset;
  last_node_dump_ = here.index;
  return map_.addNode(u);
}

}  // namespace cicerone::topology
