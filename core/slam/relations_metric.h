#pragma once

#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/slam/offline_slam.h"

namespace cicerone::slam {

/// One reference relation of the Freiburg benchmarks: the motion from the pose at t1 to the
/// pose at t2, in the frame of the pose at t1.
struct Relation {
  double t1 = 0.0, t2 = 0.0;
  geometry::Pose2 delta;
};

/// Reads "t1 t2 x y z roll pitch yaw" (or "t1 t2 x y yaw") lines; '#' lines are comments.
Result<std::vector<Relation>> readRelations(const std::string& path);

/// The relative-relations metric of Kümmerle et al. (Autonomous Robots 27(4), 2009), as
/// shared/tools/slam_eval.py computes it: per relation E = inv(delta*) * inv(P(t1)) * P(t2);
/// the translational error is |E.xy|, the rotational one |E.theta|. Mean, population standard
/// deviation and maximum of the absolute errors.
struct RelationsError {
  std::size_t used = 0, skipped = 0;  ///< skipped: a timestamp with no pose within tolerance
  double translation_mean = 0.0, translation_std = 0.0, translation_max = 0.0;  ///< m
  double rotation_mean = 0.0, rotation_std = 0.0, rotation_max = 0.0;           ///< deg
};

RelationsError evaluateRelations(const std::vector<TrajectoryPose>& trajectory,
                                 const std::vector<Relation>& relations, double tolerance = 0.001);

}  // namespace cicerone::slam
