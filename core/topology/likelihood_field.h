#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"

namespace cicerone::topology {

struct LikelihoodFieldOptions {
  double resolution = 0.05;    ///< m per cell
  double max_distance = 0.5;   ///< m; distances are capped here (and outside the grid)
  double sigma = 0.10;         ///< m, spread of a return around the nearest map point
  /// Probability floor of a return, relative to a perfect hit: returns off the map (things the
  /// node never saw, people) cost at most this much, so they cannot veto a pose.
  double random_floor = 0.02;
};

/// The likelihood-field observation model of a local metric map: for each cell the distance to
/// the nearest map point, so that scoring a scan at a pose costs one lookup per return.
class LikelihoodField {
 public:
  LikelihoodField(const std::vector<Eigen::Vector2d>& map_points, LikelihoodFieldOptions options = {});

  /// Distance from p (map frame) to the nearest map point, capped at max_distance.
  double distance(const Eigen::Vector2d& p) const;
  /// log p(scan | pose): the sum over returns of log(exp(-d²/2σ²) + floor). `points` are in the
  /// frame of `pose` (the robot's base), the pose in the map's frame.
  double logLikelihood(const geometry::Pose2& pose, const std::vector<Eigen::Vector2d>& points) const;

  const LikelihoodFieldOptions& options() const { return options_; }

 private:
  LikelihoodFieldOptions options_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();  ///< map coordinates of cell (0, 0)'s corner
  int width_ = 0, height_ = 0;
  std::vector<float> distance_;  ///< row-major, height_ x width_
};

}  // namespace cicerone::topology
