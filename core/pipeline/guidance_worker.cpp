#include "core/pipeline/guidance_worker.h"

namespace cicerone::pipeline {
namespace {

/// The SLAM trajectory by anchor key (nothing for keys it does not have yet). Valid while
/// `slam` is.
topology::HybridMap::PoseAt trajectoryOf(const slam::SlamMapView* slam) {
  return [slam](int key) -> std::optional<geometry::Pose2> {
    if (!slam || key < 0 || key >= int(slam->trajectory.size())) return std::nullopt;
    return slam->trajectory[size_t(key)];
  };
}

}  // namespace

void GuidanceWorker::request(Command command) {
  std::lock_guard lock(mutex_);
  pending_.push_back(std::move(command));
}

std::vector<int> GuidanceWorker::takeNewUserNodes() { return std::exchange(new_user_nodes_, {}); }

void GuidanceWorker::setLookingAround(bool looking) {
  std::lock_guard lock(mutex_);
  looking_around_ = looking;
}

void GuidanceWorker::attachViews(int node_id, topology::NodeViews views) {
  std::lock_guard lock(mutex_);
  pending_views_.emplace_back(node_id, std::make_shared<const topology::NodeViews>(std::move(views)));
}

void GuidanceWorker::reanchor(int node_id) {
  std::lock_guard lock(mutex_);
  pending_reanchors_.push_back(node_id);
}

void GuidanceWorker::addMessage(std::string message) {
  std::lock_guard lock(mutex_);
  messages_.push_back(std::move(message));
}

void GuidanceWorker::quit() {
  std::lock_guard lock(mutex_);
  quit_requested_ = true;
}

std::vector<std::string> GuidanceWorker::takeMessages() {
  std::lock_guard lock(mutex_);
  return std::exchange(messages_, {});
}

std::shared_ptr<const topology::HybridMap> GuidanceWorker::view() const {
  std::lock_guard lock(mutex_);
  return view_;
}

std::shared_ptr<const topology::HybridMap> GuidanceWorker::computedView() const {
  std::lock_guard lock(mutex_);
  return computed_;
}

void GuidanceWorker::setEdits(std::vector<topology::TopologyEdit> edits) {
  std::lock_guard lock(mutex_);
  edits_ = std::move(edits);
  priors_changed_ = true;
  applyEditsLocked();
}

std::optional<std::vector<slam::PosePrior>> GuidanceWorker::takeAnchorPriors() {
  std::lock_guard lock(mutex_);
  if (!std::exchange(priors_changed_, false)) return std::nullopt;
  std::vector<slam::PosePrior> priors;
  for (const auto& n : view_->nodes()) {
    if (!n.corrected_pose || n.anchor.key < 0) continue;
    // node = key · relative · offset, so the key's pose that puts the node where she said is
    // corrected · (relative · offset)⁻¹.
    const geometry::Pose2 key_pose = *n.corrected_pose * (n.anchor.relative * n.offset).inverse();
    priors.push_back({n.anchor.key, key_pose.translation()});
  }
  return priors;
}

void GuidanceWorker::applyEditsLocked() {
  if (edits_.empty()) {
    view_ = computed_;
    return;
  }
  auto edited = std::make_shared<topology::HybridMap>(topology::withEdits(*computed_, edits_));
  // Poses are the computed ones, moved nodes where she put them; edges follow both.
  edited->updatePoses([](int) -> std::optional<geometry::Pose2> { return std::nullopt; });
  view_ = std::move(edited);
}

void GuidanceWorker::onScan(const sensors::LaserScan& scan, const geometry::Pose2& odometry_pose,
                            const topology::Anchor& anchor, const slam::SlamMapView* slam,
                            const people::PeopleFrame* people, int target_id,
                            std::shared_ptr<const sensors::LaserScan> kept_scan,
                            std::shared_ptr<const sensors::CameraFrame> front_image) {
  std::vector<Command> commands;
  bool quit = false;
  std::optional<bool> looking;
  std::vector<std::pair<int, std::shared_ptr<const topology::NodeViews>>> views;
  std::vector<int> reanchors;
  {
    std::lock_guard lock(mutex_);
    commands = std::exchange(pending_, {});
    quit = std::exchange(quit_requested_, false);
    looking = std::exchange(looking_around_, std::nullopt);
    views = std::exchange(pending_views_, {});
    reanchors = std::exchange(pending_reanchors_, {});
  }
  if (looking) session_.setLookingAround(*looking);
  for (auto& [id, v] : views) changed_ |= session_.map().setViews(id, std::move(v));
  for (int id : reanchors) changed_ |= session_.map().reanchorRobotNode(id, anchor, scan.timestamp);
  session_.onPose(scan.timestamp, odometry_pose, anchor, std::move(kept_scan), std::move(front_image));
  const auto trajectory = trajectoryOf(slam);  // the R-nodes judge the path's turns on it
  std::vector<std::string> refused;
  for (const Command& c : commands) {
    int id = 0;
    switch (c.where) {
      case Where::There:
        id = session_.createNodeThere(scan.timestamp, c.label, c.category, c.notes, trajectory);
        break;
      case Where::Here: {
        const people::TrackedPerson* person = people ? people->find(target_id) : nullptr;
        if (!person) {
          refused.push_back("CREATE-A-NODE-HERE needs the curator in sight: follow her first");
          continue;
        }
        // The tracker works in the laser frame; the node's offset is in the base frame.
        const Eigen::Vector2d in_base = scan.T_base_laser * person->position_laser;
        id = session_.createNodeHere(scan.timestamp, in_base, c.label, c.category, c.notes, trajectory);
        break;
      }
      case Where::AtMapPoint: {
        if (!slam || !slam->has_pose) {
          refused.push_back("a node on the map needs the SLAM map: wait for the first scans");
          continue;
        }
        const Eigen::Vector2d in_base = slam->current_pose.inverse() * c.map_point;
        id = session_.createNodeHere(scan.timestamp, in_base, c.label, c.category, c.notes, trajectory);
        break;
      }
    }
    if (id == 0) refused.push_back("the guidance has ended (QUIT): no more nodes");
    else if (c.where != Where::AtMapPoint) new_user_nodes_.push_back(id);  // the robot is there
    changed_ = true;
  }
  if (quit) {
    session_.quit();
    changed_ = true;
  }
  if (!refused.empty()) {
    std::lock_guard lock(mutex_);
    messages_.insert(messages_.end(), refused.begin(), refused.end());
  }
  publish(slam);
}

void GuidanceWorker::publish(const slam::SlamMapView* slam) {
  // Poses change when nodes are added and whenever the trajectory is re-optimised (a new
  // SLAM view: at most a few a second).
  const std::size_t trajectory_size = slam ? slam->trajectory.size() : 0;
  const std::uint64_t slam_version = slam ? slam->version : 0;
  if (!changed_ && trajectory_size == published_trajectory_size_ && slam_version == published_slam_version_)
    return;
  // A node made on a scan newer than the SLAM view has no pose there yet: wait for the view.
  for (const auto& n : session_.map().nodes())
    if (!n.corrected_pose && n.anchor.key >= int(trajectory_size)) return;
  changed_ = false;
  published_trajectory_size_ = trajectory_size;
  published_slam_version_ = slam_version;
  auto map = std::make_shared<topology::HybridMap>(session_.map());
  map->updatePoses(trajectoryOf(slam));
  std::lock_guard lock(mutex_);
  computed_ = std::move(map);
  applyEditsLocked();
}

}  // namespace cicerone::pipeline
