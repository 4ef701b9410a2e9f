#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "core/slam/constraint.h"
#include "core/slam/fast_correlative_scan_matcher.h"
#include "core/slam/local_slam.h"
#include "core/slam/pose_graph_optimizer.h"
#include "core/slam/thread_pool.h"

namespace cicerone::slam {

struct PoseGraphStats {
  std::size_t nodes = 0;
  std::size_t submaps = 0;
  std::size_t searches = 0;             ///< loop-closure searches scheduled
  std::size_t inter_constraints = 0;    ///< accepted matches of nodes in other submaps
  std::size_t loop_closures = 0;        ///< of those, between parts of the run far apart in time
  std::size_t rejected_constraints = 0; ///< switched off by the optimiser as outliers
  std::size_t optimizations = 0;
  double search_seconds = 0.0;        ///< CPU time in loop-closure searches
  double optimization_seconds = 0.0;  ///< CPU time in optimisations
};

/// Global SLAM (the "backend"): nodes (inserted scans) and submaps, constraints between them
/// from local matching and from loop-closure searches in worker threads, and a sparse pose
/// graph optimisation, also in a worker. addNode() never waits for a search or an optimisation
/// unless `deterministic` is set; then results are taken at fixed node counts, which makes a
/// run repeatable whatever the number of threads and their timing.
class PoseGraph {
 public:
  explicit PoseGraph(const SlamOptions& options);
  ~PoseGraph();

  /// Adds an inserted scan (result.inserted must be true). Returns its node id (0, 1, ...).
  int addNode(const LocalSlamResult& result);
  /// Waits for all background work and runs the final optimisation.
  void finish();

  /// The curator's corrections: nodes held where she put them from now on, in every later
  /// optimisation. A change launches an optimisation of its own (poll() applies it), since a
  /// robot standing still adds no nodes that would.
  void setPriors(std::vector<PosePrior> priors);
  const std::vector<PosePrior>& priors() const { return priors_; }
  /// The mapping is over for now (the guidance ended, map completion ended): once the
  /// loop-closure searches under way have finished, one optimisation to convergence over all
  /// of them, as offline's last. Live, optimisations are short and come at node counts; the
  /// closures found in the last stretch would otherwise wait for nodes that never come.
  /// Without curator's corrections (priors) it also re-anchors the map frame on the first scan,
  /// as offline does.
  void requestFullOptimization() { full_optimization_wanted_ = true; }
  /// Launches the optimisation a change of priors or requestFullOptimization() asks for, and
  /// applies it once it is done; true when poses changed. Never waits. Live (not deterministic)
  /// it also applies any finished optimisation, and starts one for the closures found since
  /// the last (OptimizationOptions::live_interval).
  bool poll();
  /// The same, waiting for it: for lock-step runs and for a session rebuilt from its journal.
  /// False when there was nothing to wait for.
  bool settle();

  std::size_t numNodes() const { return nodes_.size(); }
  const geometry::Pose2& nodeGlobalPose(int node) const { return node_poses_[size_t(node)]; }
  const std::vector<geometry::Pose2>& nodeGlobalPoses() const { return node_poses_; }
  /// Every node's scan, in node order (shared: the scans never change).
  std::vector<std::shared_ptr<const RangeData>> nodeRangeDataAll() const;
  const geometry::Pose2& nodeLocalPose(int node) const { return nodes_[size_t(node)].local_pose; }
  sensors::Timestamp nodeTime(int node) const { return nodes_[size_t(node)].time; }
  const RangeData& nodeRangeData(int node) const { return *nodes_[size_t(node)].data; }
  const std::vector<geometry::Pose2>& submapGlobalPoses() const { return submap_poses_; }
  std::size_t numSubmaps() const { return submaps_.size(); }
  const std::shared_ptr<const Submap>& submap(int id) const { return submaps_[size_t(id)]->submap; }
  /// Centre of a submap (mean of its nodes) in the global frame.
  Eigen::Vector2d submapCentre(int submap) const;
  const std::vector<Constraint>& constraints() const { return constraints_; }
  PoseGraphStats stats() const;

 private:
  struct SubmapEntry {
    std::shared_ptr<const Submap> submap;
    bool finished = false;
    std::vector<int> nodes;
    Eigen::Vector2d centre_in_submap = Eigen::Vector2d::Zero();  ///< mean node position, submap frame
    std::size_t pulses = 0, samples = 0;  ///< fixed-ratio sampling of searches
    std::once_flag matcher_once;
    std::unique_ptr<FastCorrelativeScanMatcher> matcher;
  };
  struct NodeEntry {
    sensors::Timestamp time = 0.0;
    geometry::Pose2 local_pose;
    std::shared_ptr<const RangeData> data;
    std::shared_ptr<const std::vector<Eigen::Vector2f>> search_points;
    std::vector<int> submaps;
  };
  struct OptimizationResult {
    std::vector<geometry::Pose2> submaps, nodes;
    std::vector<bool> active;  ///< per constraint of the snapshot
    OptimizationSummary summary;
  };

  int submapId(const std::shared_ptr<const Submap>& submap, const geometry::Pose2& T_global_local);
  bool sample(SubmapEntry& entry);
  void searchNewNode(int node);
  void searchFinishedSubmap(int submap);
  void scheduleSearch(int node, int submap);
  void collectFoundConstraints();
  /// `reanchor`: then also move the whole map so that the first scan fits it at the origin
  /// (fitFirstScan), as offline's last step does.
  void launchOptimization(int max_iterations, bool reanchor = false);
  /// True when a finished optimisation was applied.
  bool applyOptimizationResult();
  /// Live: closures waiting and live_interval passed since the last launch.
  bool liveOptimizationDue() const;

  SlamOptions options_;
  std::vector<std::unique_ptr<SubmapEntry>> submaps_;
  std::map<const Submap*, int> submap_ids_;
  std::vector<NodeEntry> nodes_;
  std::vector<geometry::Pose2> node_poses_;    ///< global
  std::vector<geometry::Pose2> submap_poses_;  ///< global
  std::vector<Constraint> constraints_;
  std::vector<PosePrior> priors_;
  bool priors_changed_ = false;        ///< not yet in a launched optimisation
  bool full_optimization_wanted_ = false;  ///< asked for, not yet launched
  bool prior_result_pending_ = false;  ///< launched for new priors or to converge, not yet applied
  std::size_t searches_ = 0, optimizations_ = 0;
  int last_optimization_nodes_ = 0;  ///< graph size at the last optimisation point
  std::chrono::steady_clock::time_point last_launch_{};  ///< of the newest optimisation

  mutable std::mutex results_mutex_;
  std::vector<Constraint> found_;                   ///< from searches, not yet in the graph
  std::optional<OptimizationResult> optimization_;  ///< finished, not yet applied
  std::atomic<bool> optimizing_{false};
  double search_seconds_ = 0.0, optimization_seconds_ = 0.0;  ///< under results_mutex_

  ThreadPool pool_;  ///< last: its threads are joined before the state they use is destroyed
};

}  // namespace cicerone::slam
