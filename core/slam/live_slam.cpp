#include "core/slam/live_slam.h"

namespace cicerone::slam {

using Clock = std::chrono::steady_clock;

namespace {

SlamOptions liveOptions(SlamOptions options) {
  // Live, never wait for a background result; a lock-step run (the caller sets
  // repeatable_live) waits at fixed node counts, so that the same input gives the same map.
  options.deterministic = options.repeatable_live;
  if (options.threads < 1) options.threads = 1;
  return options;
}

}  // namespace

LiveSlam::LiveSlam(SlamOptions options)
    : options_(liveOptions(std::move(options))),
      local_(options_),
      graph_(options_),
      compositor_(options_.grid.resolution) {
  view_ = std::make_shared<SlamMapView>();
}

LiveSlam::~LiveSlam() = default;

void LiveSlam::addScan(const sensors::LaserScan& scan) {
  std::lock_guard lock(state_mutex_);
  if (laser_.empty()) laser_ = scan.sensor;
  if (scan.sensor != laser_) return;  // one laser per trajectory, as offline
  const auto t0 = Clock::now();
  const LocalSlamResult r = local_.addScan(scan);
  if (r.inserted) last_node_ = graph_.addNode(r);
  match_seconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
  ++scans_;
  last_local_pose_ = r.local_pose;
  if (last_node_ >= 0)
    anchor_ = {last_node_, graph_.nodeLocalPose(last_node_).inverse() * r.local_pose};
  dirty_ = true;
  publish(r.finished_submap != nullptr);
}

LiveSlam::TrajectoryAnchor LiveSlam::latestAnchor() {
  std::lock_guard lock(state_mutex_);
  return anchor_;
}

void LiveSlam::setPriors(std::vector<PosePrior> priors) {
  std::lock_guard lock(state_mutex_);
  graph_.setPriors(std::move(priors));
}

void LiveSlam::poll() {
  std::lock_guard lock(state_mutex_);
  if (graph_.poll()) dirty_ = true;
  const bool new_composite = compositor_.latest() != published_composite_;
  const bool composite_due =
      composite_outdated_ && Clock::now() - last_composite_request_ >= std::chrono::seconds(1);
  if (dirty_ || new_composite || composite_due) publish(true);
}

void LiveSlam::settle() {
  std::lock_guard lock(state_mutex_);
  if (graph_.settle() || dirty_) publish(true);
}

void LiveSlam::requestFullOptimization() {
  std::lock_guard lock(state_mutex_);
  if (graph_.numNodes() == nodes_at_full_optimization_) return;  // converged on these already
  nodes_at_full_optimization_ = graph_.numNodes();
  graph_.requestFullOptimization();
}

void LiveSlam::publishPending() {
  std::lock_guard lock(state_mutex_);
  if (dirty_) publish(true);
}

void LiveSlam::publish(bool force) {
  // Rendering the active submaps costs about a millisecond: a few times a second is plenty.
  const auto now = Clock::now();
  if (!force && now - last_publish_ < std::chrono::milliseconds(100) &&
      graph_.numNodes() < nodes_at_publish_ + 20)
    return;
  last_publish_ = now;
  nodes_at_publish_ = graph_.numNodes();
  dirty_ = false;

  auto view = std::make_shared<SlamMapView>();
  view->composite = compositor_.latest();
  published_composite_ = view->composite;
  view->version = ++published_versions_;
  const std::size_t in_composite = view->composite ? view->composite->submaps : 0;
  const auto& submap_poses = graph_.submapGlobalPoses();
  std::vector<SubmapImage> finished;
  for (std::size_t i = 0; i < graph_.numSubmaps(); ++i) {
    const int id = int(i);
    const auto& submap = graph_.submap(id);
    auto cached = finished_images_.find(id);
    if (cached == finished_images_.end() && submap->finished()) {
      // Rendered once, kept in the submap's own frame: optimisations only move it.
      SubmapImage image = renderSubmapImage(*submap, submap_poses[i], id);
      image.T_map_grid = submap_poses[i].inverse() * image.T_map_grid;
      cached = finished_images_.emplace(id, std::move(image)).first;
    }
    if (cached == finished_images_.end()) {  // active: rendered afresh, it is still growing
      view->submaps.push_back(renderSubmapImage(*submap, submap_poses[i], id));
      continue;
    }
    SubmapImage placed = cached->second;
    placed.T_map_grid = submap_poses[i] * cached->second.T_map_grid;
    finished.push_back(placed);
    if (i < in_composite) placed.pixels.reset();  // drawn by the composite
    view->submaps.push_back(std::move(placed));
  }
  requestComposite(finished, submap_poses);
  view->trajectory.reserve(graph_.numNodes());
  view->trajectory_stamps.reserve(graph_.numNodes());
  for (std::size_t n = 0; n < graph_.numNodes(); ++n) {
    view->trajectory.push_back(graph_.nodeGlobalPose(int(n)));
    view->trajectory_stamps.push_back(graph_.nodeTime(int(n)));
  }
  for (const auto& c : graph_.constraints()) {
    if (c.kind != Constraint::Kind::kLoopClosure || !c.active) continue;
    view->loop_closures.emplace_back(graph_.submapCentre(c.submap),
                                     graph_.nodeGlobalPose(c.node).translation());
  }
  if (last_node_ >= 0) {
    view->current_pose = graph_.nodeGlobalPose(last_node_) *
                         graph_.nodeLocalPose(last_node_).between(last_local_pose_);
  } else {
    view->current_pose = last_local_pose_;
  }
  view->has_pose = scans_ > 0;
  view->local = local_.stats();
  view->graph = graph_.stats();
  view->mean_match_ms = scans_ ? 1000.0 * match_seconds_ / double(scans_) : 0.0;
  std::lock_guard lock(view_mutex_);
  view_ = std::move(view);
}

void LiveSlam::requestComposite(std::vector<SubmapImage>& finished,
                                const std::vector<geometry::Pose2>& poses) {
  // A new composite when submaps finished, or when the pose graph moved one by more than a
  // cell; at most once a second (it takes tens of milliseconds on a large map).
  bool moved = finished.size() != composited_submaps_;
  for (std::size_t i = 0; !moved && i < composited_poses_.size(); ++i)
    moved = poses[i].distanceTo(composited_poses_[i]) > options_.grid.resolution ||
            std::abs(geometry::angleDiff(poses[i].theta(), composited_poses_[i].theta())) > 0.003;
  const auto now = Clock::now();
  composite_outdated_ = moved;
  if (!moved || now - last_composite_request_ < std::chrono::seconds(1)) return;
  composite_outdated_ = false;
  last_composite_request_ = now;
  composited_submaps_ = finished.size();
  composited_poses_.assign(poses.begin(), poses.begin() + std::ptrdiff_t(finished.size()));
  compositor_.request(std::move(finished));
}

std::shared_ptr<const SlamMapView> LiveSlam::view() const {
  std::lock_guard lock(view_mutex_);
  return view_;
}

}  // namespace cicerone::slam
