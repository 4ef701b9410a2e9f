#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/texturing/correction_solver.h"

using namespace cicerone::texturing;

namespace {

Eigen::Matrix<double, 2, 3> randomJacobian(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix<double, 2, 3> J;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) J(r, c) = u(rng);
  return J;
}

/// Exact measurements Jb x_b - Ja x_a of the truth, at random Jacobians (a < 0: against the plan).
CorrectionMeasurement exact(std::mt19937& rng, int a, int b, const std::vector<Eigen::Vector3d>& truth) {
  CorrectionMeasurement m;
  m.a = a;
  m.b = b;
  m.Jb = randomJacobian(rng);
  m.value = m.Jb * truth[size_t(b)];
  if (a >= 0) {
    m.Ja = randomJacobian(rng);
    m.value -= m.Ja * truth[size_t(a)];
  }
  m.sigma = 0.001;
  return m;
}

}  // namespace

// Four views, each pair measured three times and view 0 anchored to the plan: with a weak prior
// the solve recovers every view's three corrections, and one wrong measurement among the
// redundant ones is rejected and no other; one that is not finite is never used.
TEST(CorrectionSolver, RecoversTheCorrectionsAndRejectsAnOutlier) {
  std::mt19937 rng(3);
  const std::vector<Eigen::Vector3d> truth{{0.01, -0.02, 0.003}, {-0.03, 0.01, -0.002}, {0.02, 0.0, 0.001}, {0.0, 0.04, -0.004}};
  std::vector<CorrectionMeasurement> m;
  for (int k = 0; k < 3; ++k) m.push_back(exact(rng, -1, 0, truth));
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      for (int k = 0; k < 3; ++k) m.push_back(exact(rng, a, b, truth));
  const size_t wrong = 7, nan = 11;
  m[wrong].value += Eigen::Vector2d(0.05, 0.0);
  m[nan].Jb(0, 0) = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Eigen::Vector3d> zero(4, Eigen::Vector3d::Zero());
  const auto x = solveCorrections(4, m, zero, Eigen::Vector3d(100.0, 100.0, 100.0), 0.002);
  for (size_t k = 0; k < 4; ++k) EXPECT_LT((x[k] - truth[k]).norm(), 1e-6) << "view " << k;
  for (size_t i = 0; i < m.size(); ++i) EXPECT_EQ(m[i].inlier, i != wrong && i != nan) << "measurement " << i;
}

// A view with no measurement keeps its prior; relative measurements alone leave the common part
// to the priors (here: both views' corrections split the measured difference).
TEST(CorrectionSolver, UnmeasuredViewKeepsItsPriorAndTheMeanComesFromThePriors) {
  CorrectionMeasurement m;
  m.a = 0;
  m.b = 1;
  m.Ja = m.Jb = (Eigen::Matrix<double, 2, 3>() << 1, 0, 0, 0, 1, 0).finished();
  m.value = Eigen::Vector2d(0.02, 0.0);
  m.sigma = 1e-4;
  std::vector<CorrectionMeasurement> ms{m};
  const std::vector<Eigen::Vector3d> prior{{0, 0, 0}, {0, 0, 0}, {0.7, -0.2, 0.01}};
  const auto x = solveCorrections(3, ms, prior, Eigen::Vector3d(1.0, 1.0, 1.0), 0.5);
  EXPECT_LT((x[2] - prior[2]).norm(), 1e-12);
  EXPECT_NEAR(x[1].x() - x[0].x(), 0.02, 1e-6);
  EXPECT_NEAR(x[1].x() + x[0].x(), 0.0, 1e-6);
  EXPECT_NEAR(x[0].z(), 0.0, 1e-12);  // nothing measured it
}

// An along-only measurement (a corner line) weighs on its first row alone.
TEST(CorrectionSolver, AlongOnlyMeasurementIgnoresItsSecondRow) {
  CorrectionMeasurement m;
  m.b = 0;
  m.Jb = (Eigen::Matrix<double, 2, 3>() << 1, 0, 0, 0, 1, 0).finished();
  m.value = Eigen::Vector2d(0.03, 0.5);
  m.sigma = 1e-4;
  m.along_only = true;
  std::vector<CorrectionMeasurement> ms{m};
  const auto x = solveCorrections(1, ms, {Eigen::Vector3d::Zero()}, Eigen::Vector3d(1.0, 1.0, 1.0), 0.5);
  EXPECT_NEAR(x[0].x(), 0.03, 1e-6);
  EXPECT_NEAR(x[0].y(), 0.0, 1e-12);
  EXPECT_TRUE(ms[0].inlier);
}
