#include "core/slam/pose_graph.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/slam/ceres_scan_matcher.h"
#include "core/slam/reanchor.h"
#include "core/slam/scan_filter.h"

namespace cicerone::slam {

PoseGraph::PoseGraph(const SlamOptions& options)
    : options_(options), pool_(std::max(0, options.threads)) {}

PoseGraph::~PoseGraph() { pool_.waitIdle(); }

int PoseGraph::submapId(const std::shared_ptr<const Submap>& submap,
                        const geometry::Pose2& T_global_local) {
  auto it = submap_ids_.find(submap.get());
  if (it != submap_ids_.end()) return it->second;
  const int id = int(submaps_.size());
  auto entry = std::make_unique<SubmapEntry>();
  entry->submap = submap;
  submaps_.push_back(std::move(entry));
  submap_poses_.push_back(T_global_local * submap->localPose());
  submap_ids_.emplace(submap.get(), id);
  return id;
}

int PoseGraph::addNode(const LocalSlamResult& result) {
  const int id = int(nodes_.size());
  // The local-to-global correction is that of the oldest submap the scan went into (known
  // already unless this is the very first scan).
  geometry::Pose2 T_global_local;
  if (!result.insertion_submaps.empty()) {
    auto it = submap_ids_.find(result.insertion_submaps.front().get());
    if (it != submap_ids_.end()) {
      T_global_local = submap_poses_[size_t(it->second)] *
                       submaps_[size_t(it->second)]->submap->localPose().inverse();
    }
  }
  NodeEntry node;
  node.time = result.time;
  node.local_pose = result.local_pose;
  node.data = std::make_shared<const RangeData>(result.range_data);
  node.search_points = std::make_shared<const std::vector<Eigen::Vector2f>>(
      voxelFilter(result.range_data.returns, options_.loop_closure.voxel_size));
  for (const auto& submap : result.insertion_submaps) {
    const int s = submapId(submap, T_global_local);
    node.submaps.push_back(s);
    submaps_[size_t(s)]->nodes.push_back(id);
    Constraint c;
    c.submap = s;
    c.node = id;
    c.relative = submap->localPose().between(result.local_pose);
    c.translation_sigma = options_.optimization.intra_translation_sigma;
    c.rotation_sigma = options_.optimization.intra_rotation_sigma;
    c.kind = Constraint::Kind::kIntraSubmap;
    constraints_.push_back(c);
  }
  nodes_.push_back(std::move(node));
  node_poses_.push_back(T_global_local * result.local_pose);

  int finished = -1;
  if (result.finished_submap) {
    auto it = submap_ids_.find(result.finished_submap.get());
    if (it != submap_ids_.end()) {
      finished = it->second;
      SubmapEntry& entry = *submaps_[size_t(finished)];
      entry.finished = true;
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      for (int n : entry.nodes) sum += nodes_[size_t(n)].local_pose.translation();
      entry.centre_in_submap =
          entry.submap->localPose().inverse() * Eigen::Vector2d(sum / double(entry.nodes.size()));
    }
  }
  if (options_.loop_closure_enabled) {
    searchNewNode(id);
    if (finished >= 0) searchFinishedSubmap(finished);
  }

  const int new_nodes = id + 1 - last_optimization_nodes_;
  if (new_nodes >= options_.optimization.optimize_every_n_nodes &&
      new_nodes >= options_.optimization.min_growth * (id + 1)) {
    last_optimization_nodes_ = id + 1;
    if (options_.deterministic) pool_.waitIdle();
    applyOptimizationResult();
    collectFoundConstraints();
    if (!optimizing_) launchOptimization(options_.optimization.max_iterations);
  }
  return id;
}

bool PoseGraph::sample(SubmapEntry& entry) {
  ++entry.pulses;
  if (double(entry.samples) < options_.loop_closure.sampling_ratio * double(entry.pulses)) {
    ++entry.samples;
    return true;
  }
  return false;
}

Eigen::Vector2d PoseGraph::submapCentre(int submap) const {
  return submap_poses_[size_t(submap)] * submaps_[size_t(submap)]->centre_in_submap;
}

void PoseGraph::searchNewNode(int node) {
  const auto& n = nodes_[size_t(node)];
  if (int(n.search_points->size()) < options_.loop_closure.min_points) return;
  const Eigen::Vector2d position = node_poses_[size_t(node)].translation();
  std::vector<std::pair<double, int>> candidates;  // (distance, submap)
  for (int s = 0; s < int(submaps_.size()); ++s) {
    if (!submaps_[size_t(s)]->finished) continue;
    if (std::find(n.submaps.begin(), n.submaps.end(), s) != n.submaps.end()) continue;
    const double d = (submapCentre(s) - position).norm();
    if (d <= options_.loop_closure.max_constraint_distance) candidates.emplace_back(d, s);
  }
  std::sort(candidates.begin(), candidates.end());
  if (int(candidates.size()) > options_.loop_closure.max_submaps_per_node) {
    candidates.resize(size_t(std::max(0, options_.loop_closure.max_submaps_per_node)));
  }
  for (const auto& [d, s] : candidates) {
    if (sample(*submaps_[size_t(s)])) scheduleSearch(node, s);
  }
}

void PoseGraph::searchFinishedSubmap(int submap) {
  const int limit = options_.loop_closure.max_nodes_per_finished_submap;
  const auto& members = submaps_[size_t(submap)]->nodes;
  if (limit <= 0 || members.empty()) return;
  // Older nodes only, and not the neighbours in time, which local matching ties already.
  const int last = members.front() - 2 * options_.submaps.num_range_data;
  const Eigen::Vector2d centre = submapCentre(submap);
  std::vector<int> candidates;
  for (int n = 0; n < last; ++n) {
    if (int(nodes_[size_t(n)].search_points->size()) < options_.loop_closure.min_points) continue;
    if ((node_poses_[size_t(n)].translation() - centre).norm() <=
        options_.loop_closure.max_constraint_distance) {
      candidates.push_back(n);
    }
  }
  const size_t k = std::min(candidates.size(), size_t(limit));
  for (size_t i = 0; i < k; ++i) scheduleSearch(candidates[i * candidates.size() / k], submap);
}

void PoseGraph::scheduleSearch(int node, int submap) {
  ++searches_;
  SubmapEntry* entry = submaps_[size_t(submap)].get();
  const geometry::Pose2 local_pose = entry->submap->localPose();
  // Where the node is expected in the submap's grid, from the current global estimate.
  const geometry::Pose2 initial =
      local_pose * submap_poses_[size_t(submap)].between(node_poses_[size_t(node)]);
  auto points = nodes_[size_t(node)].search_points;
  auto data = nodes_[size_t(node)].data;
  const LoopClosureOptions lc = options_.loop_closure;
  const CeresMatcherOptions ceres_options = options_.ceres;
  pool_.schedule([this, entry, local_pose, initial, points, data, lc, ceres_options, node,
                  submap] {
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [start] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    std::call_once(entry->matcher_once, [entry, &lc] {
      entry->matcher = std::make_unique<FastCorrelativeScanMatcher>(entry->submap->grid(), lc);
    });
    ScanMatch match;
    const bool found =
        entry->matcher->match(initial, *points, lc.min_score, lc.local_linear_search_window,
                              lc.local_angular_search_window, &match) ||
        entry->matcher->match(initial, *points, lc.min_score, &match);
    if (!found) {
      std::lock_guard lock(results_mutex_);
      search_seconds_ += elapsed();
      return;
    }
    const ProbabilityGrid& grid = entry->submap->grid();
    const geometry::Pose2 refined =
        CeresScanMatcher(ceres_options).match(match.pose, match.pose, data->returns, grid);
    const double score = scoreScan(grid, refined, *points);
    std::lock_guard lock(results_mutex_);
    search_seconds_ += elapsed();
    if (score < lc.min_score) return;
    Constraint c;
    c.submap = submap;
    c.node = node;
    c.relative = local_pose.between(refined);
    c.translation_sigma = lc.translation_sigma;
    c.rotation_sigma = lc.rotation_sigma;
    c.kind = Constraint::Kind::kLoopClosure;
    c.score = score;
    found_.push_back(c);
  });
}

void PoseGraph::collectFoundConstraints() {
  std::vector<Constraint> found;
  {
    std::lock_guard lock(results_mutex_);
    found.swap(found_);
  }
  // Threads finish in any order; the graph must not depend on it.
  std::sort(found.begin(), found.end(), [](const Constraint& a, const Constraint& b) {
    return a.node != b.node ? a.node < b.node : a.submap < b.submap;
  });
  constraints_.insert(constraints_.end(), found.begin(), found.end());
}

std::vector<std::shared_ptr<const RangeData>> PoseGraph::nodeRangeDataAll() const {
  std::vector<std::shared_ptr<const RangeData>> scans;
  scans.reserve(nodes_.size());
  for (const auto& n : nodes_) scans.push_back(n.data);
  return scans;
}

void PoseGraph::launchOptimization(int max_iterations, bool reanchor) {
  optimizing_ = true;
  ++optimizations_;
  last_launch_ = std::chrono::steady_clock::now();
  auto submaps = submap_poses_;
  auto nodes = node_poses_;
  auto constraints = constraints_;
  auto priors = priors_;
  // The curator's corrections hold nodes in the map frame: it must not move under them.
  std::vector<std::shared_ptr<const RangeData>> scans;
  if (reanchor && priors.empty()) scans = nodeRangeDataAll();
  pool_.schedule([this, submaps = std::move(submaps), nodes = std::move(nodes),
                  constraints = std::move(constraints), priors = std::move(priors),
                  scans = std::move(scans), max_iterations]() mutable {
    const auto start = std::chrono::steady_clock::now();
    OptimizationResult r;
    r.summary = optimizePoseGraph(submaps, nodes, constraints, options_.optimization,
                                  options_.loop_closure, max_iterations, priors);
    if (!scans.empty()) {
      const auto fit = fitFirstScan(nodes.front(), *scans.front(),
                                    renderScans(nodes, scans, options_.grid), options_);
      if (fit) {
        const geometry::Pose2 T_fixed_map = fit->inverse();
        for (auto& p : submaps) p = T_fixed_map * p;
        for (auto& p : nodes) p = T_fixed_map * p;
      }
    }
    r.submaps = std::move(submaps);
    r.nodes = std::move(nodes);
    r.active.reserve(constraints.size());
    for (const auto& c : constraints) r.active.push_back(c.active);
    {
      std::lock_guard lock(results_mutex_);
      optimization_ = std::move(r);
      optimization_seconds_ +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    optimizing_ = false;
  });
}

bool PoseGraph::applyOptimizationResult() {
  std::optional<OptimizationResult> r;
  {
    std::lock_guard lock(results_mutex_);
    r.swap(optimization_);
  }
  if (!r || r->nodes.empty()) return false;
  const size_t n0 = r->nodes.size(), s0 = r->submaps.size();
  // Whatever was added since the snapshot moves with the last node of the snapshot.
  const geometry::Pose2 correction = r->nodes[n0 - 1] * node_poses_[n0 - 1].inverse();
  for (size_t i = 0; i < node_poses_.size(); ++i) {
    node_poses_[i] = i < n0 ? r->nodes[i] : correction * node_poses_[i];
  }
  for (size_t i = 0; i < submap_poses_.size(); ++i) {
    submap_poses_[i] = i < s0 ? r->submaps[i] : correction * submap_poses_[i];
  }
  for (size_t i = 0; i < r->active.size(); ++i) constraints_[i].active = r->active[i];
  return true;
}

bool PoseGraph::liveOptimizationDue() const {
  const double interval = options_.optimization.live_interval;
  if (options_.deterministic || interval <= 0.0 || optimizing_ || nodes_.empty()) return false;
  if (std::chrono::duration<double>(std::chrono::steady_clock::now() - last_launch_).count() < interval)
    return false;
  std::lock_guard lock(results_mutex_);
  return !found_.empty();
}

void PoseGraph::finish() {
  pool_.waitIdle();
  applyOptimizationResult();
  collectFoundConstraints();
  const auto start = std::chrono::steady_clock::now();
  optimizePoseGraph(submap_poses_, node_poses_, constraints_, options_.optimization,
                    options_.loop_closure, options_.optimization.final_max_iterations, priors_);
  ++optimizations_;
  priors_changed_ = prior_result_pending_ = false;
  std::lock_guard lock(results_mutex_);
  optimization_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void PoseGraph::setPriors(std::vector<PosePrior> priors) {
  std::erase_if(priors, [this](const PosePrior& p) { return p.node < 0 || p.node >= int(nodes_.size()); });
  priors_ = std::move(priors);
  priors_changed_ = true;
}

bool PoseGraph::poll() {
  bool applied = false;
  if (prior_result_pending_ && !optimizing_) {
    applyOptimizationResult();
    prior_result_pending_ = false;
    applied = true;
  }
  // Live, a finished optimisation is applied as soon as it is ready, not at the next node count.
  if (!options_.deterministic && !optimizing_ && applyOptimizationResult()) applied = true;
  if (nodes_.empty()) full_optimization_wanted_ = false;  // nothing to optimise
  // A full optimisation waits for the searches under way (nothing blocks on them: a later poll
  // launches it); the curator's corrections do not wait.
  const bool full_due = full_optimization_wanted_ && !optimizing_ && pool_.idle();
  if ((priors_changed_ || full_due) && !optimizing_ && !nodes_.empty()) {
    applyOptimizationResult();
    collectFoundConstraints();
    // A correction may bend the map far from where it was: run it to convergence.
    launchOptimization(options_.optimization.final_max_iterations, full_due);
    priors_changed_ = false;
    if (full_due) full_optimization_wanted_ = false;
    prior_result_pending_ = true;
  } else if (liveOptimizationDue()) {
    collectFoundConstraints();
    launchOptimization(options_.optimization.max_iterations);
  }
  return applied;
}

bool PoseGraph::settle() {
  if (!priors_changed_ && !prior_result_pending_ && !full_optimization_wanted_) return false;
  pool_.waitIdle();
  poll();
  pool_.waitIdle();
  poll();
  return true;
}

PoseGraphStats PoseGraph::stats() const {
  PoseGraphStats s;
  s.nodes = nodes_.size();
  s.submaps = submaps_.size();
  s.searches = searches_;
  s.optimizations = optimizations_;
  {
    std::lock_guard lock(results_mutex_);
    s.search_seconds = search_seconds_;
    s.optimization_seconds = optimization_seconds_;
  }
  const int gap = 2 * options_.submaps.num_range_data;
  for (const Constraint& c : constraints_) {
    if (c.kind != Constraint::Kind::kLoopClosure) continue;
    if (!c.active) {
      ++s.rejected_constraints;
      continue;
    }
    ++s.inter_constraints;
    const auto& members = submaps_[size_t(c.submap)]->nodes;
    if (!members.empty() && (c.node > members.back() + gap || c.node < members.front() - gap)) {
      ++s.loop_closures;
    }
  }
  return s;
}

}  // namespace cicerone::slam
