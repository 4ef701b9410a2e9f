#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/geometry/pose2.h"

namespace cicerone::topology {

struct LikelihoodFieldOptions {
  double resolution = 0.025;  ///< m per cell
  double max_distance = 0.3;  ///< m; distances are capped here (and outside the grid)
  double sigma = 0.05;        ///< m, spread of a return around the nearest map point
  /// Probability floor of a return, relative to a perfect hit: returns off the map (things the
  /// node never saw, people) cost at most this much, so they cannot veto a pose.
  double random_floor = 0.02;
  /// m beyond each map return still counted as seen, for returns a little behind a wall.
  double seen_beyond = 0.15;
};

/// The likelihood-field observation model of a local metric map: for each cell the distance to
/// the nearest map point, so that scoring a scan at a pose costs one lookup per return.
///
/// A node's map covers only what its sensor saw (an R-node: one 180° scan). A return where the
/// map saw nothing says nothing about the pose; scored as "far from every wall" it would pull
/// the robot towards the seen part (the end of a wall the map saw only partly). So, when the
/// map's sensor origins are known, cells along the map's beams are marked as seen, and a scan
/// is scored by the mean over its returns that land in seen cells.
class LikelihoodField {
 public:
  /// Every cell counts as seen.
  explicit LikelihoodField(const std::vector<Eigen::Vector2d>& map_points,
                           LikelihoodFieldOptions options = {});
  /// `origins[i]`: where the sensor was that saw `map_points[i]` (same frame).
  LikelihoodField(const std::vector<Eigen::Vector2d>& map_points,
                  const std::vector<Eigen::Vector2d>& origins, LikelihoodFieldOptions options = {});

  /// Distance from p (map frame) to the nearest map point, capped at max_distance.
  double distance(const Eigen::Vector2d& p) const;
  /// Whether the map's sensor saw the cell of p.
  bool seen(const Eigen::Vector2d& p) const;
  /// log p(scan | pose): the sum over returns of log(exp(-d²/2σ²) + floor), with the returns in
  /// unseen cells given the mean of the seen ones (at least a quarter of the returns count as
  /// seen, so a pose that puts the scan off the map is not rewarded). `points` are in the
  /// frame of `pose` (the robot's base), the pose in the map's frame.
  double logLikelihood(const geometry::Pose2& pose,
                       const std::vector<Eigen::Vector2d>& points) const;

  const LikelihoodFieldOptions& options() const { return options_; }

 private:
  LikelihoodFieldOptions options_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();  ///< map coordinates of cell (0, 0)'s corner
  int width_ = 0, height_ = 0;
  void build(const std::vector<Eigen::Vector2d>& map_points,
             const std::vector<Eigen::Vector2d>* origins);
  int cellIndex(const Eigen::Vector2d& p) const;  ///< -1 outside the grid

  std::vector<float> distance_;     ///< row-major, height_ x width_
  std::vector<std::uint8_t> seen_;  ///< same layout; empty: all seen
};

}  // namespace cicerone::topology
