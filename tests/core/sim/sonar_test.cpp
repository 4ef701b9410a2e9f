#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim_test_util.h"

using namespace cicerone;
using namespace cicerone::sim;
using namespace cicerone::sim::testing;

namespace {

sensors::SonarRing firstRing(World world, SimulatorOptions options) {
  Simulator sim(std::move(world), options);
  auto rings = messagesOf<sensors::SonarRing>(runFor(sim, 0.2));
  EXPECT_FALSE(rings.empty());
  return rings.empty() ? sensors::SonarRing{} : rings.front();
}

/// The transducer whose heading is nearest to `heading` (base frame).
size_t sonarFacing(const sensors::SonarRing& ring, double heading) {
  size_t best = 0;
  for (size_t i = 0; i < ring.T_base_sonar.size(); ++i)
    if (std::cos(ring.T_base_sonar[i].theta() - heading) >
        std::cos(ring.T_base_sonar[best].theta() - heading))
      best = i;
  return best;
}

}  // namespace

TEST(Sonar, APioneerRingHasEightTransducersEachWayAndWatchesBehind) {
  const auto ring = SonarModel::pioneerRing();
  ASSERT_EQ(ring.size(), 16u);
  int ahead = 0;
  for (const auto& s : ring) ahead += s.x() > 0.0;
  EXPECT_EQ(ahead, 8);
  sensors::SonarRing r;
  r.T_base_sonar = ring;
  r.ranges.assign(16, 1.0f);
  EXPECT_TRUE(sensors::watchesBehind(r));
  r.T_base_sonar.resize(8);  // the front array alone
  r.ranges.resize(8);
  EXPECT_FALSE(sensors::watchesBehind(r));
}

// A wall 1.2 m behind the robot, across its back, and another 2 m in front, both 4 m long: the
// rear sonars that face it hear it at 1.2 m minus their offset from the base centre.
TEST(Sonar, TheRearSonarsHearAWallBehindTheRobot) {
  const auto ring = firstRing(handBuiltWorld({straightWall("back", {-1.2, -2}, {-1.2, 2}),
                                              straightWall("front", {2.0, -2}, {2.0, 2})}),
                              exactOptions());
  ASSERT_EQ(ring.ranges.size(), 16u);
  const size_t back = sonarFacing(ring, std::numbers::pi - 0.17);  // the one at 170 deg
  const auto& T = ring.T_base_sonar[back];
  // Its beam (+-15 deg about 170 deg) holds the ray at right angles to the wall: the nearest
  // echo is straight back from the transducer.
  EXPECT_NEAR(ring.ranges[back], 1.2 + T.x(), 1e-3);
  const size_t front = sonarFacing(ring, 0.17);
  EXPECT_NEAR(ring.ranges[front], 2.0 - ring.T_base_sonar[front].x(), 1e-4);
  // Sideways (90 deg) its beam passes beyond the walls' ends: no echo.
  EXPECT_TRUE(std::isinf(ring.ranges[sonarFacing(ring, std::numbers::pi / 2)]));
}

TEST(Sonar, HearsAPersonsLegsAndCanBeSwitchedOff) {
  World w = handBuiltWorld({}, {}, {-1.0, 0.0});  // the curator stands 1 m behind the robot
  SimulatorOptions o = exactOptions();
  const auto ring = firstRing(w, o);
  const size_t back = sonarFacing(ring, std::numbers::pi - 0.17);
  EXPECT_LT(ring.ranges[back], 1.0 - 0.2);  // her nearer leg's face, < 1 m from the centre
  EXPECT_GT(ring.ranges[back], 0.4);
  o.sonar.enabled = false;
  Simulator sim(std::move(w), o);
  EXPECT_TRUE(messagesOf<sensors::SonarRing>(runFor(sim, 0.5)).empty());
}
