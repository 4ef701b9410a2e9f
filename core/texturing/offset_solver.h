#pragma once
// Internal to core/texturing: image offsets from pairwise measured shifts (least squares).

#include <Eigen/Core>
#include <vector>

namespace cicerone::texturing {

/// Measured: the content of image b is displaced by `shift` relative to image a, i.e.
/// offset_b - offset_a = shift, with standard deviation sigma.
struct PairShift {
  int a = 0, b = 0;
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  double sigma = 1.0;
  bool inlier = true;
  /// Only the first component (along the wall) is measured; the second has no weight. An
  /// anchor to the plan's end (a corner line) says where an image lies along the wall, not
  /// up it.
  bool along_only = false;
};

/// Offsets minimising sum ((o_b - o_a - shift) / sigma)^2 + sum ((o_k - prior_k) / sigma_prior)^2.
/// The prior keeps images with no measurement where they are and fixes the common position.
/// Measurements whose residual exceeds `reject` (after a first solve) are marked outliers and
/// the offsets solved again, until none is rejected (at most a few rounds). Image `fixed` (if
/// >= 0) stays at its prior: the plan, to which anchors are measured.
std::vector<Eigen::Vector2d> solveOffsets(int images, std::vector<PairShift>& shifts,
                                          const std::vector<Eigen::Vector2d>& prior, double sigma_prior,
                                          double reject, int fixed = -1);

}  // namespace cicerone::texturing
