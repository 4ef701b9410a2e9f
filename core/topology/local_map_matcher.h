#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/topology/likelihood_field.h"
#include "core/topology/pose_with_covariance.h"

namespace cicerone::topology {

/// Where to look for one local map in another: the translation within ±`reach` of the
/// reference node in any heading (two nodes the curator made "at the same place" need not face
/// the same way).
struct MapMatchOptions {
  double reach = 0.6;                ///< m
  double coarse_step = 0.10;         ///< m
  double coarse_turn = 0.035;        ///< rad (2°)
  double fine_step = 0.01;           ///< m, within ± one coarse step of the best coarse pose
  double fine_turn = 0.0044;         ///< rad (0.25°), within ± 1.5 coarse turns
  int stride = 4;                    ///< score every 4th point of the matched map
  double likelihood_exponent = 0.1;  ///< as the particle filter tempers its scans
};

/// The pose of a node in a reference node's frame from their local maps alone: an exhaustive
/// coarse search over the window, then a fine one around the best; the estimate is the
/// likelihood-weighted mean of the fine grid and its spread the covariance.
PoseWithCovariance matchLocalMaps(const LikelihoodField& reference,
                                  const std::vector<Eigen::Vector2d>& points,
                                  const MapMatchOptions& options = {});

}  // namespace cicerone::topology
