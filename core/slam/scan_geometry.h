#pragma once

#include <Eigen/Core>
#include <vector>

namespace cicerone::slam {

/// What the shape of a scan says about its own translation: sum over the returns of
/// w_i n_i n_i^T, n_i the surface normal at return i estimated from its beam-order neighbours
/// (as in point-to-line ICP's information, Censi 2007). A corridor's walls all have normals
/// across it, so its axis gets nothing. Returns without a neighbour on the same surface (an
/// isolated return, or across a depth jump) count nothing. `points` in beam order, in any one
/// frame; the matrix is in that frame.
Eigen::Matrix2d translationInformation(const std::vector<Eigen::Vector2f>& points,
                                       const std::vector<float>& weights);

/// A 2x2 weight that is `base` along well-constrained directions and grows linearly towards
/// `degenerate` along a direction whose information is below `ratio` times the best one's
/// (everywhere when there is no information at all).
Eigen::Matrix2d degeneracyAwareWeight(const Eigen::Matrix2d& information, double base,
                                      double degenerate, double ratio);

/// R M R^T: an information (or weight) matrix turned by `angle`.
Eigen::Matrix2d rotateMatrix(const Eigen::Matrix2d& m, double angle);

}  // namespace cicerone::slam
