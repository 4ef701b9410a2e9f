#include "core/export/trajectory_frames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace cicerone::exporting {
namespace {

/// A drive round a 6 m x 4 m room, one pose per 0.1 s.
std::vector<TrajectoryPose> drive() {
  std::vector<TrajectoryPose> out;
  for (int k = 0; k < 200; ++k) {
    const double a = 2.0 * M_PI * k / 200.0;
    out.push_back({0.1 * k, {3.0 * std::cos(a), 2.0 * std::sin(a), a + M_PI / 2}});
  }
  return out;
}

// The same drive in a frame turned by 0.1 deg and moved by (1.5 cm, -5 cm), with 1 cm noise on
// the other estimate: the fit gives the frame change back, and moving the drive by it lands on
// the other to the noise.
TEST(TrajectoryFrames, TheFrameChangeBetweenTwoEstimatesOfOneDrive) {
  const auto live = drive();
  const geometry::Pose2 T_live_offline(0.015, -0.05, 0.1 * M_PI / 180.0);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<TrajectoryPose> offline;
  for (size_t k = 0; k < live.size(); k += 2) {  // every other pose: the times still match
    const geometry::Pose2 p = T_live_offline.inverse() * live[k].pose;
    offline.push_back({live[k].timestamp, {p.x() + noise(rng), p.y() + noise(rng), p.theta()}});
  }
  offline.push_back({99.0, {50.0, 50.0, 0.0}});  // no partner: ignored
  const auto change = fitFrameChange(offline, live);
  ASSERT_TRUE(change);
  EXPECT_EQ(change->poses, 100);
  EXPECT_NEAR(change->T_to_from.x(), 0.015, 0.003);
  EXPECT_NEAR(change->T_to_from.y(), -0.05, 0.003);
  EXPECT_NEAR(change->T_to_from.theta(), 0.1 * M_PI / 180.0, 0.001);
  EXPECT_NEAR(change->rms, 0.01 * std::sqrt(2.0), 0.003);
  const auto moved = transformTrajectory(offline, change->T_to_from);
  EXPECT_NEAR((moved[10].pose.translation() - live[20].pose.translation()).norm(), 0.0, 0.05);
  EXPECT_NEAR(moved[10].pose.theta(), live[20].pose.theta(), 0.002);
}

// Too few shared times, or all at one place: no frame change can be told.
TEST(TrajectoryFrames, NothingToFitGivesNoFrameChange) {
  const auto live = drive();
  std::vector<TrajectoryPose> other{{1000.0, {}}, {1000.1, {}}, {1000.2, {}}};
  EXPECT_FALSE(fitFrameChange(other, live));
  std::vector<TrajectoryPose> standing, still;
  for (int k = 0; k < 10; ++k) {
    standing.push_back({0.1 * k, {1.0, 2.0, 0.0}});
    still.push_back({0.1 * k, {1.0, 2.0, 0.0}});
  }
  EXPECT_FALSE(fitFrameChange(standing, still));
}

}  // namespace
}  // namespace cicerone::exporting
