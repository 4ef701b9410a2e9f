#include <gtest/gtest.h>

#include "core/texturing/offset_solver.h"

using namespace cicerone::texturing;

// Exact chain measurements with a zero prior: the offsets are the truth minus its mean; one
// wrong measurement among redundant ones is rejected.
TEST(OffsetSolver, RecoversOffsetsUpToTheMeanAndRejectsAnOutlier) {
  const std::vector<Eigen::Vector2d> truth{{1.0, 0.0}, {-2.0, 0.5}, {3.0, -0.5}, {0.0, 1.0}};
  std::vector<PairShift> shifts;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) shifts.push_back({a, b, truth[size_t(b)] - truth[size_t(a)], 0.01});
  shifts[1].shift += Eigen::Vector2d(5.0, 0.0);  // 0 -> 2 wrong
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& t : truth) mean += t / 4.0;
  const std::vector<Eigen::Vector2d> zero(4, Eigen::Vector2d::Zero());
  const auto x = solveOffsets(4, shifts, zero, 100.0, 0.5);
  for (size_t k = 0; k < 4; ++k) EXPECT_NEAR((x[k] - (truth[k] - mean)).norm(), 0.0, 1e-3) << k;
  EXPECT_FALSE(shifts[1].inlier);
  for (size_t s = 0; s < shifts.size(); ++s) {
    if (s != 1) {
      EXPECT_TRUE(shifts[s].inlier) << s;
    }
  }
}

// An image with no measurement stays at its prior.
TEST(OffsetSolver, UnmeasuredImageKeepsItsPrior) {
  std::vector<PairShift> shifts{{0, 1, {2.0, 0.0}, 0.01}};
  const std::vector<Eigen::Vector2d> prior{{0.0, 0.0}, {0.0, 0.0}, {0.7, -0.2}};
  const auto x = solveOffsets(3, shifts, prior, 1.0, 0.5);
  EXPECT_NEAR((x[2] - prior[2]).norm(), 0.0, 1e-12);
  EXPECT_NEAR(x[1].x() - x[0].x(), 2.0, 1e-3);
}
