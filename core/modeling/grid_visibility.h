#pragma once

#include <Eigen/Core>

#include "core/slam/probability_grid.h"

namespace cicerone::modeling {

/// The fraction of the line from p to q that the grid has seen as free: beams went through it.
/// A gap in a wall that was seen through is a door or a passage; one that was never seen (unknown
/// cells) is a part of the wall the lidar did not reach.
double seenFreeFraction(const slam::ProbabilityGrid& grid, const Eigen::Vector2d& p,
                        const Eigen::Vector2d& q);

}  // namespace cicerone::modeling
