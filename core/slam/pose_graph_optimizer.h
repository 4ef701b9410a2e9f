#pragma once

#include <vector>

#include "core/slam/constraint.h"
#include "core/slam/pose_prior.h"
#include "core/slam/slam_options.h"

namespace cicerone::slam {

struct OptimizationSummary {
  int iterations = 0;
  int rejected = 0;      ///< loop closures switched off as outliers in this run
  double final_cost = 0.0;
};

/// Sparse pose-graph optimisation with Ceres: submap and node poses are the variables, each
/// constraint one residual (in standard deviations), loop closures under a Huber loss. The first
/// submap is held fixed. Loop closures still beyond OptimizationOptions::outlier_sigmas after
/// convergence are deactivated and the problem is solved again (a few rounds at most). All
/// constraints start active: the outcome depends only on the graph, not on earlier runs.
/// `priors` (the curator's corrections) hold nodes where she put them, without a robust loss:
/// she is right where the scans disagree. A prior on a node of the first submap (the map's
/// frame, held fixed) is ignored.
OptimizationSummary optimizePoseGraph(std::vector<geometry::Pose2>& submap_poses,
                                      std::vector<geometry::Pose2>& node_poses,
                                      std::vector<Constraint>& constraints,
                                      const OptimizationOptions& options,
                                      const LoopClosureOptions& loop_options, int max_iterations,
                                      const std::vector<PosePrior>& priors = {});

/// The residual of one constraint in standard deviations (norm over x, y, theta).
double constraintSigmas(const geometry::Pose2& submap_pose, const geometry::Pose2& node_pose,
                        const Constraint& c);

}  // namespace cicerone::slam
